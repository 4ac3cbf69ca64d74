"""Third order: a smooth 1-D profile carried once round the periodic box at a fixed Courant
number on four uniform meshes."""
import numpy as np
import pytest

from advectioncase import periodic_case, run_case


@pytest.mark.parametrize("courant", [0.25, 0.8])
def test_observed_order_at_fixed_courant(tmp_path, foam_env, courant):
    errors = []
    for n in (16, 32, 64, 128):
        steps = round(n / courant)  # one period: n cells at courant cells per step
        case = periodic_case(tmp_path / f"n{n}", (n,), (courant,), steps=steps)
        x, _, _ = case.centres()
        T0 = np.sin(2 * np.pi * x)
        run_case(case, T0, foam_env)
        errors.append(np.sqrt(np.mean((case.result() - T0) ** 2)))  # exact: T0 again
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    # the scheme is third order (8x per halving, observed 2.97-3.00); the issue asks >= 2.7
    assert np.all(orders >= 2.7), f"errors {errors}, observed orders {orders}"
