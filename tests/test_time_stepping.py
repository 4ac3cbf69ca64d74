"""CFD and DEM clocks stay together: fixed steps, adjustable steps rounded down to whole
DEM steps, and coupling every few CFD steps."""
import re

import numpy as np
import pytest

import ekijoka
from ekijoka.cases import DECK_FOOTER, BoxCase, deck_header, run_solver

G = 9.81


def lift_case(root, **kw):
    """One particle pushed up by twice its weight: z - z0 = g t^2 / 2 exactly, so any
    mismatch between the CFD time and the DEM time shows in z."""
    deck = (deck_header((0, 0, 0), (0.1, 0.1, 0.3), dt=kw.pop("dem_dt", 1e-4)) +
            "create_atoms 1 single 0.05 0.05 0.02 units box\nset atom 1 diameter 0.01 density 2500\n"
            + DECK_FOOTER)
    props = kw.pop("props", 'deck "DEM/in.liggghts";\ncouplingInterval 1;\n')
    props += "prescribedLoad { weightFactor 2; }\n"
    args = dict(hi=(0.1, 0.1, 0.3), cells=(2, 2, 6), deck=deck, dem_properties=props, end_time=0.2)
    args.update(kw)
    return BoxCase(root, **args).write()


def check_lift(case):
    tr = ekijoka.read_particles(case.root / "postProcessing/particles.csv").trajectory(1)
    t = tr["time"][1:]
    assert t.size >= 2
    np.testing.assert_allclose(tr["z"][1:] - 0.02, 0.5 * G * t**2, rtol=1e-9)


def test_adjustable_step_is_rounded_down_to_whole_dem_steps(tmp_path, foam_env):
    # water at rest: the Courant limit never binds, so the step grows to maxDeltaT,
    # which is 12.3 DEM steps: it must be cut to 12
    case = lift_case(tmp_path / "adjust", adjust_time_step=True, delta_t=1e-3,
                     write_control="adjustableRunTime", write_interval=0.05,
                     extra_control="maxDeltaT 0.00123;")
    proc = run_solver(case.root, foam_env)
    steps = np.array([float(x) for x in re.findall(r"^ekijoka: deltaT = (\S+)", proc.stdout, re.M)])
    assert steps.size > 50
    n = steps / 1e-4
    np.testing.assert_allclose(n, np.round(n), atol=1e-9)
    assert steps.max() == pytest.approx(12e-4, rel=1e-12)
    check_lift(case)


def test_write_times_land_on_the_times_asked_for(tmp_path, foam_env):
    # a write interval of 500 DEM steps reached in steps of at most 12: 41 steps of 12 and
    # one of 8 land on it (rounding OpenFOAM's stretched step down gave 0.04999-like times)
    case = lift_case(tmp_path / "writes", adjust_time_step=True, delta_t=1e-3,
                     write_control="adjustableRunTime", write_interval=0.05,
                     extra_control="maxDeltaT 0.00123;")
    run_solver(case.root, foam_env)
    names = sorted((p.name for p in case.root.iterdir() if re.fullmatch(r"[0-9.e-]+", p.name)), key=float)
    assert names == ["0", "0.05", "0.1", "0.15", "0.2"]
    check_lift(case)


def test_coupling_every_three_cfd_steps(tmp_path, foam_env):
    props = 'deck "DEM/in.liggghts";\ncouplingInterval 3;\n'
    case = lift_case(tmp_path / "interval", props=props, delta_t=2e-3, write_interval=0.03,
                     end_time=0.18)
    proc = run_solver(case.root, foam_env)
    assert "every 3 CFD step(s)" in proc.stdout
    check_lift(case)


def drop_deck(n_side=3):
    """n_side^3 spheres dropped in a box with walls: they collide with the floor, the walls
    and each other."""
    deck = deck_header((0, 0, 0), (0.1, 0.1, 0.1), dt=1e-5)
    for wall in ("xplane 0.0", "xplane 0.1", "yplane 0.0", "yplane 0.1", "zplane 0.0"):
        name = wall.replace(" ", "").replace(".", "")
        deck += (f"fix {name} all wall/gran model hooke/stiffness tangential history "
                 f"primitive type 1 {wall} absolute_damping on\n")
    rng = np.random.default_rng(3)
    for i in range(n_side):
        for j in range(n_side):
            for k in range(n_side):
                x = (0.025 + 0.025 * i + rng.uniform(-0.002, 0.002), 0.025 + 0.025 * j, 0.02 + 0.025 * k)
                deck += "create_atoms 1 single %r %r %r units box\n" % x
    deck += "set group all diameter 0.012 density 2500\n"
    return deck + DECK_FOOTER


def test_two_ranks_give_the_same_trajectories_as_one(tmp_path, foam_env):
    results = {}
    for n in (1, 2):
        case = BoxCase(tmp_path / f"drop{n}", deck=drop_deck(), end_time=0.3, write_interval=0.05,
                       delta_t=1e-3, decomposition=(2, 1, 1),
                       dem_properties='deck "DEM/in.liggghts";\nprescribedLoad { weightFactor 0.2; }\n'
                       ).write()
        run_solver(case.root, foam_env, nprocs=n)
        results[n] = ekijoka.read_particles(case.root / "postProcessing/particles.csv")
    one, two = results[1], results[2]
    np.testing.assert_array_equal(one["time"], two["time"])
    np.testing.assert_array_equal(one["id"], two["id"])
    # the grains have fallen and hit things (a real trajectory, not a resting state) ...
    assert one.at(0.3)["z"].min() < 0.0061 and np.abs(one["vx"]).max() > 1e-4
    # ... and the two decompositions agree to round-off grown through the collisions
    for c in ("x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz"):
        np.testing.assert_allclose(two[c], one[c], rtol=0, atol=1e-10, err_msg=c)
