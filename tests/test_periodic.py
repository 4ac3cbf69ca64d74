"""Resolved particles across cyclic patches (issue 12, item 1): a sphere across a patch is
forced and loaded on both sides, as one in the middle of the mesh is.

The cases are translates of each other by a whole number of cells in a triply periodic
box: the discrete problems are the same, so every difference is the linear solvers'
(converged to 1e-12 here) or a part of a particle that the patch cuts off."""
import numpy as np
import pytest

from ekijoka.cases import BoxCase, deck_header, run_solver
from ekijoka.readers import read_particles

H = 1e-3                # cell size [m]
N = 12                  # cells per side of the periodic cube
L = N * H
D = 4 * H               # sphere diameter: d/h = 4
NU, RHO = 1e-4, 1000.0  # a viscous liquid: Re = U d / nu = 0.1 at U = 2.5 mm/s
DT = 5e-4               # nu dt / h^2 = 0.05, under the IB's 1/16
SOLVER = "solver PCG; preconditioner DIC; tolerance 1e-13; relTol 0;"


def periodic_case(root, centre, *, held, u_bar=None, v0=None, steps=40, nprocs=1):
    """One sphere of d/h 4 in a 12-cell periodic cube of viscous liquid, no gravity: held
    fixed in a flow driven by meanVelocityForce (u_bar), or free with velocity v0."""
    deck = deck_header((0, 0, 0), (L, L, L), dt=DT / 10, g=0.0, periodic="p p p",
                       kn=10.0, kt=2.5, gamman=0.01, gammat=0.005)
    deck += f"create_atoms 1 single {centre[0]!r} {centre[1]!r} {centre[2]!r} units box\n"
    deck += f"set atom 1 diameter {D!r} density 2500\n"
    if v0 is not None:
        deck += "set atom 1 vx %r vy %r vz %r\n" % tuple(v0)
    if not held:
        deck += "fix integr all nve/sphere\n"
    deck += "fix cfd all couple/cfd couple_every 1 mpi\nfix cfd2 all couple/cfd/force transfer_density yes\n"
    fv = ""
    if u_bar is not None:
        fv = ("drive { type meanVelocityForce; selectionMode all; fields (U); "
              "Ubar (%r 0 0); relaxation 1; }\n" % u_bar)
    end = steps * DT
    return BoxCase(root, hi=(L, L, L), cells=(N, N, N), g=(0.0, 0.0, 0.0), deck=deck,
                   delta_t=DT, end_time=end, write_interval=end / 16, single_phase=True,
                   nu=NU, rho=RHO, cyclic="xyz", fv_options=fv, pressure_solver=SOLVER,
                   decomposition=(nprocs, 1, 1),
                   dem_properties='deck "DEM/in.liggghts";\nimmersedBoundary { }\n').write()


def final_row(case):
    tr = read_particles(case.root / "postProcessing/particles.csv").trajectory(1)
    return {k: v[-1] for k, v in tr.items()}, tr


@pytest.mark.parametrize("nprocs", [1, 2])
def test_drag_across_a_cyclic_patch_equals_the_drag_in_the_middle(tmp_path, foam_env, nprocs):
    """A held sphere in a driven periodic flow: across the x patch, and across the x and y
    patches at once (an edge: images by sums of periods), the load equals the load on the
    sphere in the middle to 1e-6 of it. On 2 ranks the x patch is between the ranks."""
    middle = (6.3 * H, 6.0 * H, 6.0 * H)
    shifted = {"x": (0.3 * H, 6.0 * H, 6.0 * H), "xy": (0.3 * H, 0.0, 6.0 * H)}
    runs = {}
    for name, centre in [("middle", middle), *shifted.items()]:
        case = periodic_case(tmp_path / name, centre, held=True, u_bar=2.5e-3, nprocs=nprocs)
        run_solver(case.root, foam_env, nprocs=nprocs, solver="pimpleIbDemFoam")
        runs[name] = final_row(case)[0]
    f_mid = np.array([runs["middle"][k] for k in ("fx", "fy", "fz")])
    print("middle", f_mid)
    # a real load: the drag of the driven flow, along x
    assert f_mid[0] > 0 and abs(f_mid[1]) + abs(f_mid[2]) < 1e-3 * f_mid[0]
    for name in shifted:
        f = np.array([runs[name][k] for k in ("fx", "fy", "fz")])
        print(name, f, "relative difference", np.abs(f - f_mid).max() / f_mid[0])
        assert np.abs(f - f_mid).max() < 1e-6 * f_mid[0], name


@pytest.mark.parametrize("nprocs", [1, 2])
def test_a_free_sphere_comes_back_through_the_other_side(tmp_path, foam_env, nprocs):
    """A free sphere thrown along x through liquid at rest leaves through the x patch and
    comes back through the other side: its velocity history equals that of the same throw
    through the middle of the mesh (to 1e-6 of the throw), its position is the same after
    wrapping, and it is inside the mesh at every write."""
    v0 = (0.12, 0.02, 0.0)      # Re 5, 0.06 cells per step; the liquid stops it in ~1.5 cells
    steps = 80
    starts = {"middle": (5.4 * H, 6.0 * H, 6.0 * H), "patch": (11.4 * H, 6.0 * H, 6.0 * H)}
    hist = {}
    for name, centre in starts.items():
        case = periodic_case(tmp_path / name, centre, held=False, v0=v0, steps=steps, nprocs=nprocs)
        run_solver(case.root, foam_env, nprocs=nprocs, solver="pimpleIbDemFoam")
        hist[name] = final_row(case)[1]
    mid, pat = hist["middle"], hist["patch"]
    travelled = mid["x"][-1] - starts["middle"][0]
    print("travelled", travelled / H, "cells; final speed", mid["vx"][-1], "of", v0[0])
    # the patch run crossed x = L, and the liquid slowed the sphere (a real load)
    assert starts["patch"][0] + travelled > L + 0.4 * H
    assert 0.02 * v0[0] < mid["vx"][-1] < 0.95 * v0[0]
    for k in ("vx", "vy", "vz"):
        assert np.abs(pat[k] - mid[k]).max() < 1e-6 * v0[0], k
    shift = starts["patch"][0] - starts["middle"][0]
    dx = np.mod(pat["x"] - mid["x"] - shift + L / 2, L) - L / 2
    assert np.abs(dx).max() < 1e-6 * H
    assert np.all((pat["x"] >= 0) & (pat["x"] <= L))
