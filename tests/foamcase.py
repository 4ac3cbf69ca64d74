"""The tests' case builder lives in the package (the benchmarks use it too)."""
from ekijoka.cases.box import *  # noqa: F401,F403
from ekijoka.cases.box import DECK_FOOTER, BoxCase, deck_header, error_lines, mpirun, run, run_solver  # noqa: F401
