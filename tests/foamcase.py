"""The tests' case builder lives in the package (ekijoka.cases); this name is kept for
test files that still import it (`from foamcase import BoxCase`)."""
from ekijoka.cases import *  # noqa: F401,F403
