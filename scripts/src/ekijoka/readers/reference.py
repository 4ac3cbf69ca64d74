"""Where the reference curves are: the one place that finds the folder of digitised
experiments (ten Cate's settling sphere, Martin & Moyce's surge front, ...).

The folder is $EKIJOKA_REFERENCE if that is set (and not empty), else ../shared/reference
beside the checkout. The curves stay there: they are never copied into the project.
Published numbers that set a case up (e.g. ten Cate's table of fluids) are in the code
(ekijoka.bench.settling.TENCATE_CASES), so a fresh clone with nothing beside it sets up and runs every
case; only the comparisons against a curve need the folder.

Without it, reference_dir() and reference_file() return None, and the first lookup of each
curve prints one line on stderr,

    ekijoka: note: reference curve X not found (looked in DIR; set EKIJOKA_REFERENCE); comparison skipped

after which the caller goes on without it (plots without the curve, errors nan).

To simulate the absence (in a checkout that has the folder beside it), point
EKIJOKA_REFERENCE at a folder that does not exist, e.g. EKIJOKA_REFERENCE=/nonexistent:
a set variable is never second-guessed, so ../shared/reference is then not tried."""
import os
import sys
from pathlib import Path

from ..cases.clone import repo_root

ENV = "EKIJOKA_REFERENCE"
_noted = set()


def reference_dir():
    """The reference folder, or None when it does not exist."""
    d = candidate_dir()
    return d if d.is_dir() else None


def candidate_dir() -> Path:
    """Where the folder is looked for: $EKIJOKA_REFERENCE, else ../shared/reference."""
    env = os.environ.get(ENV)
    return Path(env) if env else repo_root().parent / "shared" / "reference"


def note_missing(curve: str) -> None:
    """The one-line note that a curve is missing (once per curve and folder a process)."""
    where = candidate_dir()
    if (curve, str(where)) in _noted:
        return
    _noted.add((curve, str(where)))
    print(f"ekijoka: note: {reference_note(curve)}", file=sys.stderr, flush=True)


def reference_file(pattern: str):
    """The file of the reference folder matching the glob pattern (the first in name
    order), or None with the note when the folder or the file is missing."""
    d = reference_dir()
    matches = sorted(d.glob(pattern)) if d else []
    if not matches:
        note_missing(pattern)
        return None
    return matches[0]


def reference_note(curve: str) -> str:
    """The text of the note, for a pytest.skip reason."""
    return (f"reference curve {curve} not found (looked in {candidate_dir()}; set {ENV}); "
            "comparison skipped")
