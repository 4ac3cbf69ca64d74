"""CULtangent, the conservative tangent (THINC) method of the vofAdvection library: in a
closed box with an exactly divergence-free flux it keeps the volume and stays in [0, 1]
to round-off (1e-12), its Zalesak error falls with the mesh at better than first order,
its interface is about one cell; a 3-D mesh gives the 2-D field layer by layer; and the
coupled real-property dam break runs with it, bounded and conservative."""
import re

import numpy as np
import pytest

from ekijoka.bench.vof import run_one
from ekijoka.bench.dambreak import A, DamBreakRun
from ekijoka.cases import RIDER_KOTHE, ZALESAK, VofCase, area_fractions

ROUND_OFF = 1e-12  # the bound for volume (relative) and alpha; observed <= 1e-14


@pytest.fixture(scope="module")
def zalesak(tmp_path_factory, foam_env):
    """One revolution of Zalesak's disk on 32^2 and 64^2 at Courant 0.5 (bench-vof's
    set-up; about 3 s together)."""
    root = tmp_path_factory.mktemp("zalesak")
    return {n: run_one(root / str(n), ZALESAK, n, "CULtangent", env=foam_env)[0] for n in (32, 64)}


@pytest.mark.parametrize("n", (32, 64))
def test_zalesak_keeps_volume_and_bounds(zalesak, n):
    row = zalesak[n]
    print(f"Zalesak {n}^2: volume error max {row['max_volume_error']:.1e}, alpha in "
          f"[{row['alpha_min']:.1e}, 1 + {row['alpha_max'] - 1:.1e}]")
    assert row["max_volume_error"] < ROUND_OFF
    assert row["alpha_min"] >= -ROUND_OFF and row["alpha_max"] <= 1 + ROUND_OFF


def test_zalesak_converges_and_is_sharp(zalesak):
    e32, e64 = zalesak[32]["e1"], zalesak[64]["e1"]
    print(f"Zalesak E1: 32^2 {e32:.3e}, 64^2 {e64:.3e} (ratio {e32 / e64:.2f}); thickness "
          f"{zalesak[32]['thickness']:.2f}, {zalesak[64]['thickness']:.2f} cells")
    # first order halves E1 per halving of h; observed 1.31e-2 -> 3.22e-3 (4.0x)
    assert e64 < 0.5 * e32
    # on 64^2 as accurate as isoAdvector within 1.5x (isoAdvector 3.1e-3 there,
    # docs/validation.md; observed 1.05x)
    assert e64 < 1.5 * 3.1e-3
    # the band 0.01 < alpha < 0.99 is at most 2 cells across (observed 1.04 and 1.15)
    assert zalesak[32]["thickness"] < 2 and zalesak[64]["thickness"] < 2


def test_vortex_keeps_volume_and_bounds(tmp_path, foam_env):
    """The whole Rider-Kothe vortex (T = 8, the disk wound into a filament and back) on
    32^2: the filament is thinner than a cell at T/2, the hard case for conservation."""
    row, _ = run_one(tmp_path / "vortex", RIDER_KOTHE, 32, "CULtangent", env=foam_env)
    print(f"vortex 32^2: E1 {row['e1']:.3e}, volume error max {row['max_volume_error']:.1e}, alpha in "
          f"[{row['alpha_min']:.1e}, 1 + {row['alpha_max'] - 1:.1e}]")
    assert row["max_volume_error"] < ROUND_OFF
    assert row["alpha_min"] >= -ROUND_OFF and row["alpha_max"] <= 1 + ROUND_OFF
    # the disk comes back (observed 6.45e-2, isoAdvector 6.4e-2; the old tangent
    # transformation with its volume correction 0.126)
    assert row["e1"] < 0.08


def test_three_d_mesh_gives_the_two_d_field(tmp_path, foam_env):
    """The same vortex on a mesh 3 cells thick (z not empty, zero-gradient front and back):
    three sweeps and 2 x 2 quadrature points instead of two sweeps and 2; with no flux and
    no gradient along z every layer must be the 2-D field."""
    n, steps = 24, 40
    alpha0 = area_fractions(RIDER_KOTHE.shape, n)
    out = {}
    for layers in (1, 3):
        case = VofCase(tmp_path / f"layers{layers}", n=n, method="CULtangent", velocity=RIDER_KOTHE.velocity,
                       delta_t=0.5 / n, steps=steps, layers=layers)
        case.write(alpha0)
        case.run(env=foam_env)
        out[layers] = case.alpha().reshape(layers, -1)
    diff = np.abs(out[3] - out[1]).max()
    print(f"3 layers - 2-D: {diff:.1e}")
    assert np.abs(out[1] - alpha0).sum() / n**2 > 5e-3  # it moved
    assert diff < 1e-12, diff  # observed 5e-15


def test_coupled_dam_break(tmp_path, foam_env):
    """interIbDemFoam on the real-property dam break (damBreakWaterAir, 4 cells per a,
    1000/1.2 kg/m3) for 1 s at maxCo 0.5: stable, bounded to round-off, the volume kept
    to the pressure solver's tolerance, the surge across the tank (about 10 s)."""
    r = DamBreakRun.create(tmp_path / "db", 4, "CULtangent", end_time=1.0, env=foam_env, max_co=0.5,
                           max_delta_t=0.01)
    r.run(foam_env)
    assert r.returncode == 0, r.log[-3000:]
    assert not r.has_nan()
    assert r.end_time() == pytest.approx(1.0, abs=1e-9)
    courant = [float(c) for c in re.findall(r"^Courant Number mean: \S+ max: (\S+)", r.log, re.M)]
    bounds = r.alpha_bounds()
    vol = r.volume()
    drift = float(np.max(np.abs(vol[:, 1] / vol[0, 1] - 1)))
    front = r.front()[:, 1].max() / A
    print(f"dam break: max Courant {max(courant):.2f}, alpha in [{bounds[:, 1].min():.1e}, "
          f"1 + {bounds[:, 2].max() - 1:.1e}], volume drift {drift:.1e}, front {front:.1f} a, {r.steps()} steps")
    assert max(courant) < 1.0  # observed 0.63
    # the limiter of a cell's outflows keeps alpha in [0, 1] also where phi is only
    # divergence-free to the solver's tolerance (observed exactly 0 and 1)
    assert bounds[:, 1].min() >= -ROUND_OFF and bounds[:, 2].max() <= 1 + ROUND_OFF
    # volume: the closed tank's div(phi) (pressure tolerance), observed 2.7e-9
    assert drift < 1e-6
    assert front > 6  # the column collapsed and ran (observed 14.9 a: the far wall)
