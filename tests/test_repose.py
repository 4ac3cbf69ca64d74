"""Angle of repose (liggghts-inputs/angleOfRepose, ekijoka repose): the flank fit on
synthetic heaps of known angles, and one small real LIGGGHTS heap."""
import shutil
import subprocess

import numpy as np
import pytest

from conftest import REPO
from ekijoka.analysis.repose import FLOOR, GRAIN, heap_from_dump, measure_heap, read_final, read_parameters
from ekijoka.cli import main

DECK = REPO / "liggghts-inputs" / "angleOfRepose" / "in.angleOfRepose"


def synthetic_heap(left_deg, right_deg, height, d=1.0, jitter=0.25, seed=0):
    """Disks of diameter d on a hexagonal lattice filling a triangle with the given flank
    angles and height, each moved by up to jitter*d in x and y (grain-sized roughness)."""
    rng = np.random.default_rng(seed)
    tl, tr = np.tan(np.radians(left_deg)), np.tan(np.radians(right_deg))
    x_left, x_right = -height / tl, height / tr
    pts = []
    for j in range(int(height / (0.866 * d)) + 2):
        y = 0.5 * d + j * 0.866 * d
        for i in np.arange(np.floor(x_left / d) - 1, np.ceil(x_right / d) + 2):
            x = (i + 0.5 * (j % 2)) * d
            if y <= min(height + x * tl, height - x * tr):  # centre under the surface line
                pts.append((x, y))
    p = np.array(pts) + rng.uniform(-jitter * d, jitter * d, (len(pts), 2))
    return p[:, 0], p[:, 1], np.full(len(p), 0.5 * d)


def test_flank_fit_recovers_known_angles():
    # 50 heaps 15 d high with flanks of 30 and 35 degrees, each grain jittered by up to
    # d/4. Over 200 such heaps the fit's error had mean -0.2/-0.2 deg and standard
    # deviation 0.5/0.6 deg (left/right), the worst 1.5/2.0 deg. So: the mean over 50
    # (bias 0.2 + standard error 0.08 deg) must be within 0.5 deg, the rms error within
    # 1.2 deg (about 2x the observed scatter), no single heap off by more than 3.5 deg.
    errors, reported = [], []
    for seed in range(50):
        heap = measure_heap(*synthetic_heap(30, 35, 15, seed=seed))
        errors.append((heap.left.angle - 30, heap.right.angle - 35))
        reported.append((heap.left.angle_error, heap.right.angle_error))
    errors, reported = np.array(errors), np.array(reported)
    assert np.all(np.abs(errors.mean(axis=0)) < 0.5), errors.mean(axis=0)
    assert np.all(np.sqrt((errors ** 2).mean(axis=0)) < 1.2), np.sqrt((errors ** 2).mean(axis=0))
    assert np.abs(errors).max() < 3.5, np.abs(errors).max()
    # the reported standard errors are honest: not smaller than 0.8x the actual scatter
    assert np.all(reported.mean(axis=0) > 0.8 * errors.std(axis=0))


def test_flank_fit_of_a_clean_triangle():
    # No jitter, a tall heap (30 d): the only error left is the lattice staircase of the
    # surface, whose effect on the slope is a few tenths of a degree.
    heap = measure_heap(*synthetic_heap(25, 40, 30, jitter=0.0))
    assert heap.left.angle == pytest.approx(25, abs=0.7)
    assert heap.right.angle == pytest.approx(40, abs=0.7)
    assert heap.apex_x == pytest.approx(0, abs=2.0)  # apex within 2 d of the true one


@pytest.fixture(scope="module")
def small_heap(tmp_path_factory, foam_env):
    """Case 3 of Table 1 (mu = 0.5) with 12 rows of grains (216), run to 0.8 s at most."""
    run = tmp_path_factory.mktemp("repose") / "case3"
    run.mkdir()
    shutil.copy(DECK, run)
    subprocess.run(
        ["nice", "-n", "10", "liggghts", "-var", "case", "3", "-var", "nRows", "12", "-var", "tEnd", "0.8",
         "-in", DECK.name, "-log", "log.liggghts", "-screen", "none"],
        cwd=run, env=foam_env, check=True, timeout=300)
    return run


def test_small_real_heap(small_heap, capsys):
    dump = read_final(small_heap / "final.dump")
    kind = dump["type"].astype(int)
    grains = kind == GRAIN
    d = 1e-3
    created = int(read_parameters(small_heap / "parameters.txt")["grains"])
    # grains are only ever lost (off the floor edges, out of the box), never created
    assert 0 < grains.sum() <= created == 216

    # The smooth floor: floor grains 0.25 d apart, so a grain resting on it sits between
    # d * sqrt(1 - (1/8)^2) = 0.9922 d (in a dip) and 1.0 d (on a crest) above the floor
    # centres (with floor grains d apart a dip would be 0.866 d); the overlap under the
    # heap's weight is ~1e-4 d (Kn = 1e6 N/m^2, a column of ten grains weighs 0.2 N/m).
    # So no grain is lower than 0.990 d, and the grains touching the floor (centre within
    # 1.001 d of a floor grain) span at most 0.0078 d + 0.001 d of height.
    floor = np.c_[dump["x"][kind == FLOOR], dump["y"][kind == FLOOR]]
    floor_y = floor[:, 1].max()
    g = np.c_[dump["x"][grains], dump["y"][grains]]
    on_floor = g[:, 1] > floor_y  # not the ones that fell past the floor's ends
    assert ((g[on_floor, 1] - floor_y) / d).min() > 0.990
    to_floor = np.linalg.norm(g[on_floor, None, :] - floor[None, :, :], axis=2).min(axis=1)
    touching = (g[on_floor, 1][to_floor < 1.001 * d] - floor_y) / d
    assert len(touching) >= 10
    assert np.ptp(touching) < 0.0088, (touching.min(), touching.max())

    # No two grains overlap by more than 1 % of d: the static overlap is ~1e-4 d, so 1 %
    # only fails for a contact model that is far too soft or a blown-up run.
    dist = np.linalg.norm(g[:, None, :] - g[None, :, :], axis=2) + np.eye(len(g)) * d
    assert dist.min() > 0.99 * d, dist.min() / d

    # At rest: the deck stops once no grain on the floor moves faster than 5 mm/s (or at
    # 0.8 s); allow 2x that for grains that are still rolling off the edges.
    speed = np.hypot(dump["vx"][grains][on_floor], dump["vy"][grains][on_floor])
    assert speed.max() < 0.01

    # A heap: its angle is that of frictional disks free to roll, which in 2D DEM without
    # rolling resistance is well below the 30-35 deg of sand (FORMULAS.md section 3) and
    # above the 0 deg of a monolayer; a 216-grain heap is only a few grains high, so the
    # range is wide: 5 to 30 deg.
    heap = heap_from_dump(dump)
    assert heap.height > 2 * d
    assert 5 < heap.mean_angle < 30, (heap.left.angle, heap.right.angle)

    # the command writes the table and the figure
    assert main(["repose", str(small_heap)]) == 0
    out = capsys.readouterr().out
    assert "| 3 |" in out and f"{heap.mean_angle:.1f}" in out
    for name in ("repose.md", "repose.csv", "repose.png"):
        assert (small_heap / "plots" / name).stat().st_size > 0
