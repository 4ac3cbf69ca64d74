"""Without particles and without constant/demProperties, interIbDemFoam is interFoam:
the v1912 damBreak tutorial gives the same alpha.water at t = 0.1 s."""
import shutil
from pathlib import Path

import numpy as np

from ekijoka._foam import read_internal_field
from foamcase import run

TUTORIAL = "tutorials/multiphase/interFoam/laminar/damBreak/damBreak"


def run_dambreak(src: Path, dest: Path, solver: str, env) -> np.ndarray:
    shutil.copytree(src, dest)
    ctrl = dest / "system/controlDict"
    text = ctrl.read_text()
    for key, value in (("endTime", "0.1"), ("writeInterval", "0.1"), ("writePrecision", "17")):
        lines = [f"{key} {value};" if l.split()[:1] == [key] else l for l in text.splitlines()]
        text = "\n".join(lines) + "\n"
    ctrl.write_text(text)
    shutil.copy(dest / "0/alpha.water.orig", dest / "0/alpha.water")
    run(["blockMesh"], dest, env)
    run(["setFields"], dest, env)
    run([solver], dest, env)
    return read_internal_field(dest / "0.1/alpha.water")


def test_dambreak_matches_stock_interfoam(tmp_path, foam_env):
    src = Path(foam_env["WM_PROJECT_DIR"]) / TUTORIAL
    stock = run_dambreak(src, tmp_path / "interFoam", "interFoam", foam_env)
    ours = run_dambreak(src, tmp_path / "interIbDemFoam", "interIbDemFoam", foam_env)
    assert stock.size == ours.size == 2268
    # The water has moved by 0.1 s (a real comparison, not of two initial fields) ...
    initial = read_internal_field(tmp_path / "interFoam/0/alpha.water")
    assert np.abs(stock - initial).max() > 0.5
    # ... and both solvers agree far below the alpha solver tolerance (1e-8 in the
    # tutorial's fvSolution): same fragments, same flags as Debian's build.
    assert np.abs(stock - ours).max() < 1e-10
