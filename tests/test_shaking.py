"""A shaken container (issue 13, item 1): the frame's acceleration a(t), given to the
fluid by OpenFOAM's tabulatedAccelerationSource, reaches the grains as -(m + m_V) a(t).

In the container's frame a translation with constant acceleration a is the same problem
as gravity tilted to g - a: the fluid gets the same g each step, the grains the same
total body force (LIGGGHTS sums it in another order), so the two runs must agree to
round-off. A wrong frame force (forgotten virtual mass, wrong sign, wrong time) would
differ at first order in a."""
import numpy as np

from ekijoka.cases import BoxCase, deck_header, error_lines, run_solver
from ekijoka.readers import read_particles

A = 3.0                 # m/s^2 along +x: the container speeds up to the right
G = 9.81
T = 0.005               # 2D: mesh thickness [m]
END = 0.06


def table(rows):
    """tabulatedAccelerationSource's table: (t ((ax ay az) (Omega) (dOmega/dt)))."""
    body = "\n".join("(%r ((%r %r %r) (%r %r %r) (0 0 0)))" % (t, *a, *w) for t, a, w in rows)
    return "(\n" + body + "\n)\n"


def falling_disk(root, *, shaken, fv_table=None, end=END, fluid_water_air=True):
    """A 2D disk (d = 8 mm, SG 2.5, virtual mass 1.5) released in a 40 mm water tank with
    air above, d/h 4: either the container accelerates at A along x (the fvOption and
    the table), or gravity itself is tilted to (-A, -g)."""
    gvec = (0.0, -G, 0.0) if shaken else (-A, -G, 0.0)
    gmag = float(np.hypot(*gvec[:2]))
    deck = deck_header((0, 0, 0), (0.04, 0.04, T), gravity=(gvec[0] / gmag, gvec[1] / gmag, 0),
                       g=gmag, periodic="f f p", dt=2e-5)
    deck += ("create_atoms 1 single 0.022 0.02 0.0025 units box\n"
             "set atom 1 diameter 0.008 density 2500\n"
             "fix integr all nve/sphere\n"
             "fix cfd all couple/cfd couple_every 1 mpi\nfix cfd2 all couple/cfd/force transfer_density yes\n")
    fv = ""
    if shaken:
        (root / "constant").mkdir(parents=True, exist_ok=True)
        fv = ('shaking { type tabulatedAccelerationSource; selectionMode all; '
              'timeDataFileName "<constant>/acceleration.dat"; }\n')
    case = BoxCase(root, hi=(0.04, 0.04, T), cells=(20, 20, 1), g=gvec, deck=deck,
                   delta_t=1e-3, end_time=end, write_interval=end / 6, empty_z=True,
                   water_level=None, water_box=((-1, -1, -1), (1, 0.03, 1)),
                   fv_options=fv, single_phase=not fluid_water_air,
                   pressure_solver="solver PCG; preconditioner DIC; tolerance 1e-12; relTol 0;",
                   dem_properties='deck "DEM/in.liggghts";\n'
                                  'immersedBoundary { virtualMass 1.5; referenceDensity 1000; }\n')
    case.write()
    if shaken:
        rows = fv_table if fv_table is not None else [(0.0, (A, 0, 0), (0, 0, 0)),
                                                      (1.0, (A, 0, 0), (0, 0, 0))]
        (root / "constant/acceleration.dat").write_text(table(rows))
    return case


def trajectory(case):
    return read_particles(case.root / "postProcessing/particles.csv").trajectory(1)


def test_shaken_container_equals_tilted_gravity(tmp_path, foam_env):
    """A sinking disk in a container accelerating at 3 m/s^2 follows the disk under
    gravity tilted by atan(3/9.81): positions to 1e-9 of the distance travelled, the
    loads on it (fluid only: the frame force is not a fluid load) to 1e-7."""
    runs = {}
    for name in ("shaken", "tilted"):
        case = falling_disk(tmp_path / name, shaken=name == "shaken")
        proc = run_solver(case.root, foam_env)
        if name == "shaken":
            assert "the container is shaken" in proc.stdout
        runs[name] = trajectory(case)
    s, t = runs["shaken"], runs["tilted"]
    travel = np.hypot(t["x"][-1] - t["x"][0], t["y"][-1] - t["y"][0])
    # it fell, and sideways against the container's acceleration
    assert travel > 2e-3 and t["x"][-1] < t["x"][0] - 2e-4
    for k in ("x", "y"):
        print(k, "max difference", np.abs(s[k] - t[k]).max(), "travel", travel)
        assert np.abs(s[k] - t[k]).max() < 1e-9 * travel
    fscale = np.abs(t["fy"]).max()
    for k in ("fx", "fy"):
        print(k, "max difference", np.abs(s[k] - t[k]).max(), "scale", fscale)
        assert np.abs(s[k] - t[k]).max() < 1e-7 * fscale


def test_shaking_bad_input(tmp_path, foam_env):
    """One line each: a table that rotates the frame, a table that ends before endTime,
    a shaken single-phase scene."""
    rotating = falling_disk(tmp_path / "rot", shaken=True, end=0.002,
                            fv_table=[(0.0, (A, 0, 0), (0, 0, 1)), (1.0, (A, 0, 0), (0, 0, 1))])
    short = falling_disk(tmp_path / "short", shaken=True, end=0.002,
                         fv_table=[(0.0, (A, 0, 0), (0, 0, 0)), (0.001, (A, 0, 0), (0, 0, 0))])
    single = falling_disk(tmp_path / "single", shaken=True, end=0.002, fluid_water_air=False)
    expect = [(rotating, "rotates the frame"), (short, "is outside the table"),
              (single, "by interIbDemFoam only")]
    for case, words in expect:
        solver = "pimpleIbDemFoam" if case is single else "interIbDemFoam"
        proc = run_solver(case.root, foam_env, check=False, solver=solver)
        lines = error_lines(proc)
        print(lines)
        assert proc.returncode != 0
        assert len(lines) == 1 and words in lines[0]
