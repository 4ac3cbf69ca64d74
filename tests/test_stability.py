"""The stability suite (issue 6, item 1): the hard moments where coupled solvers blow up,
coarse (2D, d/h = 4, real water and air), each checked for boundedness in numbers.
The cases are ekijoka.cases.hard (also run by `ekijoka hard-cases OUTDIR`).

Bounds shared by every case, and why:
- no NaN: the solver runs to its end (OpenFOAM traps floating-point exceptions) and
  every written field and particle value is finite;
- 0 <= alpha <= 1 within ALPHA_TOL: MULES bounds the volume fraction only as far as its
  iterative limiter converges; a thousandth of a cell is far beyond that and far below
  anything that shows;
- kinetic energy of fluid and particles <= the energy put in (the initial kinetic
  energy plus the potential energy released since: gravity is the only external force),
  within ENERGY_TOL of the largest energy put in: interFoam's momentum transport is not
  energy-conserving at the interface (fast air beside falling water); a blow-up exceeds
  the bound by orders of magnitude;
- continuity: the volume made or lost per step by the pressure solution ('sum local' in
  the log, a fraction of a cell volume) below CONTINUITY_TOL, a thousand times the
  solvers' tolerance;
- water volume constant within WATER_TOL: MULES is conservative in a closed tank (to
  round-off explicitly; semi-implicitly to the predictor's solver tolerance, 1e-8 per
  step over about 600 steps);
- no two particles, and no particle and wall, overlap by more than 5 % of the diameter
  (the issue's bound), checked every 10 DEM steps in a LIGGGHTS dump."""
import pytest

from ekijoka.analysis.boundedness import Grid, energies
from ekijoka.cases.hard import CASES, D, RHO_A, RHO_W, SIGMA, case_notes

pytestmark = pytest.mark.stability

ALPHA_TOL = 1e-3
ENERGY_TOL = 0.1
CONTINUITY_TOL = 1e-6
WATER_TOL = 1e-5
OVERLAP = 0.05


def run_case(name, tmp_path, env):
    hc = CASES[name](tmp_path / name)
    hc.run(env)
    m = hc.measure()
    print(name, m, case_notes(name, hc))
    return hc, m


def assert_bounded(m, energy=True):
    assert m.finished and m.finite, m
    assert -ALPHA_TOL <= m.alpha_min and m.alpha_max <= 1 + ALPHA_TOL, (m.alpha_min, m.alpha_max)
    if energy:
        assert m.kinetic_excess <= ENERGY_TOL, m.kinetic_excess
    assert m.continuity_local < CONTINUITY_TOL, m.continuity_local
    assert m.water_volume_drift < WATER_TOL, m.water_volume_drift
    assert m.pair_overlap < OVERLAP and m.wall_overlap < OVERLAP, (m.pair_overlap, m.wall_overlap)


def test_dam_break_at_courant_0_9(tmp_path, foam_env):
    """Real water and air, no particles, maximum Courant number 0.9 (measured: the
    kinetic energy exceeds the potential energy released by 3 % at the run-up)."""
    _, m = run_case("damBreak", tmp_path, foam_env)
    assert_bounded(m)
    assert m.kinetic_peak > 0.3          # it did collapse (a third of the energy moving)


def test_light_particle_hits_the_surface_at_2_m_s(tmp_path, foam_env):
    hc, m = run_case("impactLight", tmp_path, foam_env)
    assert_bounded(m)
    # it went under (the hard moment happened) and came back up towards the surface
    notes = case_notes("impactLight", hc)
    assert notes["deepest below level [d]"] > 0.5 and notes["end height above level [d]"] > -0.5


def test_heavy_particle_hits_the_surface_at_5_m_s(tmp_path, foam_env):
    hc, m = run_case("impactHeavy", tmp_path, foam_env)
    assert_bounded(m)
    y = hc.particles().trajectory(1)["y"]
    assert abs(y.min() - D / 2) < 0.05 * D      # through the water down to the floor


def test_head_on_collision_in_water(tmp_path, foam_env):
    hc, m = run_case("headOn", tmp_path, foam_env)
    assert_bounded(m)
    assert m.pair_overlap > 0      # they did meet (the LIGGGHTS dump, every 10 DEM steps)


def test_wall_impact_in_water(tmp_path, foam_env):
    hc, m = run_case("wallHit", tmp_path, foam_env)
    assert_bounded(m)
    assert case_notes("wallHit", hc)["closest to wall [d]"] < 0.05


@pytest.fixture(scope="module")
def sheared(tmp_path_factory, foam_env):
    return run_case("shear", tmp_path_factory.mktemp("shear"), foam_env)


def test_neutral_particle_in_shear_flow(sheared):
    _, m = sheared
    assert_bounded(m)


def spin_outside_the_fluid_rate(hc):
    """How far the particle's spin leaves [0, rate/2] (in units of rate/2): a free
    particle in shear turns with the flow and no faster than the fluid (rate/2 in creeping
    flow, less at finite Reynolds number)."""
    spin = -hc.particles().trajectory(1)["wz"] / (hc.info["rate"] / 2)
    return float(max(spin.max() - 1, -spin.min(), 0))


def test_neutral_particle_spin_is_resolved_at_d_h_12(sheared, tmp_path, foam_env):
    """At d/h = 4 the particle drifts across the mesh and the spin leaves the physical
    range by more than rate/2 (measured: up to 2.8 x rate/2; at d/h = 8 it turns against
    the shear at 0.76 x rate/2). At d/h = 12 (10 s) it stays within 10 % of the range."""
    coarse, _ = sheared
    fine = CASES["shear"](tmp_path / "shear12", h=D / 12)
    fine.run(foam_env)
    assert_bounded(fine.measure())
    excess_fine = spin_outside_the_fluid_rate(fine)
    excess_coarse = spin_outside_the_fluid_rate(coarse)
    print("spin outside [0, rate/2]: d/h 4", excess_coarse, "d/h 12", excess_fine)
    assert excess_fine < 0.1, excess_fine
    assert excess_fine <= excess_coarse, (excess_coarse, excess_fine)   # falls with h


def test_300_grains_settle_into_a_bed_and_rest(tmp_path, foam_env):
    """2D: the fluid sees disks of 0.7 R, so that touching grains keep a pore open
    (fluidRadiusRatio; with the full radius the bed blew up at 0.29-0.31 s)."""
    hc, m = run_case("bed", tmp_path, foam_env)
    assert_bounded(m)
    notes = case_notes("bed", hc)
    # at rest: every grain slower than 5 % of the settling speed at its peak
    assert notes["max speed at end [m/s]"] < 0.05 * notes["peak mean speed [m/s]"]


def test_close_packed_block_sinks_whole(tmp_path, foam_env):
    """The seed's 315-particle block close-packed (0.1 cell apart), 2D with
    fluidRadiusRatio 0.7 (with the full radius it was stopped at 0.28 s, the water at
    81 m/s), 0.3 s: bounded, and the block sinks as one body, its particles' vertical
    speeds spread by under a third of their mean."""
    hc, m = run_case("packedBlock", tmp_path, foam_env)
    assert_bounded(m)
    notes = case_notes("packedBlock", hc)
    assert notes["mean vy at end [m/s]"] < -0.2
    assert notes["spread of vy at end [m/s]"] < -notes["mean vy at end [m/s]"] / 3


def test_particle_crossing_a_processor_boundary(tmp_path, foam_env):
    hc, m = run_case("processorCrossing", tmp_path, foam_env)
    assert hc.nprocs == 2
    assert_bounded(m)
    assert case_notes("processorCrossing", hc)["past the boundary at end [d]"] > 0


def test_particle_floating_against_a_wall(tmp_path, foam_env):
    """At rest where it floats: nothing releases potential energy, so the energy bound
    is the surface energy of the free surface (sigma x its length x the thickness), the
    only other store; the VoF potential energy is not resolved that finely."""
    hc, m = run_case("floatAtWall", tmp_path, foam_env)
    assert_bounded(m, energy=False)
    c = hc.case
    surface_energy = SIGMA * c.hi[0] * c.hi[2]
    e = energies(hc.root, Grid.of(c), c.g, RHO_W, RHO_A, c.hi[2])
    assert e.kinetic.max() < surface_energy, (e.kinetic.max(), surface_energy)
    notes = case_notes("floatAtWall", hc)
    # it stays afloat at its Archimedes height (half immersed), within 0.1 d
    assert abs(notes["mean height above level [d]"]) < 0.1
    assert notes["max drift up/down [d]"] < 0.1
