"""The cost benchmark's cases and log parser (`ekijoka bench-cost`, issue 16). The
benchmark itself is not run here and nothing is timed: its cases are built and read back,
and its parser reads logs written below."""
import math
import re
import subprocess

import numpy as np
import pytest
from foamlib import FoamFile

from ekijoka.cases import repo_root
from ekijoka.readers import last_frame
from ekijoka.bench.cost import (PB_FRACTION, SolverRun, block_layout, combine_repeats, cost_case, first_steps,
                                 markdown_table, measure, overlap_steps, parse_log, stock_case)

REPO_DECK = "liggghts-inputs/particleBlock/in.liggghts"


def deck_particles(case):
    """(diameter, (n, 3) centres) from the case's LIGGGHTS deck."""
    text = (case / "DEM/in.liggghts").read_text()
    centres = [[float(v) for v in l.split()[3:6]] for l in text.splitlines() if l.startswith("create_atoms")]
    d = float(re.search(r"^set\s+group all diameter (\S+)", text, re.M).group(1))
    return d, np.array(centres)


def mesh(case):
    """(tank lengths, cells) from the case's blockMeshDict."""
    mesh_dict = FoamFile(case / "system/blockMeshDict")
    verts = np.asarray(mesh_dict["vertices"], dtype=float)
    cells = [int(v) for v in mesh_dict["blocks"][2]]      # hex (0 .. 7) (nx ny nz) simpleGrading ...
    return verts.max(axis=0) - verts.min(axis=0), cells


def test_smallest_case_physics(tmp_path):
    """N = 35: 35 particles of 40 mm, d/h = 4, the block's solid fraction that of
    particleBlock (0.352) within 2 %, gaps of about 2 cells, in a square tank 2.0/1.06
    times the block's side, under the surface; stock interFoam's copy has no particles."""
    case = cost_case(tmp_path / "n35", 35, steps=4, warmup=2)
    d, c = deck_particles(case.root)
    assert len(c) == case.n == 35
    (lx, ly, lz), (nx, ny, nz) = mesh(case.root)
    h = lx / nx
    assert ly / ny == pytest.approx(h) and nz == 1 and lz == pytest.approx(0.05)
    assert d / h == pytest.approx(4)
    ext = c.max(axis=0) - c.min(axis=0) + d          # the block's bounding box, disks included
    fraction = 35 * math.pi * d ** 2 / 4 / (ext[0] * ext[1])
    assert fraction == pytest.approx(PB_FRACTION, rel=0.02) and PB_FRACTION == pytest.approx(0.352, abs=1e-3)
    gaps = np.hypot(*(c[:, None, :2] - c[None, :, :2]).transpose(2, 0, 1)) + np.diag([np.inf] * len(c))
    assert 1.9 * h <= gaps.min() - d <= 2.2 * h
    # the tank: square, whole cells, particleBlock's proportions; the block inside the water
    assert lx == pytest.approx(ly) and lx == pytest.approx(round(lx / 0.01) * 0.01)
    assert 2.0 / 1.06 * max(ext[:2]) <= lx < 2.0 / 1.06 * max(ext[:2]) + h
    assert (c[:, 0] - d / 2).min() == pytest.approx(lx - (c[:, 0] + d / 2).max())        # centred
    assert (c[:, 1] + d / 2).max() == pytest.approx(0.85 * ly)
    (_, region), = FoamFile(case.root / "system/setFieldsDict")["regions"]
    level = float(region["box"][1][1])
    assert level == pytest.approx(0.9 * ly, abs=h / 2) and level > (c[:, 1] + d / 2).max() + 2 * h
    assert np.all(c[:, 2] == pytest.approx(0.025))
    # a fixed step, the same for both solvers; no writes; the solver's default band
    control = FoamFile(case.root / "system/controlDict")
    assert control["adjustTimeStep"] is False and control["endTime"] == pytest.approx(0.006, rel=1e-12)
    assert "forcingBand" not in (case.root / "constant/demProperties").read_text()
    stock = stock_case(case.root, tmp_path / "stock")
    assert not (stock / "constant/demProperties").exists() and not (stock / "DEM").exists()
    assert FoamFile(stock / "system/controlDict")["application"] == "interFoam"


def test_315_is_particleBlock(tmp_path, foam_env):
    """N = 315 gives particleBlock's tank, mesh and positions (its deck's lattice, placed
    by the standalone LIGGGHTS)."""
    case = cost_case(tmp_path / "n315", 315)
    (lx, ly, _), cells = mesh(case.root)
    assert (lx, ly, cells) == (pytest.approx(2.0), pytest.approx(2.0), [200, 200, 1])
    run = tmp_path / "lattice"
    run.mkdir()
    text = (repo_root() / REPO_DECK).read_text()
    text = "\n".join(l for l in text.splitlines() if "couple/cfd" not in l and not l.startswith("dump"))
    (run / "in.liggghts").write_text(text + "\ndump d all custom 1 atoms.dump id x y z\nrun 0\n")
    (run / "DEM").mkdir()
    subprocess.run(["/usr/bin/liggghts", "-in", "in.liggghts", "-log", "none", "-screen", "none"], cwd=run,
                   env=foam_env, check=True)
    atoms = last_frame(run / "atoms.dump").rows("x", "y", "z")
    ours = deck_particles(case.root)[1]
    order = lambda p: p[np.lexsort((p[:, 0], p[:, 1]))]
    np.testing.assert_allclose(order(ours), order(atoms), atol=1e-12)


def test_mesh_factor_keeps_the_particles_in_a_bigger_tank(tmp_path):
    """--mesh 4 on N = 315: the same 315 particles of 40 mm at the same spacing and cell
    size in a tank twice as wide (4.0 m, 400 x 400 cells: four times particleBlock's),
    the block centred across it, under the surface."""
    base = cost_case(tmp_path / "m1", 315)
    big = cost_case(tmp_path / "m4", 315, mesh_factor=4)
    (lx, ly, _), cells = mesh(big.root)
    assert (lx, ly, cells) == (pytest.approx(4.0), pytest.approx(4.0), [400, 400, 1])
    assert big.n_cells == 4 * base.n_cells and big.describe()["case"] == "2D N=315 mesh x4"
    d, c = deck_particles(big.root)
    d0, c0 = deck_particles(base.root)
    assert d == d0 and len(c) == len(c0) == 315
    # the same block, moved: its shape to round-off
    np.testing.assert_allclose(c - c.min(axis=0), c0 - c0.min(axis=0), atol=1e-12)
    assert (c[:, 0] - d / 2).min() == pytest.approx(lx - (c[:, 0] + d / 2).max())
    assert (c[:, 1] + d / 2).max() == pytest.approx(0.85 * ly)
    with pytest.raises(Exception, match="at least 1"):
        cost_case(tmp_path / "m05", 315, mesh_factor=0.5, write=False)


def test_3d_block():
    """The 3D case: 216 spheres (6 x 6 x 6), each layer particleBlock's fraction, gaps of
    about 2 cells in every direction."""
    lay = block_layout(216, dims=3)
    assert lay.n == 216 and lay.layers == 6
    assert 1.45 < lay.spacing / lay.d < 1.55


COUPLED_LOG = """Time = 0.001

ekijoka: deltaT = 0.001 (50 DEM steps)
ekijoka: exchange traffic per coupling step [bytes]: sent 3360 received 9240
ekijoka: IB cells per step: near 2000 forcing 700
ekijoka: step time [s]: fluid 1.0 DEM 1.0 exchange 1.0 IB 1.0 guards 1.0 output 1.0
ekijoka: step CPU time [s]: fluid 1.0 DEM 1.0 exchange 1.0 IB 1.0 guards 1.0 output 1.0
ExecutionTime = 9 s  ClockTime = 10 s

Time = 0.002

GAMG:  Solving for p_rgh, Initial residual = 0.01, Final residual = 1e-4, No Iterations 4
DICPCG:  Solving for pcorr, Initial residual = 0, Final residual = 0, No Iterations 7
GAMG:  Solving for p_rgh, Initial residual = 1e-3, Final residual = 1e-5, No Iterations 2
ekijoka: exchange traffic per coupling step [bytes]: sent 3360 received 9240
ekijoka: IB cells per step: near 2100 forcing 700
ekijoka: step time [s]: fluid 0.2 DEM 0.05 exchange 0.01 IB 0.1 guards 0.001 output 0.002
ekijoka: step CPU time [s]: fluid 0.1 DEM 0.04 exchange 0.01 IB 0.05 guards 0.001 output 0.001
ExecutionTime = 9.5 s  ClockTime = 10 s

Time = 0.003

GAMG:  Solving for p_rgh, Initial residual = 0.01, Final residual = 1e-4, No Iterations 4
ekijoka: exchange traffic per coupling step [bytes]: sent 3360 received 9240
ekijoka: IB cells per step: near 2300 forcing 900 (all ranks)
ekijoka: step time [s]: fluid 0.4 DEM 0.15 exchange 0.03 IB 0.1 guards 0.003 output 0.002
ekijoka: step CPU time [s]: fluid 0.3 DEM 0.1 exchange 0.01 IB 0.07 guards 0.001 output 0.001
ExecutionTime = 10.3 s  ClockTime = 11 s

ekijoka: peak memory [MB]: 412.5
ekijoka: total time [s]: fluid 1.6 DEM 1.2 exchange 1.04 IB 1.2
End
"""

STOCK_LOG = """Time = 0.001

GAMG:  Solving for p_rgh, Initial residual = 1, Final residual = 1e-4, No Iterations 5
ExecutionTime = 1 s  ClockTime = 1 s

Time = 0.002

ExecutionTime = 1.2 s  ClockTime = 1 s

Time = 0.003

ExecutionTime = 1.6 s  ClockTime = 2 s

End
"""


def test_log_parser_reads_every_line():
    """Parts by name (new ones included), the steps after the first, traffic, IB cells and
    peak memory; a stock interFoam log gives its ExecutionTime and nan for the rest."""
    r = parse_log(COUPLED_LOG, warmup=1)
    assert r["steps"] == 3 and r["measured"] == 2
    assert list(r["parts"]) == ["fluid", "DEM", "exchange", "IB", "guards", "output"]
    assert r["parts"]["fluid"] == pytest.approx(0.3) and r["parts"]["DEM"] == pytest.approx(0.1)
    assert r["parts"]["guards"] == pytest.approx(0.002) and r["parts"]["output"] == pytest.approx(0.002)
    # each part's fastest measured step (the first step is the warm-up)
    assert r["fastest"]["fluid"] == pytest.approx(0.2) and r["fastest"]["DEM"] == pytest.approx(0.05)
    # the main thread's CPU time per part, beside the wall time
    assert r["cpu_parts"]["fluid"] == pytest.approx(0.2) and r["cpu_parts"]["IB"] == pytest.approx(0.06)
    assert r["cpu_per_step"] == pytest.approx((10.3 - 9) / 2)
    assert (r["sent"], r["received"]) == (3360, 9240)
    assert r["ib_cells"] == {"near": pytest.approx(2200), "forcing": pytest.approx(800)}
    assert r["peak_mb"] == 412.5
    assert r["p_iterations"] == pytest.approx((4 + 2 + 4) / 2)    # p_rgh only (not pcorr)
    s = parse_log(STOCK_LOG, warmup=1)
    assert s["steps"] == 3 and s["cpu_per_step"] == pytest.approx(0.3)
    assert s["parts"] == {} and s["ib_cells"] == {} and s["p_iterations"] == 0   # the first step is not counted
    assert all(np.isnan(s[k]) for k in ("sent", "received", "peak_mb"))
    # the lines may carry a rank prefix (Pout); the largest rank's traffic is kept
    ranks = "[0] ekijoka: exchange traffic per coupling step [bytes]: sent 100 received 200\n" \
            "[1] ekijoka: exchange traffic per coupling step [bytes]: sent 300 received 50\n"
    assert parse_log(ranks, warmup=0)["sent"] == 300 and parse_log(ranks, warmup=0)["received"] == 200


def test_row_of_the_table(tmp_path):
    """measure(): per-step wall times from the stamps of the ExecutionTime lines, the ratio,
    the costs per particle and per forcing cell; ru_maxrss when the solver prints no peak."""
    case = cost_case(tmp_path / "n35", 35, steps=2, warmup=1)
    coupled = SolverRun("interIbDemFoam", COUPLED_LOG.replace("ekijoka: peak memory [MB]: 412.5\n", ""),
                        [10.0, 10.6, 11.6], 12.0, 300.0, 0)
    stock = SolverRun("interFoam", STOCK_LOG, [1.0, 1.2, 1.4], 2.0, 100.0, 0)
    row = measure(case, coupled, stock, warmup=1)
    assert row["n"] == 35 and row["steps_measured"] == 2
    assert row["coupled_s"] == pytest.approx(0.8) and row["stock_s"] == pytest.approx(0.2)
    assert row["ratio"] == pytest.approx(4) and row["ratio_cpu"] == pytest.approx(0.65 / 0.3)
    assert row["parts_sum_s"] == pytest.approx(0.3 + 0.1 + 0.02 + 0.1 + 0.002 + 0.002)
    assert row["other_s"] == pytest.approx(0.8 - row["parts_sum_s"])
    assert row["extra_us_per_particle_step"] == pytest.approx(1e6 * 0.6 / 35)
    assert row["DEM_us_per_particle_dem_step"] == pytest.approx(1e6 * 0.1 / (35 * 50))
    assert row["IB_us_per_forcing_cell"] == pytest.approx(1e6 * 0.1 / 800)
    assert row["IB_us_per_particle_fastest"] == pytest.approx(1e6 * 0.1 / 35) and row["IB_fastest"] == 0.1
    assert row["IB_cpu_us_per_particle"] == pytest.approx(1e6 * 0.06 / 35)
    assert (row["peak_mb"], row["peak_source"], row["stock_peak_mb"]) == (300.0, "ru_maxrss", 100.0)


def test_repeats_give_medians(tmp_path):
    """combine_repeats(): three pairs, one hit by a burst of other jobs (its coupled run
    slow): the row's times are the medians, the ratio the median of the pairs' ratios
    (not the ratio of the medians), with its range; the case's counts are kept."""
    case = cost_case(tmp_path / "n35", 35, steps=2, warmup=1)
    stock = SolverRun("interFoam", STOCK_LOG, [1.0, 1.2, 1.4], 2.0, 100.0, 0)
    pairs = []
    for last in (11.6, 12.6, 11.8):     # coupled 0.8, 1.3 and 0.9 s per step
        coupled = SolverRun("interIbDemFoam", COUPLED_LOG, [10.0, 10.6, last], 12.0, 300.0, 0)
        pairs.append(measure(case, coupled, stock, warmup=1))
    pairs[2]["stock_s"] = 0.25          # a pair whose stock run was slower too
    pairs[2]["ratio"] = pairs[2]["coupled_s"] / 0.25
    row = combine_repeats(pairs)
    assert row["repeats"] == 3 and row["n"] == 35 and row["steps_measured"] == 2
    assert row["coupled_s"] == pytest.approx(0.9) and row["stock_s"] == pytest.approx(0.2)
    assert row["ratio"] == pytest.approx(4.0)           # of 4, 6.5 and 3.6
    assert (row["ratio_min"], row["ratio_max"]) == (pytest.approx(3.6), pytest.approx(6.5))
    assert row["ratio_cpu"] == pytest.approx(0.65 / 0.3) and row["ratio_cpu_max"] == row["ratio_cpu_min"]
    assert "(3.60-6.50)" in markdown_table([row])


def test_runs_alongside_are_measured_while_both_ran(tmp_path):
    """measure() of two runs started together: stock's three steps end at 1.4 s, the
    coupled run's third step at 11.6 - 10 = 1.6 s, after stock ended: the coupled run is
    measured over its first two steps only (one after the warm-up), its parts too; its
    end-of-run lines (traffic, IB cells) are read all the same. Runs one after the other
    are measured whole."""
    case = cost_case(tmp_path / "n35", 35, steps=2, warmup=1)
    stamps = [0.3, 0.9, 1.6]
    coupled = SolverRun("interIbDemFoam", COUPLED_LOG, stamps, 2.0, 300.0, 0, started=100.0)
    stock = SolverRun("interFoam", STOCK_LOG, [1.0, 1.2, 1.4], 2.0, 100.0, 0, started=100.0)
    assert overlap_steps(coupled, stock) == (2, 3)
    row = measure(case, coupled, stock, warmup=1)
    assert row["steps_measured"] == 1 and row["stock_steps_measured"] == 2
    assert row["coupled_s"] == pytest.approx(0.6) and row["stock_s"] == pytest.approx(0.2)
    assert row["fluid_s"] == pytest.approx(parse_log(first_steps(coupled, 2).log, 1)["parts"]["fluid"])
    assert row["sent_bytes"] == 3360 and row["ib_forcing_cells"] == pytest.approx(800)
    later = SolverRun("interFoam", STOCK_LOG, [1.0, 1.2, 1.4], 2.0, 100.0, 0, started=103.0)
    assert overlap_steps(coupled, later) == (3, 3)


def test_bad_input_is_one_line(tmp_path, capsys):
    """Refused before any case is built."""
    from ekijoka.cli import main

    assert main(["bench-cost", str(tmp_path / "out"), "--warmup", "0"]) == 1
    assert "--warmup 0: at least 1" in capsys.readouterr().err
    assert main(["bench-cost", str(tmp_path / "out"), "--n", "1"]) == 1
    assert main(["bench-cost", str(tmp_path / "out"), "--repeat", "0"]) == 1
    assert "--repeat 0: at least 1" in capsys.readouterr().err
    assert not (tmp_path / "out").exists()
