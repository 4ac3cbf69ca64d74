"""The ekijoka Python package: reading outputs (CSV and, through meshio, VTK), cloning
cases, and the plot command."""
import numpy as np
import pytest

import ekijoka
from ekijoka.cli import main
from ekijoka.cases import DECK_FOOTER, BoxCase, deck_header, run_solver

HEADER = "time,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz,radius,density\n"


def row(t, pid, z):
    return f"{t},{pid},0.1,0.2,{z}," + ",".join(["0"] * 12) + ",0.005,2500\n"


def test_history_orders_trajectories_by_time(tmp_path):
    csv = tmp_path / "particles.csv"
    csv.write_text(HEADER + row(0.1, 2, 5) + row(0, 1, 1) + row(0, 2, 4) + row(0.1, 1, 2))
    hist = ekijoka.read_particles(csv)
    assert list(hist.ids) == [1, 2]
    np.testing.assert_array_equal(hist.trajectory(2)["z"], [4, 5])
    np.testing.assert_array_equal(hist.at(0.09)["z"], [2, 5])
    with pytest.raises(ekijoka.EkijokaError, match="particle 3"):
        hist.trajectory(3)


def test_bad_header_names_file_and_line(tmp_path):
    csv = tmp_path / "particles.csv"
    csv.write_text("t,id\n0,1\n")
    with pytest.raises(ekijoka.EkijokaError, match=r"particles.csv:1: unexpected header"):
        ekijoka.read_particles(csv)


def test_clone_puts_the_deck_in_DEM(tmp_path):
    dest = ekijoka.clone_case("damBreakGrains", tmp_path / "run")
    assert (dest / "DEM/in.liggghts").is_file()
    assert (dest / "system/controlDict").is_file()
    assert "DEM/in.liggghts" in (dest / "constant/demProperties").read_text()
    with pytest.raises(ekijoka.EkijokaError, match="known cases: .*damBreakGrains"):
        ekijoka.clone_case("noSuchCase", tmp_path / "x")


def test_vtk_output_matches_csv_and_plot_command(tmp_path, foam_env):
    deck = deck_header((0, 0, 0), (0.1, 0.1, 0.1))
    for i, x in enumerate((0.02, 0.05, 0.08)):
        deck += f"create_atoms 1 single {x} 0.05 0.06 units box\n"
    deck += "set group all diameter 0.01 density 2000\n" + DECK_FOOTER
    case = BoxCase(tmp_path / "vtk", deck=deck, end_time=0.02, write_interval=0.01).write()
    run_solver(case.root, foam_env)
    hist = ekijoka.read_particles(case.root / "postProcessing/particles.csv")
    last = hist.at(0.02)
    series = (case.root / "VTK/particles.vtk.series").read_text()
    name = series.split('"name" : "')[-1].split('"')[0]
    vtk = ekijoka.read_particles_vtk(case.root / "VTK" / name)
    np.testing.assert_array_equal(vtk["position"], np.c_[last["x"], last["y"], last["z"]])
    np.testing.assert_array_equal(vtk["velocity"][:, 2], last["vz"])
    np.testing.assert_array_equal(vtk["id"], [1, 2, 3])
    # free fall in water (no hydrodynamic force yet): z = z0 - g t^2 / 2
    np.testing.assert_allclose(last["z"], 0.06 - 0.5 * 9.81 * last["time"] ** 2, rtol=1e-9)

    assert main(["plot", str(case.root)]) == 0
    png = case.root / "plots/particles.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
