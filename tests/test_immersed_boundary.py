"""Resolved particles: direct forcing, the solid density function and the hydrodynamic
load, against cases with known answers."""
import re

import numpy as np
import pytest

import ekijoka
from ekijoka.readers import read_internal_field, reference_note, time_dirs
from ekijoka.bench.settling import floating_case, immersion_history, run_tencate, tencate_reference
from ekijoka.cases import BoxCase, deck_header, run_solver

RHO_W = 1000.0


def resting_sphere_case(root, force="momentumExchange", cells=16, decomposition=(1, 1, 2), ib=""):
    """A sphere (d = 20 mm, d/h = 4 on 16^3 cells, density 2500) held still (no
    integrator) in the middle of a closed box of water at rest; ib: more
    immersedBoundary entries."""
    deck = (deck_header((0, 0, 0), (0.08, 0.08, 0.08)) +
            "create_atoms 1 single 0.04 0.04 0.04 units box\nset atom 1 diameter 0.02 density 2500\n"
            "fix cfd all couple/cfd couple_every 1 mpi\nfix cfd2 all couple/cfd/force transfer_density yes\n")
    props = f'deck "DEM/in.liggghts";\nimmersedBoundary {{ force {force}; {ib} }}\n'
    return BoxCase(root, hi=(0.08,) * 3, cells=(cells,) * 3, deck=deck, dem_properties=props,
                   end_time=0.05, write_interval=0.05, delta_t=1e-3,
                   decomposition=decomposition).write()


def resting_loads(case):
    tr = ekijoka.read_particles(case.root / "postProcessing/particles.csv").trajectory(1)
    return np.c_[tr["fx"], tr["fy"], tr["fz"]][-1], np.c_[tr["tx"], tr["ty"], tr["tz"]][-1]


@pytest.mark.parametrize("ib", ["", "solidMixture on; virtualMass 1.5; referenceDensity 1000;"])
@pytest.mark.parametrize("force", ["momentumExchange", "surfaceTraction"])
def test_resting_sphere_feels_its_buoyancy(tmp_path, foam_env, force, ib):
    """Also with the seed's three-phase field (solidMixture): the sphere (2.5 times as
    dense as the water) is in the pressure step's density but its weight is LIGGGHTS's;
    with its weight on the grid too the water ran through it at 19 mm/s."""
    case = resting_sphere_case(tmp_path / "rest", force, ib=ib)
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
    here through the inner fluid momentum and the virtual-mass term. The liquid is 100x
    more viscous than water so that the bobbing dies within the run, and has no surface
    tension, whose meniscus force (2 pi R sigma) would shift the balance by 20 %."""
    n = 18                                           # d/h = 6
    case = floating_case(tmp_path / "float", n, end_time=1.2)
    run_solver(case.root, foam_env)
    hist = immersion_history(case.root, n)
    early, late = hist[2:10, 1], hist[-8:, 1]        # 0.15-0.5 s and the last 0.4 s
    # at rest half immersed, within 5 % of the diameter (the acceptance bound)
    assert abs(late.mean() - 0.5) < 0.05, late
    # the bobbing decays, never grows
    assert np.ptp(late) < 0.5 * np.ptp(early), (early, late)
    tr = ekijoka.read_particles(case.root / "postProcessing/particles.csv").trajectory(1)
    assert tr["z"].max() < 0.1 and np.abs(tr["vz"]).max() < 1.0


def held_disk_case(root, cells, end_time, motion=""):
    """2D (5 mm thick): a disk of d = 20 mm, density 2500, held (no integrator) in the
    middle of a closed 0.08 m tank of water; motion: LIGGGHTS set commands for it."""
    t = 0.005
    deck = (deck_header((0, 0, 0), (0.08, 0.08, t), gravity=(0, -1, 0), periodic="f f p") +
            "create_atoms 1 single 0.04 0.04 0.0025 units box\nset atom 1 diameter 0.02 density 2500\n"
            + motion +
            "fix cfd all couple/cfd couple_every 1 mpi\nfix cfd2 all couple/cfd/force transfer_density yes\n")
    return BoxCase(root, hi=(0.08, 0.08, t), cells=(cells, cells, 1), deck=deck,
                   dem_properties='deck "DEM/in.liggghts";\nimmersedBoundary { }\n', end_time=end_time,
                   write_interval=end_time, delta_t=1e-3, g=(0.0, -9.81, 0.0), empty_z=True).write()


def test_disk_in_2d_water_weighs_like_its_sphere(tmp_path, foam_env):
    """2D: the fluid sees a disk of the mesh thickness, LIGGGHTS moves a sphere; the load
    sent is scaled by m_sphere/m_disk, so the buoyancy sent is that of the sphere."""
    case = held_disk_case(tmp_path / "disk", cells=32, end_time=0.02)
    run_solver(case.root, foam_env)
    F, _ = resting_loads(case)
    sphere_buoyancy = RHO_W * np.pi / 6 * 0.02**3 * 9.81
    # phiS holds the disk's area (ramp centred for a disk): at d/h = 8 the quadrature
    # error is below 1 % (at d/h = 4 it is 1.5 %, more than for a sphere)
    assert F[1] == pytest.approx(sphere_buoyancy, rel=0.01)
    assert abs(F[0]) < 1e-6 * sphere_buoyancy


def test_2d_disk_moves_only_in_its_plane(tmp_path, foam_env):
    """2D: a disk that LIGGGHTS gives an out-of-plane velocity and spin (vz, wx, wy; no
    fix enforce2d) forces the fluid only in the plane: the water's Uz stays zero and the
    load has no fz, tx or ty, while the in-plane motion it was given stirs the water."""
    case = held_disk_case(tmp_path / "disk", cells=16, end_time=0.01,
                          motion="set atom 1 vx 0.05 vy 0 vz 0.05 omegax 3 omegay -3 omegaz 2\n")
    run_solver(case.root, foam_env)
    U = read_internal_field(case.root / "0.01/U")
    tr = ekijoka.read_particles(case.root / "postProcessing/particles.csv").trajectory(1)
    print("max |Ux| |Uz|", np.abs(U[:, 0]).max(), np.abs(U[:, 2]).max(),
          "fz tx ty", tr["fz"][-1], tr["tx"][-1], tr["ty"][-1], "fx", tr["fx"][-1])
    assert np.abs(U[:, 0]).max() > 0.01                # the disk's vx moved the water
    assert np.abs(U[:, 2]).max() == 0.0
    assert tr["fz"][-1] == 0.0 and tr["tx"][-1] == 0.0 and tr["ty"][-1] == 0.0
    assert abs(tr["fx"][-1]) > 0                     # the in-plane load is there


def test_2d_virtual_mass_acts_in_the_plane_only(tmp_path, foam_env):
    """2D with virtualMass 1: LIGGGHTS integrates the disk's sphere with m + m_V, and the
    coupling's lagged term -m_V (a - g) gives back what the water does not carry, in the
    plane only. Pushed out of the plane by LIGGGHTS alone (fix addforce, 1 mN along z,
    0.01 s), the sphere accelerates as F / (m + m_V), with no added term (before: F / m
    within a few steps, the term then feeding its own lag)."""
    t, d, rho_s, F, end = 0.005, 0.02, 2500.0, 1e-3, 0.01
    deck = (deck_header((0, 0, 0), (0.08, 0.08, t), gravity=(0, -1, 0), periodic="f f p") +
            "create_atoms 1 single 0.04 0.04 0.0025 units box\nset atom 1 diameter 0.02 density 2500\n"
            "fix integr all nve/sphere\n"
            f"fix push all addforce 0 0 {F}\n"
            "fix cfd all couple/cfd couple_every 1 mpi\nfix cfd2 all couple/cfd/force transfer_density yes\n")
    case = BoxCase(tmp_path / "disk", hi=(0.08, 0.08, t), cells=(16, 16, 1), deck=deck,
                   dem_properties='deck "DEM/in.liggghts";\nimmersedBoundary { virtualMass 1; referenceDensity 1000; }\n',
                   end_time=end, write_interval=end, delta_t=1e-3, g=(0.0, -9.81, 0.0), empty_z=True).write()
    run_solver(case.root, foam_env)
    tr = ekijoka.read_particles(case.root / "postProcessing/particles.csv").trajectory(1)
    V = np.pi / 6 * d**3
    m, m_v = rho_s * V, RHO_W * V
    print("vz", tr["vz"][-1], "F t / (m + m_V)", F * end / (m + m_v), "F t / m", F * end / m,
          "vy", tr["vy"][-1])
    assert tr["vz"][-1] == pytest.approx(F * end / (m + m_v), rel=0.01)
    assert tr["vy"][-1] < -0.01           # in the plane the disk sinks, the term acting


def near_wall_case(root, dims, nprocs):
    """A particle (d = 20 mm, density 2500) settling 1.6 cells above the floor of
    a closed box of water, on the processor boundary (x = 0.04) on 2 ranks: forcing
    cells whose probes' tetrahedra hold wall points, processor-patch points and, in 2D,
    points of the empty front and back. 2D: 32 x 32 cells (d/h 8); 3D: 16^3 (d/h 4).
    A band of 0.75 cells (probes 1.5 cells out) for probes enough. The debug switch of
    probeInterpolation compares its probe velocities with interpolationCellPoint's in
    every corrector."""
    n = 32 if dims == 2 else 16
    t = 0.005 if dims == 2 else 0.08
    lift = 0.01 + 1.6 * 0.08 / n     # some probes in the lower half of the first cells
    gravity, g = ((0, -1, 0), (0.0, -9.81, 0.0)) if dims == 2 else ((0, 0, -1), (0.0, 0.0, -9.81))
    centre = (0.04, lift, t / 2) if dims == 2 else (0.04, 0.04, lift)
    deck = (deck_header((0, 0, 0), (0.08, 0.08, t), gravity=gravity, periodic="f f p" if dims == 2 else "f f f")
            + "create_atoms 1 single %r %r %r units box\n" % centre
            + "set atom 1 diameter 0.02 density 2500\n"
            "fix integr all nve/sphere\n"
            "fix cfd all couple/cfd couple_every 1 mpi\nfix cfd2 all couple/cfd/force transfer_density yes\n")
    return BoxCase(root, hi=(0.08, 0.08, t), cells=(n, n, 1 if dims == 2 else n), deck=deck,
                   dem_properties='deck "DEM/in.liggghts";\n'
                   'immersedBoundary { forcingBand 0.75; probeDistance 1.5; }\n', end_time=0.01,
                   write_interval=0.01, delta_t=1e-3, g=g, empty_z=dims == 2, decomposition=(nprocs, 1, 1),
                   extra_control="DebugSwitches { probeInterpolation 1; }").write()


@pytest.mark.parametrize("dims, nprocs", [(2, 1), (2, 2), (3, 2)])
def test_probe_velocities_are_interpolation_cell_points(tmp_path, foam_env, dims, nprocs):
    """The probe velocities come from the cells and faces around the probes only
    (ib/probeInterpolation), with volPointInterpolation's weights and order: they are
    interpolationCellPoint's (point values over the whole mesh) bit for bit, by a wall,
    across a processor boundary and on the empty planes of a 2D mesh."""
    case = near_wall_case(tmp_path / "wall", dims, nprocs)
    proc = run_solver(case.root, foam_env, nprocs=nprocs)
    found = [[float(v) for v in m.groups()] for m in re.finditer(
        r"probeInterpolation: largest difference from interpolationCellPoint (\S+) m/s over (\d+) probes "
        r"\(largest speed (\S+) m/s; points \d+, on walls and other patches (\d+), on processor patches "
        r"(\d+)\)", proc.stdout)]
    # two correctors per step, 10 steps
    assert len(found) == 20, proc.stdout[-3000:]
    differences, probes, speeds, on_walls, on_processors = np.array(found).T
    # probes there, the water moving, and points of each kind among theirs
    assert probes.min() >= 10 and speeds.max() > 1e-3
    assert on_walls.min() > 0 and (on_processors.min() > 0) == (nprocs > 1)
    assert differences.max() == 0.0, differences


def test_settling_is_the_same_on_two_ranks(tmp_path, foam_env):
    """The E2 sphere at d/h = 4 for 0.1 s, serial and cut in half by a processor boundary
    through its centre (x): forcing cells whose probe lies on the other rank, and faces
    between forcing cells on two ranks. Measured 2e-8 (z) and 4e-6 (vz) relative; with
    the surface velocity for off-rank probes and the forcing not refreshed in the
    processor patches of HbyA, 3e-5 and 2e-3."""
    runs = [run_tencate(tmp_path / f"np{n}", "E2", 4, 0.1, nprocs=n, env=foam_env, write=0.02,
                        decomposition=(n, 1, 1))
            for n in (1, 2)]
    assert runs[0].z[-1] < 0.1275 - 1e-4              # it has moved
    # linear solvers stop at 1e-7 (GAMG, whose agglomeration differs on two ranks):
    # positions agree inside 1e-6 relative; velocities, a step's difference of them, to
    # a few 1e-6 (4e-6 measured), so 1e-5; the old faults gave 3e-5 and 2e-3
    np.testing.assert_allclose(runs[1].z, runs[0].z, rtol=1e-6)
    np.testing.assert_allclose(runs[1].vz, runs[0].vz, rtol=1e-5, atol=1e-8)


@pytest.fixture(scope="module")
def coarse_e2(tmp_path_factory, foam_env):
    """ten Cate et al. (2002) E2 (Re 4.1, density ratio 1.16) at d/h = 4 for 0.8 s on 2
    ranks: the experiment's sphere reaches its plateau by about 0.7 s. 400 steps; 785 s
    on the 2-core machine shared with other test runs (load 7), hence the timeout."""
    return run_tencate(tmp_path_factory.mktemp("coarse") / "E2", "E2", 4, 0.8, nprocs=2, env=foam_env,
                       timeout=1800)


def test_coarse_ten_cate_e2_reaches_the_published_terminal_speed(coarse_e2):
    """Against the paper's own number, u_inf = 0.06 m/s (ten Cate et al. 2002, Table 1),
    which needs no reference folder."""
    r = coarse_e2
    # measured: largest speed 0.0565 m/s by 0.8 s, -5.8 % (run to 2.5 s it reaches about
    # 0.0577, -3.9 %, README; the digitised experiment is itself 2.7 % below u_inf at
    # 0.77 s); 8 % allows those 5.8 % and 2 points for changes of the method; the
    # smoothed-surface traction's 0.112 m/s, or a sphere without the fluid's drag, fails
    assert abs(r.terminal_error_published()) < 0.08, r.terminal_velocity()
    # and the largest speed is the plateau, not a spike of the coarse mesh: the mean speed
    # over the last 0.1 s (the fall) within 4 % of it (measured 0.0552 m/s, 2.3 % below)
    last = r.t >= r.t[-1] - 0.1 - 1e-9
    mean = (r.z[last][0] - r.z[-1]) / (r.t[-1] - r.t[last][0])
    assert mean > 0.96 * r.terminal_velocity(), (mean, r.terminal_velocity())


def test_coarse_ten_cate_e2_follows_the_measured_curve(request):
    """Against the digitised settling velocity (the reference folder, see
    ekijoka.readers.reference); skipped without it."""
    ref = tencate_reference("E2", "velocity")
    if ref is None:
        pytest.skip(reference_note("tenCate2002_E2_*_velocity_vs_time.csv"))
    r = request.getfixturevalue("coarse_e2")
    # measured 4.2 % rms over 0.8 s (d/h = 6: 3.5 %, README); 7 % leaves room for the
    # digitisation (a few %) and fails for a sphere without the fluid's drag or added mass
    assert r.velocity_error() < 0.07
    # pointwise: measured at most 11.0 % (at 0.12 s, in the acceleration), so 15 %
    inside = ref[ref[:, 0] <= r.t[-1]]
    v = np.interp(inside[:, 0], r.t, r.vz)
    np.testing.assert_allclose(v, inside[:, 1], rtol=0.15)
