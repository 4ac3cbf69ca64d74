"""`ekijoka bench-advection --quick` writes its table and plots, with sensible numbers."""
import csv

from ekijoka.cli import main


def test_bench_advection_quick(tmp_path, foam_env, monkeypatch, capsys):
    for key, value in foam_env.items():  # the command runs culAdvectionFoam from PATH
        monkeypatch.setenv(key, value)
    out = tmp_path / "bench"
    assert main(["bench-advection", str(out), "--quick"]) == 0
    for name in ("results.csv", "results.md", "error_vs_cells.png", "error_vs_walltime.png"):
        assert (out / name).stat().st_size > 0, name
    assert not (out / "cases").exists()  # removed unless --keep-cases
    rows = list(csv.DictReader(open(out / "results.csv")))
    assert len(rows) == 2 * 4 * 2  # 1-D and 2-D, four methods, two meshes
    err = {(r["case"], r["method"], int(r["n"])): float(r["l2_error"]) for r in rows}
    for case in ("1-D", "2-D"):
        # third order from 16 to 32 cells per direction (observed 2.96-2.98; 2.7 as in the order test)
        order = [float(r["order"]) for r in rows if r["case"] == case and r["method"] == "CUL"][1]
        assert order >= 2.7
        # on the same mesh CUL beats linearUpwind beats upwind (observed 4-7x and 20x apart)
        assert err[(case, "CUL", 32)] < err[(case, "linearUpwind", 32)] < err[(case, "upwind", 32)]
    assert "| 2-D | CUL |" in capsys.readouterr().out
