"""Serial and 2-rank runs agree: the face values on processor and processorCyclic patches
are the same on both sides."""
import numpy as np
import pytest

from advectioncase import periodic_case, run_case


def initial_field(case):
    x, y, _ = case.centres()
    # a smooth part and a square (for the limiter), off-centre so no symmetry hides a bug
    square = (np.abs(x - 0.3) < 0.2) & (np.abs(y - 0.55) < 0.2)
    return np.sin(2 * np.pi * x) * np.cos(2 * np.pi * (y - 0.1)) + square


@pytest.mark.parametrize("decomposition", [(2, 1, 1), (1, 2, 1)], ids=["x-split", "y-split"])
@pytest.mark.parametrize("scheme", ["Gauss CUL", "Gauss CULbounded"])
def test_serial_and_two_ranks_agree(tmp_path, foam_env, scheme, decomposition):
    results, norms = [], []
    for nprocs in (1, 2):
        case = periodic_case(tmp_path / f"np{nprocs}", (24, 24), (0.4, 0.3), steps=60,
                             scheme=scheme, decomposition=decomposition)
        run_case(case, initial_field(case), foam_env, nprocs=nprocs)
        results.append(case.result())
        norms.append(case.norms())
    # the only difference is the order of floating-point sums at processor faces
    # (observed <= 1e-15); 1e-10 is the acceptance bound
    np.testing.assert_allclose(results[1], results[0], rtol=0, atol=1e-10)
    for key in ("min", "max", "L2", "integral"):
        np.testing.assert_allclose(norms[1][key], norms[0][key], rtol=0, atol=1e-10)
