"""Scenes simulate only the effects they declare (constant/sceneProperties), and with the
other effects off the result is the specialised tool's: a grains-only scene is LIGGGHTS
standalone, a single-phase scene without particles is pimpleFoam (the water-air one is
interFoam: test_interfoam_equivalence.py). Bad declarations are refused in one line."""
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

import ekijoka
from ekijoka.readers import read_dump, read_internal_field
from ekijoka.cases import DECK_FOOTER, BoxCase, deck_header, error_lines, foam_file, run, run_solver

REPO = Path(__file__).resolve().parents[1]
DEM_DT = 1e-5
GRAINS_END = 0.15          # s: 15000 DEM steps, the grains fall, collide and pile up
GRAINS_DELTA_T = 1e-3      # the report step: 100 DEM steps per "run ... pre no post no"
# LIGGGHTS normalises the gravity direction: this magnitude along (0.3 0 -1) is (2.943 0 -9.81)
G_MAG = 9.81 * float(np.hypot(0.3, 1.0))


def grains_deck(footer=""):
    """Grains only: a lattice of 10 mm grains, and five more staggered above it, dropped on
    a floor under tilted gravity (so that they collide sideways too, with tangential
    history), dumped with all 17 digits at the start and the end."""
    return (deck_header((0, 0, 0), (0.1, 0.1, 0.1), dt=DEM_DT, gravity=(0.3, 0, -1), g=G_MAG)
            + "fix floor all wall/gran model hooke/stiffness tangential history primitive type 1 "
              "zplane 0.0 absolute_damping on\n"
              "fix side all wall/gran model hooke/stiffness tangential history primitive type 1 "
              "xplane 0.1 absolute_damping on\n"
              "lattice sc 0.0105\nregion blob block 0.02 0.08 0.02 0.08 0.005 0.06 units box\n"
              "create_atoms 1 region blob\nset group all diameter 0.01 density 2500\n"
            + "".join(f"create_atoms 1 single {0.026 + 0.0105 * i!r} {0.03 + 0.004 * i!r} 0.07 units box\n"
                      for i in range(5))
            + "set group all diameter 0.01 density 2500\n"
              "fix integr all nve/sphere\n"
              f"dump final all custom {round(GRAINS_END / DEM_DT)} DEM/final.dump id x y z vx vy vz\n"
              'dump_modify final format "%d %.17g %.17g %.17g %.17g %.17g %.17g" sort id\n'
            + footer)


def grains_case(root, scene=None, props='deck "DEM/in.liggghts";\n', deck=None, write_interval=0.05,
                end_time=GRAINS_END):
    """A grains-only case: no mesh, no fields; system/controlDict sets the run."""
    root.mkdir(parents=True)
    foam_file(root / "constant/sceneProperties", scene if scene is not None else
              "fluid none;\nparticles DEM;\ncoupling none;\ngravity (2.943 0 -9.81);\n")
    foam_file(root / "constant/demProperties", props)
    foam_file(root / "system/controlDict", f"""application demFoam;
startFrom startTime; startTime 0; stopAt endTime; endTime {end_time!r}; deltaT {GRAINS_DELTA_T!r};
writeControl runTime; writeInterval {write_interval!r};
""")
    (root / "DEM").mkdir()
    (root / "DEM/in.liggghts").write_text(deck if deck is not None else grains_deck())
    return root


def read_frames(path):
    """The frames of a LIGGGHTS custom dump (id x y z vx vy vz), each sorted by id."""
    cols = ("id", "x", "y", "z", "vx", "vy", "vz")
    return [f.rows(*cols, by_id=True) for f in read_dump(path, columns=cols)]


def step_times(log):
    """Each 'ekijoka: step time' line as {part: seconds}."""
    rows = []
    for line in log.splitlines():
        if line.startswith("ekijoka: step time [s]:"):
            words = line.split(":", 2)[2].split()
            rows.append({words[i]: float(words[i + 1]) for i in range(0, len(words), 2)})
    return rows


def progress(log):
    """(t, endTime, percent) of each progress line."""
    pat = re.compile(r"ekijoka: progress: t = (\S+) s of (\S+) s \((\S+) %\), elapsed "
                     r"\d+:\d\d:\d\d, left \d+:\d\d:\d\d")
    return [tuple(map(float, m.groups())) for m in pat.finditer(log)]


@pytest.fixture(scope="module")
def grains(tmp_path_factory, foam_env):
    root = tmp_path_factory.mktemp("grains")
    # no write time within the run: a write's DEM restart sets LIGGGHTS up again, which
    # changes the order of its sums (a pile of grains is chaotic: a few steps later the
    # last digits differ, by the end 0.3 m/s, as standalone LIGGGHTS's own "run 5000"
    # then "run 10000" differs from "run 15000")
    case = grains_case(root / "demFoam", write_interval=1.0)
    proc = run(["demFoam"], case, foam_env)
    # the same deck, run by the standalone LIGGGHTS for the same number of steps
    alone = root / "liggghts"
    (alone / "DEM").mkdir(parents=True)
    (alone / "in.liggghts").write_text(grains_deck(f"run {round(GRAINS_END / DEM_DT)}\n"))
    run(["/usr/bin/liggghts", "-in", "in.liggghts", "-log", "log.liggghts", "-screen", "none"],
        alone, foam_env)
    return case, proc.stdout, alone


def test_grains_only_scene_equals_standalone_liggghts(grains):
    case, _, alone = grains
    (start, ours), (_, theirs) = read_frames(case / "DEM/final.dump"), read_frames(alone / "DEM/final.dump")
    assert ours.shape == theirs.shape and len(ours) > 100
    # a real run: the grains fell (the lattice started 5-60 mm up) and moved downhill
    assert np.abs(ours[:, 1:4] - start[:, 1:4]).max() > 0.01
    # identical: the same steps, in chunks of "run 100 pre no post no" or in one run
    np.testing.assert_array_equal(ours, theirs)


def test_grains_only_scene_has_no_mesh_no_fluid_and_zero_fluid_time(grains):
    case, log, _ = grains
    assert "ekijoka: scene: fluid none, particles DEM, coupling none" in log
    assert "active parts: fluid off, DEM LIGGGHTS" in log
    assert not (case / "constant/polyMesh").exists()
    # nothing but the deck's own output is written (no write time in the run): no time
    # directories, no fields
    assert sorted(p.name for p in case.iterdir()) == ["DEM", "constant", "log.liggghts", "system"]
    rows = step_times(log)
    assert len(rows) == round(GRAINS_END / GRAINS_DELTA_T)
    assert all(r["fluid"] == 0 and r["exchange"] == 0 and r["IB"] == 0 for r in rows)
    assert sum(r["DEM"] for r in rows) > 0


def test_progress_lines_are_sparse_and_end_at_100_percent(grains):
    _, log, _ = grains
    lines = progress(log)
    # at the write times (at most one a second) and every 10 s, never every step
    assert 1 <= len(lines) < round(GRAINS_END / GRAINS_DELTA_T) / 10
    assert lines[-1] == pytest.approx((GRAINS_END, GRAINS_END, 100.0))
    assert all(a[0] < b[0] for a, b in zip(lines, lines[1:]))


def cavity(root, single_phase=True, **kw):
    """A closed 8^3 box of fluid started with a uniform velocity: the first projection
    makes it divergence-free and it decays and recirculates (a flow, not a field at rest)."""
    args = dict(single_phase=single_phase, dem_properties=None, u0=(0.01, 0.004, 0.0), nu=1e-4,
                cells=(8, 8, 8), delta_t=0.005, end_time=0.1, write_interval=0.1)
    args.update(kw)
    return BoxCase(root, **args).write()


def test_single_phase_scene_without_particles_equals_pimplefoam(tmp_path, foam_env):
    stock = cavity(tmp_path / "pimpleFoam")
    run_solver(stock.root, foam_env, solver="pimpleFoam")
    ours = cavity(tmp_path / "pimpleIbDemFoam")
    proc = run_solver(ours.root, foam_env, solver="pimpleIbDemFoam")
    log = proc.stdout
    u_stock, u_ours = (read_internal_field(c.root / "0.1/U", 512) for c in (stock, ours))
    p_stock, p_ours = (read_internal_field(c.root / "0.1/p", 512) for c in (stock, ours))
    # a real flow: the initial 0.01 m/s has been projected and has decayed
    assert 1e-4 < np.abs(u_stock).max() < 0.01
    # the same fragments, so equal far below the solver tolerances (U 1e-9, p 1e-9);
    # observed: bit-identical
    assert np.abs(u_ours - u_stock).max() < 1e-10
    assert np.abs(p_ours - p_stock).max() < 1e-10
    # no volume fraction, no LIGGGHTS
    assert not (ours.root / "0.1/alpha.water").exists()
    assert "LIGGGHTS" not in log and not (ours.root / "log.liggghts").exists()
    assert "fluid pimpleFoam (single phase, no volume fraction), DEM off" in log
    rows = step_times(log)
    assert len(rows) == 20 and all(r["DEM"] == r["exchange"] == r["IB"] == 0 for r in rows)
    assert progress(log)[-1][2] == 100.0


def test_single_phase_scene_with_resolved_sphere_feels_its_buoyancy(tmp_path, foam_env):
    """pimpleIbDemFoam with coupling immersedBoundary: a sphere held still (no integrator)
    in water at rest. The fluid equations are kinematic and without gravity, so the load
    is all in the momentum exchange's -rho V g: Archimedes, to the quadrature error of a
    sphere 4 cells across (measured +0.26 %, as in interIbDemFoam)."""
    deck = (deck_header((0, 0, 0), (0.08, 0.08, 0.08)) +
            "create_atoms 1 single 0.04 0.04 0.04 units box\nset atom 1 diameter 0.02 density 2500\n"
            "fix cfd all couple/cfd couple_every 1 mpi\nfix cfd2 all couple/cfd/force transfer_density yes\n")
    case = BoxCase(tmp_path / "rest", single_phase=True, hi=(0.08,) * 3, cells=(16,) * 3, deck=deck,
                   dem_properties='deck "DEM/in.liggghts";\nimmersedBoundary { }\n',
                   end_time=0.02, write_interval=0.02, delta_t=1e-3).write()
    proc = run_solver(case.root, foam_env, solver="pimpleIbDemFoam")
    tr = ekijoka.read_particles(case.root / "postProcessing/particles.csv").trajectory(1)
    F = np.array([tr["fx"][-1], tr["fy"][-1], tr["fz"][-1]])
    buoyancy = 1000.0 * np.pi / 6 * 0.02**3 * 9.81
    assert F[2] == pytest.approx(buoyancy, rel=0.01)
    assert np.abs(F[:2]).max() < 1e-6 * buoyancy
    assert "coupling immersedBoundary" in proc.stdout
    assert all(r["IB"] > 0 and r["DEM"] > 0 for r in step_times(proc.stdout))


# ---- refusals: one line naming the file, the key and the fix, and exit 1 ----------------

GOOD_DECK = (deck_header((0, 0, 0), (0.1, 0.1, 0.1)) + "create_atoms 1 single 0.05 0.05 0.05 units box\n"
             "set atom 1 diameter 0.01 density 2500\n" + DECK_FOOTER)
SCENE = "fluid waterAir;\nparticles DEM;\ncoupling none;\nsurfaceTension on;\ngravity (0 0 -9.81);\n"


def refused(proc, *words):
    assert proc.returncode == 1, f"accepted ({proc.returncode}):\n{proc.stdout[-1500:]}"
    lines = error_lines(proc)
    assert len(lines) == 1, lines
    for w in ("; fix: ",) + words:
        assert w in lines[0], f"{w!r} missing from: {lines[0]}"
    return lines[0]


def box(tmp_path, **kw):
    args = dict(deck=GOOD_DECK, dem_properties='deck "DEM/in.liggghts";\n', end_time=2e-3)
    args.update(kw)
    return BoxCase(tmp_path / "bad", **args).write()


@pytest.mark.parametrize("scene, words", [
    (SCENE.replace("particles", "particle"), ["sceneProperties", "particle", "unknown key", "particles"]),
    (SCENE.replace("coupling none;\n", ""), ["coupling", "missing required key"]),
    (SCENE.replace("waterAir", "water"), ["fluid", "'water'", "none singlePhase waterAir"]),
    (SCENE.replace("coupling none", "coupling immersedBoundary").replace("particles DEM", "particles none"),
     ["coupling", "needs particles"]),
    (SCENE.replace("surfaceTension on;\n", ""), ["surfaceTension", "missing required key"]),
    (SCENE.replace("on;", "off;"), ["surfaceTension", "sigma", "0.07"]),
    (SCENE.replace("(0 0 -9.81)", "(0 -9.81 0)"), ["gravity", "constant/g"]),
    (SCENE.replace("fluid waterAir", "fluid singlePhase").replace("surfaceTension on;\n", ""),
     ["fluid", "interIbDemFoam cannot simulate fluid singlePhase", "pimpleIbDemFoam"]),
    (SCENE.replace("fluid waterAir", "fluid singlePhase"), ["surfaceTension", "only a waterAir fluid"]),
])
def test_bad_scene_declaration_is_refused(tmp_path, foam_env, scene, words):
    case = box(tmp_path, scene=scene)
    refused(run_solver(case.root, foam_env, check=False), "constant/sceneProperties", *words)


def test_particles_without_dem_properties_are_refused(tmp_path, foam_env):
    case = box(tmp_path, dem_properties=None, scene=SCENE)
    refused(run_solver(case.root, foam_env, check=False), "particles", "no constant/demProperties")


def test_dem_properties_in_a_scene_without_particles_are_refused(tmp_path, foam_env):
    case = box(tmp_path, scene=SCENE.replace("particles DEM", "particles none"))
    refused(run_solver(case.root, foam_env, check=False), "particles none", "remove constant/demProperties")


def test_water_air_without_volume_fraction_is_refused(tmp_path, foam_env):
    case = box(tmp_path, scene=SCENE)
    (case.root / "0/alpha.water").unlink()
    refused(run_solver(case.root, foam_env, check=False), "fluid", "0/alpha.water", "setFields")


def test_immersed_boundary_settings_in_an_uncoupled_scene_are_refused(tmp_path, foam_env):
    case = box(tmp_path, scene=SCENE, dem_properties='deck "DEM/in.liggghts";\nimmersedBoundary { }\n')
    refused(run_solver(case.root, foam_env, check=False),
            "constant/demProperties", "immersedBoundary", "coupling none", "coupling immersedBoundary")


def test_deck_gravity_other_than_the_scene_is_refused(tmp_path, foam_env):
    deck = GOOD_DECK.replace("vector 0 0 -1", "vector 0 -1 0")
    case = box(tmp_path, scene=SCENE, deck=deck)
    refused(run_solver(case.root, foam_env, check=False), "gravity", "the deck", "(0,-9.81,0)")


@pytest.mark.parametrize("scene, props, words", [
    ("fluid none;\nparticles none;\ncoupling none;\ngravity (0 0 0);\n", None, ["nothing to simulate"]),
    ("fluid none;\nparticles DEM;\ncoupling immersedBoundary;\ngravity (2.943 0 -9.81);\n", None,
     ["coupling", "needs a fluid"]),
    ("fluid none;\nparticles DEM;\ncoupling none;\nsurfaceTension off;\ngravity (2.943 0 -9.81);\n", None,
     ["surfaceTension", "only a waterAir fluid"]),
    ("fluid waterAir;\nparticles DEM;\ncoupling none;\nsurfaceTension off;\ngravity (2.943 0 -9.81);\n",
     None, ["demFoam cannot simulate fluid waterAir", "interIbDemFoam"]),
    (None, 'deck "DEM/in.liggghts";\ncouplingInterval 2;\n', ["demProperties", "couplingInterval",
                                                             "needs a fluid"]),
])
def test_bad_grains_only_scene_is_refused(tmp_path, foam_env, scene, props, words):
    case = grains_case(tmp_path / "g", scene=scene, **({"props": props} if props else {}))
    refused(run(["demFoam"], case, foam_env, check=False), *words)


def test_grains_only_deck_with_coupling_fixes_is_refused(tmp_path, foam_env):
    case = grains_case(tmp_path / "g", deck=grains_deck(DECK_FOOTER.replace("fix integr all nve/sphere\n", "")))
    refused(run(["demFoam"], case, foam_env, check=False), "fix couple/cfd", "no fluid to couple to")


def restart_grains_deck():
    """grains_deck with the restart convention: a restarted run reads the solver's restart
    instead of creating the box and the grains; the contacts, walls and dumps follow in
    both cases."""
    lines = grains_deck().splitlines(keepends=True)
    creates = ("region box", "create_box", "lattice", "region blob", "create_atoms", "set group")
    start = lines.index("units si\n") + 1
    head, rest = lines[:start], lines[start:]
    create = [l for l in rest if l.startswith(creates)]
    settings = [l for l in rest if not l.startswith(creates)]
    return "".join(head + ['if "${restart} == 1" then "jump SELF restarted"\n'] + create
                   + ["jump SELF settings\n", "label restarted\n", "read_restart ${restartFile}\n",
                      "label settings\n"] + settings)


def test_grains_only_run_resumes_from_its_latest_write_like_the_one_never_stopped(tmp_path, foam_env):
    """demFoam keeps the DEM state at each write time (uniform/liggghts.restart, then the
    mark of a whole time); stopped at 0.1 s and run again by runEkijoka (a case's Allrun
    after a kill or a later endTime), it resumes there and ends as the run never stopped
    does, which wrote the same times: the grains to 1e-10 of their largest speed."""
    full = grains_case(tmp_path / "full", deck=restart_grains_deck())
    run(["demFoam"], full, foam_env)
    case = grains_case(tmp_path / "part", deck=restart_grains_deck(), end_time=0.1)
    script = ["sh", "-c", '. "$WM_PROJECT_DIR/bin/tools/RunFunctions" && . "$1" && runEkijoka',
              "sh", str(REPO / "scripts/caseFunctions")]
    subprocess.run(script, cwd=case, env=foam_env, check=True, capture_output=True)
    assert sorted(p.parent.parent.name for p in case.glob("*/uniform/ekijokaCoupling")) == ["0.05", "0.1"]
    foam_file(case / "system/controlDict", (case / "system/controlDict").read_text()
              .split("FoamFile", 1)[-1].split("}", 1)[-1].replace("endTime 0.1;", f"endTime {GRAINS_END!r};"))
    again = subprocess.run(script, cwd=case, env=foam_env, check=True, capture_output=True, text=True)
    assert "resuming demFoam from t = 0.1" in again.stdout, again.stdout[-2000:]
    assert "ekijoka: restart from t = 0.1" in (case / "log.demFoam").read_text()
    # the resumed run's dump has the final frame only (the deck's dump starts again)
    ours, (start, theirs) = read_frames(case / "DEM/final.dump")[-1], read_frames(full / "DEM/final.dump")
    assert np.abs(theirs[:, 1:4] - start[:, 1:4]).max() > 0.01          # they fell and piled up
    speed = np.abs(theirs[:, 4:7]).max()
    print("resumed against never stopped:", np.abs(ours - theirs).max() / speed)
    assert np.abs(ours[:, 1:] - theirs[:, 1:]).max() < 1e-10 * speed


def test_grains_only_start_without_a_restart_is_refused(tmp_path, foam_env):
    case = grains_case(tmp_path / "g")
    foam_file(case / "system/controlDict", (case / "system/controlDict").read_text()
              .split("FoamFile", 1)[-1].split("}", 1)[-1].replace("startTime 0;", "startTime 0.05;"))
    (case / "0.05").mkdir()
    refused(run(["demFoam"], case, foam_env, check=False), "startFrom", "no LIGGGHTS restart",
            "startFrom latestTime")


@pytest.mark.parametrize("fluid, app", [("none", "demFoam"), ("singlePhase", "pimpleIbDemFoam"),
                                        ("waterAir", "interIbDemFoam")])
def test_case_runner_picks_the_application_from_the_scene(tmp_path, foam_env, fluid, app):
    case = grains_case(tmp_path / "g", scene=f"fluid {fluid};\n")
    out = subprocess.run(
        ["sh", "-c", '. "$WM_PROJECT_DIR/bin/tools/RunFunctions" && . "$1" && sceneApplication',
         "sh", str(REPO / "scripts/caseFunctions")],
        cwd=case, env=foam_env, capture_output=True, text=True, check=True).stdout
    assert out.strip() == app
