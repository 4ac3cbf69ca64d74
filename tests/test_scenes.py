"""The seed's scene of particles dropped into water (issue 5, item 4), coarse: a 2D tank
(one cell thick) with real water and air, one particle of specific gravity 2.0 and two of
0.5 dropped from the air, their ends checked against what buoyancy says."""
import numpy as np
import pytest

import ekijoka
from ekijoka.readers import read_dump, read_internal_field, time_dirs
from ekijoka.cases import DECK_FOOTER, BoxCase, deck_header, run_solver

W, H, T = 0.15, 0.12, 0.025     # tank [m]; thicker than d so LIGGGHTS's z images never touch
N = (45, 36)                    # h = 3.33 mm: d/h = 6, what the immersed boundary needs
D, R = 0.02, 0.01
LEVEL = 0.06                    # still water level [m]
H_CELL = W / N[0]
# id: (x, y, specific gravity); the two light ones 2.5 mm apart, so that they collide
PARTICLES = {1: (0.035, 0.090, 2.0), 2: (0.080, 0.085, 0.5), 3: (0.1025, 0.088, 0.5)}
DUMP_EVERY = 50                 # DEM steps (0.5 ms): a contact (2 ms at kn 1e4) is seen 4 times
END = 1.8                       # s; real water bobs for about 1.3 s
WINDOW = 0.5                    # s, the end of the run over which floating is judged


def drop_case(root):
    """The tank, its deck (walls at the mesh boundaries, the particles, a dump of the
    positions every DUMP_EVERY steps) and the immersed boundary as in the scene."""
    walls = "".join(f"fix {name} all wall/gran model hooke/stiffness tangential history "
                    f"primitive type 1 {plane} absolute_damping on\n"
                    for name, plane in (("floor", "yplane 0.0"), ("top", f"yplane {H}"),
                                        ("left", "xplane 0.0"), ("right", f"xplane {W}")))
    atoms = "".join(f"create_atoms 1 single {x} {y} {T / 2} units box\n"
                    f"set atom {i} diameter {D} density {1000 * sg}\n"
                    for i, (x, y, sg) in PARTICLES.items())
    deck = deck_header((0, 0, 0), (W, H, T), dt=1e-5, gravity=(0, -1, 0), periodic="f f p") \
        + walls + atoms + DECK_FOOTER \
        + f"dump positions all custom {DUMP_EVERY} DEM/positions.dump id x y\n"
    props = 'deck "DEM/in.liggghts";\nimmersedBoundary { virtualMass 1.5; referenceDensity 1000; }\n'
    case = BoxCase(root, hi=(W, H, T), cells=(*N, 1), g=(0.0, -9.81, 0.0), empty_z=True,
                   water_box=((-1e3, -1e3, -1e3), (1e3, LEVEL, 1e3)), sigma=0.0, deck=deck,
                   dem_properties=props, end_time=END, write_interval=0.01, delta_t=1e-3).write()
    return case


def positions(path, columns):
    """{step: rows of the columns} of the deck's dump."""
    return {f.step: f.rows(*columns) for f in read_dump(path, columns=columns)}


def local_level(alpha, xs, i):
    """Height of the water beside particle i: the mean of the nearest columns of cells on
    either side that are clear of every particle (the surface it floats in, waves and all)."""
    columns = alpha.reshape(N[1], N[0]).sum(axis=0) * H_CELL
    centres = (np.arange(N[0]) + 0.5) * H_CELL
    clear = np.min(np.abs(centres[:, None] - np.asarray(xs)[None, :]), axis=1) > R + H_CELL
    left = np.nonzero(clear & (centres < xs[i]))[0]
    right = np.nonzero(clear & (centres > xs[i]))[0]
    return columns[list(left[-1:]) + list(right[:1])].mean()


@pytest.fixture(scope="module")
def dropped(tmp_path_factory, foam_env):
    case = drop_case(tmp_path_factory.mktemp("scene") / "drop")
    run_solver(case.root, foam_env)
    history = ekijoka.read_particles(case.root / "postProcessing/particles.csv")
    return case, history


def test_every_particle_stays_in_the_tank_and_apart(dropped):
    case, history = dropped
    assert history.times[-1] == pytest.approx(END)
    frames = positions(case.root / "DEM/positions.dump", ("id", "x", "y"))      # every 0.5 ms
    assert max(frames) == round(END / 1e-5)
    closest = np.inf
    for step, rows in frames.items():
        assert sorted(rows[:, 0].astype(int)) == sorted(PARTICLES), step   # none lost
        x, y = rows[:, 1], rows[:, 2]
        # inside the tank: at most 5 % of d into a wall (the wall contact overlap)
        assert (x > R - 0.05 * D).all() and (x < W - R + 0.05 * D).all(), (step, x)
        assert (y > R - 0.05 * D).all() and (y < H - R + 0.05 * D).all(), (step, y)
        gaps = np.hypot(x[:, None] - x[None, :], y[:, None] - y[None, :])[np.triu_indices(len(x), 1)]
        closest = min(closest, gaps.min())
    # the acceptance bound: no two overlap by more than 5 % of d
    assert closest > D * (1 - 0.05), closest
    # and the light ones did touch (else the bound tests nothing; closest measured 0.996 d)
    assert closest < D * 1.001, closest


def test_heavy_particle_ends_on_the_bottom(dropped):
    _, history = dropped
    tr = history.trajectory(1)
    late = tr["time"] > END - 0.2
    # resting on the floor: the centre at R, less the contact overlap under its submerged
    # weight (micrometres); 5 % of d allows for that and nothing else
    assert np.abs(tr["y"][late] - R).max() < 0.05 * D, tr["y"][late]
    # at rest, up to the sloshing water's push on it (measured 12 mm/s)
    assert np.abs(tr["vy"][late]).max() < 0.03


def test_light_particles_end_floating_at_the_water_level(dropped):
    """A disk of specific gravity 0.5 floats half immersed: its centre at the water level."""
    case, history = dropped
    n_cells = N[0] * N[1]
    rows = []
    for t, path in time_dirs(case.root):
        if t < END - WINDOW - 1e-9:
            continue
        p = history.at(t)
        alpha = read_internal_field(path / "alpha.water", n_cells)
        rows.append([p["y"][j] - local_level(alpha, p["x"], j) for j in (1, 2)])   # ids 2, 3
    rise = np.array(rows) / D                   # centre above the surface beside it, in d
    # over the last 0.5 s: on average within 0.1 d of the surface (measured -0.010 d and
    # -0.001 d; sunk would be -2.5 d, riding on top +0.5 d). Real water barely damps the
    # bobbing, so each write time is allowed 0.3 d (measured at most 0.12 d)
    assert np.abs(rise.mean(axis=0)).max() < 0.1, rise.mean(axis=0)
    assert np.abs(rise).max() < 0.3, rise


# --- The same scene in 3D (issue 5, item 4): one sphere of each specific gravity in a
# closed tank at d/h = 4, the coarsest resolution the immersed boundary is validated at.
W3, H3, T3 = 0.08, 0.10, 0.04   # tank [m], y up; 2 d deep
N3 = (16, 20, 8)                # h = 5 mm: d/h = 4
LEVEL3 = 0.05
H3_CELL = W3 / N3[0]
PARTICLES3 = {1: (0.020, 0.080, 2.0), 2: (0.057, 0.075, 0.5)}   # id: (x, y, SG), z mid-depth
END3 = 1.2


def drop_case_3d(root):
    walls = "".join(f"fix {name} all wall/gran model hooke/stiffness tangential history "
                    f"primitive type 1 {plane} absolute_damping on\n"
                    for name, plane in (("floor", "yplane 0.0"), ("top", f"yplane {H3}"),
                                        ("left", "xplane 0.0"), ("right", f"xplane {W3}"),
                                        ("front", "zplane 0.0"), ("back", f"zplane {T3}")))
    atoms = "".join(f"create_atoms 1 single {x} {y} {T3 / 2} units box\n"
                    f"set atom {i} diameter {D} density {1000 * sg}\n"
                    for i, (x, y, sg) in PARTICLES3.items())
    deck = deck_header((0, 0, 0), (W3, H3, T3), dt=1e-5, gravity=(0, -1, 0)) \
        + walls + atoms + DECK_FOOTER \
        + f"dump positions all custom {DUMP_EVERY} DEM/positions.dump id x y z\n"
    props = 'deck "DEM/in.liggghts";\nimmersedBoundary { virtualMass 1.5; referenceDensity 1000; }\n'
    case = BoxCase(root, hi=(W3, H3, T3), cells=N3, g=(0.0, -9.81, 0.0),
                   water_box=((-1e3, -1e3, -1e3), (1e3, LEVEL3, 1e3)), sigma=0.0, deck=deck,
                   dem_properties=props, end_time=END3, write_interval=0.02, delta_t=1e-3).write()
    return case


@pytest.fixture(scope="module")
def dropped_3d(tmp_path_factory, foam_env):
    case = drop_case_3d(tmp_path_factory.mktemp("scene3d") / "drop")
    run_solver(case.root, foam_env)
    return case, ekijoka.read_particles(case.root / "postProcessing/particles.csv")


def test_3d_spheres_stay_in_the_tank_and_apart(dropped_3d):
    case, history = dropped_3d
    assert history.times[-1] == pytest.approx(END3)
    frames = positions(case.root / "DEM/positions.dump", ("id", "x", "y", "z"))
    assert max(frames) == round(END3 / 1e-5)
    for step, rows in frames.items():
        assert sorted(rows[:, 0].astype(int)) == sorted(PARTICLES3), step
        for k, size in ((1, W3), (2, H3), (3, T3)):
            assert (rows[:, k] > R - 0.05 * D).all() and (rows[:, k] < size - R + 0.05 * D).all(), (step, rows)
        gap = np.linalg.norm(rows[0, 1:4] - rows[1, 1:4])
        assert gap > D * (1 - 0.05), (step, gap)


def test_3d_heavy_sphere_ends_on_the_bottom_light_one_floats(dropped_3d):
    case, history = dropped_3d
    heavy = history.trajectory(1)
    late = heavy["time"] > END3 - 0.2
    assert np.abs(heavy["y"][late] - R).max() < 0.05 * D, heavy["y"][late]
    # the floater against the water level beside it: the mean height of the columns of
    # cells clear of both spheres (waves and all)
    n_cells = N3[0] * N3[1] * N3[2]
    # blockMesh numbers cells x fastest, then y, then z
    xc = (np.arange(N3[0]) + 0.5) * H3_CELL
    zc = (np.arange(N3[2]) + 0.5) * H3_CELL
    rise = []
    for t, path in time_dirs(case.root):
        if t < END3 - WINDOW - 1e-9:
            continue
        p = history.at(t)
        alpha = read_internal_field(path / "alpha.water", n_cells).reshape(N3[2], N3[1], N3[0])
        columns = alpha.sum(axis=1) * H3_CELL                     # (z, x) water heights
        clear = np.ones(columns.shape, bool)
        for x, z in zip(p["x"], p["z"]):
            clear &= np.hypot(xc[None, :] - x, zc[:, None] - z) > R + H3_CELL
        rise.append((p["y"][1] - columns[clear].mean()) / D)
    rise = np.array(rise)
    # half immersed: the centre at the surface; on average within 0.1 d over the last
    # 0.5 s, each write time within 0.3 d (as in 2D; sunk would be -2 d, on top +0.5 d)
    assert abs(rise.mean()) < 0.1, rise.mean()
    assert np.abs(rise).max() < 0.3, rise
