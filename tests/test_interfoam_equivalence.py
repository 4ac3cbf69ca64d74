"""Without particles, interIbDemFoam is interFoam: the v1912 damBreak tutorial, declared
as a water-air scene without particles (constant/sceneProperties), gives the same
alpha.water at t = 0.1 s, opens no LIGGGHTS and spends no time in the other parts."""
import shutil
from pathlib import Path

import numpy as np

from ekijoka.readers import read_internal_field
from ekijoka.cases import foam_file, run
from test_scene_effects import progress, step_times

TUTORIAL = "tutorials/multiphase/interFoam/laminar/damBreak/damBreak"


SCENE = ("fluid waterAir;\nparticles none;\ncoupling none;\nsurfaceTension on;\n"
         "gravity (0 -9.81 0);\n")


def run_dambreak(src: Path, dest: Path, solver: str, env, scene=None):
    shutil.copytree(src, dest)
    if scene:
        foam_file(dest / "constant/sceneProperties", scene)
    ctrl = dest / "system/controlDict"
    text = ctrl.read_text()
    for key, value in (("endTime", "0.1"), ("writeInterval", "0.1"), ("writePrecision", "17")):
        lines = [f"{key} {value};" if l.split()[:1] == [key] else l for l in text.splitlines()]
        text = "\n".join(lines) + "\n"
    ctrl.write_text(text)
    shutil.copy(dest / "0/alpha.water.orig", dest / "0/alpha.water")
    run(["blockMesh"], dest, env)
    run(["setFields"], dest, env)
    log = run([solver], dest, env).stdout
    return read_internal_field(dest / "0.1/alpha.water"), log


def test_dambreak_matches_stock_interfoam(tmp_path, foam_env):
    src = Path(foam_env["WM_PROJECT_DIR"]) / TUTORIAL
    stock, _ = run_dambreak(src, tmp_path / "interFoam", "interFoam", foam_env)
    ours, log = run_dambreak(src, tmp_path / "interIbDemFoam", "interIbDemFoam", foam_env, SCENE)
    assert stock.size == ours.size == 2268
    # The water has moved by 0.1 s (a real comparison, not of two initial fields) ...
    initial = read_internal_field(tmp_path / "interFoam/0/alpha.water")
    assert np.abs(stock - initial).max() > 0.5
    # ... and both solvers agree far below the alpha solver tolerance (1e-8 in the
    # tutorial's fvSolution): same fragments, same flags as Debian's build.
    assert np.abs(stock - ours).max() < 1e-10
    # the declared scene, and only the fluid ran: no LIGGGHTS, zero time in the other parts
    assert "ekijoka: scene: fluid waterAir, particles none, coupling none, surfaceTension on" in log
    assert "LIGGGHTS" not in log and not (tmp_path / "interIbDemFoam/log.liggghts").exists()
    rows = step_times(log)
    assert rows and all(r["DEM"] == r["exchange"] == r["IB"] == 0 < r["fluid"] for r in rows)
    assert progress(log)[-1][2] == 100.0
