"""Oblique flow: CUL in directional sweeps does not grow (2-D and 3-D diagonal advection at
Courant 0.5 per direction); the unsplit face-by-face sum does, so the test can tell."""
import numpy as np

from advectioncase import periodic_case, run_case

# A step-to-step growth of the L2 norm larger than this is not round-off: the norm is
# O(0.1-1) and each step adds a few 1e-17 of rounding per cell.
L2_ROUNDOFF = 1e-13


def assert_no_growth(norms, what):
    l2 = norms["L2"]
    growth = np.max(np.diff(l2) / l2[:-1])
    assert growth <= L2_ROUNDOFF, f"{what}: L2 grew by {growth:.3g} in one step"


def test_diagonal_2d_smooth_mode_2000_steps(tmp_path, foam_env):
    n = 16
    case = periodic_case(tmp_path / "case", (n, n), (0.5, 0.5), steps=2000)
    x, y, _ = case.centres()
    # cos*cos through cell 0: max|T0| = 1 is sampled, and each of its four Fourier modes has
    # amplitude 1/4 and |G| <= 1, so max|T| <= 1 at every step for a stable scheme
    T0 = np.cos(2 * np.pi * (x - x[0])) * np.cos(2 * np.pi * (y - y[0]))
    norms = run_case(case, T0, foam_env).norms()
    assert len(norms["L2"]) == 2001
    max_abs = np.maximum(np.abs(norms["min"]), np.abs(norms["max"]))
    assert max_abs.max() <= 1 + 1e-12, f"max|T| reached {max_abs.max()!r}"  # round-off of O(1) values
    assert_no_growth(norms, "smooth mode")


def test_diagonal_2d_random_field_2000_steps(tmp_path, foam_env):
    n = 16
    case = periodic_case(tmp_path / "case", (n, n), (0.5, 0.5), steps=2000)
    # random data holds every mode, the grid-scale ones where face-by-face QUICKEST grows
    T0 = np.random.default_rng(3).random(n * n) - 0.5
    norms = run_case(case, T0, foam_env).norms()
    assert_no_growth(norms, "random field")
    # the sweeps take the dilatation term at T^n, so the integral is kept to round-off
    # (sum of 256 O(1) values times cell volume 1/256)
    assert abs(norms["integral"][-1] - norms["integral"][0]) <= 1e-13


def test_diagonal_3d_random_field(tmp_path, foam_env):
    n = 8
    case = periodic_case(tmp_path / "case", (n, n, n), (0.5, 0.5, 0.5), steps=500)
    T0 = np.random.default_rng(5).random(n ** 3) - 0.5
    norms = run_case(case, T0, foam_env).norms()
    assert_no_growth(norms, "3-D random field")


def test_unsplit_face_by_face_grows(tmp_path, foam_env):
    """Without the sweeps the same 2-D problem blows up (von Neumann: up to 1.28 per step)."""
    n = 16
    case = periodic_case(tmp_path / "case", (n, n), (0.5, 0.5), steps=100, splitting=False)
    T0 = np.random.default_rng(3).random(n * n) - 0.5
    norms = run_case(case, T0, foam_env).norms()
    # 1.28^100 ~ 5e10 for the worst mode; a factor 1e3 is far beyond any stable scheme
    assert norms["L2"][-1] > 1e3 * norms["L2"][0]
