import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def foam_env():
    """The environment of build/bashrc (OpenFOAM v1912 + our build), as a dict."""
    bashrc = REPO / "build" / "bashrc"
    if not bashrc.is_file():
        pytest.fail("build/bashrc is missing: run ./Allrun test (it sets up and builds first)")
    out = subprocess.run(["bash", "-c", f". '{bashrc}' && env -0"], capture_output=True, check=True).stdout
    env = dict(item.split("=", 1) for item in out.decode().split("\0") if "=" in item)
    return env


def pytest_configure(config):
    config.addinivalue_line("markers", "stability: the hard cases of the stability suite "
                            "(tests/test_stability.py; select with -m stability)")
