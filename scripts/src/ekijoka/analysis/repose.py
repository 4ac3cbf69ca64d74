"""Angle of repose of a 2D heap of grains: read a LIGGGHTS dump of the final state, find
the free surface (the highest grain top in each x-bin one grain wide) and fit a straight
line to each flank, leaving out the top and the toe (by height: 15 % to 80 % of the heap).

Particle types follow liggghts-inputs/angleOfRepose: 1 grains, 2 floor, 3 silo."""
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .._errors import EkijokaError
from ..readers.dump import last_frame

GRAIN, FLOOR, SILO = 1, 2, 3


def read_final(path):
    """The deck's final state (`write_dump custom` at the end: one snapshot), with the
    columns the heap needs."""
    return last_frame(path, columns=("type", "x", "y", "radius"))


def read_parameters(path) -> dict:
    """parameters.txt written by the deck: 'key value' pairs on its first line, and the
    'settled at t = ...' line after it."""
    path = Path(path)
    if not path.is_file():
        return {}
    text = path.read_text()
    words = text.splitlines()[0].split()
    params = {}
    for key, value in zip(words[::2], words[1::2]):
        try:
            params[key] = float(value)
        except ValueError:
            params[key] = value
    settled = re.search(r"settled at t = ([0-9.eE+-]+) s", text)
    if settled:
        params["tSettled"] = float(settled.group(1))
    return params


def surface_profile(x, top, bin_width, x_min, x_max):
    """Highest `top` in each bin of width bin_width over [x_min, x_max]: (bin centres,
    heights); bins holding no point get NaN."""
    edges = np.arange(x_min, x_max + 0.5 * bin_width, bin_width)
    if edges[-1] < x_max:
        edges = np.append(edges, edges[-1] + bin_width)
    centres = 0.5 * (edges[:-1] + edges[1:])
    heights = np.full(len(centres), np.nan)
    idx = np.clip(np.digitize(x, edges) - 1, 0, len(centres) - 1)
    for i, h in zip(idx, top):
        if np.isnan(heights[i]) or h > heights[i]:
            heights[i] = h
    return centres, heights


@dataclass
class FlankFit:
    """A straight-line fit h = slope x + intercept to the surface bins of one flank."""

    side: str
    slope: float
    intercept: float
    slope_error: float  # standard error of the slope
    x: np.ndarray  # bins used
    h: np.ndarray

    @property
    def angle(self):
        return float(np.degrees(np.arctan(abs(self.slope))))

    @property
    def angle_error(self):
        return float(np.degrees(self.slope_error / (1 + self.slope ** 2)))


def fit_line(x, h, side):
    if len(x) < 3:
        raise EkijokaError(f"{side} flank: only {len(x)} surface bins to fit (need 3); is there a heap?")
    A = np.c_[x, np.ones_like(x)]
    (slope, intercept), *_ = np.linalg.lstsq(A, h, rcond=None)
    resid = h - (slope * x + intercept)
    sxx = np.sum((x - x.mean()) ** 2)
    err = np.sqrt(np.sum(resid ** 2) / max(len(x) - 2, 1) / sxx) if sxx > 0 else np.inf
    return FlankFit(side, float(slope), float(intercept), float(err), x, h)


@dataclass
class Heap:
    """The measured heap: surface profile, apex, and the two flank fits."""

    x: np.ndarray  # bin centres
    h: np.ndarray  # surface height above the floor top (NaN: no grain)
    apex_x: float
    height: float
    left: FlankFit
    right: FlankFit
    grains: int

    @property
    def mean_angle(self):
        return 0.5 * (self.left.angle + self.right.angle)


def measure_heap(x, y, radius, floor_top=0.0, x_min=None, x_max=None, bin_width=None,
                 top_fraction=0.2, toe_fraction=0.15):
    """Fit both flanks of a heap of disks with centres (x, y) resting on a floor whose top
    is at floor_top, between x_min and x_max (default: the extent of the grains).

    The surface is the highest grain top (y + r) in bins one grain diameter wide, with
    height h above the floor top; H is the highest bin. The apex is the middle of the bins
    within one grain radius of H. Each flank is fitted over the bins between its toe (the
    outermost occupied bin) and the apex whose height lies between toe_fraction*H and
    (1 - top_fraction)*H: this leaves out the rounded or flat top and the toe, whatever
    the heap's shape (cone, dome or flat-topped mound)."""
    x, y, radius = (np.asarray(a, float) for a in (x, y, radius))
    if len(x) == 0:
        raise EkijokaError("no grains on the floor: nothing to measure")
    d = float(2 * np.median(radius))
    bin_width = bin_width or d
    x_min = float(x.min() - radius.max()) if x_min is None else x_min
    x_max = float(x.max() + radius.max()) if x_max is None else x_max
    xc, h = surface_profile(x, y + radius - floor_top, bin_width, x_min, x_max)
    occupied = ~np.isnan(h)
    height = float(np.nanmax(h))
    near_top = occupied & (h >= height - 0.5 * d)
    apex_x = float(np.median(xc[near_top]))
    # Where the flank crosses the two heights, walking in from the toe on a profile smoothed
    # over 5 bins; then fit every bin between the crossings (choosing bins by their own
    # height would bias the slope low: noise up is kept at the bottom, noise down at the top).
    hs = np.where(occupied, h, 0.0)
    smooth = np.convolve(hs, np.ones(5) / 5, mode="same")
    lo_h, hi_h = toe_fraction * height, (1 - top_fraction) * height

    def flank(side):
        inward = np.flatnonzero(xc < apex_x) if side == "left" else np.flatnonzero(xc > apex_x)[::-1]
        if len(inward) == 0:
            raise EkijokaError(f"{side} flank: the apex is at the end of the floor; is there a heap?")
        prof = smooth[inward]
        start = inward[np.argmax(prof >= lo_h)] if (prof >= lo_h).any() else inward[-1]
        stop = inward[np.argmax(prof >= hi_h)] if (prof >= hi_h).any() else inward[-1]
        a, b = sorted((xc[start], xc[stop]))
        use = occupied & (xc >= a) & (xc <= b)
        return fit_line(xc[use], h[use], side)

    return Heap(xc, h, apex_x, height, flank("left"), flank("right"), grains=len(x))


def heap_from_dump(dump) -> Heap:
    """Measure the heap in a dump of the angleOfRepose deck: grains resting on the floor
    (above its top minus one radius, within its x extent, below the silo)."""
    kind = dump["type"].astype(int)
    floor = kind == FLOOR
    if not floor.any():
        raise EkijokaError("the dump holds no floor particles (type 2)")
    fx, fy, fr = dump["x"][floor], dump["y"][floor], dump["radius"][floor]
    floor_top = float(np.max(fy + fr))
    x0, x1 = float(fx.min()), float(fx.max())
    y_cut = float(np.min(dump["y"][kind == SILO] - dump["radius"][kind == SILO])) if (kind == SILO).any() else np.inf
    g = (kind == GRAIN) & (dump["y"] > floor_top - dump["radius"]) & (dump["y"] < y_cut) \
        & (dump["x"] >= x0) & (dump["x"] <= x1)
    return measure_heap(dump["x"][g], dump["y"][g], dump["radius"][g], floor_top, x0, x1)
