"""Upward seepage through a free bed (issue 12, items 3 and 5): once the bed is fluidized the
pressure drop across it carries its buoyant weight per area W'/A = sum((rho_s - rho_f) V g)/A.

It is a momentum balance, so it holds at coarse resolution: on the liquid between inlet
and outlet, rho dp A = sum of the loads on the grains (no wall shear: the sides are
periodic, the 2D front and back empty) + the rate of change of the liquid's momentum; on
the grains, that load = W' - (floor and lid contacts) - the rate of change of their
momentum. With the bed afloat and the flow held, both rates average out.

The case is the shipped upwardSeepage2D, shrunk: 24 grains in a periodic strip 24 mm wide,
48 x 48 cells, a constant inflow of 3.6 times the onset of upwardSeepage2D's bed."""
import re
import shutil

import numpy as np
import pytest

from ekijoka.analysis import seepage
from ekijoka.cases import clone_case, run

D = 2e-3                 # grain diameter [m] (d/h = 4 as in the shipped case)
WIDTH, HEIGHT = 0.024, 0.024
U_IN = 0.06              # m/s; 3.6 times the 2D bed's onset (16.5 mm/s in upwardSeepage2D)
LID = 0.023              # the deck's DEM lid [m], 1 mm under the outlet
END = 2.5                # s
AVERAGE_FROM = 1.0       # s: the bed afloat and the flow steady by then (its print)


def shrink(case):
    """upwardSeepage2D made small: its mesh, inflow and deck."""
    bm = case / "system/blockMeshDict"
    text = bm.read_text()
    text = text.replace("(0 0 0) (78 0 0) (78 64 0) (0 64 0)", "(0 0 0) (24 0 0) (24 24 0) (0 24 0)")
    text = text.replace("(0 0 2.5) (78 0 2.5) (78 64 2.5) (0 64 2.5)", "(0 0 2.5) (24 0 2.5) (24 24 2.5) (0 24 2.5)")
    text = text.replace("(156 128 1)", "(48 48 1)")
    bm.write_text(text)
    u = case / "0.orig/U"
    text = u.read_text()
    start = text.index("table")
    stop = text.index(");", start) + 2
    u.write_text(text[:start] + f"table ((0 (0 0 0)) (0.1 (0 {U_IN!r} 0)) (100 (0 {U_IN!r} 0)));" + text[stop:])
    deck = case / "DEM/in.liggghts"
    text = deck.read_text()
    for old, new in [("region          strip block 0 0.078 0 0.064 0 0.0025 units box",
                      "region          strip block 0 0.024 0 0.024 0 0.0025 units box"),
                     ("variable        lidAt equal 0.063", f"variable        lidAt equal {LID!r}")]:
        assert old in text, old
        text = text.replace(old, new)
    deck.write_text(text)
    # 3 rows 2 mm apart of 8 grains 3 mm apart, alternately shifted by 1.5 mm, jittered
    rng = np.random.default_rng(1)
    lines = []
    for row in range(3):
        for i in range(8):
            x = (0.75 + 1.5 * (row % 2) + 3 * i) * 1e-3 + rng.uniform(-1e-4, 1e-4)
            y = (2.0 + 2.0 * row) * 1e-3 + rng.uniform(-1e-4, 1e-4)
            lines.append(f"create_atoms 1 single {x!r} {y!r} 0.00125 units box")
    (case / "DEM/grains.in").write_text("\n".join(lines) + "\n")
    cd = case / "system/controlDict"
    text = re.sub(r"\nendTime\s+[^;]+;", f"\nendTime {END};", cd.read_text())
    cd.write_text(re.sub(r"\nwriteInterval\s+[^;]+;", "\nwriteInterval 0.5;", text))


def small_bed_case(root, foam_env, correctors=None):
    """The small bed run to its end (the shipped PIMPLE settings, or nCorrectors set)."""
    case = clone_case("upwardSeepage2D", root)
    shrink(case)
    if correctors is not None:
        fv = case / "system/fvSolution"
        text, n = re.subn(r"\n(\s*)nCorrectors\s+\d+;", rf"\n\g<1>nCorrectors {correctors};", fv.read_text())
        assert n == 1
        fv.write_text(text)
    shutil.copytree(case / "0.orig", case / "0")
    run(["blockMesh"], case, foam_env)
    run(["pimpleIbDemFoam"], case, foam_env, timeout=600)
    return case


@pytest.fixture(scope="module")
def small_bed(tmp_path_factory, foam_env):
    return small_bed_case(tmp_path_factory.mktemp("seepage") / "bed", foam_env)


def weight_balance(info):
    """The pressure drop and the floor's share less the lid's, of W'/A, from AVERAGE_FROM
    (the flow held there: no acceleration of the liquid column)."""
    t, dp = info["t_f"], info["dp"]
    tw, floor_share, lid_share = info["walls"]
    keep = tw >= AVERAGE_FROM
    return float(dp[t >= AVERAGE_FROM].mean() / info["weight"]
                 + floor_share[keep].mean() + lid_share[keep].mean())


def test_fluidized_bed_carries_its_buoyant_weight(small_bed):
    """The pressure drop averaged over the fluidized, steady part equals W'/A to 4 %."""
    info = seepage.measure(small_bed)
    t, u, dp = info["t_f"], info["u_s"], info["dp"]
    weight = info["weight"]
    late = t >= AVERAGE_FROM
    mean = dp[late].mean()
    # the scatter of 0.1 s means (the bed's jitter)
    blocks = [dp[(t >= a) & (t < a + 0.1)].mean() for a in np.arange(AVERAGE_FROM, END - 0.05, 0.1)]
    frames = [f for f, tf in zip(info["frames"], info["times"]) if tf >= AVERAGE_FROM]
    top = max(float((f["y"] + f["radius"]).max()) for f in frames)
    on_floor = np.mean([((f["y"] - f["radius"]) < info["floor"] + 0.01 * D).sum() for f in frames])
    print(f"{info['n_grains']} grains: W'/A = {weight:.4f} Pa, mean dp from {AVERAGE_FROM} s = {mean:.4f} Pa "
          f"({100 * (mean / weight - 1):+.2f} %), step sd {100 * dp[late].std() / weight:.2f} %, "
          f"0.1 s means sd {100 * np.std(blocks) / weight:.2f} %; bed height {info['heights'][-1] * 1e3:.2f} mm, "
          f"top grain {top * 1e3:.2f} mm (lid {LID * 1e3:.2f} mm), grains on the floor "
          f"{on_floor:.2f} on average; largest overlap {100 * info['overlap']:.2f} % of d; lost {info['lost']}")
    assert abs(u[late] / U_IN - 1).max() < 1e-6          # the inflow is what was set
    assert info["lost"] == 0 and info["overlap"] < 0.05
    # the lid carries nothing: no grain reaches it at the frames (22.48 mm against 23 mm
    # with virtual mass 0), and its record below is zero between them
    assert top < LID
    # Measured (2026-12-17): +1.35 % (jitter seed 1) and +0.30 % (seed 2), the fifteen
    # 0.1 s means scattering by 2.3-3.1 % (0.6-0.8 % for their mean: 3 standard errors
    # are 2.4 %); at 40 mm/s, nearer the onset, the bottom grains keep falling back onto
    # the floor, which then carries part of the weight (-3.5 %, -7.3 %; upwardSeepage2D
    # leaves 1.4 % of sum(m g) to it at 2.4 U_mf). 4 % is the three standard errors and
    # that share; a load or a buoyancy off by the disk/sphere scaling (4R/(3 c^2 t) =
    # 1.09 here), or a bed left resting on the floor, is outside it.
    # With virtual mass 0 (2026-12-24, seed 1): -2.03 %, the floor's record below 3.03 % of
    # W' (impacts: no grain rests on it at the 0.02 s frames), dp + floor 1.010.
    assert abs(mean / weight - 1) < 0.04
    # The deck's own record of its walls (DEM/wallLoads.dat, time means of each contact's
    # spring and dashpot): what the grains' balance leaves to the floor, measured rather
    # than inferred. Over the same rows the pressure drop and the floor's share make up the
    # bed's weight, to the scatter of the 0.1 s means and the grains' inertia (4 %, as above)
    walls = info["walls"]
    assert walls is not None, "the deck writes DEM/wallLoads.dat"
    tw, floor_share, lid_share = walls
    keep = tw >= AVERAGE_FROM
    floor_mean, lid_mean = float(floor_share[keep].mean()), float(-lid_share[keep].mean())
    balance = weight_balance(info)
    print(f"walls from {AVERAGE_FROM} s: floor {100 * floor_mean:.2f} % of W', lid {100 * lid_mean:.2f} %; "
          f"dp + floor - lid = {balance:.4f} of W'/A")
    assert lid_mean == 0                          # the lid is never touched (top, above)
    assert 0 <= floor_mean < 0.04                 # a bed afloat, not resting
    assert abs(balance - 1) < 0.04


@pytest.fixture(scope="module")
def packed_bed_two_ranks(tmp_path_factory, foam_env):
    """The shipped upwardSeepage2D on 2 ranks (its decomposeParDict: cut across x, the x
    cyclic pair a processorCyclic pair), stopped at 0.8 s: settled, then the inflow ramped
    to 8 mm/s, half the onset, so the bed stays packed on the floor."""
    case = clone_case("upwardSeepage2D", tmp_path_factory.mktemp("seepage") / "packed")
    cd = case / "system/controlDict"
    text = re.sub(r"\nendTime\s+[^;]+;", "\nendTime 0.8;", cd.read_text())
    cd.write_text(re.sub(r"\nwriteInterval\s+[^;]+;", "\nwriteInterval 0.8;", text))
    shutil.copytree(case / "0.orig", case / "0")
    run(["blockMesh"], case, foam_env)
    run(["decomposePar", "-force"], case, foam_env)
    run(["mpirun", "-np", "2", "pimpleIbDemFoam", "-parallel"], case, foam_env, timeout=600)
    return case


def test_packed_bed_is_still_on_two_ranks(packed_bed_two_ranks):
    """Under a slow Darcy flow a packed bed is a porous solid at rest: the pressure drop
    follows the inflow smoothly. With virtual mass 1 the bed on the DEM floor vibrated on 2
    ranks with a period of 4 coupling steps (docs/validation.md, upward seepage: the
    step-to-step scatter of dp 2.7 Pa, 4.5 % of W'/A, against 0.25 Pa on 1 rank; the 3D
    case blew up); without it 0.06 Pa. 2 % of W'/A (1.2 Pa) lies between."""
    info = seepage.measure(packed_bed_two_ranks)
    t, dp = info["t_f"], info["dp"]
    packed = (t > 0.45) & (t < 0.8)
    jitter = float(np.diff(dp[packed]).std())
    print(f"2 ranks, packed bed 0.45-0.8 s: dp from {dp[packed][0]:.2f} to {dp[packed][-1]:.2f} Pa, "
          f"step-to-step sd {jitter:.3f} Pa ({100 * jitter / info['weight']:.2f} % of W'/A); lost {info['lost']}")
    assert info["lost"] == 0
    assert dp[packed][-1] < 0.6 * info["weight"]         # still packed: below the onset
    assert jitter < 0.02 * info["weight"]


def test_the_analysis_pieces_on_made_up_data(tmp_path):
    """Without a run: the nearest periodic image in the overlap, Ergun's U_mf and the
    terminal speed as roots of their balances, and a resumed run's function-object files
    joined in time order."""
    from ekijoka.readers import DumpFrame, closest_approach

    R, L = 1e-3, 0.012
    # two grains 1.9 R apart across the x patch, a third far away
    x = np.array([0.05 * R, L - 1.85 * R, 0.006])
    frame = DumpFrame(0, np.zeros(3), np.array([L, L, 0.024]), (True, True, False),
                      {"id": np.array([1.0, 2.0, 3.0]), "x": x, "y": np.full(3, 0.006),
                       "z": np.array([0.005, 0.005, 0.015]), "radius": np.full(3, R)})
    overlap, ids = closest_approach(frame)
    assert set(ids) == {1, 2} and abs(overlap - 0.05) < 1e-9      # 0.1 R of 2 R
    frame.periodic = (False, False, False)
    assert closest_approach(frame)[0] == 0
    n, d, mu, rho, rho_s = 0.45, 2e-3, 1e-2, 1000.0, 2500.0
    u = seepage.ergun_umf(n, d, mu, rho, rho_s)
    weight = (rho_s - rho) * seepage.G * (1 - n)
    assert abs(seepage.ergun_dp_per_length(u, n, d, mu, rho) / weight - 1) < 1e-12
    # Kozeny-Carman is Ergun's viscous term with 180 for 150
    k = seepage.kozeny_carman_permeability(n, d)
    assert abs(mu / k / (150 * mu * (1 - n) ** 2 / (n ** 3 * d ** 2)) - 1.2) < 1e-12
    ut = seepage.schiller_naumann_terminal(d, rho_s, rho, mu / rho)
    re_t = ut * d * rho / mu
    cd = 24 / re_t * (1 + 0.15 * re_t ** 0.687)
    assert abs(cd * 0.5 * rho * ut ** 2 * np.pi * d ** 2 / 4 / ((rho_s - rho) * seepage.G * np.pi * d ** 3 / 6) - 1) < 1e-9
    # a run resumed from 0.2 s: its rows replace the first run's after 0.2
    for start, rows in (("0", [(0.1, 1.0), (0.2, 2.0), (0.3, 99.0)]), ("0.2", [(0.3, 3.0), (0.4, 4.0)])):
        f = tmp_path / "postProcessing/inletFlux" / start / "surfaceFieldValue.dat"
        f.parent.mkdir(parents=True)
        f.write_text("# Area          : 1.0e-04\n# Time sum(phi)\n" + "".join(f"{a} {b}\n" for a, b in rows))
    t, v, header = seepage.read_function_object(tmp_path, "inletFlux")
    assert list(t) == [0.1, 0.2, 0.3, 0.4] and list(v) == [1.0, 2.0, 3.0, 4.0]
    assert seepage.header_value(header, "Area") == 1e-4


def test_balance_does_not_move_with_the_correctors(small_bed, tmp_path, foam_env):
    """PIMPLE splittingLag return (the shipped case; splittingLag.H): the momentum PISO's
    last corrector leaves out goes back to the liquid in the next step, so the liquid's
    pressure drop against what the grains' loads and the walls carry does not depend on
    the number of correctors. Measured on this bed (2026-12-25, dp + floor - lid of W'/A):
    with return 1.0208 (2 correctors) and 1.0252 (3); with ignore, interFoam's PISO,
    1.0218 and 1.0551, the 3 correctors' splitting momentum +3 % of the bed's weight. The
    two runs part ways (a chaotic bed), so 1.5 % is their scatter with room, half of what
    ignore moves."""
    three = small_bed_case(tmp_path / "bed3", foam_env, correctors=3)
    b2 = weight_balance(seepage.measure(small_bed))
    b3 = weight_balance(seepage.measure(three))
    print(f"dp + floor - lid of W'/A: 2 correctors {b2:.4f}, 3 correctors {b3:.4f}")
    assert abs(b3 - b2) < 0.015
