"""CUL in flux form is the cubic-Lagrange semi-Lagrangian step: one explicit step on a
uniform periodic 1-D mesh with constant velocity equals an independent implementation."""
import numpy as np
import pytest

from advectioncase import lagrange_departure_update, periodic_case, run_case

COURANT = [round(0.1 * k, 1) for k in range(1, 11)]


@pytest.mark.parametrize("sign", [1, -1], ids=["u>0", "u<0"])
@pytest.mark.parametrize("courant", COURANT)
def test_one_step_equals_semi_lagrangian_cubic(tmp_path, foam_env, courant, sign):
    n = 20
    # random data excites every mode, so agreement is not luck of a smooth profile
    T0 = np.random.default_rng(7).random(n)
    case = run_case(periodic_case(tmp_path / "case", (n,), (sign * courant,), steps=1), T0, foam_env)
    expected = lagrange_departure_update(T0, sign * courant)
    # values are O(1); the two evaluations differ only by round-off (observed <= 3e-15),
    # 1e-12 is the acceptance bound
    np.testing.assert_allclose(case.result(), expected, rtol=0, atol=1e-12)
