"""Just enough of OpenFOAM's ASCII field format to read internal fields of our runs."""
from pathlib import Path

import numpy as np

from .._errors import EkijokaError


def read_internal_field(path, n_cells=None) -> np.ndarray:
    """internalField of an ASCII vol field: (n,) for scalars, (n, 3) for vectors.
    A uniform field needs n_cells to be expanded."""
    path = Path(path)
    if not path.is_file():
        raise EkijokaError(f"{path}: not found")
    text = path.read_text()
    try:
        body = text.split("internalField", 1)[1].lstrip()
    except IndexError:
        raise EkijokaError(f"{path}: no internalField entry") from None
    if body.startswith("uniform"):
        value = body[len("uniform"):].split(";", 1)[0].strip().strip("()").split()
        if n_cells is None:
            raise EkijokaError(f"{path}: internalField is uniform; give n_cells to expand it")
        return np.tile(np.array(value, dtype=float), (n_cells, 1)).squeeze()
    kind = body.split(">", 1)[0]
    count_text, rest = body.split(">", 1)[1].split("(", 1)
    n = int(count_text)
    if "vector" in kind:
        values = np.array(rest.replace("(", " ").replace(")", " ").split()[: 3 * n], dtype=float)
        return values.reshape(n, 3)
    values = np.array(rest.split(")", 1)[0].split(), dtype=float)
    if values.size != n:
        raise EkijokaError(f"{path}: internalField has {values.size} values, header says {n}")
    return values


def time_dirs(case) -> list:
    """The case's time directories (numeric names), in time order, as (time, path)."""
    out = []
    for p in Path(case).iterdir():
        try:
            out.append((float(p.name), p))
        except ValueError:
            continue
    return sorted(out)
