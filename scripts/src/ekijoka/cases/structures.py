"""What stands on (or in) the liquefaction scene's bed: rigid structures of overlapping
spheres (constant/structureProperties; absent = none, the scene as it was).

Each structure is one LIGGGHTS `fix rigid` body of spheres of radius R on a square
lattice `spacing` apart, in the scene's one layer (z = the box's middle):

- a footing: a plate `width` wide of `rows` rows, put on the bed's surface (the highest
  grain under it, DEM/bed.dump) and settled onto it under its buoyant weight; its
  `bearingPressure` q [Pa] = (weight - buoyancy) / (width x thickness) sets its density;
- a pipe: a filled disk of `diameter` (contact outline) centred at `centre`, buried: the
  grains where it goes are deleted and the bed re-settles around it (the pipe held);
  its `specificGravity` (mass / the mass of the water it displaces) sets its density.

Volumes: the fluid sees each sphere as a disk of fluidRadiusRatio R through the
thickness, so a body displaces the union of its disks times the thickness (V_f,
computed on a fine grid here). LIGGGHTS sums the spheres' masses (their overlaps
counted each time): the density is the body's mass over N 4/3 pi R^3. In 2D the
coupling scales each disk's load by s = 4R/(3 t c^2), the sphere's mass over the disk's
(loadModel::addScaled), so LIGGGHTS's world is s times as heavy as the fluid's: a body's
LIGGGHTS mass is s x its mass as the fluid sees it (a pipe: s SG rho V_f), and a
footing's bearing pressure is LIGGGHTS's, (M g - s rho g V_f) / (width t), as the
grains' contact stresses are (1.09 x the fluid's for R = 1 mm, c = 0.7, t = 2.5 mm).

The buoyancy the IB gives a body is too large: its momentum-exchange load gives
every particle the buoyancy of its own disk, rho g pi (c R)^2 t, so a body of N
overlapping disks gets rho g N pi (c R)^2 t instead of rho g V_f (1.74 x for the
shipped footing, 2.06 x for the pipe; tests/test_structures.py measures it). The coupling
knows no bodies; the correction is the deck's (DEM/bodies.in): each atom of a body gets
s rho (N pi (c R)^2 t - V_f)/N (g - a(t)) (g down, a(t) the container's acceleration): the
excess lift taken back in the container's frame, by fix addforce, which fix rigid sums
with the fluid's own load."""
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .._errors import EkijokaError

STRUCTURE_FILE = "constant/structureProperties"
KINDS = ("footing", "pipe")


@dataclass
class Structure:
    name: str
    kind: str
    x: np.ndarray               # atom centres [m]
    y: np.ndarray
    radius: float               # LIGGGHTS sphere radius [m]
    mass: float                 # the body's mass [kg]
    fluid_volume: float         # V_f: the union of its fluid disks x thickness [m^3]
    disk_volume: float          # N pi (c R)^2 t: what the IB's buoyancy counts [m^3]
    keys: dict = field(default_factory=dict)
    scale: float = 1.0          # the coupling's 2D load scaling 4R / (3 t c^2)

    @property
    def density(self):
        return self.mass / (len(self.x) * 4 / 3 * np.pi * self.radius**3)


def union_area(x, y, r, cell=None):
    """Area of the union of disks (centres x, y, radius r), counted on a grid of cells
    r/40 wide (area to about 0.1 % for the bodies here)."""
    cell = cell or r / 40
    gx = np.arange(x.min() - r, x.max() + r + cell, cell)
    gy = np.arange(y.min() - r, y.max() + r + cell, cell)
    X, Y = np.meshgrid(gx + cell / 2, gy + cell / 2, indexing="ij")
    inside = np.zeros(X.shape, bool)
    for xi, yi in zip(x, y):
        inside |= (X - xi) ** 2 + (Y - yi) ** 2 <= r**2
    return inside.sum() * cell**2


def footing_lattice(left, right, bottom, rows, spacing, radius):
    """Centres of a plate from x = left to right with its lowest sphere touching y =
    bottom: `rows` rows `spacing` apart, each from left + R to right - R, its spheres
    evenly at most `spacing` apart."""
    # at most `spacing` apart (the fluid's disks must overlap), evenly over the width
    n = int(np.ceil((right - left - 2 * radius) / spacing - 1e-9)) + 1
    xs = np.linspace(left + radius, right - radius, n)
    x, y = np.meshgrid(xs, bottom + radius + spacing * np.arange(rows), indexing="ij")
    return x.ravel(), y.ravel()


def pipe_lattice(cx, cy, diameter, spacing, radius):
    """Centres of a filled disk: the square lattice through (cx, cy) within
    diameter/2 - R of it (its spheres inside the outline)."""
    reach = diameter / 2 - radius
    k = np.arange(-int(reach / spacing) - 1, int(reach / spacing) + 2)
    dx, dy = np.meshgrid(k * spacing, k * spacing, indexing="ij")
    keep = np.hypot(dx, dy) <= reach + 1e-12
    return cx + dx[keep], cy + dy[keep]


def _get(d, key, where, kind=float):
    if key not in d:
        raise EkijokaError(f"{where}: {key}: missing required key; fix: add it (see the file's comments)")
    return kind(d[key])


def read_structures(case, bed_top=None):
    """The structures of a case (constant/structureProperties), [] when it has none.
    bed_top(x0, x1): the bed's surface under a footing from x0 to x1 (default: from
    DEM/bed.dump's last frame)."""
    from foamlib import FoamFile

    case = Path(case)
    path = case / STRUCTURE_FILE
    if not path.is_file():
        return []
    props = FoamFile(path)
    demp = FoamFile(case / "constant/demProperties")
    c = float(demp["immersedBoundary"].get("fluidRadiusRatio", 1.0))
    rho_f = float(FoamFile(case / "constant/transportProperties")["water"]["rho"])
    g = float(np.linalg.norm(FoamFile(case / "constant/g")["value"]))
    thick = 0.0025                  # the decks' box in z (in.deposit's tank)
    out = []
    for name in props:
        if name == "FoamFile" or not hasattr(props[name], "keys"):
            continue
        d = dict(props[name])
        where = f"{path}: {name}"
        kind = d.get("type")
        if kind not in KINDS:
            raise EkijokaError(f"{where}: type {kind}: unknown; fix: one of {', '.join(KINDS)}")
        radius = _get(d, "sphereRadius", where)
        spacing = _get(d, "spacing", where)
        if spacing >= 2 * c * radius / np.sqrt(2):
            raise EkijokaError(f"{where}: spacing {spacing}: the fluid's disks (radius {c * radius:g}) would leave "
                               f"holes between the lattice's spheres; fix: spacing < {2 * c * radius / np.sqrt(2):.4g}")
        if kind == "footing":
            width, cx = _get(d, "width", where), _get(d, "centre", where)
            rows, q = _get(d, "rows", where, int), _get(d, "bearingPressure", where)
            left, right = cx - width / 2, cx + width / 2
            top = bed_top(left, right) if bed_top else _dump_top(case, left, right)
            # a tenth of a millimetre above the highest grain: it settles onto the bed
            x, y = footing_lattice(left, right, top + 1e-4, rows, spacing, radius)
        else:
            cx, cy = (float(v) for v in _get(d, "centre", where, list))
            diameter, sg = _get(d, "diameter", where), _get(d, "specificGravity", where)
            x, y = pipe_lattice(cx, cy, diameter, spacing, radius)
        v_f = union_area(x, y, c * radius) * thick
        v_disks = len(x) * np.pi * (c * radius) ** 2 * thick
        # LIGGGHTS's world: the coupling scales a disk's load by the sphere's mass over the
        # disk's, s = 4R / (3 t c^2), so that a grain accelerates alike in both; a body of
        # spheres of R, as heavy in LIGGGHTS as s x its mass as the fluid sees it, does too
        s_2d = 4 * radius / (3 * thick * c**2)
        mass = (q * width * thick / g + s_2d * rho_f * v_f) if kind == "footing" else s_2d * sg * rho_f * v_f
        out.append(Structure(name, kind, x, y, radius, mass, v_f, v_disks, d, scale=s_2d))
    return out


def _dump_top(case, left, right):
    from ..readers.dump import last_frame

    f = last_frame(Path(case) / "DEM/bed.dump")
    x, y, r = f["x"], f["y"], f["radius"]
    under = (x + r > left) & (x - r < right)
    return float((y[under] + r[under]).max())


def write_decks(case, structures, z=0.00125):
    """DEM/structures.atoms (in.structures: the atoms, their groups and densities),
    DEM/bodies.in (in.liggghts: the rigid bodies; without structures only the group of
    grains, every atom) and DEM/structures.json (what ekijoka liquefaction measures)."""
    from foamlib import FoamFile

    case = Path(case)
    dem = case / "DEM"
    # the grains integrated one by one: every atom but a rough floor's (DEM/grains.in's
    # group floor, held) and the structures'
    bodies = ["# The rigid structures (constant/structureProperties; written by ekijoka structures)",
              "group           grains subtract all floor"]
    if not structures:
        (dem / "bodies.in").write_text("\n".join(bodies + ["# none: every atom but the floor's is a grain"]) + "\n")
        (dem / "structures.json").write_text("[]\n")
        return
    rho_f = float(FoamFile(case / "constant/transportProperties")["water"]["rho"])
    g = float(np.linalg.norm(FoamFile(case / "constant/g")["value"]))
    names = " ".join(s.name for s in structures)
    # LIGGGHTS creates no atoms after a restart with per-atom data (contact history): the
    # box and the grains as deposited (DEM/bed.dump's last frame, at rest), then theirs
    from ..analysis.liquefaction import grain_densities
    from ..readers.dump import last_frame

    bed = last_frame(dem / "bed.dump")
    rho_s = grain_densities(dem / "grains.in")
    # the fluid's box (in.deposit dumped the bed in its taller box of the rain)
    lo, hi = bed.lo, bed.hi.copy()
    hi[1] = float(FoamFile(case / "constant/bedProperties")["height"])
    atoms = ["# The bed as deposited (DEM/bed.dump) and the structures' atoms (ekijoka structures)",
             f"region          tank block {lo[0]:.9g} {hi[0]:.9g} {lo[1]:.9g} {hi[1]:.9g} {lo[2]:.9g} {hi[2]:.9g} "
             "units box",
             "create_box      1 tank"]
    order = np.argsort(bed["id"])
    ids = bed["id"][order].astype(int)
    if (ids != np.arange(1, len(ids) + 1)).any():
        raise EkijokaError(f"{dem / 'bed.dump'}: the grains' tags are not 1..{len(ids)}; fix: deposit again")
    for k, xi, yi, zi, ri in zip(ids, *(bed[c][order] for c in ("x", "y", "z", "radius"))):
        atoms.append(f"create_atoms    1 single {xi:.9g} {yi:.9g} {zi:.9g} units box")
        atoms.append(f"set             atom {k} diameter {2 * ri:.9g} density {rho_s[k]:g}")
    from .liquefaction import floor_group, floor_grains

    atoms.append(floor_group(floor_grains(dem / "grains.in")))
    atoms.append("group           grains subtract all floor")
    settle = ["# The footings settle onto the bed under their buoyant weight (ekijoka structures)"]
    tag = len(ids) + 1                  # after the grains' tags
    info = []
    for s in structures:
        ids = list(range(tag, tag + len(s.x)))
        for k, (xi, yi) in zip(ids, zip(s.x, s.y)):
            atoms.append(f"create_atoms    1 single {xi:.7f} {yi:.7f} {z:.7f} units box")
            atoms.append(f"set             atom {k} diameter {2 * s.radius:.7f} density {s.density:.6g}")
        atoms.append(f"group           {s.name} id {ids[0]}:{ids[-1]}")
        tag += len(s.x)
        info.append({"name": s.name, "kind": s.kind, "ids": [ids[0], ids[-1]], "radius": s.radius,
                     "mass": s.mass, "fluid_volume": s.fluid_volume, "disk_volume": s.disk_volume,
                     "density": s.density, "scale": s.scale, "x0": float(s.x.mean()), "y0": float(s.y.mean()),
                     "keys": {k: v if isinstance(v, (int, float, str)) else list(v) for k, v in s.keys.items()}})
        if s.kind == "footing":
            buoyant = g * (1 - s.scale * rho_f * s.fluid_volume / s.mass)
            settle += [f"neigh_modify    exclude group {s.name} {s.name}",
                       f"fix             gravity_{s.name} {s.name} gravity {buoyant:.6g} vector 0 -1 0",
                       f"fix             settle_{s.name} {s.name} rigid group 1 {s.name} "
                       "force * on on off torque * off off on"]
    atoms.append(f"group           structures union {names}")
    # then the grains where a pipe goes (any that would overlap it); created first, so
    # that the new atoms' tags follow the grains' (create_atoms takes the largest + 1)
    for s in structures:
        if s.kind == "pipe":
            reach = np.hypot(s.x - s.x.mean(), s.y - s.y.mean()).max() + s.radius + 0.0011
            atoms += [f"region          hole_{s.name} cylinder z {s.x.mean():.7f} {s.y.mean():.7f} {reach:.7f} "
                      "INF INF units box",
                      f"group           hole_{s.name} region hole_{s.name}",
                      f"group           hole_{s.name} subtract hole_{s.name} structures",
                      f"delete_atoms    group hole_{s.name} compress no"]
    (dem / "structures.settle").write_text("\n".join(settle) + "\n")
    (dem / "structures.atoms").write_text("\n".join(atoms) + "\n")

    bodies.append(f"group           grains subtract all floor {names}")
    for s in structures:
        # a body's spheres overlap each other for good: no contacts between them
        bodies.append(f"neigh_modify    exclude group {s.name} {s.name}")
    # in-plane bodies: forces in x-y, rotation about z only
    # `held true`: the body stays where it is (a check of the fluid's load on it)
    held = [k for k, s in enumerate(structures, start=1)
            if str(s.keys.get("held", False)).lower() in ("true", "yes", "on")]
    flags = "".join(f" force {k} off off off torque {k} off off off" for k in held)
    bodies.append(f"fix             bodies structures rigid group {len(structures)} {names} "
                  f"force * on on off torque * off off on{flags}")
    # the IB's buoyancy excess, taken back: -rho (V_disks - V_f)/N (g - a(t)) per atom, in
    # the container's frame (a(t) of constant/shakingProperties, as ekijoka shaking-table)
    bodies += _frame_acceleration(case)
    for s in structures:
        dv = s.scale * (s.disk_volume - s.fluid_volume) / len(s.x)
        bodies.append(f"variable        bx_{s.name} equal {-rho_f * dv:.6e}*v_ax")
        bodies.append(f"fix             buoy_{s.name} {s.name} addforce v_bx_{s.name} {-rho_f * g * dv:.6e} 0.0")
    (dem / "bodies.in").write_text("\n".join(bodies) + "\n")
    (dem / "structures.json").write_text(json.dumps(info, indent=1) + "\n")


def _frame_acceleration(case):
    """LIGGGHTS equal-style variables for a(t) along x (the scene shakes along x):
    A env sin(2 pi f (t - start)), env the ramps (no min/max in LIGGGHTS's formulas:
    max(u, 0) = (u + |u|)/2, min(u, 1) = (u + 1 - |u - 1|)/2)."""
    from .liquefaction import Shaking

    s = Shaking.read(case)
    if abs(s.direction[1]) > 1e-12 or abs(s.direction[2]) > 1e-12:
        raise EkijokaError(f"{case}/constant/shakingProperties: direction {s.direction}: structures take the "
                           "buoyancy excess back along x only; fix: direction (1 0 0)")
    ramp = s.ramp_cycles / s.frequency
    up = f"(time-{s.start:.9g})/{ramp:.9g}" if ramp > 0 else "1e9"
    down = f"({s.end:.9g}-time)/{ramp:.9g}" if ramp > 0 else "1e9"
    return [f"variable        rampUp equal \"({up}+abs({up}))/2\"",
            f"variable        rampDown equal \"({down}+abs({down}))/2\"",
            "variable        env0 equal \"(v_rampUp+v_rampDown-abs(v_rampUp-v_rampDown))/2\"",
            "variable        env equal \"(v_env0+1-abs(v_env0-1))/2\"",
            f"variable        ax equal \"{s.amplitude * s.direction[0]:.9g}*v_env*"
            f"sin(2*PI*{s.frequency:.9g}*(time-{s.start:.9g}))\""]
