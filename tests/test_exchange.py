"""The particle exchange: what LIGGGHTS holds arrives in the particle container, and the
loads we send act as forces and torques in LIGGGHTS, on 1 and 2 ranks."""
import numpy as np
import pytest

import ekijoka
from ekijoka.cases import DECK_FOOTER, BoxCase, deck_header, run_solver

G = 9.81


def placed_particles(n=50, seed=7):
    """n non-overlapping particles on a jittered lattice in (0, 0.1)^3, with velocities,
    angular velocities, radii and densities of their own."""
    rng = np.random.default_rng(seed)
    grid = np.array([(i, j, k) for i in range(4) for j in range(4) for k in range(4)])[:n]
    pos = 0.0125 + 0.025 * grid + rng.uniform(-0.003, 0.003, (n, 3))
    return dict(pos=pos, vel=rng.uniform(-0.1, 0.1, (n, 3)), omega=rng.uniform(-5, 5, (n, 3)),
                radius=rng.uniform(0.002, 0.004, n), density=rng.uniform(1100, 2700, n))


def num(x):
    """Shortest decimal text that reads back as the same double."""
    return repr(float(x))


def round_trip_deck(p):
    lines = [deck_header((0, 0, 0), (0.1, 0.1, 0.1))]
    for i, (x, v, w, r, rho) in enumerate(zip(p["pos"], p["vel"], p["omega"], p["radius"], p["density"])):
        lines.append("create_atoms 1 single %s %s %s units box\n" % tuple(map(num, x)))
        lines.append("set atom %d diameter %s density %s vx %s vy %s vz %s omegax %s omegay %s omegaz %s\n"
                     % (i + 1, num(2 * r), num(rho), *map(num, v), *map(num, w)))
    return "".join(lines) + DECK_FOOTER


@pytest.mark.parametrize("nprocs", [1, 2])
def test_round_trip_50_particles(tmp_path, foam_env, nprocs):
    p = placed_particles()
    case = BoxCase(tmp_path / "roundTrip", deck=round_trip_deck(p), end_time=1e-3).write()
    run_solver(case.root, foam_env, nprocs)
    first = ekijoka.read_particles(case.root / "postProcessing/particles.csv").at(0.0)
    assert first["time"].max() == 0.0
    assert np.array_equal(first["id"], np.arange(1, 51))
    # Decimal text in the deck -> LIGGGHTS doubles -> MPI sum with zeros -> 17-digit CSV:
    # every step is exact, so "round-off" here means bit for bit.
    np.testing.assert_array_equal(np.c_[first["x"], first["y"], first["z"]], p["pos"])
    np.testing.assert_array_equal(np.c_[first["vx"], first["vy"], first["vz"]], p["vel"])
    np.testing.assert_array_equal(np.c_[first["wx"], first["wy"], first["wz"]], p["omega"])
    np.testing.assert_array_equal(first["radius"], p["radius"])
    np.testing.assert_allclose(first["density"], p["density"], rtol=1e-15)


def one_particle_case(root, load, end_time, z0=0.05, hi_z=0.1, cells=(4, 4, 4), write=0.05):
    deck = (deck_header((0, 0, 0), (0.1, 0.1, hi_z)) +
            f"create_atoms 1 single 0.05 0.05 {z0!r} units box\n"
            "set atom 1 diameter 0.01 density 2500\n" + DECK_FOOTER)
    props = f'deck "DEM/in.liggghts";\ncouplingInterval 1;\nprescribedLoad {{ {load} }}\n'
    return BoxCase(root, hi=(0.1, 0.1, hi_z), cells=cells, deck=deck, dem_properties=props,
                   end_time=end_time, write_interval=write, delta_t=1e-3).write()


@pytest.mark.parametrize("nprocs", [1, 2])
def test_weight_balanced_by_prescribed_force_holds_particle(tmp_path, foam_env, nprocs):
    case = one_particle_case(tmp_path / "hold", "weightFactor 1;", end_time=1.0, write=0.25)
    run_solver(case.root, foam_env, nprocs)
    tr = ekijoka.read_particles(case.root / "postProcessing/particles.csv").trajectory(1)
    assert tr["time"][-1] == pytest.approx(1.0)
    drift = np.abs(np.c_[tr["x"], tr["y"], tr["z"]] - [0.05, 0.05, 0.05]).max()
    assert drift < 1e-9, f"particle drifted {drift:.3e} m in 1 s"
    mass = 2500 * np.pi / 6 * 0.01**3
    np.testing.assert_allclose(tr["fz"][1:], mass * G, rtol=1e-12)


@pytest.mark.parametrize("nprocs", [1, 2])
def test_twice_the_weight_lifts_at_g(tmp_path, foam_env, nprocs):
    # Tall box decomposed in z on 2 ranks: the particle crosses from rank 0 to rank 1.
    case = one_particle_case(tmp_path / "lift", "weightFactor 2;", end_time=0.2, z0=0.02,
                             hi_z=0.3, cells=(2, 2, 12), write=0.05)
    run_solver(case.root, foam_env, nprocs)
    tr = ekijoka.read_particles(case.root / "postProcessing/particles.csv").trajectory(1)
    t = tr["time"][1:]
    assert t[-1] == pytest.approx(0.2)
    # velocity Verlet is exact for a constant force: only round-off remains
    np.testing.assert_allclose(tr["z"][1:] - 0.02, 0.5 * G * t**2, rtol=1e-9)
    np.testing.assert_allclose(tr["vz"][1:], G * t, rtol=1e-9)


@pytest.mark.parametrize("nprocs", [1, 2])
def test_prescribed_torque_spins_particle_at_T_over_I(tmp_path, foam_env, nprocs):
    torque = 2e-7
    case = one_particle_case(tmp_path / "spin", f"weightFactor 1; torque (0 0 {torque!r});",
                             end_time=0.2, write=0.05)
    run_solver(case.root, foam_env, nprocs)
    tr = ekijoka.read_particles(case.root / "postProcessing/particles.csv").trajectory(1)
    mass = 2500 * np.pi / 6 * 0.01**3
    inertia = 0.4 * mass * 0.005**2  # solid sphere, as fix nve/sphere integrates it
    t = tr["time"][1:]
    np.testing.assert_allclose(tr["wz"][1:], torque / inertia * t, rtol=1e-9)
    assert np.abs(np.c_[tr["wx"], tr["wy"]]).max() == 0.0


def test_writing_every_step_keeps_two_ranks_on_the_serial_path(tmp_path, foam_env):
    """A free sphere thrown across the processor boundaries of 2 ranks through a viscous
    liquid, with a write (and LIGGGHTS write_restart, which moves atoms between ranks) at
    every step: its speed on 2 ranks equals 1 rank's to 1e-8 of the throw (before the set-up
    after write_restart it differed by 2e-2: a moved atom's force stayed behind)."""
    from ekijoka.readers import read_particles
    h, n, dt, v0 = 1e-3, 12, 5e-4, (0.12, 0.02, 0.0)
    runs = {}
    for nprocs in (1, 2):
        deck = (deck_header((0, 0, 0), (n * h,) * 3, dt=dt / 10, g=0.0, kn=10.0, kt=2.5, gamman=0.01,
                            gammat=0.005)
                + f"create_atoms 1 single {5.4 * h!r} {6 * h!r} {6 * h!r} units box\n"
                  f"set atom 1 diameter {4 * h!r} density 2500\nset atom 1 vx {v0[0]} vy {v0[1]} vz 0\n"
                + DECK_FOOTER)
        case = BoxCase(tmp_path / f"np{nprocs}", hi=(n * h,) * 3, cells=(n,) * 3, g=(0.0, 0.0, 0.0), deck=deck,
                       delta_t=dt, end_time=40 * dt, write_interval=dt, single_phase=True, nu=1e-4,
                       pressure_solver="solver PCG; preconditioner DIC; tolerance 1e-13; relTol 0;",
                       decomposition=(nprocs, 1, 1),
                       dem_properties='deck "DEM/in.liggghts";\nimmersedBoundary { }\n').write()
        run_solver(case.root, foam_env, nprocs=nprocs, solver="pimpleIbDemFoam")
        runs[nprocs] = read_particles(case.root / "postProcessing/particles.csv").trajectory(1)
    slowed = runs[1]["vx"][-1] / v0[0]
    diff = max(np.abs(runs[1][k] - runs[2][k]).max() for k in ("vx", "vy", "vz"))
    print("speed left", slowed, "largest 1/2-rank difference", diff / v0[0])
    assert slowed < 0.5                   # the liquid's load acted
    assert diff < 1e-8 * v0[0]
