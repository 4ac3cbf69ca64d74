"""The block measures of `ekijoka block` (particleBlock) on clouds whose shape is known."""
import numpy as np
import pytest

from ekijoka.analysis.block import shape

D = 0.04


def square_lattice(n=15, a=0.06):
    i, j = np.meshgrid(np.arange(n), np.arange(n))
    return i.ravel() * a, j.ravel() * a


def test_square_block_has_aspect_one():
    x, y = square_lattice()
    moments, principal, box = shape(x, y, D)
    assert moments == pytest.approx(1, abs=1e-12)
    assert principal == pytest.approx(1, abs=1e-12)
    assert box == pytest.approx(1, abs=1e-12)


def test_stretched_block_has_its_stretch():
    """Stretched 2x sideways: the moments give exactly 2 (they scale with the positions);
    the box adds one diameter to each side, so (2L + d)/(L + d)."""
    x, y = square_lattice()
    moments, principal, box = shape(2 * x, y, D)
    assert moments == pytest.approx(2, rel=1e-12)
    assert principal == pytest.approx(2, rel=1e-12)
    L = np.ptp(y)
    assert box == pytest.approx((2 * L + D) / (L + D), rel=1e-12)
    # taller than wide reads below 1
    assert shape(x, 2 * y, D)[0] == pytest.approx(0.5, rel=1e-12)


def test_tilted_ellipse_principal_ratio_ignores_orientation():
    """A uniformly filled ellipse with axes 2:1 turned by 45 degrees: the principal ratio
    is 2 (to sampling noise), while sqrt(Cxx/Cyy) sees no width/height difference."""
    rng = np.random.default_rng(1)
    pts = rng.uniform(-1, 1, (20000, 2))
    pts = pts[(pts ** 2).sum(axis=1) < 1] * [2.0, 1.0]
    c, s = np.cos(np.pi / 4), np.sin(np.pi / 4)
    x, y = c * pts[:, 0] - s * pts[:, 1], s * pts[:, 0] + c * pts[:, 1]
    moments, principal, _ = shape(x, y, D)
    assert principal == pytest.approx(2, rel=0.02)
    assert moments == pytest.approx(1, rel=0.02)
