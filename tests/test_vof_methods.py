"""The volume-fraction methods of the vofAdvection library, in vofAdvectionFoam with a
prescribed divergence-free flow (stream-function fluxes, closed box): each keeps the
water volume and stays in [0, 1], the tangent (THINC) variant is sharper than plain CUL,
the CUL methods give the same field on 2 ranks, and bad input is one line. CULtangent's
own checks (volume and bounds to 1e-12, convergence, 3-D, dam break) are in
test_vof_thinc.py."""
import numpy as np
import pytest

from ekijoka.cases import RIDER_KOTHE, VofCase, area_fractions, interface_thickness

N = 32
COURANT = 0.5
METHODS = ("MULES", "isoAdvector", "CUL", "CULtangent")


def vortex(root, method, steps=48, extra="", decomposition=(2, 1, 1)):
    """The Rider-Kothe vortex on N^2 for `steps` steps at Courant 0.5 (t = 0.75 of 8):
    a closed box (no flux through the walls), the disk already stretched."""
    case = VofCase(root, n=N, method=method, velocity=RIDER_KOTHE.velocity,
                   delta_t=COURANT / N / RIDER_KOTHE.max_speed, steps=steps, extra_keys=extra,
                   decomposition=decomposition)
    return case.write(area_fractions(RIDER_KOTHE.shape, N))


@pytest.fixture(scope="module")
def runs(tmp_path_factory, foam_env):
    root = tmp_path_factory.mktemp("vof")
    out = {}
    for method in METHODS:
        case = vortex(root / method, method)
        case.run(env=foam_env)
        out[method] = case
    return out


@pytest.mark.parametrize("method", METHODS)
def test_volume_is_kept(runs, method):
    rec = runs[method].record()
    drift = np.abs(rec["volume"] - rec["volume"][0]).max() / rec["volume"][0]
    # The flux is divergence-free to round-off, so the conservative methods keep the
    # volume to round-off (observed <= 1e-10, isoAdvector's own tolerances 1e-8 on the
    # face cut; CULtangent's flux form ~3e-15)
    print(f"{method}: volume drift {drift:.1e}")
    assert drift < 1e-10, drift
    # ... and the shape did move (the test is not of a field at rest)
    moved = np.abs(runs[method].alpha() - area_fractions(RIDER_KOTHE.shape, N)).sum() / N**2
    assert moved > 5e-3, moved


@pytest.mark.parametrize("method", METHODS)
def test_alpha_stays_bounded(runs, method):
    rec = runs[method].record()
    print(f"{method}: alpha in [{rec['min'].min():.1e}, 1 + {rec['max'].max() - 1:.1e}]")
    assert rec["min"].min() >= -1e-6 and rec["max"].max() <= 1 + 1e-6, (rec["min"].min(), rec["max"].max())


def test_tangent_is_sharper_than_cul(runs):
    perimeter = RIDER_KOTHE.perimeter  # of the initial circle; the stretched one is longer,
    # the same for both methods, so the ratio is what counts
    cul = interface_thickness(runs["CUL"].alpha(), N, perimeter)
    tangent = interface_thickness(runs["CULtangent"].alpha(), N, perimeter)
    print(f"interface cells per cell of perimeter: CUL {cul:.2f}, CULtangent {tangent:.2f}")
    assert tangent < 0.6 * cul, (cul, tangent)


@pytest.mark.parametrize("method", ("CUL", "CULtangent"))
def test_two_ranks_match_serial(runs, tmp_path, foam_env, method):
    # x-split: the sweeps, the CUL stencil, CULtangent's upwind profiles and outflow
    # limiter cross the processor boundary in the middle of the vortex
    case = vortex(tmp_path / method, method)
    case.run(env=foam_env, nprocs=2)
    serial = runs[method].alpha()
    diff = np.abs(case.alpha() - serial).max()
    print(f"{method}: 2 ranks - serial {diff:.1e}")
    assert diff < 1e-10, diff


def _error_line(proc):
    lines = [l for l in (proc.stdout + proc.stderr).splitlines() if l.startswith("ekijoka: error:")]
    assert proc.returncode != 0 and len(lines) == 1, proc.stdout[-2000:] + proc.stderr[-2000:]
    return lines[0]


@pytest.mark.parametrize("method, extra, words", [
    ("CULL", "", ("solvers.alpha.water.method", "unknown method 'CULL'", "CULtangent")),
    ("CUL", "volumeCorection no;", ("solvers.alpha.water.volumeCorection", "unknown key")),
    ("CULtangent", "epsilon 0.7;", ("solvers.alpha.water.epsilon", "(1e-12, 0.5)")),
    ("CULtangent", "beta -1;", ("solvers.alpha.water.beta", "(0, 1000)")),
])
def test_bad_input_is_one_line(tmp_path, foam_env, method, extra, words):
    import subprocess

    case = vortex(tmp_path / "bad", method, steps=1, extra=extra)
    subprocess.run(["blockMesh"], cwd=case.root, env=foam_env, capture_output=True, check=True)
    proc = subprocess.run(["vofAdvectionFoam"], cwd=case.root, env=foam_env, capture_output=True, text=True)
    line = _error_line(proc)
    assert "system/fvSolution" in line and "fix:" in line
    for w in words:
        assert w in line, line
