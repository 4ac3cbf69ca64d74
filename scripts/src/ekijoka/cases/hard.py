"""The hard cases of the stability suite (issue 6): the moments where coupled solvers
blow up, as small 2D BoxCase runs with real water and air (rho 1000/1.2 kg/m^3, mu
1e-3/1.8e-5 Pa s, sigma 0.07 N/m), particles 4 cells across.

Each builder returns a HardCase; HardCase.run() runs it and HardCase.measure() returns
what the suite asserts (Measured). The plane of a 2D case is x-y with gravity along -y;
z is the mesh's one-cell thickness (empty), periodic in LIGGGHTS."""
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from foamlib import FoamFile

from ..analysis.boundedness import Grid, energies, fields_finite, max_overlaps, read_log
from .box import DECK_FOOTER, BoxCase, deck_header, run, run_solver
from .foamfile import write_field
from ..readers.dump import iter_dump
from ..readers.particles import read_particles

RHO_W, RHO_A = 1000.0, 1.2
TRANSPORT = ("water { transportModel Newtonian; nu 1e-06; rho 1000; }\n"
             "air { transportModel Newtonian; nu 1.5e-05; rho 1.2; }")   # mu 1.8e-5 Pa s
SIGMA = 0.07
G = (0.0, -9.81, 0.0)
D = 0.02                    # particle diameter [m]
H_CELL = D / 4              # d/h = 4
THICK = 0.025               # mesh thickness [m]: more than d, so LIGGGHTS's z images never touch
IB = "immersedBoundary { virtualMass 1.5; referenceDensity 1000; }\n"
# Contacts stiff enough that a 5 m/s impact (with the virtual mass, 15 g) overlaps by
# 0.6 mm = 3 % of d (v sqrt(m/kn)); they last pi sqrt(m/kn) ~ 0.3 ms, 30 DEM steps of 1e-5 s
CONTACT = dict(kn=1.0e6, kt=2.5e5, gamman=5.0, gammat=2.5, friction=0.3)
DUMP_EVERY = 10             # DEM steps between overlap checks (a contact is seen 3 times or more)


@dataclass
class Particle:
    x: float
    y: float
    sg: float = 2.0
    d: float = D
    vx: float = 0.0
    vy: float = 0.0


@dataclass
class Measured:
    """Everything the suite asserts, for one run."""

    finished: bool
    finite: bool
    alpha_min: float
    alpha_max: float
    max_courant: float
    continuity_local: float             # largest 'sum local' of any corrector
    continuity_cumulative: float        # |cumulative| at the end
    kinetic_excess: float               # max(KE - energy put in) / max(energy put in)
    kinetic_peak: float                 # max KE / max energy put in
    water_volume_drift: float           # max |V(t) - V(0)| / V(0)
    pair_overlap: float                 # largest, / d
    wall_overlap: float
    wall_time: float
    steps: int


@dataclass
class HardCase:
    name: str
    case: BoxCase
    walls: list = field(default_factory=list)        # (axis, position) planes of the deck
    periodic: dict = field(default_factory=dict)     # axis: length
    nprocs: int = 1
    dumped: bool = True
    info: dict = field(default_factory=dict)         # what the builder set up (for case_notes)
    wall_time: float = 0.0

    @property
    def root(self) -> Path:
        return Path(self.case.root)

    def run(self, env, check=True):
        start = time.perf_counter()
        proc = run_solver(self.root, env, nprocs=self.nprocs, check=check)
        self.wall_time = time.perf_counter() - start
        (self.root / "log.interIbDemFoam").write_text(proc.stdout + proc.stderr)
        if self.nprocs > 1 and proc.returncode == 0:
            run(["reconstructPar"], self.root, env)     # the fields, measured serially
        return proc

    def particles(self):
        return read_particles(self.root / "postProcessing/particles.csv")

    def measure(self) -> Measured:
        grid = Grid.of(self.case)
        log = read_log(self.root / "log.interIbDemFoam")
        thickness = self.case.hi[2] - self.case.lo[2] if self.case.empty_z else None
        e = energies(self.root, grid, self.case.g, RHO_W, RHO_A, thickness,
                     radius_ratio=self.info.get("fluid_radius_ratio", 1.0))
        pair = wall = 0.0
        if self.dumped:
            frames = iter_dump(self.root / "DEM/frames.dump", columns=("x", "y", "z", "radius"))
            pair, wall = max_overlaps(frames, self.walls, self.periodic)
        v = e.water_volume
        return Measured(
            finished=log.finished, finite=fields_finite(self.root, grid),
            alpha_min=float(log.alpha_min.min()), alpha_max=float(log.alpha_max.max()),
            max_courant=float(np.nanmax(log.courant)),
            continuity_local=float(log.continuity_local.max()),
            continuity_cumulative=float(abs(log.continuity_cumulative[-1])),
            kinetic_excess=e.kinetic_excess(),
            kinetic_peak=float(e.kinetic.max() / e.energy_input.max()),
            water_volume_drift=float(np.abs(v - v[0]).max() / v[0]),
            pair_overlap=pair, wall_overlap=wall, wall_time=self.wall_time, steps=len(log.time))


def tank(root, name, width, height, particles, level=None, end_time=0.1, write=0.005,
         delta_t=2e-4, max_delta_t=1e-3, dem_dt=1e-5, contact=CONTACT, nprocs=(1, 1, 1),
         periodic_x=False, h=H_CELL, thick=THICK, dump_every=DUMP_EVERY, ib=IB, **kw) -> HardCase:
    """A closed 2D tank (walls in the mesh and in the deck), water below `level` (None:
    full of water) under air, the particles placed with their initial velocities."""
    hi = (width, height, thick)
    walls = [(1, 0.0), (1, height)] + ([] if periodic_x else [(0, 0.0), (0, width)])
    planes = {(0, 0.0): "xplane 0.0", (0, width): f"xplane {width!r}",
              (1, 0.0): "yplane 0.0", (1, height): f"yplane {height!r}"}
    deck = deck_header((0, 0, 0), hi, dt=dem_dt, gravity=(0, -1, 0),
                       periodic="p f p" if periodic_x else "f f p", **contact)
    deck += "".join(f"fix wall{i} all wall/gran model hooke/stiffness tangential history "
                    f"primitive type 1 {planes[w]} absolute_damping on\n" for i, w in enumerate(walls))
    for i, p in enumerate(particles, 1):
        deck += (f"create_atoms 1 single {p.x!r} {p.y!r} {thick / 2!r} units box\n"
                 f"set atom {i} diameter {p.d!r} density {1000 * p.sg!r}\n")
    for i, p in enumerate(particles, 1):
        if p.vx or p.vy:
            deck += f"group p{i} id {i}\nvelocity p{i} set {p.vx!r} {p.vy!r} 0.0 units box\n"
    deck += DECK_FOOTER + f"dump frames all custom {dump_every} DEM/frames.dump id x y z radius\n"
    cells = (round(width / h), round(height / h), 1)
    args = dict(hi=hi, cells=cells, g=G, empty_z=True, sigma=SIGMA, transport=TRANSPORT,
                deck=deck, dem_properties='deck "DEM/in.liggghts";\n' + ib, end_time=end_time,
                write_interval=write, write_control="adjustableRunTime", delta_t=delta_t,
                adjust_time_step=True, extra_control=f"maxDeltaT {max_delta_t!r};",
                decomposition=nprocs)
    if level is not None:
        args["water_box"] = ((-1.0, -1.0, -1.0), (width + 1.0, level, thick + 1.0))
    args.update(kw)
    case = BoxCase(root, **args).write()
    return HardCase(name, case, walls=walls, periodic={0: width} if periodic_x else {},
                    nprocs=int(np.prod(nprocs)))


# ---------------------------------------------------------------- the cases

def dam_break(root, end_time=0.6) -> HardCase:
    """Martin & Moyce's column (a = 0.146 m wide, 2a high) in a 4a x 4a tank, real water
    and air, maximum Courant number 0.9, semi-implicit MULES as in interFoam's damBreak
    tutorial; no particles (interIbDemFoam without constant/demProperties), 48 x 48
    cells. The surge hits the far wall at 0.25 s, runs up it and falls back by 0.6 s."""
    a = 0.146
    case = BoxCase(root, hi=(4 * a, 4 * a, 0.0146), cells=(48, 48, 1), g=G, empty_z=True,
                   water_box=((-1.0, -1.0, -1.0), (a, 2 * a, 1.0)), sigma=SIGMA, transport=TRANSPORT,
                   dem_properties=None, end_time=end_time, write_interval=0.02,
                   write_control="adjustableRunTime", delta_t=1e-3, adjust_time_step=True,
                   max_co=0.9, alpha_controls="nAlphaCorr 2; nAlphaSubCycles 1; cAlpha 1; "
                   "MULESCorr yes; nLimiterIter 5;").write()
    return HardCase("damBreak", case, dumped=False)


def surface_impact(root, sg, speed, end_time) -> HardCase:
    """A particle thrown down at `speed` from one cell above still water 3.5 d deep."""
    level = 0.07
    p = Particle(0.06, level + D / 2 + H_CELL, sg=sg, vy=-speed)
    hc = tank(root, f"impact SG {sg:g} at {speed:g} m/s", 0.12, 0.12, [p], level=level,
              end_time=end_time, delta_t=min(2e-4, 0.2 * H_CELL / speed))
    hc.info.update(level=level, speed=speed)
    return hc


def head_on(root, speed=1.0, end_time=0.06) -> HardCase:
    """Two particles of SG 2.0 thrown at each other at `speed` each, in water, from a
    gap of half a diameter."""
    ps = [Particle(0.1 - 0.75 * D, 0.05, vx=speed), Particle(0.1 + 0.75 * D, 0.05, vx=-speed)]
    hc = tank(root, "head-on collision in water", 0.2, 0.1, ps, end_time=end_time,
              delta_t=0.2 * H_CELL / speed)
    hc.info.update(speed=speed)
    return hc


def wall_hit(root, speed=1.0, end_time=0.06) -> HardCase:
    """A particle of SG 2.0 thrown at a side wall at `speed`, in water, from a gap of
    half a diameter."""
    hc = tank(root, "wall impact in water", 0.1, 0.1, [Particle(D, 0.05, vx=-speed)],
              end_time=end_time, delta_t=0.2 * H_CELL / speed)
    hc.info.update(speed=speed)
    return hc


def shear_flow(root, rate=2.0, end_time=1.0, h=H_CELL) -> HardCase:
    """A neutrally buoyant particle (SG 1.0), at rest at first, in the middle of a simple
    shear flow u = rate (y - H/2) in water: periodic in x, slip walls at y = 0 and H, where
    the linear profile is a steady solution (viscous decay time H^2/nu ~ 1e4 s). It spins
    up toward rate/2, slowly (particle Reynolds number rate R^2/nu = 200); the density
    ratio 1 is where explicit coupling fails without the inner-fluid momentum and the
    virtual mass. Once the particle drifts off the line where the flow is at rest, it
    moves through the mesh and the staircase of forced cells turns it: at d/h = 4 up to
    2.8 x rate/2 or against the shear (README, Hard cases); the error falls with h."""
    W, H = 0.2, 0.1
    hc = tank(root, "neutral particle in shear", W, H, [Particle(W / 2, H / 2, sg=1.0)],
              end_time=end_time, write=0.02, delta_t=1e-3, max_delta_t=0.01, periodic_x=True,
              h=h)
    hc.info.update(rate=rate)
    r, (nx, ny, _) = hc.root, hc.case.cells
    FoamFile(r / "system/blockMeshDict")["boundary"] = [
        ("left", {"type": "cyclic", "neighbourPatch": "right", "faces": [[0, 4, 7, 3]]}),
        ("right", {"type": "cyclic", "neighbourPatch": "left", "faces": [[1, 2, 6, 5]]}),
        ("walls", {"type": "wall", "faces": [[0, 1, 5, 4], [3, 7, 6, 2]]}),
        ("frontAndBack", {"type": "empty", "faces": [[0, 3, 2, 1], [4, 5, 6, 7]]})]
    y = (np.arange(ny) + 0.5) * H / ny
    u = np.repeat(rate * (y - H / 2), nx)

    def bc(wall):
        return {"walls": wall, "left": {"type": "cyclic"}, "right": {"type": "cyclic"},
                "frontAndBack": {"type": "empty"}}
    write_field(r / "0/U", "volVectorField", [0, 1, -1, 0, 0, 0, 0], np.c_[u, np.zeros_like(u), np.zeros_like(u)], bc({"type": "slip"}))
    write_field(r / "0/alpha.water", "volScalarField", [0, 0, 0, 0, 0, 0, 0], 1, bc({"type": "zeroGradient"}))
    write_field(r / "0/p_rgh", "volScalarField", [1, -1, -2, 0, 0, 0, 0], 0,
                bc({"type": "fixedFluxPressure", "value": 0.0}))
    return hc


def settling_bed(root, n=300, end_time=0.6, seed=1, fluid_radius_ratio=0.7) -> HardCase:
    """n sand grains (SG 2.65, d = 2 mm +- 10 %, d/h = 4 at the mean) released from a
    loose jiggled lattice (no two closer than 1.11 d, the largest diameter 1.1 d) in a
    water-filled tank 20 d wide: they settle into a bed about 15 d deep and come to rest
    (the last of them, a grain on top rolling into its pocket, at 0.52 s in the run of
    2026-12-24: 0.6 s leaves a margin).
    Contacts: kn 1e3 N/m (a 0.2 m/s impact overlaps by 1 % of d, the bed's weight by
    0.05 %), damping ratio about 0.3 (they last 0.3 ms).

    The fluid sees disks of fluid_radius_ratio x the grain radius: in 2D, disks that touch
    close the pore between them, and the water trapped there cannot leave as the bed
    compacts (with the full radius the forcing slip grew from 0.03 to 4 m/s in the bed's
    corner and the run was stopped at 0.29-0.31 s, depending on the write times). 0.7
    leaves 1.2 cells of water between touching disks; with 0.8 (0.8 cells) the bed
    formed but its grains kept moving at 0.3 of their settling speed."""
    d = 0.002
    per_row = 16
    rng = np.random.default_rng(seed)
    ps = []
    for k in range(n):
        row, col = divmod(k, per_row)
        ps.append(Particle(float((col + 0.5) * 1.25 * d + rng.uniform(-0.07, 0.07) * d),
                           (1.5 + 1.25 * row) * d, sg=2.65, d=float(d * rng.uniform(0.9, 1.1))))
    contact = dict(kn=1.0e3, kt=2.5e2, gamman=0.05, gammat=0.025, friction=0.3)
    ib = IB.replace("{", "{ fluidRadiusRatio %r;" % fluid_radius_ratio, 1)
    hc = tank(root, f"{n} grains settling into a bed", 20 * d, 30 * d, ps, end_time=end_time,
              write=0.01, delta_t=1e-3, max_delta_t=2e-3, contact=contact, h=d / 4, thick=1.5 * d,
              dump_every=100, ib=ib)
    hc.info.update(d=d, fluid_radius_ratio=fluid_radius_ratio)
    return hc


def packed_block(root, end_time=0.3, fluid_radius_ratio=0.7) -> HardCase:
    """The seed's block of 315 particles (d = 40 mm, SG 2.0; 18 rows of alternately 18 and
    17) close-packed: 0.1 cell apart (spacing 1.025 d), released at rest 0.12 m under the
    surface of a 2 m x 2 m tank with water 1.8 m deep, h = 10 mm (d/h = 4), the contacts
    of liggghts-inputs/particleBlock. With the full radius each row is an impermeable
    plate to the fluid, whose added mass the explicit load cannot carry: the forcing slip
    grows from 0.04 m/s at 0.2 s to 31 m/s and the run is stopped at 0.28 s (the water at
    81 m/s; with the case's half-cell band at 0.10 s). With fluidRadiusRatio 0.7 the water
    passes between the disks and the block sinks whole."""
    d, W = 0.04, 2.0
    a = 1.025 * d
    ps = []
    for row in range(18):
        n = 18 if row % 2 == 0 else 17
        ps += [Particle(W / 2 + (i - (n - 1) / 2) * a, 1.68 - row * a, d=d) for i in range(n)]
    contact = dict(kn=5.0e5, kt=1.25e5, gamman=45.0, gammat=22.5, friction=0.5)
    ib = IB.replace("{", "{ fluidRadiusRatio %r;" % fluid_radius_ratio, 1)
    hc = tank(root, "close-packed block", W, W, ps, level=1.8, end_time=end_time, write=0.01,
              delta_t=1e-3, max_delta_t=2e-3, dem_dt=2e-5, contact=contact, h=0.01,
              thick=0.05, dump_every=50, ib=ib,
              pressure_solver="solver GAMG; smoother DIC; tolerance 1e-8; relTol 0;")
    hc.info.update(fluid_radius_ratio=fluid_radius_ratio)
    return hc


def processor_crossing(root, speed=1.0, end_time=0.08, nprocs=2) -> HardCase:
    """A particle of SG 2.0 thrown across the processor boundary x = W/2 of a tank of
    water decomposed in two along x (DEM decomposed by LIGGGHTS on its own)."""
    hc = tank(root, "processor-boundary crossing", 0.2, 0.1, [Particle(0.07, 0.05, vx=speed)],
              end_time=end_time, delta_t=0.2 * H_CELL / speed, nprocs=(nprocs, 1, 1))
    hc.info.update(boundary=0.1)
    return hc


def float_at_wall(root, end_time=0.5) -> HardCase:
    """A particle of SG 0.5 at rest where it floats (a disk of SG 0.5 is half immersed:
    centre at the water level), touching a side wall."""
    level = 0.06
    hc = tank(root, "floating against a wall", 0.12, 0.12, [Particle(D / 2, level, sg=0.5)],
              level=level, end_time=end_time, write=0.01, delta_t=1e-3)
    hc.info.update(level=level)
    return hc


CASES = {
    "damBreak": dam_break,
    "impactLight": lambda root: surface_impact(root, 0.5, 2.0, 0.3),
    "impactHeavy": lambda root: surface_impact(root, 2.0, 5.0, 0.1),
    "headOn": head_on,
    "wallHit": wall_hit,
    "shear": shear_flow,
    "bed": settling_bed,
    "packedBlock": packed_block,
    "processorCrossing": processor_crossing,
    "floatAtWall": float_at_wall,
}


def case_notes(name, hc: HardCase) -> dict:
    """What the particles did in each case (beside the boundedness measures), in units
    of the particle diameter d where it is a length."""
    if hc.case.dem_properties is None:
        return {}
    hist, info = hc.particles(), hc.info
    tr = hist.trajectory(int(hist.ids[0]))
    t, x, y = tr["time"], tr["x"], tr["y"]
    if name.startswith("impact"):
        return {"deepest below level [d]": float((info["level"] - y.min()) / D),
                "end height above level [d]": float((y[-1] - info["level"]) / D)}
    if name == "headOn":
        other = hist.trajectory(int(hist.ids[1]))
        return {"closest centres [d]": float(np.min(other["x"] - x) / D),
                "rebound vx/v0": float(-tr["vx"][-1] / info["speed"])}
    if name == "wallHit":
        return {"closest to wall [d]": float((x.min() - D / 2) / D),
                "rebound vx/v0": float(tr["vx"][-1] / info["speed"])}
    if name == "shear":
        return {"spin wz/(rate/2)": float(-tr["wz"][-1] / (info["rate"] / 2)),
                "max speed [m/s]": float(np.hypot(tr["vx"], tr["vy"]).max())}
    if name == "bed":
        end = hist.at(hist.times[-1])
        speeds = [np.hypot(hist.at(s)["vx"], hist.at(s)["vy"]).mean() for s in hist.times]
        return {"peak mean speed [m/s]": float(max(speeds)),
                "max speed at end [m/s]": float(np.hypot(end["vx"], end["vy"]).max()),
                "bed top [d]": float((end["y"] + end["radius"]).max() / info["d"])}
    if name == "packedBlock":
        end = hist.at(hist.times[-1])
        return {"mean vy at end [m/s]": float(end["vy"].mean()),
                "spread of vy at end [m/s]": float(end["vy"].std()),
                "max speed [m/s]": float(max(np.hypot(hist.at(s)["vx"], hist.at(s)["vy"]).max()
                                             for s in hist.times))}
    if name == "processorCrossing":
        return {"past the boundary at end [d]": float((x[-1] - info["boundary"]) / D)}
    if name == "floatAtWall":
        return {"max drift up/down [d]": float(np.abs(y - y[0]).max() / D),
                "max drift from wall [d]": float(np.abs(x - x[0]).max() / D),
                "mean height above level [d]": float(np.mean(y[t > t[-1] / 2] - info["level"]) / D)}
    return {}
