"""`ekijoka bench-vof --quick` writes its table and plots, with sensible numbers."""
import csv

from ekijoka.cli import main


def test_bench_vof_quick(tmp_path, foam_env, monkeypatch, capsys):
    for key, value in foam_env.items():  # the command runs vofAdvectionFoam from PATH
        monkeypatch.setenv(key, value)
    out = tmp_path / "bench"
    assert main(["bench-vof", str(out), "--quick", "--benchmarks", "zalesak"]) == 0
    for name in ("results.csv", "results.md", "shapes.png", "error_vs_walltime.png"):
        assert (out / name).stat().st_size > 0, name
    assert not (out / "cases").exists()  # removed unless --keep-cases
    rows = list(csv.DictReader(open(out / "results.csv")))
    assert len(rows) == 4 * 2  # four methods, two meshes
    row = {(r["method"], int(r["n"])): r for r in rows}
    # isoAdvector converges: E1 falls from 16^2 to 32^2 (observed 1.8e-2 -> 8.8e-3)
    assert float(row[("isoAdvector", 32)]["e1"]) < 0.7 * float(row[("isoAdvector", 16)]["e1"])
    # the closed box keeps the volume of the conservative methods (observed <= 2e-11)
    for m in ("MULES", "isoAdvector", "CUL", "CULtangent"):
        assert float(row[(m, 32)]["max_volume_error"]) < 1e-9, m
    # isoAdvector and CULtangent are sharp (about one cell, observed 1.06 and 1.04), CUL
    # the most diffuse
    assert float(row[("isoAdvector", 32)]["thickness"]) < 1.5 < float(row[("CUL", 32)]["thickness"])
    assert float(row[("CULtangent", 32)]["thickness"]) < 1.5
    assert "| zalesak | CULtangent |" in capsys.readouterr().out
