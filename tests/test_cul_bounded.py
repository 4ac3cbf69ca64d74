"""CULbounded (ULTIMATE limiter) keeps a step profile within [0, 1]; plain CUL does not."""
import numpy as np
import pytest

from advectioncase import periodic_case, run_case

# values are 0 and 1; the limited update only rounds (observed within 1e-14)
BOUND_TOL = 1e-12


def extremes(norms):
    return norms["min"].min(), norms["max"].max()


@pytest.mark.parametrize("courant", [0.3, 0.7, 1.0, -0.45])
def test_1d_step_stays_in_unit_interval(tmp_path, foam_env, courant):
    case = periodic_case(tmp_path / "case", (60,), (courant,), steps=200, scheme="Gauss CULbounded")
    x, _, _ = case.centres()
    lo, hi = extremes(run_case(case, ((x > 0.2) & (x < 0.5)).astype(float), foam_env).norms())
    assert lo >= -BOUND_TOL and hi <= 1 + BOUND_TOL, f"range [{lo!r}, {hi!r}]"


def test_unbounded_cul_overshoots_the_same_step(tmp_path, foam_env):
    """The limiter is doing the work: plain CUL over- and undershoots by ~0.1 here."""
    case = periodic_case(tmp_path / "case", (60,), (0.3,), steps=200)
    x, _, _ = case.centres()
    lo, hi = extremes(run_case(case, ((x > 0.2) & (x < 0.5)).astype(float), foam_env).norms())
    assert lo < -0.01 and hi > 1.01


def test_2d_diagonal_square_stays_in_unit_interval(tmp_path, foam_env):
    case = periodic_case(tmp_path / "case", (32, 32), (0.5, 0.5), steps=128, scheme="Gauss CULbounded")
    x, y, _ = case.centres()
    T0 = ((np.abs(x - 0.5) < 0.2) & (np.abs(y - 0.5) < 0.2)).astype(float)
    norms = run_case(case, T0, foam_env).norms()
    lo, hi = extremes(norms)
    assert lo >= -BOUND_TOL and hi <= 1 + BOUND_TOL, f"range [{lo!r}, {hi!r}]"
    # limiting keeps the flux form: the volume of the square is kept (0.16 = 0.4 x 0.4)
    assert abs(norms["integral"][-1] - norms["integral"][0]) <= 1e-13
