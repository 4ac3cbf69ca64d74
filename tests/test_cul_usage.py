"""Using the scheme and the application: a stock solver loads CUL through controlDict libs;
culAdvectionFoam refuses bad controls with one clear line."""
import subprocess

import numpy as np
from foamlib import FoamFile

from advectioncase import periodic_case
from ekijoka.cases import foam_file


def write_case(tmp_path, **kw):
    case = periodic_case(tmp_path / "case", (16,), (0.5,), steps=3, **kw)
    x, _, _ = case.centres()
    case.write(np.sin(2 * np.pi * x))
    return case


def run(cmd, case, env):
    return subprocess.run(cmd, cwd=case.root, env=env, capture_output=True, text=True, timeout=300)


def test_stock_scalar_transport_foam_loads_cul(tmp_path, foam_env):
    case = write_case(tmp_path)
    root = case.root
    foam_file(root / "constant/transportProperties", {"DT": 0})
    foam_file(root / "system/fvSolution", {
        "solvers": {"T": {"solver": "PBiCGStab", "preconditioner": "DILU", "tolerance": 1e-12, "relTol": 0}},
        "SIMPLE": {"nNonOrthogonalCorrectors": 0}})
    FoamFile(root / "system/controlDict")["application"] = "scalarTransportFoam"
    assert run(["blockMesh"], case, foam_env).returncode == 0
    proc = run(["scalarTransportFoam"], case, foam_env)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    # the scheme ran (implicit upwind part + CUL correction), and T stayed finite
    T = case.result()
    assert np.all(np.isfinite(T)) and np.abs(T).max() < 1.5


def test_without_libs_the_scheme_is_unknown(tmp_path, foam_env):
    case = write_case(tmp_path)
    del FoamFile(case.root / "system/controlDict")["libs"]
    assert run(["blockMesh"], case, foam_env).returncode == 0
    proc = run(["culAdvectionFoam"], case, foam_env)
    assert proc.returncode != 0
    assert "scheme CUL is not loaded; fix: add libs (\"libculSchemes.so\")" in proc.stdout + proc.stderr


def test_rk3_with_cul_is_refused(tmp_path, foam_env):
    case = write_case(tmp_path, integration="RK3")
    assert run(["blockMesh"], case, foam_env).returncode == 0
    proc = run(["culAdvectionFoam"], case, foam_env)
    assert proc.returncode != 0
    assert "CUL already integrates over deltaT" in proc.stdout + proc.stderr


def test_unknown_advection_key_is_refused(tmp_path, foam_env):
    case = write_case(tmp_path)
    with FoamFile(case.root / "system/fvSolution") as solution:     # a misspelt key
        solution["advection", "directionalSpliting"] = solution["advection", "directionalSplitting"]
        del solution["advection", "directionalSplitting"]
    assert run(["blockMesh"], case, foam_env).returncode == 0
    proc = run(["culAdvectionFoam"], case, foam_env)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "directionalSpliting: unknown key" in out and "directionalSplitting" in out
