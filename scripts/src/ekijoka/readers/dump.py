"""LIGGGHTS `dump custom` files: every snapshot with its step, its box and its columns."""
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .._errors import EkijokaError


@dataclass
class DumpFrame:
    """One snapshot: the DEM step, the box (lo, hi, periodic per axis) and the atoms'
    columns by name."""

    step: int
    lo: np.ndarray
    hi: np.ndarray
    periodic: tuple
    columns: dict

    def __getitem__(self, name):
        return self.columns[name]


def read_dump(path) -> list:
    """The snapshots of a custom dump, in file order (a restarted run appends its own)."""
    path = Path(path)
    if not path.is_file():
        raise EkijokaError(f"{path}: not found; run the case first")
    lines = path.read_text().splitlines()
    frames, i = [], 0
    while i < len(lines):
        if lines[i] != "ITEM: TIMESTEP" or i + 9 > len(lines):
            raise EkijokaError(f"{path}:{i + 1}: expected 'ITEM: TIMESTEP' and a whole header")
        step, n = int(lines[i + 1]), int(lines[i + 3])
        flags = lines[i + 4].split()[3:]
        bounds = np.array([lines[i + 5 + k].split()[:2] for k in range(3)], dtype=float)
        cols = lines[i + 8].split()[2:]
        if i + 9 + n > len(lines):
            break   # the last snapshot of a run killed while writing it
        rows = np.loadtxt(lines[i + 9:i + 9 + n], ndmin=2) if n else np.empty((0, len(cols)))
        frames.append(DumpFrame(step, bounds[:, 0], bounds[:, 1], tuple(f == "pp" for f in flags),
                                {c: rows[:, k] for k, c in enumerate(cols)}))
        i += 9 + n
    return frames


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
