"""The small-strain shear modulus G of a bed's grain skeleton and its shear-wave speed
V_s = sqrt(G / rho_sat), from one frame of positions and radii (`ekijoka liquefaction`).

Method: the linear stiffness of the contact network under a small simple shear.

- Contacts: every pair of grains that overlaps (a linear spring carries force exactly
  while they do). The stiffness of a hooke/stiffness contact does not depend on its
  overlap, only on which pairs touch. The dump's 6 digits of older runs (1e-6 m across
  the 0.2 m box, against overlaps of 1-14 um at rest, under 1 um liquefied) find
  LIGGGHTS's own count (c_contacts) for 99 % of the core's grains at rest, 91 %
  liquefied, where they blur G by about 100 Pa (docs/validation.md); the shaking deck
  now dumps 10 digits.
- Stiffness: each contact is a normal spring kn and a tangential spring kt at its contact
  point (the deck's DEM/contacts.in), 3 degrees of freedom per disk (x, y and the
  rotation, scaled by the mean radius so all are lengths), and the preload's geometric
  term: a normal force F = kn x overlap turns with its contact, a stiffness -F/L across
  it (L the centres' distance). Small against kn and kt (F/L about 0.2 N/m) but not for
  the soft non-affine modes: on the loose bed it lowers G by 3 % and brings it to
  LIGGGHTS's own shear (tests/test_shear_modulus.py, docs/validation.md). Left out: the
  tangential preload (the springs' history is not dumped) and the stress of the preload
  along the moved branches (relative size overlap / diameter, 0.2 %). A frame in motion
  (a shaken bed) is no equilibrium of its preload, which then makes floppy modes unstable:
  where K is not positive definite (no Cholesky factor) the springs alone are used and
  the frame says so. All contacts are taken to stick: a small-strain modulus is the
  elastic one, before any contact slides.
- Shear: the affine simple shear u_x = gamma y (with the continuum's spin, -gamma/2, for
  the rotations) of a window of the bed's core: the grains outside it follow it exactly,
  the grains inside relax (the non-affine part w: K_ff w = -f_affine). A vertically
  travelling shear wave of a horizontally shaken bed strains it this way, so G is the
  modulus C_xyxy that sets its speed.
- Singular K: a grain with fewer than 2 contacts in the network (a rattler) can not hold
  itself; such grains are dropped, repeatedly, with their contacts (they carry no force).
  What floppy modes remain move no contact, so the affine force has no part along them:
  a Tikhonov term of 1e-9 kn (K_ff + eps I) picks their zero amplitude and changes the
  soft but rigid modes by a billionth.
- Stress: the Love-Weber sum over the window's grains of (contact point - centre) x the
  contact force, over the window's area (Christoffersen, Mehrabadi & Nemat-Nasser 1981,
  J. Appl. Mech. 48:339); its symmetric xy part over gamma is the 2D modulus [N/m]. The
  quasi-2D layer is one sphere thick in a periodic box of thickness t (the dump's z
  extent, 2.5 mm), so G [Pa] = G_2D / t, the convention of LIGGGHTS's stresses in the
  rest of the command.
- Density: the pore water moves with the grains in a shear wave below Biot's
  characteristic frequency f_c = n mu / (2 pi rho_w k) (Biot 1956, J. Acoust. Soc. Am.
  28:168; n the porosity, k the permeability): with the scene's mu 0.15 Pa s and k
  2-4e-8 m^2 it is 500-750 Hz, and the bed's first shear mode, V_s / (4 H) with H about
  40 mm, is 11-17 Hz. So the wave carries the saturated bed's bulk density, rho_sat =
  rho_w + (rho_s - rho_w) phi, phi the spheres' volume in the window's slab A t.

Check: a triangular lattice of equal disks relaxes by nothing (every disk a centre of
symmetry; with the spin the contacts' moments cancel), and its modulus is
G_2D = sqrt(3) (kn + kt) / 4 (tests/test_shear_modulus.py derives it)."""
import numpy as np

from .._errors import EkijokaError

TIKHONOV = 1e-9       # of kn: the floppy modes' zero amplitude, nothing else


def find_contacts(x, y, r):
    """Pairs (i, j), i < j, of disks that overlap."""
    gap = np.hypot(x[:, None] - x[None, :], y[:, None] - y[None, :]) - (r[:, None] + r[None, :])
    i, j = np.nonzero(np.triu(gap < 0, 1))
    return i, j


def shear_modulus(x, y, r, window, kn, kt, thickness):
    """G [Pa] of the grains with centres in window (x0, x1, y0, y1) under simple shear,
    those outside following it; also the details (G_2D, grains, contacts, rattlers, the
    non-affine part, whether the preload's term was kept)."""
    x0, x1, y0, y1 = window
    inside = (x > x0) & (x < x1) & (y > y0) & (y < y1)
    if inside.sum() < 10:
        raise EkijokaError(f"shear window {window}: {inside.sum()} grains; fix: a larger window")
    # the window's grains and whatever can touch them
    reach = 2.2 * r.max()
    near = (x > x0 - reach) & (x < x1 + reach) & (y > y0 - reach) & (y < y1 + reach)
    xs, ys, rs, ins = x[near], y[near], r[near], inside[near]
    i, j = find_contacts(xs, ys, rs)
    both_outside = ~ins[i] & ~ins[j]
    i, j = i[~both_outside], j[~both_outside]
    free, rattlers = remove_rattlers(ins, i, j)
    # a dropped rattler's contacts go with it (it would otherwise be held like the outside)
    live = (free[i] | free[j]) & (free | ~ins)[i] & (free | ~ins)[j]
    i, j = i[live], j[live]
    G2, w, preload = _relaxed_shear(xs, ys, rs, free, i, j, kn, kt, area=(x1 - x0) * (y1 - y0))
    return G2 / thickness, {"G_2D": G2, "grains": int(ins.sum()), "rattlers": rattlers,
                            "contacts": len(i), "nonaffine": w, "preload": preload}


def remove_rattlers(inside, i, j):
    """The window's grains that hold in the network: rattlers (fewer than 2 contacts with
    grains outside or held) dropped until none is left, since dropping one can leave a
    neighbour short. Returns (held, the number dropped)."""
    held = inside.copy()
    while True:
        anchored = held | ~inside            # outside grains are held by the shear itself
        ok = anchored[i] & anchored[j]
        count = np.bincount(i[ok], minlength=len(held)) + np.bincount(j[ok], minlength=len(held))
        short = held & (count < 2)
        if not short.any():
            return held, int((inside & ~held).sum())
        held &= ~short


def _contact_matrices(xs, ys, rs, i, j, scale):
    """Per contact its unit normal n (i to j), tangent t, and the rows B_n, B_t, B_c (6
    each: u_i, v_i, phi_i, u_j, v_j, phi_j; phi = rotation x scale) with Delta_n = B_n q,
    Delta_t = B_t q the relative displacement of the contact points of j to i, and B_c q
    that of the centres across n (which turns n); and L."""
    dx, dy = xs[j] - xs[i], ys[j] - ys[i]
    L = np.hypot(dx, dy)
    n = np.column_stack([dx / L, dy / L])
    t = np.column_stack([-n[:, 1], n[:, 0]])
    z = np.zeros(len(i))
    Bn = np.column_stack([-n[:, 0], -n[:, 1], z, n[:, 0], n[:, 1], z])
    # the rotations move the contact points R_i theta_i t (of i) and -R_j theta_j t (of j)
    Bt = np.column_stack([-t[:, 0], -t[:, 1], -rs[i] / scale, t[:, 0], t[:, 1], -rs[j] / scale])
    Bc = np.column_stack([-t[:, 0], -t[:, 1], z, t[:, 0], t[:, 1], z])
    return n, t, Bn, Bt, Bc, L


def _assemble(Kc, dof, where, q):
    """K_ff and the affine force K q on the free degrees of freedom from the contacts'
    6 x 6 blocks Kc (where: a degree of freedom's row among the free ones, else -1)."""
    nf = int((where >= 0).sum())
    K, f = np.zeros((nf, nf)), np.zeros(nf)
    loc = where[dof]
    fc = np.einsum("cab,cb->ca", Kc, q[dof])
    for a in range(6):
        ok = loc[:, a] >= 0
        np.add.at(f, loc[ok, a], fc[ok, a])
        for b in range(6):
            both = ok & (loc[:, b] >= 0)
            np.add.at(K, (loc[both, a], loc[both, b]), Kc[both, a, b])
    return K, f


def _relaxed_shear(xs, ys, rs, free, i, j, kn, kt, area, gamma=1e-4):
    """Impose the affine shear, relax the free grains, return (G_2D [N/m], the non-affine
    displacement's rms over the affine's across one diameter, whether the preload's term
    was kept)."""
    scale = rs.mean()
    n, t, Bn, Bt, Bc, L = _contact_matrices(xs, ys, rs, i, j, scale)
    # the preload's turning: -F/L across the contact (a compressed pair turned sideways
    # pushes its grains further aside)
    kg = -kn * np.clip(rs[i] + rs[j] - L, 0, None) / L
    dof = np.column_stack([3 * i, 3 * i + 1, 3 * i + 2, 3 * j, 3 * j + 1, 3 * j + 2])
    q = np.column_stack([gamma * ys, np.zeros_like(ys), np.full_like(ys, -gamma / 2 * scale)]).ravel()
    fdof = np.flatnonzero(np.repeat(free, 3))
    where = np.full(3 * len(xs), -1)
    where[fdof] = np.arange(len(fdof))
    # the sum over the contacts of kn Bn^T Bn + kt Bt^T Bt (+ kg Bc^T Bc)
    springs = kn * Bn[:, :, None] * Bn[:, None, :] + kt * Bt[:, :, None] * Bt[:, None, :]
    turning = kg[:, None, None] * Bc[:, :, None] * Bc[:, None, :]
    regular = TIKHONOV * kn * np.eye(len(fdof))
    K, f = _assemble(springs + turning, dof, where, q)
    try:
        # a frame in motion (a shaken, liquefied bed) is no equilibrium of its preload:
        # the turning then makes its floppy modes unstable (K indefinite), and the
        # springs alone give its modulus
        np.linalg.cholesky(K + regular)
        preload = True
    except np.linalg.LinAlgError:
        K, f = _assemble(springs, dof, where, q)
        kg, preload = 0 * kg, False
    w = np.linalg.solve(K + regular, -f) if len(fdof) else f
    q[fdof] += w
    dn, dt, dc = (np.einsum("ca,ca->c", B, q[dof]) for B in (Bn, Bt, Bc))
    F = kn * dn[:, None] * n + (kt * dt + kg * dc)[:, None] * t     # force on i, minus that on j
    # Love-Weber over the free grains: (contact point - centre) x force on the grain;
    # i's point is +R_i n with force +F, j's -R_j n with force -F: both R n x F
    arm = rs[i] * free[i] + rs[j] * free[j]
    sxy = (arm * n[:, 0] * F[:, 1]).sum() / area
    syx = (arm * n[:, 1] * F[:, 0]).sum() / area
    nonaffine = np.sqrt(np.mean(w**2)) / (gamma * 2 * scale) if len(w) else 0.0
    return (sxy + syx) / 2 / gamma, float(nonaffine), preload


def saturated_density(r, rho_s, window, thickness, rho_w):
    """rho_sat of the window's slab (area x thickness) and the spheres' volume fraction
    phi in it: r, rho_s the radii and densities of the grains with centres in it."""
    x0, x1, y0, y1 = window
    phi = (4 / 3 * np.pi * r**3).sum() / ((x1 - x0) * (y1 - y0) * thickness)
    return rho_w + ((rho_s - rho_w) * 4 / 3 * np.pi * r**3).sum() / ((x1 - x0) * (y1 - y0) * thickness), phi


def contact_springs(contacts_in):
    """(kn, kt) [N/m] of a deck's `fix ... property/global kn|kt peratomtypepair 1 K`
    lines (DEM/contacts.in: one grain type)."""
    from pathlib import Path

    springs = {}
    for line in Path(contacts_in).read_text().splitlines():
        w = line.split("#")[0].split()
        # fix ID GROUP property/global NAME peratomtypepair 1 VALUE
        if len(w) == 8 and w[3] == "property/global" and w[4] in ("kn", "kt") and w[5] == "peratomtypepair":
            springs[w[4]] = float(w[7])
    if set(springs) != {"kn", "kt"}:
        raise EkijokaError(f"{contacts_in}: no 'fix ... property/global kn|kt peratomtypepair 1 K' "
                           "lines (one grain type); fix: the deck's contacts")
    return springs["kn"], springs["kt"]


def bed_stiffness(frames, times, window, kn, kt, rho_by_id, rho_w):
    """Per frame of a bed: G [Pa], V_s [m/s], rho_sat and the details, in a dict of arrays
    (t, G, V_s, rho_sat, phi, the share of the window's grains dropped as rattlers, the
    non-affine displacement's rms over the affine's across a diameter, whether the
    preload's term was kept)."""
    x0, x1, y0, y1 = window
    rows = []
    for t, f in zip(times, frames):
        x, y, r = f["x"], f["y"], f["radius"]
        thickness = f.hi[2] - f.lo[2]
        if "z" in f.columns and np.ptp(f["z"]) > 1e-3 * r.min():
            # the disks' contacts are in the plane: spheres off it touch otherwise
            raise EkijokaError(f"frame at t = {t:.3f} s: grains off one plane (z from {f['z'].min():.6g} to "
                               f"{f['z'].max():.6g}); the shear modulus is for one layer of grains")
        G, info = shear_modulus(x, y, r, window, kn, kt, thickness)
        inside = (x > x0) & (x < x1) & (y > y0) & (y < y1)
        rho_s = np.array([rho_by_id[int(i)] for i in f["id"][inside]])
        rho_sat, phi = saturated_density(r[inside], rho_s, window, thickness, rho_w)
        rows.append((t, G, np.sqrt(max(G, 0.0) / rho_sat), rho_sat, phi, info["rattlers"] / info["grains"],
                     info["nonaffine"], info["preload"]))
    keys = ("t", "G", "V_s", "rho_sat", "phi", "rattlers", "nonaffine", "preload")
    return {k: np.array(v) for k, v in zip(keys, zip(*rows))}


def biot_frequency(porosity, mu, rho_w, k):
    """Biot's characteristic frequency [Hz], n mu / (2 pi rho_w k): below it the pore
    water moves with the skeleton (Biot 1956, J. Acoust. Soc. Am. 28:168)."""
    return porosity * mu / (2 * np.pi * rho_w * k)
