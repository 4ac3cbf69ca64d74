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
import subprocess
from pathlib import Path

import numpy as np
import pytest

from ekijoka.analysis.liquefaction import bed_surface
from ekijoka.analysis.shear_modulus import find_contacts, shear_modulus
from ekijoka.cases import clone_case
from ekijoka.readers.dump import read_dump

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


def test_a_chain_of_rattlers_is_dropped_link_by_link():
    """Two neighbouring disks of the lattice taken out and two small ones (0.6 R) put in
    their hole, a chain: the first touches the lattice and the second, the second only the
    first. The second has one contact and goes; then the first has one and goes too."""
    x, y, r, window = triangular(12, 10)
    h = np.sqrt(3) / 2 * L
    a = np.argmin(np.hypot(x - 6.25 * L, y - 5.5 * h))
    b = np.argmin(np.hypot(x - 7.25 * L, y - 5.5 * h))
    x0, y0 = x[a], y[a]
    # the first 0.59 R from the left neighbour's reach, the second just touching it
    x[a], y[a], r[a] = x0 - 0.41 * R, y0, 0.6 * R
    x[b], y[b], r[b] = x0 + 0.78 * R, y0, 0.6 * R
    _, info = shear_modulus(x, y, r, window, KN, KT, THICK)
    assert info["rattlers"] == 2
    # two vacancies in 120 disks soften the lattice a little: 10 of its 360 contacts go,
    # and the disks around the hole relax into it (0.92 of the lattice's G)
    expected = np.sqrt(3) * (KN + KT) / 4
    assert 0.85 * expected < info["G_2D"] < expected


def test_contacts_are_the_overlapping_pairs():
    x = np.array([0.0, 0.0019, 0.0045])
    i, j = find_contacts(x, np.zeros(3), np.full(3, R))
    assert list(zip(i, j)) == [(0, 1)]


def run_liggghts(env, cwd, deck, **var):
    args = ["liggghts", "-in", deck, "-log", f"{deck}.log"]
    for k, v in var.items():
        args += ["-var", k, str(v)]
    proc = subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, (proc.stdout + proc.stderr)[-3000:]
    return (Path(cwd) / f"{deck}.log").read_text()


def test_liggghts_simple_shear_of_a_deposited_bed_gives_the_same_modulus(tmp_path, foam_env):
    """A bed of 240 grains in a 40 mm container, deposited by the scene's own deck (as
    the loose bed, deposition friction 0.8), sheared by LIGGGHTS alone
    (DEM/in.shear: the window's outside carried through gamma = 1e-4, the inside relaxed
    by damped dynamics, G from LIGGGHTS's own pair stress) and by the stiffness matrix on
    the relaxed bed (DEM/shear.dump, 10 digits): the same window, the same G.
    Measured (2026-12-24): LIGGGHTS 6,561 Pa, the matrix 6,632 (+1.1 %; 83 grains in
    the window, no rattlers). The tolerance, 10 %: what the matrix leaves out (the
    preload's terms, contacts that slide, LIGGGHTS's half-branch stresses on the window's
    edge) is a few per cent on the scene's full beds (docs/validation.md)."""
    case = clone_case("liquefaction", tmp_path / "scene")
    dem = case / "DEM"
    subprocess.run(["ekijoka", "grains", str(dem / "grains.in"), "--number", "240", "--width", "0.04",
                    "--diameter", "0.0018", "0.0022"], env=foam_env, check=True, capture_output=True)
    run_liggghts(foam_env, case, "DEM/in.deposit", friction=0.8, width=0.04, height=0.032)
    frame = read_dump(dem / "bed.dump")[-1]
    surface = bed_surface(frame, 0.04)
    window = (0.01, 0.03, 0.1 * surface, 0.75 * surface)
    log = run_liggghts(foam_env, case, "DEM/in.shear", width=0.04, x0=window[0], x1=window[1],
                       y0=window[2], y1=window[3], gamma=1e-4)
    value = {w[1]: float(w[2]) for w in (l.split() for l in log.splitlines()) if w[:1] == ["shear:"]}
    area = (window[1] - window[0]) * (window[3] - window[2])
    G_liggghts = (value["after"] - value["before"]) / (value["gamma"] * area * THICK)
    relaxed = read_dump(dem / "shear.dump")[-1]
    G, info = shear_modulus(relaxed["x"], relaxed["y"], relaxed["radius"], window, KN, KT, THICK)
    print(f"G: LIGGGHTS {G_liggghts:.0f} Pa, matrix {G:.0f} Pa, {info}")
    assert G_liggghts > 1000      # a rigid deposit: the order of the scene's (5.6 kPa)
    assert G == pytest.approx(G_liggghts, rel=0.10)


def test_the_summary_reads_before_lowest_and_ends():
    """ekijoka liquefaction's stiffness line on a made-up series: G 5 kPa at rest, 100 Pa
    at 0.6 s, 3 kPa at the shaking's end (1.2 s), 4 kPa at the run's end."""
    from types import SimpleNamespace

    from ekijoka.cases.liquefaction import Shaking
    from ekijoka.commands.liquefaction import stiffness_line

    t = np.round(np.arange(0, 1.41, 0.02), 2)
    G = np.interp(t, [0, 0.2, 0.6, 1.2, 1.4], [5e3, 5e3, 100.0, 3e3, 4e3])
    rho = np.full(t.size, 1700.0)
    st = {"t": t, "G": G, "V_s": np.sqrt(G / rho), "rho_sat": rho, "first_mode": 11.0, "biot_frequency": 580.0}
    shaking = Shaking(2.5, 10.0, 10.0, 1.0, 0.2, (1.0, 0.0, 0.0))
    line = stiffness_line(SimpleNamespace(name="loose", stiffness=st, shaking=shaking))
    print(line)
    assert f"before the shaking {np.sqrt(5e3 / 1700):.2f} m/s (G 5.00 kPa, 0.20 s)" in line
    assert "lowest while shaken 0.24 m/s (G 0.10 kPa, 0.60 s)" in line
    assert f"at its end {np.sqrt(3e3 / 1700):.2f} m/s (G 3.00 kPa, 1.20 s)" in line
    assert "(G 4.00 kPa, 1.40 s), 0.89 of before" in line
    # a run stopped before the shaking says so, not a "lowest while shaken"
    early = {k: (v[:5] if np.ndim(v) else v) for k, v in st.items()}
    line = stiffness_line(SimpleNamespace(name="dense", stiffness=early, shaking=shaking))
    assert "the run stops at 0.08 s, before the shaking" in line and "lowest" not in line
