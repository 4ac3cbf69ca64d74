"""interIbDemFoam with a vofAdvection method named in fvSolution: `method MULES` is
interFoam's own alpha equation to the bit, and every method runs the v1912 damBreak
tutorial (real water and air densities) keeping the water volume and alpha in [0, 1]."""
import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from ekijoka.readers import read_internal_field
from ekijoka.cases import run

TUTORIAL = "tutorials/multiphase/interFoam/laminar/damBreak/damBreak"
END = 0.05  # s: the column has started to collapse (alpha changes by > 0.5 somewhere)


def dambreak(src: Path, dest: Path, env, method=None, extra="") -> Path:
    shutil.copytree(src, dest)
    ctrl = dest / "system/controlDict"
    text = ctrl.read_text()
    for key, value in (("endTime", str(END)), ("writeInterval", str(END)), ("writePrecision", "17"),
                       ("maxAlphaCo", "0.5")):
        text = re.sub(rf"^{key}\s+\S+;", f"{key} {value};", text, flags=re.M)
    ctrl.write_text(text)
    if method:
        fv = dest / "system/fvSolution"
        fv.write_text(fv.read_text().replace("nAlphaCorr      2;", f"method {method}; nAlphaCorr 2; {extra}", 1))
    shutil.copy(dest / "0/alpha.water.orig", dest / "0/alpha.water")
    run(["blockMesh"], dest, env)
    run(["setFields"], dest, env)
    proc = run(["interIbDemFoam"], dest, env)
    (dest / "log.interIbDemFoam").write_text(proc.stdout)
    return dest


def volumes(case: Path) -> np.ndarray:
    """'vofAdvection: phase-1 volume ...' (17 digits) of each time step."""
    text = (case / "log.interIbDemFoam").read_text()
    values = [float(v) for v in re.findall(r"vofAdvection: phase-1 volume (\S+)", text)]
    assert values, "no volume lines in the log"
    return np.array(values)


@pytest.fixture(scope="module")
def stock(tmp_path_factory, foam_env):
    src = Path(foam_env["WM_PROJECT_DIR"]) / TUTORIAL
    return dambreak(src, tmp_path_factory.mktemp("db") / "stock", foam_env)


def test_method_mules_is_stock_interfoam(stock, tmp_path, foam_env):
    src = Path(foam_env["WM_PROJECT_DIR"]) / TUTORIAL
    ours = dambreak(src, tmp_path / "mules", foam_env, "MULES")
    a = read_internal_field(stock / f"{END:g}/alpha.water")
    b = read_internal_field(ours / f"{END:g}/alpha.water")
    initial = read_internal_field(stock / "0/alpha.water")
    assert np.abs(a - initial).max() > 0.5  # the water has moved
    print(f"damBreak, method MULES - stock: {np.abs(a - b).max():.1e}")
    # Same operations in the same order as interFoam's alphaEqn.H (MULESCorr yes, 2 passes)
    assert np.abs(a - b).max() < 1e-12, np.abs(a - b).max()


@pytest.mark.parametrize("method", ("isoAdvector", "CUL", "CULtangent"))
def test_methods_run_the_dambreak(stock, tmp_path, foam_env, method):
    src = Path(foam_env["WM_PROJECT_DIR"]) / TUTORIAL
    case = dambreak(src, tmp_path / method, foam_env, method)
    alpha = read_internal_field(case / f"{END:g}/alpha.water")
    initial = read_internal_field(stock / "0/alpha.water")
    assert np.isfinite(alpha).all()
    assert np.abs(alpha - initial).max() > 0.5
    assert alpha.min() >= -1e-6 and alpha.max() <= 1 + 1e-6, (alpha.min(), alpha.max())
    v = volumes(case)
    drift = np.abs(v - v[0]).max() / v[0]
    print(f"damBreak {method}: alpha in [{alpha.min():.1e}, 1 + {alpha.max() - 1:.1e}], volume drift {drift:.1e}")
    # No water reaches the open top by END, so the volume is kept, to the pressure
    # solver's tolerance (all three are conservative)
    assert drift < 1e-6, drift
