"""The ekijoka Python package: reading outputs (CSV and, through meshio, VTK), cloning
cases, and the plot command."""
import numpy as np
import pytest

import ekijoka
import ekijoka.cases
import ekijoka.readers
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


def dump_frame(step, rows, box="pp ff pp"):
    head = (f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{len(rows)}\nITEM: BOX BOUNDS {box}\n"
            "0 0.1\n0 0.2\n0 0.3\nITEM: ATOMS id x y z radius\n")
    return head + "".join(" ".join(map(str, r)) + "\n" for r in rows)


def test_dump_reader_frames_columns_and_a_cut_last_frame(tmp_path):
    """The one LIGGGHTS dump reader: every snapshot with its step, box and columns by name;
    the last snapshot of a run killed while writing it is left out; a missing column is
    named with the file and line."""
    path = tmp_path / "positions.dump"
    first = dump_frame(0, [(2, 0.05, 0.1, 0.15, 0.01), (1, 0.02, 0.1, 0.15, 0.01)])
    second = dump_frame(100, [(1, 0.03, 0.1, 0.15, 0.01), (2, 0.06, 0.1, 0.15, 0.01)])
    path.write_text(first + second + second[:second.index("ITEM: ATOMS") + 30])   # cut mid-frame
    frames = ekijoka.readers.read_dump(path)
    assert [f.step for f in frames] == [0, 100] and len(frames[0]) == 2
    assert frames[0].periodic == (True, False, True)
    np.testing.assert_array_equal(frames[0].hi, [0.1, 0.2, 0.3])
    np.testing.assert_array_equal(frames[0]["x"], [0.05, 0.02])
    np.testing.assert_array_equal(frames[0].rows("id", "x", by_id=True), [[1, 0.02], [2, 0.05]])
    assert [f.step for f in ekijoka.readers.iter_dump(path)] == [0, 100]
    assert ekijoka.readers.last_frame(path).step == 100
    with pytest.raises(ekijoka.EkijokaError, match=r"positions.dump:9: column 'vx' missing"):
        ekijoka.readers.read_dump(path, columns=("id", "vx"))
    path.write_text("ITEM: TIMESTEP\n0\nnot a dump\n" * 4)
    with pytest.raises(ekijoka.EkijokaError, match=r"positions.dump:1: expected 'ITEM: TIMESTEP'"):
        ekijoka.readers.read_dump(path)


def test_foam_files_round_trip_through_foamlib(tmp_path):
    """Dictionaries (from a dict or OpenFOAM text) and fields written by ekijoka.cases and
    read back by ekijoka.readers: values, macros and nonuniform lists (also of 3 cells,
    which foamlib alone would take for one vector) survive."""
    from foamlib import FoamFile
    ekijoka.cases.foam_file(tmp_path / "system/fvSolution",
                            'solvers { p { solver PCG; tolerance 1e-9; } pFinal { $p; relTol 0; } }\n'
                            'PIMPLE { nCorrectors 2; }\n')
    sol = FoamFile(tmp_path / "system/fvSolution")
    assert sol["solvers", "pFinal"].as_dict() == {"$p": None, "relTol": 0}
    assert sol["PIMPLE", "nCorrectors"] == 2 and sol.class_ == "dictionary"
    values = np.array([0.1, 1 / 3, 2.0])
    ekijoka.cases.write_field(tmp_path / "0/T", "volScalarField", [0, 0, 0, 0, 0, 0, 0], values,
                              {"walls": {"type": "zeroGradient"}})
    np.testing.assert_array_equal(ekijoka.readers.read_internal_field(tmp_path / "0/T"), values)
    u = np.arange(12.0).reshape(4, 3) / 7
    ekijoka.cases.write_field(tmp_path / "0/U", "volVectorField", [0, 1, -1, 0, 0, 0, 0], u,
                              {"walls": {"type": "noSlip"}})
    np.testing.assert_array_equal(ekijoka.readers.read_internal_field(tmp_path / "0/U"), u)
    ekijoka.cases.write_field(tmp_path / "0/V", "volVectorField", [0, 1, -1, 0, 0, 0, 0], (1, 2, 3),
                              {"walls": {"type": "noSlip"}})
    np.testing.assert_array_equal(ekijoka.readers.read_internal_field(tmp_path / "0/V", 2), [[1, 2, 3]] * 2)
    with pytest.raises(ekijoka.EkijokaError, match="0/V: internalField is uniform; give n_cells"):
        ekijoka.readers.read_internal_field(tmp_path / "0/V")
