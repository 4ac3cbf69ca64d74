"""The ten Cate et al. (2002) settling sphere (Phys. Fluids 14:4012) and a floating
sphere, built as BoxCase runs of interIbDemFoam, with their error measures.

The cases' fluids are the paper's published numbers (TENCATE_CASES), so set-up needs no
data folder. The digitised curves (velocity and gap against time) are read from the
reference folder (ekijoka.readers.reference: $EKIJOKA_REFERENCE or ../shared/reference, files
tenCate2002_*.csv, see the README there); without it the curve comparisons are nan and
one note says so."""
import csv
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..cases.box import DECK_FOOTER, BoxCase, deck_header, run_solver
from .._errors import EkijokaError
from ..readers.foam import read_internal_field, time_dirs
from ..readers.particles import read_particles
from ..readers.reference import reference_file

D_P, RHO_P = 0.015, 1120.0            # nylon sphere
BOX = (0.1, 0.1, 0.16)                # m
Z0 = 0.1275                           # release height of the centre (gap 8 d_p)
GAMG = "solver GAMG; smoother DIC; tolerance 1e-7; relTol 0.01;"

# ten Cate, Nieuwstad, Derksen & Van den Akker (2002), Phys. Fluids 14(11):4012-4025,
# doi:10.1063/1.1512918, Table 1: the fluid's density rho_f [kg/m^3] and dynamic viscosity
# mu_f [Pa s], and the measured terminal velocity u_inf [m/s], of the four experiments with a
# nylon sphere (D_P 15 mm, RHO_P 1120 kg/m^3). As carried by LBDEMcoupling's and musubi's
# examples (see ../shared/reference/tenCate2002_cases.csv, whose header names them).
TENCATE_CASES = {   # case: (rho_f, mu_f, u_inf)
    "E1": (970.0, 0.373, 0.038),
    "E2": (965.0, 0.212, 0.060),
    "E3": (962.0, 0.113, 0.091),
    "E4": (960.0, 0.058, 0.128),
}


def read_csv(path):
    rows = [r for r in csv.reader(l for l in path.open() if not l.startswith("#"))]
    return rows[0], rows[1:]


def tencate_fluid(case: str) -> dict:
    """rho [kg/m^3], nu [m^2/s], u_inf [m/s] and Re = rho u_inf d_p / mu of a case. nu is
    mu/rho to 5 significant figures (the figures every run so far was set up with)."""
    if case not in TENCATE_CASES:
        raise EkijokaError(f"ten Cate case {case}: unknown; fix: use one of {', '.join(TENCATE_CASES)}")
    rho, mu, u_inf = TENCATE_CASES[case]
    return {"rho": rho, "nu": float(f"{mu / rho:.5g}"), "u_inf": u_inf, "Re": rho * u_inf * D_P / mu}


def tencate_reference(case: str, what: str):
    """(t, value) of the digitised curve: what = 'velocity' (m/s, negative down) or
    'gap' (h/d_p); None (with a one-line note) when the reference folder or the curve is
    missing."""
    if case not in TENCATE_CASES:
        raise EkijokaError(f"ten Cate case {case}: unknown; fix: use one of {', '.join(TENCATE_CASES)}")
    path = reference_file(f"tenCate2002_{case}_*_{what}_vs_time.csv")
    if path is None:
        return None
    _, rows = read_csv(path)
    data = np.array(rows, dtype=float)
    return data[np.argsort(data[:, 0])]


DT = 2e-3                   # CFD step of the settling runs [s], unless viscosity limits it
VISCOUS_NUMBER = 0.0625     # largest nu dt/h^2 (see tencate_dt)


def tencate_dt(case: str, res: float) -> float:
    """The CFD step: DT, or less where nu DT/h^2 would exceed VISCOUS_NUMBER, rounded down
    to the DEM step of 1e-4 s. The IB's forcing answers the flow of the step before, and
    the fluid the viscous term drags along in a step is nu dt/h^2 cells deep: E1 at d/h 6
    settled 5 % slow at 0.24, E2 at d/h 8 7.1 % slow at 0.125 and 3.7 % at 0.062. Limited:
    E1 at d/h 6 and 8, E2 at d/h 6 and 8, E3 at d/h 8."""
    h = D_P / res
    dt = min(DT, VISCOUS_NUMBER * h**2 / tencate_fluid(case)["nu"])
    return max(1, int(dt / 1e-4 + 1e-9)) * 1e-4 if dt < DT else DT


def tencate_arrival(case: str, gap=1.0) -> float:
    """The time the experiment's sphere reaches a gap of `gap` d_p to the bottom [s], or
    nan without the reference curve."""
    ref = tencate_reference(case, "gap")
    if ref is None:
        return np.nan
    i = np.nonzero(ref[:, 1] < gap)[0][0]
    return float(np.interp(gap, ref[i - 1:i + 1, 1][::-1], ref[i - 1:i + 1, 0][::-1]))


def tencate_case(root, case="E2", res=6, end_time=0.5, dt=None, write=0.02, nprocs=1, ib="",
                 shift=0.0, decomposition=None, virtual_mass=1.5):
    """A BoxCase of ten Cate's experiment at d_p/h = res; shift moves the sphere off the
    box axis by shift * h in x and y (to test how the grid alignment matters);
    decomposition (nx, ny, nz) defaults to nprocs slabs along z (the fall); dt defaults
    to tencate_dt; virtual_mass is the IB's C_V (0: off)."""
    fluid = tencate_fluid(case)
    dt = dt or tencate_dt(case, res)
    h = D_P / res
    cells = (round(BOX[0] / h), round(BOX[1] / h), round(BOX[2] / h))
    deck = (deck_header((0, 0, 0), BOX, dt=1e-4)
            + "fix floor all wall/gran model hooke/stiffness tangential history "
              "primitive type 1 zplane 0.0 absolute_damping on\n"
            + f"create_atoms 1 single {0.05 + shift * h!r} {0.05 + shift * h!r} {Z0} units box\n"
              f"set atom 1 diameter {D_P} density {RHO_P}\n" + DECK_FOOTER)
    props = ('deck "DEM/in.liggghts";\nimmersedBoundary { virtualMass %r; referenceDensity %r; %s }\n'
             % (virtual_mass, fluid["rho"], ib))
    transport = (f"water {{ transportModel Newtonian; nu {fluid['nu']!r}; rho {fluid['rho']!r}; }}\n"
                 "air { transportModel Newtonian; nu 1.48e-05; rho 1; }")
    return BoxCase(root, hi=BOX, cells=cells, deck=deck, dem_properties=props, end_time=end_time,
                   write_interval=write, delta_t=dt, transport=transport, pressure_solver=GAMG,
                   decomposition=decomposition or (1, 1, nprocs)).write()


@dataclass
class SettlingResult:
    case: str
    res: float
    t: np.ndarray
    z: np.ndarray
    vz: np.ndarray
    wall: float

    def velocity_error(self):
        """Relative error of the settling velocity against the reference curve, over the
        reference points inside the run (before the sphere feels the bottom: gap > 1 d);
        nan without the reference curve."""
        ref = tencate_reference(self.case, "velocity")
        if ref is None:
            return np.nan
        gap = (self.z - D_P / 2) / D_P
        ok = gap > 1.0
        t_end = self.t[ok].max()
        sel = (ref[:, 0] <= t_end) & (ref[:, 0] >= self.t[1])
        if not sel.any():
            return np.nan
        v = np.interp(ref[sel, 0], self.t, self.vz)
        return float(np.sqrt(np.mean((v - ref[sel, 1]) ** 2)) / abs(ref[sel, 1]).max())

    def terminal_velocity(self):
        """Largest settling speed reached (the plateau, before the bottom slows it)."""
        return float(-self.vz.min())

    def terminal_error(self):
        """Relative error of the largest settling speed against the experiment's largest
        speed over the same time (so a run stopped before the plateau is not penalised for
        the part of the acceleration the experiment had not finished either); nan without
        the reference curve (terminal_error_published needs none)."""
        ref = tencate_reference(self.case, "velocity")
        if ref is None:
            return np.nan
        v_exp = -ref[ref[:, 0] <= self.t.max(), 1].min()
        return float((self.terminal_velocity() - v_exp) / v_exp)

    def terminal_error_published(self):
        """Relative error of the largest settling speed against the paper's u_inf."""
        u_inf = tencate_fluid(self.case)["u_inf"]
        return float((self.terminal_velocity() - u_inf) / u_inf)

    def gap_time_error(self, gap=1.0):
        """Relative error of the time at which the gap to the bottom falls to `gap` d_p
        (the approach to the bottom), or nan if the run stopped before it or without the
        reference curve."""
        t_sim = self.arrival_time(gap)
        if np.isnan(t_sim):
            return np.nan
        t_exp = tencate_arrival(self.case, gap)
        return float((t_sim - t_exp) / t_exp)

    def arrival_time(self, gap=0.1):
        """Time the gap to the bottom falls below `gap` d_p, or nan."""
        g = (self.z - D_P / 2) / D_P
        below = np.nonzero(g < gap)[0]
        return float(self.t[below[0]]) if below.size else np.nan


def run_tencate(root, case="E2", res=6, end_time=0.5, nprocs=1, env=None, reuse=False,
                timeout=900, **kw) -> SettlingResult:
    """Run the case (or, with reuse, read a finished run of the same set-up in root: a
    benchmark interrupted halfway need not repeat the runs it has)."""
    root = Path(root)
    stamp = root / "wall_time"
    setup = f"{case} {res!r} {end_time!r} {nprocs} {sorted(kw.items())!r}"
    dt = kw.get("dt") or tencate_dt(case, res)
    if dt != DT:
        setup += f" dt {dt!r}"      # (runs at DT keep their stamps)
    if not (reuse and stamp.is_file() and stamp.read_text().split("\n", 1)[-1] == setup):
        c = tencate_case(root, case, res, end_time, nprocs=nprocs, **kw)
        start = time.perf_counter()
        run_solver(c.root, env, nprocs=nprocs, timeout=timeout)
        stamp.write_text(f"{time.perf_counter() - start!r}\n{setup}")
    tr = read_particles(root / "postProcessing/particles.csv").trajectory(1)
    wall = float(stamp.read_text().split("\n", 1)[0])
    return SettlingResult(case, res, tr["time"], tr["z"], tr["vz"], wall)


FLOAT = dict(L=0.06, H=0.1, d=0.02, level=0.05, rho_p=500.0)


def floating_case(root, n=18, end_time=1.2, nu=1e-4):
    """A sphere of specific gravity 0.5 released under the free surface (no surface
    tension), n cells across a 0.06 m box."""
    L, H, d = FLOAT["L"], FLOAT["H"], FLOAT["d"]
    nz = round(n * H / L)
    deck = (deck_header((0, 0, 0), (L, L, H), dt=1e-4)
            + f"create_atoms 1 single 0.03 0.03 0.035 units box\nset atom 1 diameter {d} "
              f"density {FLOAT['rho_p']}\n" + DECK_FOOTER)
    props = 'deck "DEM/in.liggghts";\nimmersedBoundary { virtualMass 1.5; referenceDensity 1000; }\n'
    return BoxCase(root, hi=(L, L, H), cells=(n, n, nz), deck=deck, dem_properties=props,
                   end_time=end_time, write_interval=0.05, delta_t=1e-3, water_level=FLOAT["level"],
                   sigma=0.0, transport=f"water {{ transportModel Newtonian; nu {nu!r}; rho 1000; }}\n"
                                        "air { transportModel Newtonian; nu 1.48e-05; rho 1; }").write()


def immersion_history(case_dir, n):
    """(t, immersed depth / d) at write times, the water level taken in a far corner."""
    L, H, d = FLOAT["L"], FLOAT["H"], FLOAT["d"]
    nz = round(n * H / L)
    tr = read_particles(Path(case_dir) / "postProcessing/particles.csv").trajectory(1)
    out = []
    for t, path in time_dirs(case_dir)[1:]:
        alpha = read_internal_field(path / "alpha.water", n * n * nz).reshape(nz, n, n)
        level = alpha[:, 0, 0].sum() * H / nz
        z = tr["z"][np.argmin(np.abs(tr["time"] - t))]
        out.append((t, (level - (z - d / 2)) / d))
    return np.array(out)
