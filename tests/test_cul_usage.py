"""Using the scheme and the application: a stock solver loads CUL through controlDict libs;
culAdvectionFoam refuses bad controls with one clear line."""
import subprocess

import numpy as np

from advectioncase import periodic_case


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
    (root / "constant").mkdir(exist_ok=True)
    (root / "constant/transportProperties").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary; object transportProperties; }\n"
        "DT 0;\n")
    (root / "system/fvSolution").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary; object fvSolution; }\n"
        "solvers { T { solver PBiCGStab; preconditioner DILU; tolerance 1e-12; relTol 0; } }\n"
        "SIMPLE { nNonOrthogonalCorrectors 0; }\n")
    controls = (root / "system/controlDict").read_text().replace("culAdvectionFoam", "scalarTransportFoam")
    (root / "system/controlDict").write_text(controls)
    assert run(["blockMesh"], case, foam_env).returncode == 0
    proc = run(["scalarTransportFoam"], case, foam_env)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    # the scheme ran (implicit upwind part + CUL correction), and T stayed finite
    T = case.result()
    assert np.all(np.isfinite(T)) and np.abs(T).max() < 1.5


def test_without_libs_the_scheme_is_unknown(tmp_path, foam_env):
    case = write_case(tmp_path)
    controls = (case.root / "system/controlDict").read_text().replace('libs ("libculSchemes.so");', "")
    (case.root / "system/controlDict").write_text(controls)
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
    solution = (case.root / "system/fvSolution").read_text().replace("directionalSplitting", "directionalSpliting")
    (case.root / "system/fvSolution").write_text(solution)
    assert run(["blockMesh"], case, foam_env).returncode == 0
    proc = run(["culAdvectionFoam"], case, foam_env)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "directionalSpliting: unknown key" in out and "directionalSplitting" in out
