"""Restart (issue 6, item 4): a run stopped at a write time and restarted with startFrom
latestTime continues like the unstopped run.

The case carries every kind of state the coupling keeps between steps: resolved particles
(the IB load computed at one step and sent at the next, the inner-fluid momentum of the
last step, the forcing field), the virtual mass (its lagged acceleration), a heavy particle
resting and sliding on the floor (LIGGGHTS's tangential contact history) and the forces
that start the next DEM run. The deck follows the restart convention of the README."""
import os
import shutil
import signal
import subprocess
import time

import numpy as np
import pytest
from foamlib import FoamFile

import ekijoka
from ekijoka.cases import DECK_FOOTER, BoxCase, error_lines, run, run_solver

W, H = 0.09, 0.06
T = 0.025
N = (27, 18)            # h = 3.33 mm: d/h = 6
D, R = 0.02, 0.01
END, STOP = 0.06, 0.04  # 60 steps of 1 ms; stopped after 40 (a write time)


# particle centres (x): 10 mm or more clear of the walls and of the processor boundary
# of the 2-rank runs (x = 0.045), or the light one across it ("cut")
CLEAR = (0.02, 0.068)
CUT = (0.02, 0.045)


# the decks' neighbour lists, contact model and gravity (after a restart too)
CONTACTS = """neighbor 0.001 bin
neigh_modify delay 0
fix kn all property/global kn peratomtypepair 1 1.0e4
fix kt all property/global kt peratomtypepair 1 2.5e3
fix cn all property/global gamman_abs peratomtypepair 1 0.5
fix ct all property/global gammat_abs peratomtypepair 1 0.25
fix mu all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran model hooke/stiffness tangential history absolute_damping on
pair_coeff * *
timestep 1e-5
fix gravi all gravity 9.81 vector 0 -1 0"""


def box_walls():
    """The tank's four primitive walls, with their own tangential history."""
    return "".join(f"fix {n} all wall/gran model hooke/stiffness tangential history primitive type 1 {p} "
                   "absolute_damping on\n"
                   for n, p in (("floor", "yplane 0.0"), ("top", f"yplane {H}"),
                                ("left", "xplane 0.0"), ("right", f"xplane {W}")))


def deck_head():
    """The decks' first lines: a restarted run jumps past the box and its grains."""
    return f"""variable restart index 0
atom_style granular
atom_modify map array
boundary f f p
newton off
communicate single vel yes
units si
if "${{restart}} == 1" then "jump SELF restarted"
region box block 0 {W} 0 {H} 0 {T} units box
create_box 1 box
"""


def restart_deck(xs=CLEAR):
    walls = box_walls()
    return deck_head() + f"""create_atoms 1 single {xs[0]} {R + 0.0005} {T / 2} units box
create_atoms 1 single {xs[1]} 0.03 {T / 2} units box
set atom 1 diameter {D} density 2000
set atom 2 diameter {D} density 500
velocity all set 0.05 0 0 units box
jump SELF settings
label restarted
read_restart ${{restartFile}}
label settings
{CONTACTS}
""" + walls + DECK_FOOTER


def tank(root, end, xs=CLEAR, guess="extrapolate", lag="ignore"):
    props = 'deck "DEM/in.liggghts";\nimmersedBoundary { virtualMass 1.5; referenceDensity 1000; }\n'
    return BoxCase(root, hi=(W, H, T), cells=(*N, 1), g=(0.0, -9.81, 0.0), empty_z=True, sigma=0.0,
                   deck=restart_deck(xs), dem_properties=props, end_time=end, write_interval=0.02,
                   delta_t=1e-3, decomposition=(2, 1, 1),
                   # extrapolate: p_rgh_0 carries it; splittingLag return: ibSplittingLag
                   pimple_controls=f"pressureGuess {guess}; splittingLag {lag};").write()


def continue_to(case, end, env, nprocs):
    with FoamFile(case.root / "system/controlDict") as ctrl:
        ctrl["startFrom"], ctrl["endTime"] = "latestTime", end
    cmd = ["mpirun", "-np", str(nprocs), "interIbDemFoam", "-parallel"] if nprocs > 1 else ["interIbDemFoam"]
    return run(cmd, case.root, env)


def final_state(case, end=END):
    h = ekijoka.read_particles(case.root / "postProcessing/particles.csv")
    rows = h.at(h.times[-1])
    assert h.times[-1] == pytest.approx(end)
    order = np.argsort(rows["id"])
    return (np.column_stack([rows[k][order] for k in "xyz"]),
            np.column_stack([rows[k][order] for k in ("vx", "vy", "vz")]))


def relative(a, b):
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


@pytest.mark.parametrize("nprocs, xs, tol, guess, lag", [(1, CLEAR, 1e-10, "extrapolate", "ignore"),
                                                         (2, CLEAR, 1e-10, "extrapolate", "ignore"),
                                                         (2, CUT, 1e-10, "extrapolate", "ignore"),
                                                         (1, CLEAR, 1e-10, "previous", "ignore"),
                                                         (2, CUT, 1e-10, "previous", "return")],
                         ids=["1rank", "2ranks", "2ranks-cut", "1rank-previous-guess",
                              "2ranks-cut-splitting-lag"])
def test_stopped_and_restarted_run_continues_like_the_unstopped_one(tmp_path, foam_env, nprocs, xs,
                                                                     tol, guess, lag):
    """Positions 20 steps after the restart to 1e-10 relative on 1 and 2 ranks, also with a
    particle across the processor boundary (measured 4e-14 and 7e-14; that one was 5e-7
    before the coupling state was written at 17 digits and the cell search changed), with
    the extrapolated first pressure guess (p_rgh_0 carries it) and without, and with the
    last corrector's splitting momentum given back (ibSplittingLag carries it)."""
    full = tank(tmp_path / "full", END, xs, guess, lag)
    run_solver(full.root, foam_env, nprocs=nprocs)
    part = tank(tmp_path / "part", STOP, xs, guess, lag)
    run_solver(part.root, foam_env, nprocs=nprocs)
    proc = continue_to(part, END, foam_env, nprocs)
    assert "ekijoka: restart from t = 0.04" in proc.stdout
    x_full, v_full = final_state(full)
    x_part, v_part = final_state(part)
    # the heavy particle is at the floor (the contact history matters)
    assert x_full[0, 1] < R * 1.05
    dx, dv = relative(x_part, x_full), relative(v_part, v_full)
    print(f"restart on {nprocs} rank(s): positions {dx:.2e}, velocities {dv:.2e} (relative)")
    assert dx < tol


# a case's Allrun runs the solver through runEkijoka (scripts/caseFunctions), which resumes
RUN_EKIJOKA = ('. "$WM_PROJECT_DIR/bin/tools/RunFunctions" && . "$EKIJOKA_DIR/scripts/caseFunctions" '
               '&& nProcs={n} && runEkijoka')


def kill_all_in(root):
    """kill -9 every process working in root (the shell, mpirun and the ranks, which
    mpirun's own death does not stop), as a crash or an out-of-memory kill would."""
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            if os.readlink(f"/proc/{pid}/cwd").startswith(str(root)):
                os.kill(int(pid), signal.SIGKILL)
        except OSError:
            pass


def is_time_after(name, t):
    try:
        return float(name) > t + 1e-9
    except ValueError:
        return False


@pytest.mark.parametrize("nprocs", [1, 2], ids=["1rank", "2ranks"])
def test_killed_run_resumes_like_the_unkilled_one(tmp_path, foam_env, nprocs):
    """kill -9 of the whole run (solver, mpirun) once t = 0.04 is written, and a later time
    directory left half-written (fields, no coupling state: as a kill during a write
    leaves it); running the case again resumes from 0.04, drops the cut-short time, and
    ends where the run that was never killed ends: to 1e-8 (measured: see the print)."""
    full = tank(tmp_path / "full", END)
    run_solver(full.root, foam_env, nprocs=nprocs)

    # the run to be killed is set to go on well past END, so that the kill always comes
    # mid-run however fast the machine (on a fast one 20 steps took less than noticing
    # 0.04 and killing); the times it wrote after 0.04 are then removed, as if the kill had
    # come just after 0.04, and the run is ended at END again
    case = tank(tmp_path / "killed", 10 * END)
    run(["blockMesh"], case.root, foam_env)
    script = ["sh", "-c", RUN_EKIJOKA.format(n=nprocs)]
    proc = subprocess.Popen(script, cwd=case.root, env=foam_env, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    top = case.root / ("processor0" if nprocs > 1 else "")
    # every rank's 0.04 whole (each writes its own marker last)
    markers = [case.root / (f"processor{i}" if nprocs > 1 else "") / "0.04/uniform/ekijokaCoupling"
               for i in range(nprocs)]
    deadline = time.monotonic() + 600
    while not all(m.is_file() for m in markers):
        assert proc.poll() is None, "the run ended before it could be killed"
        assert time.monotonic() < deadline, "t = 0.04 was never written"
        time.sleep(0.05)
    kill_all_in(case.root)
    proc.wait()
    for d in [top] if nprocs == 1 else sorted(case.root.glob("processor*")):
        for later in (t for t in d.iterdir() if is_time_after(t.name, STOP)):
            shutil.rmtree(later)
        shutil.rmtree(d / "0.05", ignore_errors=True)
        shutil.copytree(d / "0.04", d / "0.05")
        (d / "0.05/uniform/ekijokaCoupling").unlink()
    with FoamFile(case.root / "system/controlDict") as ctrl:
        ctrl["endTime"] = END

    again = run(script, case.root, foam_env)
    assert "resuming interIbDemFoam from t = 0.04" in again.stdout
    # the run's progress reaches the terminal (runEkijoka's withProgress), not only the log
    assert "ekijoka: progress: t = 0.06 s of 0.06 s (100" in again.stdout, again.stdout[-2000:]
    assert not (top / "0.05").exists()
    assert "ekijoka: restart from t = 0.04" in (case.root / "log.interIbDemFoam").read_text()
    x_full, v_full = final_state(full)
    x_res, v_res = final_state(case)
    dx, dv = relative(x_res, x_full), relative(v_res, v_full)
    print(f"killed and resumed on {nprocs} rank(s): positions {dx:.2e}, velocities {dv:.2e}")
    assert dx < 1e-8 and dv < 1e-8


def test_run_killed_before_its_first_whole_time_runs_again(tmp_path, foam_env):
    """Killed before any time was written whole (a log without End, the first time
    directory cut short): running the case again runs the solver again from the start
    (runApplication alone would call it already run and the case would go on with
    nothing), and ends as the run never killed does."""
    full = tank(tmp_path / "full", END)
    run_solver(full.root, foam_env)
    case = tank(tmp_path / "killed", END)
    run(["blockMesh"], case.root, foam_env)
    (case.root / "log.interIbDemFoam").write_text("Starting time loop\n\nTime = 0.001\n")
    shutil.copytree(case.root / "0", case.root / "0.02")     # fields, no coupling state
    again = run(["sh", "-c", RUN_EKIJOKA.format(n=1)], case.root, foam_env)
    assert "no time to resume from: running interIbDemFoam again from the start" in again.stdout
    assert (case.root / "0.02/uniform/ekijokaCoupling").is_file()      # 0.02 written again, whole
    assert "\nEnd\n" in (case.root / "log.interIbDemFoam").read_text()
    x_full, v_full = final_state(full)
    x_run, v_run = final_state(case)
    assert relative(x_run, x_full) < 1e-12 and relative(v_run, v_full) < 1e-12


def test_restart_needs_the_deck_convention(tmp_path, foam_env):
    """A deck that creates its particles again on a restart is refused, with the fix."""
    case = tank(tmp_path / "plain", STOP)
    run_solver(case.root, foam_env)
    deck = case.root / "DEM/in.liggghts"
    deck.write_text(deck.read_text().replace('if "${restart} == 1" then "jump SELF restarted"\n', ""))
    FoamFile(case.root / "system/controlDict")["startFrom"] = "latestTime"
    proc = run(["interIbDemFoam"], case.root, foam_env, check=False)
    lines = error_lines(proc)
    assert proc.returncode != 0 and len(lines) == 1, lines
    assert "DEM/in.liggghts: read_restart:" in lines[0] and "${restartFile}" in lines[0]


def test_start_time_without_a_liggghts_restart_is_refused(tmp_path, foam_env):
    """Fluid fields at t > 0 (copied by hand) without the DEM state: refused, not started
    with the particles of t = 0 under a fluid of t = 0.02."""
    case = tank(tmp_path / "copied", STOP)
    shutil.copytree(case.root / "0", case.root / "0.02")
    FoamFile(case.root / "system/controlDict")["startFrom"] = "latestTime"
    run_solver_only = run
    run_solver_only(["blockMesh"], case.root, foam_env)
    proc = run_solver_only(["interIbDemFoam"], case.root, foam_env, check=False)
    lines = error_lines(proc)
    assert proc.returncode != 0 and len(lines) == 1, lines
    assert "system/controlDict: startFrom:" in lines[0] and "no LIGGGHTS restart" in lines[0]


def test_particles_join_a_fluid_that_ran_alone(tmp_path, foam_env):
    """The tank run without particles first (particles none: its water settling alone, to
    t = 0.02), then with its deck and demProperties from that time (startFrom latestTime):
    the deck's particles start there, under the water as it stands, and move over the next
    0.02 s as those of the run that had them from t = 0 move over its first 0.02 s (the
    water at rest in both): positions and velocities to 1e-6."""
    fresh = tank(tmp_path / "fresh", 0.02)
    run_solver(fresh.root, foam_env)
    ref_x, ref_v = final_state(fresh, 0.02)

    case = tank(tmp_path / "joined", 0.02)
    scene = case.root / "constant/sceneProperties"
    with_particles = scene.read_text()
    dem = case.root / "constant/demProperties"
    dem.rename(case.root / "demProperties.later")
    scene.write_text(with_particles.replace("particles DEM", "particles none")
                     .replace("coupling immersedBoundary", "coupling none"))
    run_solver(case.root, foam_env)
    assert (case.root / "0.02/uniform/ekijokaCoupling").is_file()
    (case.root / "demProperties.later").rename(dem)
    scene.write_text(with_particles)
    log = continue_to(case, 0.04, foam_env, 1)
    assert "t = 0.02 was written without particles" in log.stdout
    x, v = final_state(case, 0.04)
    print(f"joined at 0.02 against fresh at 0: positions {relative(x, ref_x):.2e}, "
          f"velocities {relative(v, ref_v):.2e}")
    assert relative(x, ref_x) < 1e-6 and relative(v, ref_v) < 1e-6


# --- the last good state of a run a guard stopped ----------------------------------------

def history_deck():
    """Two grains stacked on the floor at their resting overlaps (m g/k with each
    other, 2 m g/k with the floor), the upper one moving sideways: it rolls and slides on
    the lower one, which rolls on the floor, so the springs of both contacts carry load
    (the lower one's tangential history with the floor, the pair's with each other).
    A third grain falls free beside them and passes the speed bound at a known step.
    The restart convention of the README."""
    walls = box_walls()
    return deck_head() + f"""create_atoms 1 single 0.03 {R - 1.6e-5} {T / 2} units box
create_atoms 1 single 0.03 {3 * R - 2.4e-5} {T / 2} units box
create_atoms 1 single 0.07 0.045 {T / 2} units box
set atom * diameter {D} density 2000
group top id 2
velocity top set 0.05 0 0 units box
group falling id 3
velocity falling set 0 {-FALL_V0} 0 units box
jump SELF settings
label restarted
read_restart ${{restartFile}}
label settings
{CONTACTS}
""" + walls + DECK_FOOTER


# the falling grain's speed 0.1 + g t passes the bound between t = 0.019 (0.286 m/s) and
# 0.020 (0.296): the guard stops step 20 and writes step 19 as the last good state
FALL_V0, TRIP_BOUND, END_HISTORY = 0.1, 0.1 + 9.81 * 0.0195, 0.04


def grains_in_still_water(root, bound):
    """No immersed boundary (coupling none): the grains' motion is the DEM's alone, so the
    restarted run can only differ from the unstopped one by the DEM state it restarts from."""
    props = f'deck "DEM/in.liggghts";\nguards {{ maxVelocity {bound!r}; }}\n'
    return BoxCase(root, hi=(W, H, T), cells=(9, 6, 1), g=(0.0, -9.81, 0.0), empty_z=True, sigma=0.0,
                   deck=history_deck(), dem_properties=props, end_time=END_HISTORY,
                   write_control="timeStep", write_interval=10, delta_t=1e-3,
                   decomposition=(2, 1, 1)).write()


@pytest.mark.parametrize("nprocs", [1, 2], ids=["1rank", "2ranks"])
def test_run_stopped_by_a_guard_resumes_with_its_contact_history(tmp_path, foam_env, nprocs):
    """The last good state a guard writes carries LIGGGHTS's contact history of that step
    (pair and wall springs), not the broken step's: the bound raised, the run resumed from
    it ends where the run never stopped ends, on 1 and 2 ranks. Positions, velocities and
    angular velocities to 1e-10 relative (measured 2026-12-23: the same doubles; with the
    broken step's history, as before, 1.1e-5, 7.0e-4 and 1.3e-2 on 1 rank)."""
    full = grains_in_still_water(tmp_path / "full", 5.0)
    run_solver(full.root, foam_env, nprocs=nprocs)
    case = grains_in_still_water(tmp_path / "stopped", TRIP_BOUND)
    proc = run_solver(case.root, foam_env, nprocs=nprocs, check=False)
    lines = error_lines(proc)
    assert proc.returncode != 0 and len(lines) == 1, lines
    assert "run stopped at step 20" in lines[0] and "written to 0.019/" in lines[0], lines[0]
    FoamFile(case.root / "constant/demProperties")["guards", "maxVelocity"] = 5.0
    FoamFile(case.root / "system/controlDict")["startFrom"] = "latestTime"
    cmd = ["mpirun", "-np", str(nprocs), "interIbDemFoam", "-parallel"] if nprocs > 1 else ["interIbDemFoam"]
    again = run(cmd, case.root, foam_env)
    assert "ekijoka: restart from t = 0.019" in again.stdout

    def state(c):
        h = ekijoka.read_particles(c.root / "postProcessing/particles.csv")
        assert h.times[-1] == pytest.approx(END_HISTORY)
        rows = h.at(h.times[-1])
        order = np.argsort(rows["id"])
        return [np.column_stack([rows[k][order] for k in keys])
                for keys in ("xyz", ("vx", "vy", "vz"), ("wx", "wy", "wz"))]

    x_full, v_full, w_full = state(full)
    x_res, v_res, w_res = state(case)
    # the upper grain still touches the lower one (its spring carries load at the end)
    assert np.linalg.norm(x_full[1] - x_full[0]) < D
    dx, dv, dw = relative(x_res, x_full), relative(v_res, v_full), relative(w_res, w_full)
    print(f"resumed from the last good state: positions {dx:.2e}, velocities {dv:.2e}, "
          f"angular velocities {dw:.2e} (relative)")
    assert dx < 1e-10 and dv < 1e-10 and dw < 1e-10


# --- a run without particles (interFoam step for step: damBreakWaterAir) -----------------

FLUID_END = 0.08        # 160 steps of 0.5 ms, written every 0.01 s


def dam_break(root, end=FLUID_END):
    """A water column (20 x 30 mm) collapsing in a 50 mm square tank, 2D, no particles."""
    return BoxCase(root, hi=(0.05, 0.05, 0.005), cells=(30, 30, 1), g=(0.0, -9.81, 0.0), empty_z=True,
                   dem_properties=None, water_box=((0, 0, 0), (0.02, 0.03, 0.005)), end_time=end,
                   write_interval=0.01, delta_t=5e-4).write()


def fields_at(case, t):
    time_dir = case.root / f"{t:g}"
    return (np.asarray(FoamFile(time_dir / "alpha.water")["internalField"], dtype=float),
            np.asarray(FoamFile(time_dir / "U")["internalField"], dtype=float))


def test_killed_run_without_particles_resumes_like_the_unkilled_one(tmp_path, foam_env):
    """No DEM, so no coupling state to restore: the solver still writes
    uniform/ekijokaCoupling last at each write time (the time only), so that kill -9 of
    the run once a time is written, with a later time left half-written, resumes from the
    latest whole time instead of running again from 0, and ends where the run that was
    never killed ends: alpha and U to 1e-8 (restarted from fields of 12 digits; measured
    2026-12-24: 3.2e-10 and 2.4e-10)."""
    full = dam_break(tmp_path / "full")
    run_solver(full.root, foam_env)

    # set to go on past FLUID_END so the kill comes mid-run however fast the machine; the
    # times after 0.02 are removed as if the kill had come just after it (as above)
    case = dam_break(tmp_path / "killed", 10 * FLUID_END)
    run(["blockMesh"], case.root, foam_env)
    run(["setFields"], case.root, foam_env)
    script = ["sh", "-c", RUN_EKIJOKA.format(n=1)]
    proc = subprocess.Popen(script, cwd=case.root, env=foam_env, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 600
    while not (case.root / "0.02/uniform/ekijokaCoupling").is_file():
        assert proc.poll() is None, "the run ended before it could be killed"
        assert time.monotonic() < deadline, "t = 0.02 was never written"
        time.sleep(0.02)
    kill_all_in(case.root)
    proc.wait()
    for later in (t for t in case.root.iterdir() if is_time_after(t.name, 0.02)):
        shutil.rmtree(later)
    with FoamFile(case.root / "system/controlDict") as ctrl:
        ctrl["endTime"] = FLUID_END
    written = sorted(float(p.parent.parent.name) for p in case.root.glob("*/uniform/ekijokaCoupling"))
    assert written[-1] == pytest.approx(0.02)
    assert "particles" in FoamFile(case.root / "0.02/uniform/ekijokaCoupling")
    half = case.root / "0.0725"       # fields, no marker: as a kill during a write leaves it
    shutil.copytree(case.root / "0.02", half)
    (half / "uniform/ekijokaCoupling").unlink()

    again = run(script, case.root, foam_env)
    assert f"resuming interIbDemFoam from t = {written[-1]:g}" in again.stdout, again.stdout[-2000:]
    assert not half.exists()
    alpha_full, u_full = fields_at(full, FLUID_END)
    alpha_res, u_res = fields_at(case, FLUID_END)
    # the column has collapsed: along the floor the surge has reached the far wall
    assert alpha_full.reshape(30, 30)[0, -1] > 0.5 and u_full[:, 0].max() > 0.3
    da, du = relative(alpha_res, alpha_full), relative(u_res, u_full)
    print(f"killed at t = {written[-1]:g} and resumed: alpha {da:.2e}, U {du:.2e} (relative)")
    assert da < 1e-8 and du < 1e-8


def test_case_killed_before_its_first_whole_time_sets_its_fields_again(tmp_path, foam_env):
    """A case's Allrun run again after a kill before any time was written whole: 0/ is
    restored from 0.orig/ and setFields runs again (its log from the killed run would
    have made runApplication skip it, and the dam would have started as 0.orig has it:
    all water), so the run ends as the one never killed: alpha and U to 1e-12."""
    full = dam_break(tmp_path / "full")
    run_solver(full.root, foam_env)
    case = dam_break(tmp_path / "killed")
    shutil.copytree(case.root / "0", case.root / "0.orig")
    run(["blockMesh"], case.root, foam_env)
    # the first, killed run: setFields (with its log), the solver's log without End
    first = RUN_EKIJOKA.format(n=1).replace("&& runEkijoka", "&& runApplication setFields")
    run(["sh", "-c", first], case.root, foam_env)
    (case.root / "log.interIbDemFoam").write_text("Starting time loop\n\nTime = 0.0005\n")
    shutil.copytree(case.root / "0", case.root / "0.01")     # fields, no marker: cut short
    allrun = RUN_EKIJOKA.format(n=1).replace(   # damBreakWaterAir's Allrun, as it runs them
        "&& runEkijoka", "&& restoreZeroUnlessResuming && runApplication setFields && runEkijoka")
    again = run(["sh", "-c", allrun], case.root, foam_env)
    assert "no time to resume from: running interIbDemFoam again from the start" in again.stdout
    alpha_full, u_full = fields_at(full, FLUID_END)
    alpha_run, u_run = fields_at(case, FLUID_END)
    assert alpha_full.reshape(30, 30)[0, -1] > 0.5           # it collapsed
    assert relative(alpha_run, alpha_full) < 1e-12 and relative(u_run, u_full) < 1e-12
