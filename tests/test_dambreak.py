"""Stability of the real-property dam break (issue 3, acceptance "Stability"): Martin &
Moyce's column (a = 2.25 in, n^2 = 2) of real water in real air collapses in the closed
15a x 3a tank of openfoam-cases/damBreakWaterAir, coarse (4 cells per a), for 1 s of
physical time at maximum Courant 0.5: the surge crosses the tank (0.53 s), hits the far
wall and runs up it. Every volume-fraction method of interIbDemFoam, and the momentum
and density options of UEqn.H, must get through without NaN, keep alpha within
[-1e-6, 1 + 1e-6] when the method is bounded and keep the water volume to 0.1 % when it
is conservative (the tank is closed, so any change of volume is the method's). Also
bench-dambreak's pointwise front error, on made-up fronts with known answers."""
import re

import numpy as np
import pytest

from ekijoka.bench.dambreak import A, METHODS, T_SCALE, DamBreakRun, reference
from ekijoka.commands.bench_dambreak import summarise

N = 4                 # cells per column width: 60 x 12 cells, h = 14 mm
END = 1.0             # s of physical time
BOUND_TOL = 1e-6      # the bound on alpha
DRIFT_TOL = 1e-3      # the 0.1 % on the water volume

# (method, extra fvSolution entries, extra fvSchemes entries)
# (the seed preset's own run, with tighter bounds: test_seed_method.py)
VARIANTS = [(m, {}, {}) for m, spec in METHODS.items() if spec["solver"] == "interIbDemFoam" and m != "seed"] + [
    ("MULES", {"PIMPLE/momentumAdvection": "explicit"}, {"divSchemes/div(rhoPhi,U)": "Gauss CUL"}),
    ("MULES", {}, {"divSchemes/div(rhoPhi,U)": "Gauss CUL"}),
    ("MULES", {"PIMPLE/densitySmoothing": "2"}, {}),
]


def variant_id(v):
    method, sol, sch = v
    extra = [f"{k.split('/')[-1]}={val}" for k, val in {**sol, **sch}.items()]
    return "-".join([method] + extra).replace(" ", "")


@pytest.mark.parametrize("variant", VARIANTS, ids=variant_id)
def test_real_property_dam_break_one_second(tmp_path, foam_env, variant, record_property):
    method, sol, sch = variant
    r = DamBreakRun.create(tmp_path / "db", N, method, end_time=END, env=foam_env, fv_solution=sol,
                           fv_schemes=sch, max_co=0.5, max_delta_t=0.01)
    r.run(foam_env)
    assert r.returncode == 0, r.log[-3000:]
    assert not r.has_nan(), "NaN in the log"
    assert r.end_time() == pytest.approx(END, abs=1e-9)

    courant = [float(c) for c in re.findall(r"^Courant Number mean: \S+ max: (\S+)", r.log, re.M)]
    # maxCo 0.5 sets each step from the velocity before it; the Courant number of the
    # velocity after it is what the log prints (up to 0.64 in these runs). It must stay
    # below 1, the limit of the explicit schemes: a spike past it is an instability.
    record_property("max_courant", max(courant))
    # the explicit step too: it advects the velocity, clipped to its stencil (the step it
    # replaced, rho U in sweeps, spiked to 260 here)
    assert max(courant) < 1.0

    bounds = r.alpha_bounds()
    vol = r.volume()
    drift = float(np.max(np.abs(vol[:, 1] / vol[0, 1] - 1)))
    record_property("volume_drift", drift)
    print(f"{variant_id(variant)}: water volume drift {drift:.2e}, alpha in "
          f"[{bounds[:, 1].min():.2e}, 1{bounds[:, 2].max() - 1:+.2e}], max Courant {max(courant):.2f}, "
          f"{r.steps()} steps, {r.wall:.1f} s")
    assert np.all(np.isfinite(bounds[:, 1:]))
    if METHODS[method]["bounded"]:
        assert bounds[:, 1].min() >= -BOUND_TOL
        assert bounds[:, 2].max() <= 1 + BOUND_TOL
    if METHODS[method]["conservative"]:
        assert drift < DRIFT_TOL

    # the column did collapse and run: the front passed 6a (it starts at 1a). On this mesh
    # the surge gets thinner than a cell near 9a and the coarse fronts of CUL and MULES
    # stall there (9.1a for CUL), so a farther bound would test the mesh, not stability
    front = r.front()
    record_property("max_front_over_a", front[:, 1].max() / 0.05715)
    assert front[:, 1].max() > 6 * 0.05715


def test_bad_density_and_momentum_options(tmp_path, foam_env):
    """Each bad option gives one error line naming the file, the key and the fix."""
    for entry, value, key in (("PIMPLE/momentumAdvection", "semiLagrangian", "PIMPLE.momentumAdvection"),
                              ("PIMPLE/densitySmoothing", "-1", "PIMPLE.densitySmoothing")):
        r = DamBreakRun.create(tmp_path / key, N, "MULES", end_time=0.01, env=foam_env,
                               fv_solution={entry: value})
        r.run(foam_env)
        errors = [l for l in r.log.splitlines() if l.startswith("ekijoka: error:")]
        assert r.returncode == 1
        assert len(errors) == 1 and f"system/fvSolution: {key}:" in errors[0] and "fix:" in errors[0], r.log[-2000:]


def cul_symbol(c, theta):
    """Amplification factor of one explicit 1-D CUL step (u > 0, Courant c), MET. §1."""
    w = (-c * (1 - c * c) / 6, c * (1 + c) * (2 - c) / 2, (1 - c * c) * (2 - c) / 2, -c * (1 - c) * (2 - c) / 6)
    return sum(wk * np.exp(1j * k * theta) for wk, k in zip(w, (-2, -1, 0, 1)))


def test_cul_momentum_implicit_is_stable_but_diffusive():
    """Why momentumAdvection explicit exists. Von Neumann on a 2-D diagonal flow (c per
    direction): in interFoam's implicit UEqn (fvm::div: implicit upwind, the CUL face value
    as a deferred correction from U^n) the step G = (1 + A_up - A_CUL)/(1 + A_up) is
    stable without sweeps for every c <= 1, while the explicit unsplit step grows (1.28 at
    c = 0.5, METHODS.md). But the implicit form damps a 16-cell wave far more than the
    explicit step: the c-terms of CUL assume forward Euler and add their diffusion to
    backward Euler's."""
    th = np.linspace(-np.pi, np.pi, 181)
    tx, ty = np.meshgrid(th, th)
    for c in (0.1, 0.25, 0.5, 0.75, 1.0):
        a_cul = (1 - cul_symbol(c, tx)) + (1 - cul_symbol(c, ty))
        a_up = c * (1 - np.exp(-1j * tx)) + c * (1 - np.exp(-1j * ty))
        assert np.abs((1 + a_up - a_cul) / (1 + a_up)).max() <= 1 + 1e-12
        if c >= 0.25:
            assert np.abs(1 - a_cul).max() > 1.02   # 1.03 at c = 0.25, 1.28 at 0.5
    # amplitude of a 16-cell wave after it has moved one wavelength, 1-D, c = 0.5
    c, th16 = 0.5, 2 * np.pi / 16
    a_up = c * (1 - np.exp(-1j * th16))
    implicit = abs((1 + a_up - (1 - cul_symbol(c, th16))) / (1 + a_up)) ** (16 / c)
    explicit = abs(cul_symbol(c, th16)) ** (16 / c)
    print(f"16-cell wave after one wavelength at c = 0.5: explicit CUL {explicit:.3f}, implicit {implicit:.3f}")
    assert explicit > 0.98 and implicit < 0.35


class _FrontOnly(DamBreakRun):
    """A run that has only a front (Z against T given), for the front measures."""

    def __init__(self, T, Z):
        super().__init__(root=".", n=8, method="CULtangent")
        self._tx = np.column_stack([T / T_SCALE, Z * A])

    def front(self):
        return self._tx

    def volume(self):
        return np.array([[0.0, 1.0], [0.5, 1.0]])

    def alpha_bounds(self):
        return np.array([[0.0, 0.0, 1.0]])

    def max_courant(self):
        return 0.5

    def steps(self):
        return 1

    def end_time(self):
        return 0.5

    def cpu_time(self):
        return 0.0

    def pressure_iterations(self):
        return 0


def test_pointwise_relative_front_error():
    """bench-dambreak's largest relative error is |Z_sim - Z_exp| / Z_exp at the worst of
    the experiment's points, raw and at the start delay of the least rms (issue 14's 5 %
    goal is pointwise). A front 5 % ahead everywhere reads 5 % raw; the experiment's own
    curve started 0.2 earlier reads 0 after the delay, found as T0 = +0.2 (the fit's grid
    is 0.01). Tolerances: round-off of the interpolation, and the T0 grid."""
    ref = reference()
    if ref is None:
        pytest.skip("no Martin & Moyce reference curve (../shared/reference)")
    # the experiment's points (and those 0.2 earlier) among the samples: no kink cut off
    T = np.unique(np.concatenate([np.linspace(0, 9.3, 2001), ref[:, 0], ref[:, 0] - 0.2]))
    ahead = summarise(_FrontOnly(T, 1.05 * np.interp(T, ref[:, 0], ref[:, 1])))
    assert ahead["front_max_rel"] == pytest.approx(0.05, abs=1e-12)
    early = summarise(_FrontOnly(T, np.interp(T + 0.2, ref[:, 0], ref[:, 1])))
    assert early["shift_T"] == pytest.approx(0.2, abs=1e-9)
    assert early["shifted_max_rel"] < 1e-9 and early["shifted_rms"] < 1e-9
    assert early["least_max_T"] == pytest.approx(0.2, abs=1e-9) and early["least_max_rel"] < 1e-9
    assert early["front_max_rel"] > 0.05    # raw, the early start shows
    # the same curve with its first point 6 % ahead: the rms fit keeps T0 = 0.2 and reads
    # 6 % there; the least largest error trades that point against the others, by a
    # delay that puts the first point and the worst later one the same error apart
    bump = np.where(T < ref[0, 0] - 0.2 + 0.3, 0.06 * ref[0, 1] * np.clip(1 - np.abs(T - ref[0, 0] + 0.2) / 0.3, 0, 1), 0)
    first = summarise(_FrontOnly(T, np.interp(T + 0.2, ref[:, 0], ref[:, 1]) + bump))
    assert first["shifted_max_rel"] == pytest.approx(0.06, abs=2e-3)
    assert 0.2 < first["least_max_T"] < 0.3 and first["least_max_rel"] < 0.06 - 1e-3
