"""PIMPLE pressureGuess extrapolate (adapter/solvers/include/pressureGuess.H): the first pressure
corrector of a step starts from p_rgh extrapolated in time. The pressure iterations fall,
and where a corrector stops at a relative tolerance its answer moves toward the exact
one. (Its restart is in test_restart: its tanks use it; a bad value in test_bad_input.)"""
import re

import numpy as np

import ekijoka
from ekijoka.cases import DECK_FOOTER, BoxCase, deck_header, run_solver

W = 0.2
STEPS = 60


def sinking_grains(root, guess, solver="solver GAMG; smoother DIC; tolerance 1e-7; relTol 0.05;",
                   single_phase=False):
    """A block of 3 x 3 disks (d/h 4, 1.5 times water's density) sinking from rest through
    water under air in a closed 2D box, as particleBlock's does; the pressure solved as
    particleBlock's (GAMG, the first corrector to relTol 0.05, the final one to 1e-7).
    single_phase: the box full of water, pimpleIbDemFoam (kinematic p)."""
    deck = deck_header((0, 0, 0), (W, W, 0.01), gravity=(0, -1, 0), periodic="f f p")
    for x in (0.06, 0.1, 0.14):
        for y in (0.1, 0.13, 0.16):
            deck += f"create_atoms 1 single {x} {y} 0.005 units box\n"
    deck += "set group all diameter 0.02 density 1500\n" + DECK_FOOTER
    props = 'deck "DEM/in.liggghts";\nimmersedBoundary { virtualMass 1.5; referenceDensity 1000; }\n'
    return BoxCase(root, hi=(W, W, 0.01), cells=(40, 40, 1), g=(0.0, -9.81, 0.0), empty_z=True,
                   sigma=0.0, water_box=None if single_phase else ((-1, -1, -1), (1, 0.18, 1)), deck=deck,
                   dem_properties=props, end_time=STEPS * 1e-3, write_interval=STEPS * 1e-3, delta_t=1e-3,
                   pressure_solver=solver, pimple_controls=f"pressureGuess {guess};",
                   single_phase=single_phase).write()


def iterations(log):
    """The pressure (p_rgh or p) iterations of each corrector, in order."""
    return [int(n) for n in re.findall(r"Solving for p(?:_rgh)?,.*No Iterations (\d+)", log)]


def velocities(case, env):
    """The pressure iterations of each corrector, and the particles' velocities at the end."""
    proc = run_solver(case.root, env, solver="pimpleIbDemFoam" if case.single_phase else "interIbDemFoam")
    h = ekijoka.read_particles(case.root / "postProcessing/particles.csv")
    rows = h.at(h.times[-1])
    order = np.argsort(rows["id"])
    return iterations(proc.stdout), np.column_stack([rows[k][order] for k in ("vx", "vy")])


def test_extrapolated_guess_saves_iterations_and_keeps_the_answer(tmp_path, foam_env):
    """Half the pressure iterations, and a closer answer: with relTol 0.05 the first
    corrector's answer depends on where it starts, and the particles' velocities after 60
    steps are off those of a pressure solved exactly (PCG to 1e-12 in both correctors) by
    3.1e-3 from the last pressure, by 1.3e-4 from the extrapolated one (measured
    2026-12-24; iterations over steps 11-60: 282 and 148)."""
    n_prev, v_prev = velocities(sinking_grains(tmp_path / "previous", "previous"), foam_env)
    n_extr, v_extr = velocities(sinking_grains(tmp_path / "extrapolate", "extrapolate"), foam_env)
    _, v_ref = velocities(sinking_grains(tmp_path / "exact", "previous",
                                         "solver PCG; preconditioner DIC; tolerance 1e-12; relTol 0;"),
                          foam_env)
    assert len(n_prev) == len(n_extr) == 2 * STEPS
    # the first 10 steps start the motion (no smooth history to extrapolate)
    saved = 1 - sum(n_extr[20:]) / sum(n_prev[20:])
    err = {k: float(np.max(np.abs(v - v_ref)) / np.max(np.abs(v_ref)))
           for k, v in (("previous", v_prev), ("extrapolate", v_extr))}
    print(f"p_rgh iterations over steps 11-{STEPS}: {sum(n_prev[20:])} previous, {sum(n_extr[20:])} "
          f"extrapolate ({saved:.0%} fewer); sinking at {-v_ref[:, 1].mean() * 1e3:.1f} mm/s; "
          f"velocities off the exact pressure's by {err['previous']:.1e} (previous), "
          f"{err['extrapolate']:.1e} (extrapolate)")
    assert -v_ref[:, 1].mean() > 0.05       # the grains do sink: there is a flow to follow
    assert saved > 0.3
    assert err["extrapolate"] < 0.2 * err["previous"]
