"""LIGGGHTS `dump custom` and `write_dump custom` files: the one reader of them.

A dump is a sequence of snapshots, each a 9-line header and one line per atom::

    ITEM: TIMESTEP / <step> / ITEM: NUMBER OF ATOMS / <n> /
    ITEM: BOX BOUNDS <xx yy zz flags> / <xlo xhi> / <ylo yhi> / <zlo zhi> /
    ITEM: ATOMS <column names> / n rows

Use::

    from ekijoka.readers import read_dump, iter_dump, last_frame
    for frame in iter_dump("DEM/positions.dump"):      # one snapshot at a time
        frame.step, frame.lo, frame.hi, frame["x"]     # columns by name, as float arrays
    frames = read_dump(path, columns=("id", "x", "y"))  # all of them; the columns checked
    final = last_frame(path)

A restarted run appends its own snapshots (steps may repeat); the last snapshot of a run
killed while writing it is left out."""
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .._errors import EkijokaError

HEADER_LINES = 9


@dataclass
class DumpFrame:
    """One snapshot: the DEM step, the box (lo, hi, periodic per axis) and the atoms'
    columns by name (float arrays, in the file's row order)."""

    step: int
    lo: np.ndarray
    hi: np.ndarray
    periodic: tuple
    columns: dict

    def __getitem__(self, name):
        return self.columns[name]

    def __len__(self):
        return len(next(iter(self.columns.values()), ()))

    def rows(self, *names, by_id=False) -> np.ndarray:
        """The named columns side by side, (n, len(names)), in file order or by_id."""
        out = np.column_stack([self.columns[n] for n in names])
        return out[np.argsort(self.columns["id"], kind="stable")] if by_id else out


def iter_dump(path, columns=()):
    """The snapshots of a custom dump one by one, in file order. columns: names every
    snapshot must have (an error names the file, the line and the dump command to fix)."""
    path = Path(path)
    if not path.is_file():
        raise EkijokaError(f"{path}: not found; run the case first")
    lines = path.read_text().splitlines()
    i = 0
    while i < len(lines):
        if lines[i] == "ITEM: TIMESTEP" and i + HEADER_LINES > len(lines):
            return      # a header cut short: the run was killed while writing it
        try:
            if lines[i] != "ITEM: TIMESTEP" or not lines[i + 8].startswith("ITEM: ATOMS"):
                raise ValueError
            step, n = int(lines[i + 1]), int(lines[i + 3])
            flags = lines[i + 4].split()[3:]
            bounds = np.array([lines[i + 5 + k].split()[:2] for k in range(3)], dtype=float)
        except (ValueError, IndexError):
            raise EkijokaError(f"{path}:{i + 1}: expected 'ITEM: TIMESTEP' and a whole header "
                               "(is this a LIGGGHTS `dump custom` file?)") from None
        names = lines[i + 8].split()[2:]
        for need in columns:
            if need not in names:
                raise EkijokaError(f"{path}:{i + 9}: column '{need}' missing; dump custom ... "
                                   f"{' '.join(columns)}")
        if i + HEADER_LINES + n > len(lines):
            return      # the last snapshot of a run killed while writing it
        body = lines[i + HEADER_LINES:i + HEADER_LINES + n]
        rows = np.loadtxt(body, ndmin=2) if n else np.empty((0, len(names)))
        yield DumpFrame(step, bounds[:, 0], bounds[:, 1], tuple(f == "pp" for f in flags),
                        {c: rows[:, k] for k, c in enumerate(names)})
        i += HEADER_LINES + n


def read_dump(path, columns=()) -> list:
    """Every snapshot of a custom dump, in file order (see iter_dump)."""
    return list(iter_dump(path, columns))


def last_frame(path, columns=()) -> DumpFrame:
    """The last whole snapshot of a dump (e.g. the state a `write_dump` wrote at the end)."""
    frame = None
    for frame in iter_dump(path, columns):
        pass
    if frame is None:
        raise EkijokaError(f"{path}: no snapshot in the file; run the case to its end first")
    return frame


def closest_approach(frame: DumpFrame):
    """(largest overlap R_i + R_j - |x_i - x_j| over the pairs, as a fraction of the mean
    diameter, and the two ids), with the nearest periodic image along periodic axes."""
    x = np.column_stack([frame["x"], frame["y"], frame["z"]])
    r = frame["radius"] if "radius" in frame.columns else None
    if r is None:
        raise EkijokaError("the dump has no radius column (dump custom ... radius)")
    delta = x[:, None, :] - x[None, :, :]
    span = frame.hi - frame.lo
    for k in range(3):
        if frame.periodic[k]:
            delta[:, :, k] -= span[k] * np.round(delta[:, :, k] / span[k])
    gap = np.linalg.norm(delta, axis=2) - (r[:, None] + r[None, :])
    np.fill_diagonal(gap, np.inf)
    k = np.unravel_index(np.argmin(gap), gap.shape)
    ids = frame["id"].astype(int)
    return max(0.0, -gap[k]) / (2 * r.mean()), (ids[k[0]], ids[k[1]])
