"""Case folders: an OpenFOAM case in openfoam-cases/<name> and its LIGGGHTS deck in
liggghts-inputs/<name>; a run copies both into one folder (the deck goes to DEM/)."""
import os
import shutil
from pathlib import Path

from .._errors import EkijokaError


def repo_root() -> Path:
    """The Ekijoka checkout: $EKIJOKA_DIR, or the one this package lives in."""
    env = os.environ.get("EKIJOKA_DIR")
    if env:
        return Path(env)
    return Path(__file__).resolve().parents[4]


def clone_case(name: str, dest, root=None) -> Path:
    """Copy openfoam-cases/<name> (and liggghts-inputs/<name> as DEM/) to dest.

    dest is replaced if it exists, as a fresh run should start clean."""
    root = Path(root) if root else repo_root()
    src = root / "openfoam-cases" / name
    if not src.is_dir():
        known = sorted(p.name for p in (root / "openfoam-cases").iterdir() if p.is_dir())
        raise EkijokaError(f"{src}: no such case; known cases: {', '.join(known)}")
    dest = Path(dest)
    if dest.exists():
        shutil.rmtree(dest)
    shutil.copytree(src, dest, symlinks=True)
    deck = root / "liggghts-inputs" / name
    if deck.is_dir():
        shutil.copytree(deck, dest / "DEM")
    return dest
