"""Permeability of a periodic array of fixed spheres (`ekijoka bench-permeability`): one
coarse simple-cubic point against Zick & Homsy (1982)."""
import pytest

from ekijoka.bench import permeability as pm


@pytest.fixture
def simple_cubic_cell(tmp_path):
    """One sphere held in the middle of a periodic cube (cyclic patches on all six sides,
    LIGGGHTS boundary p p p) at solid fraction 0.125 and d/h 8: 13^3 cells, Stokes flow
    driven by meanVelocityForce. Returns the unit cell and the case written for it."""
    cell = pm.unit_cell("sc", 0.125, 8)
    return cell, pm.write_case(cell, tmp_path / "sc")


def test_simple_cubic_permeability_against_zick_homsy(simple_cubic_cell, foam_env):
    """K = F/(6 pi mu a U) of the coarse cell against Zick & Homsy's 4.292.

    Measured at this resolution (2026-12-17): K = 4.122, -4.0 % (the IB's effective
    sphere at d/h 8; the error falls with d/h, docs/validation.md#permeability). The
    tolerance of 6 % is that error plus a margin for the solver's tolerances; a sphere
    the fluid sees 1/8 cell larger or smaller moves K by about 5 %, and the bug this
    guards against (the forcing cells never set to their targets in pimpleIbDemFoam)
    gave K = 13.7. The momentum balance: the IB's reported load equals the driving
    gradient times the cell's volume to 1 % at steady state (measured 0.991; the rest is
    the time step's share of slip, see ekijoka.bench.permeability.STAGES)."""
    cell, root = simple_cubic_cell
    r = pm.run_case(cell, root, foam_env)
    reference = pm.ZICK_HOMSY_SC[0.125]
    print(f"K {r.K:.4f} vs Zick-Homsy {reference} ({100 * (r.K / reference - 1):+.2f} %), "
          f"F_IB / rho G V {r.ib_force_ratio:.4f}, U {r.superficial:.6g}, {r.steps} steps, {r.wall:.0f} s")
    assert r.steady, "the flow did not reach its steady state"
    assert abs(r.superficial / pm.U_BAR - 1) < 1e-3, "the superficial velocity is the one prescribed"
    assert abs(r.K / reference - 1) < 0.06
    assert abs(r.ib_force_ratio - 1) < 0.015
