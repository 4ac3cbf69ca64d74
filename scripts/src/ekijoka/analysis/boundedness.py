"""What the stability suite measures on a run of interIbDemFoam in a BoxCase: every step
from the solver log (volume fraction bounds, continuity errors, Courant number), every
write time from the fields and postProcessing/particles.csv (kinetic and potential
energy of fluid and particles, water volume), and every few DEM steps from a LIGGGHTS
dump (particle overlaps)."""
import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .._errors import EkijokaError
from ..readers.foam import read_internal_field, time_dirs
from ..readers.particles import read_particles

FLOAT = r"([-+0-9.eE]+|nan|-?inf)"


@dataclass
class Grid:
    """Cell centres and volumes of a uniform BoxCase mesh (blockMesh order: x fastest)."""

    lo: tuple
    hi: tuple
    cells: tuple

    @classmethod
    def of(cls, case):
        return cls(tuple(case.lo), tuple(case.hi), tuple(case.cells))

    @property
    def spacing(self):
        return np.subtract(self.hi, self.lo) / np.array(self.cells)

    @property
    def n(self):
        return int(np.prod(self.cells))

    @property
    def centres(self):
        axes = [self.lo[i] + (np.arange(self.cells[i]) + 0.5) * self.spacing[i] for i in range(3)]
        z, y, x = np.meshgrid(axes[2], axes[1], axes[0], indexing="ij")
        return np.c_[x.ravel(), y.ravel(), z.ravel()]

    @property
    def volume(self):
        return float(np.prod(self.spacing))


# ---------------------------------------------------------------- the solver log

@dataclass
class LogHistory:
    """Per time step: time, deltaT, max Courant number, min and max of alpha.water, the
    largest 'sum local' continuity error of the step, and the cumulative one."""

    time: np.ndarray
    delta_t: np.ndarray
    courant: np.ndarray
    alpha_min: np.ndarray
    alpha_max: np.ndarray
    continuity_local: np.ndarray
    continuity_cumulative: np.ndarray
    finished: bool


def read_log(path) -> LogHistory:
    """Parse log.interIbDemFoam (or any interFoam log). The Courant number and deltaT are
    printed before the 'Time =' line of the step they belong to."""
    path = Path(path)
    if not path.is_file():
        raise EkijokaError(f"{path}: not found; run the case first")
    lines = path.read_text(errors="replace").splitlines()
    rows, cur, courant, dt = [], None, np.nan, np.nan
    for line in lines:
        if line.startswith("Courant Number mean"):
            courant = float(line.split("max:")[1])
        elif line.startswith("deltaT = "):
            dt = float(line.split()[2])
        elif line.startswith("Time = "):
            cur = dict(time=float(line.split()[2]), dt=dt, co=courant, amin=np.inf,
                       amax=-np.inf, cl=0.0, cc=0.0)
            rows.append(cur)
        elif cur is None:
            continue
        elif line.startswith("Phase-1 volume fraction"):
            m = re.search(r"Min\(alpha\.water\) = " + FLOAT + r"\s+Max\(alpha\.water\) = " + FLOAT, line)
            cur["amin"] = min(cur["amin"], float(m.group(1)))
            cur["amax"] = max(cur["amax"], float(m.group(2)))
        elif line.startswith("time step continuity errors"):
            m = re.search(r"sum local = " + FLOAT + r", global = " + FLOAT + r", cumulative = " + FLOAT, line)
            local = float(m.group(1))
            cur["cl"] = math.nan if math.isnan(local) or math.isnan(cur["cl"]) else max(cur["cl"], local)
            cur["cc"] = float(m.group(3))
    col = lambda k: np.array([r[k] for r in rows])  # noqa: E731
    return LogHistory(time=col("time"), delta_t=col("dt"), courant=col("co"), alpha_min=col("amin"),
                      alpha_max=col("amax"), continuity_local=col("cl"),
                      continuity_cumulative=col("cc"),
                      finished=any(l.strip() == "End" for l in lines[-5:]))


# ---------------------------------------------------------------- fields and particles

def solid_fraction(centres, particles, h, width=1.0, thickness=None):
    """The solid density function phiS of ib/solidFraction (linear over `width` cells
    on either side of the surface, centred so that it holds the particle's volume; in 2D a
    disk of the mesh thickness), for a time at which the solver has not written it (0)."""
    phi = np.zeros(len(centres))
    w = width * h
    for x, y, z, r in particles:
        rel = centres - np.array([x, y, z])
        if thickness is not None:
            rel[:, 2] = 0
            centre = math.sqrt(max(r * r - w * w / 3, (0.1 * r) ** 2))
        else:
            centre = r
            for _ in range(30):     # rho^3 + rho w^2 = R^3 (Newton)
                step = (centre**3 + centre * w * w - r**3) / (3 * centre**2 + w * w)
                centre -= step
        d = np.linalg.norm(rel, axis=1) - r
        phi = np.maximum(phi, np.clip(0.5 * (1 - (d + r - centre) / w), 0, 1))
    return phi


@dataclass
class EnergyHistory:
    """At write times [J]: kinetic and potential energy (height along -g from the origin)
    of the fluid outside the particles (weighted by 1 - phiS) and of the particles, and
    the water volume [m^3]. In 2D the particles are disks of the mesh thickness (the
    body the fluid sees; LIGGGHTS moves a sphere that accelerates like it)."""

    time: np.ndarray
    ke_fluid: np.ndarray
    ke_particles: np.ndarray
    pe_fluid: np.ndarray
    pe_particles: np.ndarray
    water_volume: np.ndarray

    @property
    def kinetic(self):
        return self.ke_fluid + self.ke_particles

    @property
    def energy_input(self):
        """The energy put in up to each time: the kinetic energy at the start plus the
        potential energy released since (gravity is the only external force)."""
        pe = self.pe_fluid + self.pe_particles
        return self.kinetic[0] + pe[0] - pe

    def kinetic_excess(self):
        """max over time of (kinetic energy - energy put in), relative to the largest
        energy put in: <= 0 for any dissipative flow; a blow-up makes it large."""
        return float(np.max(self.kinetic - self.energy_input) / np.max(self.energy_input))


def energies(case_dir, grid: Grid, g, rho_water, rho_air, thickness=None,
             ib_width=1.0, radius_ratio=1.0) -> EnergyHistory:
    """Energies and water volume at every write time of a BoxCase run. In 2D a particle
    is the disk the fluid sees: of the mesh thickness and radius_ratio x its radius
    (immersedBoundary.fluidRadiusRatio), the body whose motion the scaled load gives."""
    case_dir = Path(case_dir)
    C, V, n = grid.centres, grid.volume, grid.n
    g = np.asarray(g, dtype=float)
    up = -g / np.linalg.norm(g)
    height = C @ up
    csv = case_dir / "postProcessing/particles.csv"
    hist = read_particles(csv) if csv.is_file() else None
    h = grid.spacing[0]
    out = []
    for t, path in time_dirs(case_dir):
        alpha = read_internal_field(path / "alpha.water", n)
        U = read_internal_field(path / "U", n).reshape(n, 3)
        rho = alpha * rho_water + (1 - alpha) * rho_air
        ke_p = pe_p = 0.0
        phi = np.zeros(n)
        if hist is not None and hist.times.size:
            p = hist.at(t)
            if abs(float(p["time"][0]) - t) > 1e-9 * max(1.0, t):
                raise EkijokaError(f"{csv}: no particle rows at write time {t}")
            r = p["radius"] * (radius_ratio if thickness is not None else 1.0)
            if thickness is None:
                m, inertia = p["density"] * 4 / 3 * np.pi * r**3, 0.4
            else:
                m, inertia = p["density"] * np.pi * r**2 * thickness, 0.5
            v = np.c_[p["vx"], p["vy"], p["vz"]]
            w = np.c_[p["wx"], p["wy"], p["wz"]]
            ke_p = float(np.sum(0.5 * m * (v**2).sum(1) + 0.5 * inertia * m * r**2 * (w**2).sum(1)))
            x = np.c_[p["x"], p["y"], p["z"]]
            pe_p = float(np.sum(m * np.linalg.norm(g) * (x @ up)))
            phi_file = path / "phiS"
            phi = read_internal_field(phi_file, n) if phi_file.is_file() else \
                solid_fraction(C, np.c_[x, r], h, ib_width, thickness)
        fluid = (1 - phi) * rho * V
        out.append((t, float(0.5 * np.sum(fluid * (U**2).sum(1))), ke_p,
                    float(np.linalg.norm(g) * np.sum(fluid * height)), pe_p, float(np.sum(alpha) * V)))
    a = np.array(out)
    return EnergyHistory(*a.T)


def fields_finite(case_dir, grid: Grid, names=("alpha.water", "U", "p_rgh")) -> bool:
    """Every written field and particle value is a finite number."""
    case_dir = Path(case_dir)
    for _, path in time_dirs(case_dir):
        for name in names:
            if (path / name).is_file() and not np.isfinite(read_internal_field(path / name, grid.n)).all():
                return False
    csv = case_dir / "postProcessing/particles.csv"
    if csv.is_file():
        hist = read_particles(csv)
        if not all(np.isfinite(v).all() for v in hist.columns.values()):
            return False
    return True


# ---------------------------------------------------------------- overlaps

def max_overlaps(frames, walls=(), periodic=None):
    """Largest particle-particle and particle-wall overlap over all frames, each as a
    fraction of the (smaller) diameter. frames: LIGGGHTS dump frames (ekijoka.readers.dump)
    with x y z radius; walls: (axis, position) planes; periodic: {axis: length} for periodic
    directions (nearest image). 2D runs give z = the mid-plane, so the distance is in-plane."""
    pair, wall = 0.0, 0.0
    for frame in frames:
        x, r = frame.rows("x", "y", "z"), frame["radius"]
        for ax, pos in walls:
            wall = max(wall, float(np.max((r - np.abs(x[:, ax] - pos)) / (2 * r))))
        if len(r) < 2:
            continue
        dx = x[:, None, :] - x[None, :, :]
        for ax, length in (periodic or {}).items():
            dx[..., ax] -= length * np.round(dx[..., ax] / length)
        dist = np.linalg.norm(dx, axis=2)
        overlap = (r[:, None] + r[None, :] - dist) / (2 * np.minimum(r[:, None], r[None, :]))
        iu = np.triu_indices(len(r), 1)
        pair = max(pair, float(overlap[iu].max()))
    return pair, wall
