"""What the structures on a liquefaction bed did (DEM/structures.json, DEM/positions.dump):
each body's centroid and rotation from its atoms' positions, the footing's settlement and
tilt and the pipe's uplift against time (`ekijoka liquefaction`)."""
import json
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np


def read_info(case):
    """The structures ekijoka structures wrote for the case ([] without any)."""
    path = Path(case) / "DEM/structures.json"
    return json.loads(path.read_text()) if path.is_file() else []


def grains_only(case, frames):
    """The frames without the structures' atoms (the same frames when there are none)."""
    info = read_info(case)
    if not info:
        return frames
    out = []
    for f in frames:
        ids = f["id"]
        keep = np.ones(len(ids), bool)
        for s in info:
            keep &= ~((ids >= s["ids"][0]) & (ids <= s["ids"][1]))
        out.append(replace(f, columns={k: v[keep] for k, v in f.columns.items()}))
    return out


@dataclass
class BodyRecord:
    name: str
    kind: str
    t: np.ndarray
    x: np.ndarray           # centroid of its atoms [m]
    y: np.ndarray
    angle: np.ndarray       # rotation about z since the first frame [rad], anticlockwise
    info: dict

    @property
    def rise(self):
        """Uplift (+) or settlement (-) of the centroid since the first frame [m]."""
        return self.y - self.y[0]


def rotation(p0, p):
    """The angle of the best rotation taking the points p0 (n, 2) onto p, both about
    their centroids (2D Kabsch)."""
    a, b = p0 - p0.mean(axis=0), p - p.mean(axis=0)
    return float(np.arctan2((a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]).sum(), (a * b).sum()))


def measure_structures(case, dt=None):
    """Each structure's BodyRecord from the dump (times = step x the deck's timestep)."""
    from ..readers.dump import read_dump
    from .liquefaction import _deck_value

    case = Path(case)
    info = read_info(case)
    if not info:
        return []
    dt = dt or float(_deck_value(case / "DEM/in.liggghts", "timestep")[0])
    frames = read_dump(case / "DEM/positions.dump")
    out = []
    for s in info:
        lo, hi = s["ids"]
        t, x, y, ang, p0 = [], [], [], [], None
        for f in frames:
            m = (f["id"] >= lo) & (f["id"] <= hi)
            order = np.argsort(f["id"][m])
            p = np.column_stack([f["x"][m][order], f["y"][m][order]])
            if len(p) != hi - lo + 1:
                continue
            p0 = p if p0 is None else p0
            t.append(f.step * dt)
            x.append(p[:, 0].mean())
            y.append(p[:, 1].mean())
            ang.append(rotation(p0, p))
        out.append(BodyRecord(s["name"], s["kind"], *(np.array(v) for v in (t, x, y, ang)), s))
    return out
