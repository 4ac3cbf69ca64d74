"""OpenFOAM fields and dictionaries of our runs, read through foamlib (written by
ekijoka.cases.foamfile)."""
from pathlib import Path

import numpy as np
from foamlib import FoamFieldFile

from .._errors import EkijokaError


def read_internal_field(path, n_cells=None) -> np.ndarray:
    """internalField of a vol field: (n,) for scalars, (n, 3) for vectors.
    A uniform field needs n_cells to be expanded."""
    path = Path(path)
    if not path.is_file():
        raise EkijokaError(f"{path}: not found")
    try:
        field = FoamFieldFile(path)
        entries, scalar = field.as_dict(), "Scalar" in field.class_
    except Exception as err:     # foamlib's parse errors name the position, not the file
        raise EkijokaError(f"{path}: not an OpenFOAM field ({err})") from None
    if "internalField" not in entries:
        raise EkijokaError(f"{path}: no internalField entry")
    value = np.asarray(entries["internalField"], dtype=float)
    if value.ndim == 2 or (value.ndim == 1 and scalar):
        return value    # one value per cell
    if n_cells is None:
        raise EkijokaError(f"{path}: internalField is uniform; give n_cells to expand it")
    return np.tile(value, (n_cells, 1)).squeeze()


def time_dirs(case) -> list:
    """The case's time directories (numeric names), in time order, as (time, path)."""
    out = []
    for p in Path(case).iterdir():
        try:
            out.append((float(p.name), p))
        except ValueError:
            continue
    return sorted(out)
