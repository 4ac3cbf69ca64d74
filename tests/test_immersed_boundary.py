"""Resolved particles: direct forcing, the solid density function and the hydrodynamic
load, against cases with known answers."""
import numpy as np
import pytest

import ekijoka
from ekijoka._foam import read_internal_field, time_dirs
from foamcase import BoxCase, deck_header, run_solver

RHO_W = 1000.0


def resting_sphere_case(root, force="momentumExchange", cells=16, decomposition=(1, 1, 2)):
    """A sphere (d = 20 mm, d/h = 4 on 16^3 cells) held still (no integrator) in the
    middle of a closed box of water at rest."""
    deck = (deck_header((0, 0, 0), (0.08, 0.08, 0.08)) +
            "create_atoms 1 single 0.04 0.04 0.04 units box\nset atom 1 diameter 0.02 density 2500\n"
            "fix cfd all couple/cfd couple_every 1 mpi\nfix cfd2 all couple/cfd/force transfer_density yes\n")
    props = f'deck "DEM/in.liggghts";\nimmersedBoundary {{ force {force}; }}\n'
    return BoxCase(root, hi=(0.08,) * 3, cells=(cells,) * 3, deck=deck, dem_properties=props,
                   end_time=0.05, write_interval=0.05, delta_t=1e-3,
                   decomposition=decomposition).write()


def resting_loads(case):
    tr = ekijoka.read_particles(case.root / "postProcessing/particles.csv").trajectory(1)
    return np.c_[tr["fx"], tr["fy"], tr["fz"]][-1], np.c_[tr["tx"], tr["ty"], tr["tz"]][-1]


@pytest.mark.parametrize("force", ["momentumExchange", "surfaceTraction"])
def test_resting_sphere_feels_its_buoyancy(tmp_path, foam_env, force):
    case = resting_sphere_case(tmp_path / "rest", force)
    run_solver(case.root, foam_env)
    F, T = resting_loads(case)
    buoyancy = RHO_W * np.pi / 6 * 0.02**3 * 9.81
    # 1 % is the acceptance bound; phiS is centred so that it holds the sphere's volume,
    # which leaves the quadrature error of a 4-cell-wide sphere (measured 0.3 %)
    assert F[2] == pytest.approx(buoyancy, rel=0.01)
    assert np.abs(F[:2]).max() < 1e-6 * buoyancy and np.abs(T).max() < 1e-9
    # the water stays at rest: spurious currents below 1e-5 m/s
    t_last = time_dirs(case.root)[-1][1]
    U = read_internal_field(t_last / "U", n_cells=16**3)
    assert np.abs(U).max() < 1e-5


def test_sphere_split_between_two_ranks_gets_its_whole_load(tmp_path, foam_env):
    serial = resting_sphere_case(tmp_path / "serial")
    run_solver(serial.root, foam_env)
    split = resting_sphere_case(tmp_path / "split")   # the processor boundary at z = 0.04
    run_solver(split.root, foam_env, nprocs=2)
    F1, _ = resting_loads(serial)
    F2, _ = resting_loads(split)
    # each rank sends its cells' share; the exchange sums them: the same load as in
    # serial to the linear-solver tolerance (GAMG, 1e-9 absolute on p_rgh)
    np.testing.assert_allclose(F2, F1, rtol=1e-6, atol=1e-12)
