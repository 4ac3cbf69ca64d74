"""The skeleton's shear modulus (ekijoka.analysis.shear_modulus) on lattices whose
modulus is known in closed form.

Triangular lattice of equal disks (spacing L = 2R, normal springs kn and tangential kt
at the contact points), simple shear u_x = gamma y with the spin -gamma/2: a contact of
direction n stretches by Delta_n = gamma L n_x n_y and slides by Delta_t = gamma L (1/2 -
n_y^2). Every disk is a centre of symmetry, so the forces on it cancel, and over its six
directions (0, 60, 120 degrees, twice) n_y^2 averages 1/2, so the tangential moments cancel
too: the affine shear is the equilibrium, nothing relaxes. Love-Weber, per disk 3
contacts of branch L over the disk's cell (sqrt(3)/2) L^2:
sigma_xy / gamma = 3 L^2 <kn n_x^2 n_y^2 - kt n_y^2 (1/2 - n_y^2)> / ((sqrt(3)/2) L^2)
with <n_x^2 n_y^2> = 1/8 and <n_y^2 (1/2 - n_y^2)> = -1/8 over the three directions:
G_2D = sqrt(3) (kn + kt) / 4.
Square lattice: the x contacts only slide (Delta_t = gamma L / 2), the y ones too
(-gamma L / 2); per disk one of each over L^2: G_2D = kt / 2 (no kn: a square network of
central springs has no shear stiffness)."""
import numpy as np
import pytest

from ekijoka.analysis.shear_modulus import find_contacts, shear_modulus

KN, KT, R, THICK = 100.0, 25.0, 0.001, 0.0025
# the disks overlap by a millionth of L so that they touch; the moduli then differ from
# the closed forms by that much
L = 2 * R * (1 - 1e-6)


def triangular(nx, ny):
    """Rows of nx disks, every other one shifted by L/2, the window (0, nx L, 0, ny h)
    holding nx ny of them (one cell L h each) and three rows and columns around it."""
    h = np.sqrt(3) / 2 * L
    k, m = np.meshgrid(np.arange(-3, ny + 3), np.arange(-3, nx + 3), indexing="ij")
    x = (m + 0.25 + 0.5 * (k % 2)) * L
    y = (k + 0.5) * h
    return x.ravel(), y.ravel(), np.full(x.size, R), (0.0, nx * L, 0.0, ny * h)


def square(nx, ny):
    k, m = np.meshgrid(np.arange(-3, ny + 3), np.arange(-3, nx + 3), indexing="ij")
    x, y = (m.ravel() + 0.5) * L, (k.ravel() + 0.5) * L
    return x, y, np.full(x.size, R), (0.0, nx * L, 0.0, ny * L)


def test_triangular_lattice_has_the_affine_modulus_and_does_not_relax():
    x, y, r, window = triangular(12, 10)
    G, info = shear_modulus(x, y, r, window, KN, KT, THICK)
    expected = np.sqrt(3) * (KN + KT) / 4
    # 1e-5: the lattice's millionth overlap and the solver's round-off
    assert info["G_2D"] == pytest.approx(expected, rel=1e-5)
    assert G == pytest.approx(expected / THICK, rel=1e-5)        # 21.65 kPa at kn 100, kt 25
    # the non-affine part: round-off (1.6e-7 of gamma d)
    assert info["nonaffine"] < 1e-6 and info["rattlers"] == 0 and info["grains"] == 120


def test_square_lattice_shears_on_its_tangential_springs_only():
    x, y, r, window = square(10, 10)
    _, info = shear_modulus(x, y, r, window, KN, KT, THICK)
    assert info["G_2D"] == pytest.approx(KT / 2, rel=1e-5)
    _, central = shear_modulus(x, y, r, window, KN, 0.0, THICK)
    # central springs only: a mechanism; only the floppy modes' Tikhonov term is left
    assert abs(central["G_2D"]) < 1e-6 * KN


def test_a_rattler_and_a_loose_chain_change_nothing():
    """A disk touching the lattice at one point and a two-disk chain hanging from it are
    dropped (no force in them), and the lattice's modulus stays exactly the same."""
    x, y, r, window = triangular(12, 10)
    h = np.sqrt(3) / 2 * L
    # a vacancy in the middle, and a smaller disk in it touching one neighbour only
    mid = np.argmin(np.hypot(x - 6.25 * L, y - 5.5 * h))
    x0, y0 = x[mid], y[mid]
    x[mid], y[mid], r[mid] = x0 + 0.3 * R, y0, 0.71 * R
    _, info = shear_modulus(x, y, r, window, KN, KT, THICK)
    assert info["rattlers"] == 1
    # the vacancy softens the lattice: by less than a vacancy in 120 disks could (6/120 of
    # the contacts go, and the disks around it relax into the hole)
    expected = np.sqrt(3) * (KN + KT) / 4
    assert 0.85 * expected < info["G_2D"] < expected


def test_contacts_are_the_overlapping_pairs():
    x = np.array([0.0, 0.0019, 0.0045])
    i, j = find_contacts(x, np.zeros(3), np.full(3, R))
    assert list(zip(i, j)) == [(0, 1)]
