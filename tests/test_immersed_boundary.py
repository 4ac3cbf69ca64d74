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


def test_light_sphere_floats_at_its_archimedes_immersion(tmp_path, foam_env):
    """Specific gravity 0.5, released under the surface: it rises, bobs and floats half
    immersed. The classic failure of explicit coupling (density ratio below 1); stable
    here through the inner fluid momentum and the virtual-mass term."""
    L, H, d, n = 0.06, 0.1, 0.02, 18   # d/h = 6
    deck = (deck_header((0, 0, 0), (L, L, H), dt=1e-4) +
            f"create_atoms 1 single 0.03 0.03 0.035 units box\nset atom 1 diameter {d} density 500\n"
            + DECK_FOOTER)
    props = 'deck "DEM/in.liggghts";\nimmersedBoundary { virtualMass 1.5; referenceDensity 1000; }\n'
    # a liquid 100x more viscous than water damps the bobbing within the run; no
    # surface tension, whose meniscus force (2 pi R sigma) would shift the balance by 20 %
    case = BoxCase(tmp_path / "float", hi=(L, L, H), cells=(n, n, 30), deck=deck, dem_properties=props,
                   end_time=1.2, write_interval=0.05, delta_t=1e-3, water_level=0.05, sigma=0.0,
                   transport="water { transportModel Newtonian; nu 1e-4; rho 1000; }\n"
                             "air { transportModel Newtonian; nu 1.48e-05; rho 1; }").write()
    run_solver(case.root, foam_env)
    tr = ekijoka.read_particles(case.root / "postProcessing/particles.csv").trajectory(1)
    immersion = []
    for t, path in time_dirs(case.root)[1:]:
        alpha = read_internal_field(path / "alpha.water", n * n * 30).reshape(30, n, n)
        level = alpha[:, 0, 0].sum() * H / 30          # water column in a far corner
        z = tr["z"][np.argmin(np.abs(tr["time"] - t))]
        immersion.append((level - (z - d / 2)) / d)
    immersion = np.array(immersion)
    early, late = immersion[2:10], immersion[-8:]   # 0.15-0.5 s and the last 0.4 s
    # at rest half immersed, within 5 % of the diameter (the acceptance bound)
    assert abs(late.mean() - 0.5) < 0.05, late
    # bobbing decays, never grows
    assert np.ptp(late) < 0.5 * np.ptp(early), (early, late)
    assert tr["z"].max() < H and np.abs(tr["vz"]).max() < 1.0
