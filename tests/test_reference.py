"""The reference data (issue 15 item 1): a fresh clone with nothing beside it sets up every
case from the published numbers in the code; without the folder of digitised curves
(EKIJOKA_REFERENCE pointing at a folder that does not exist simulates that), the lookup
returns None, each curve's comparison says so in one line and nothing raises. No solver."""
import numpy as np
import pytest
from foamlib import FoamFile

from ekijoka.bench.dambreak import REFERENCE, A, T_SCALE, DamBreakRun, reference
from ekijoka.readers import candidate_dir, reference_dir, reference_note
from ekijoka.bench.settling import (D_P, TENCATE_CASES, SettlingResult, read_csv, tencate_arrival, tencate_case,
                                    tencate_fluid, tencate_reference)
from ekijoka.cli import main


@pytest.fixture
def absent(tmp_path, monkeypatch):
    """The reference folder made absent: EKIJOKA_REFERENCE names a folder that does not exist."""
    missing = tmp_path / "no-reference"
    monkeypatch.setenv("EKIJOKA_REFERENCE", str(missing))
    return missing


def note_lines(err):
    return [l for l in err.splitlines() if l.startswith("ekijoka: note: reference curve")]


def test_absent_reference_returns_none_with_one_note_per_curve(absent, capsys):
    assert candidate_dir() == absent and reference_dir() is None
    assert tencate_reference("E2", "velocity") is None
    assert tencate_reference("E2", "velocity") is None      # asked again: no second note
    assert reference() is None
    assert np.isnan(tencate_arrival("E2"))
    lines = note_lines(capsys.readouterr().err)
    assert len(lines) == 3, lines                           # E2 velocity, dam break, E2 gap
    assert all(f"(looked in {absent}; set EKIJOKA_REFERENCE); comparison skipped" in l for l in lines)
    assert "tenCate2002_E2_*_velocity_vs_time.csv" in lines[0] and REFERENCE in lines[1]


def test_ten_cate_cases_need_no_folder(absent, tmp_path, capsys):
    """The case set-up takes the paper's numbers (ten Cate et al. 2002, Table 1) from the code."""
    e2 = tencate_fluid("E2")
    assert (e2["rho"], e2["u_inf"]) == (965.0, 0.06)
    assert e2["nu"] == 2.1969e-4 and e2["Re"] == pytest.approx(4.1, abs=0.01)
    assert [round(tencate_fluid(c)["Re"], 1) for c in TENCATE_CASES] == [1.5, 4.1, 11.6, 31.8]
    c = tencate_case(tmp_path / "E1", "E1", res=6, end_time=0.01)
    water = FoamFile(c.root / "constant/transportProperties")["water"]
    assert (water["nu"], water["rho"]) == (0.00038454, 970.0)
    assert note_lines(capsys.readouterr().err) == []        # set-up reads no curve


def test_settling_measures_without_the_curve(absent):
    t = np.linspace(0, 0.8, 81)
    vz = -0.057 * (1 - np.exp(-t / 0.05))
    r = SettlingResult("E2", 4, t, 0.1275 + np.cumsum(vz) * 0.01, vz, wall=1.0)
    assert np.isnan(r.velocity_error()) and np.isnan(r.terminal_error()) and np.isnan(r.gap_time_error())
    # the published terminal speed needs no folder: 0.057 against u_inf 0.06
    assert r.terminal_error_published() == pytest.approx(-0.05, abs=1e-6)


def fake_dam_break(root, fronts):
    """A damBreakWaterAir run's front samples only: (t, x_front) each as an alpha profile."""
    x = (np.arange(60) + 0.5) * 15 * A / 60
    for t, xf in fronts:
        d = root / "postProcessing/front" / f"{t:g}"
        d.mkdir(parents=True)
        np.savetxt(d / "bottom_alpha.water.xy", np.c_[x, np.clip(0.5 + (xf - x) / 0.06, 0, 1)])
    return root


def test_surge_front_plot_without_the_curve(absent, tmp_path, capsys):
    """The damBreakWaterAir case's last step (ekijoka surge-front .): the plot of the run's
    front alone, one note, exit 0."""
    case = fake_dam_break(tmp_path / "db", [(0.01, 1.05 * A), (0.05, 1.4 * A)])
    assert DamBreakRun(case, 0, "").front_error().shape == (0, 3)
    assert main(["surge-front", str(case)]) == 0
    out, err = capsys.readouterr()
    assert len(note_lines(err)) == 1 and REFERENCE in err
    assert (case / "plots/surge_front.png").stat().st_size > 0
    assert "2 samples, front at 1.400 a" in out and "no experiment to compare" in out


def present_or_skip(curve):
    if reference_dir() is None:
        pytest.skip(reference_note(curve))


def test_published_table_matches_the_shared_case_file():
    """Where the folder is there: the numbers in the code are those of its ten Cate table."""
    present_or_skip("tenCate2002_cases.csv")
    header, table = read_csv(reference_dir() / "tenCate2002_cases.csv")
    rows = {r[0]: dict(zip(header, r)) for r in table}
    assert sorted(rows) == sorted(TENCATE_CASES)
    for case, (rho, mu, u_inf) in TENCATE_CASES.items():
        rec = rows[case]
        assert (float(rec["rho_f_kg_m3"]), float(rec["mu_f_Pa_s"]), float(rec["u_inf_exp_m_s"])) == (rho, mu, u_inf)
        assert tencate_fluid(case)["nu"] == float(rec["nu_f_m2_s"])
        assert (float(rec["d_p_m"]), float(rec["rho_p_kg_m3"])) == (D_P, 1120.0)


def test_present_reference_curves_are_read(tmp_path, capsys):
    present_or_skip(REFERENCE)
    ref = reference()
    assert ref.shape[1] == 2 and np.all(np.diff(ref[:, 0]) > 0)
    v = tencate_reference("E2", "velocity")
    assert -v[:, 1].max() > 0 and 0.5 < tencate_arrival("E2") < 3.0
    case = fake_dam_break(tmp_path / "db", [(t, A * (1 + 20 * t)) for t in np.arange(0.01, 0.31, 0.01)])
    err = DamBreakRun(case, 0, "").front_error()
    assert len(err) > 0 and np.all(err[:, 0] <= 0.3 * T_SCALE)
    assert main(["surge-front", str(case)]) == 0
    out, err = capsys.readouterr()
    assert "measured points" in out and note_lines(err) == []


class _KeepOpen:
    """pyplot whose figures stay open after the command's close, for the test to read."""
    def __init__(self):
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        self.plt, self.figs = plt, []

    def subplots(self, *args, **kw):
        fig, ax = self.plt.subplots(*args, **kw)
        self.figs.append(fig)
        return fig, ax

    def close(self, fig):
        pass

    def texts(self):
        out = [t.get_text() for f in self.figs for a in f.axes for t in a.texts]
        for f in self.figs:
            self.plt.close(f)
        return out


NAN = float("nan")


def test_bench_outputs_without_the_curve(absent, tmp_path):
    """bench-dambreak's and bench-settling's tables print n/a where the reference is
    missing (not nan), their empty error-against-cost panels say why in text, and the
    progress lines print plain numbers (no np.float64(...))."""
    from ekijoka.commands._format import plain
    from ekijoka.commands.bench_dambreak import table, write_pareto
    from ekijoka.commands.bench_settling import write_accuracy_cost
    row = dict(method="MULES", mesh="60x12", cells_per_a=4, front_rms=NAN, front_bias=NAN, front_max_rel=NAN,
               shifted_rms=NAN, shift_T=NAN, shifted_max_rel=NAN, least_max_rel=NAN, least_max_T=NAN, points=0, volume_drift=1.6e-7,
               alpha_min=-1.3e-17, alpha_max=1.00000003, max_courant=0.25, steps=508, end_time=0.5,
               wall_s=2.6, cpu_s=1.6, p_iterations=32501)
    t = table([row])
    assert "nan" not in t and "| n/a | n/a | n/a | n/a |" in t and "| 1.6e-07 |" in t
    plt = _KeepOpen()
    write_pareto(tmp_path, [row], None, plt)
    assert "nan" not in (tmp_path / "pareto.md").read_text()
    assert any(t.startswith("no reference curve") for t in plt.texts())
    plt = _KeepOpen()
    write_accuracy_cost(tmp_path / "accuracy_cost.png", [dict(test="tenCate E2", resolution="d/h=4", error=NAN,
                                                              wall_s=70.0)], 1, plt)
    assert any(t.startswith("no reference curve") for t in plt.texts())
    assert plain(dict(Cd_CGW=np.float64(4.25812), steps=np.int64(508), error=np.nan, test="tenCate E2")) \
        == "Cd_CGW=4.258, steps=508, error=n/a, test=tenCate E2"
