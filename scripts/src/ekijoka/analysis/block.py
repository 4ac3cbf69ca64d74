"""The settling block of particles (openfoam-cases/particleBlock): its shape and the
upward motion by the walls, from a finished run.

Shape, at each write time, from the particle centres x_i (relative to their centroid):
  - moments:   C = mean((x - x̄)(x - x̄)^T); aspect = sqrt(Cxx / Cyy), > 1 when the cloud
               is wider than tall (a filled square gives 1); its principal aspect
               sqrt(λmax / λmin) ignores the orientation;
  - bounding box: (x_max - x_min + d) / (y_max - y_min + d), the outline a picture shows.
Upward motion: the mean vertical velocity of the particles that started in the block's
outer columns (|x0 - x̄0| ≥ SIDE of the half width) against those that started in
its central columns (≤ CENTRE of it), and the fluid's mean vertical velocity in the water of a strip
STRIP wide by each side wall."""
from pathlib import Path

import numpy as np

from .._errors import EkijokaError
from ..readers.foam import read_internal_field, time_dirs
from ..readers.particles import read_particles

SIDE = 0.8      # "side" particles start in the outer 20 % of the block's half width
CENTRE = 0.25   # "centre" particles start in its central quarter (of the half width)
STRIP = 0.1     # m: the fluid strip by each wall


def shape(x, y, d):
    """(moment aspect wide/tall, principal aspect, bounding-box aspect) of a cloud."""
    c = np.cov(np.vstack([x, y]), bias=True)
    lam = np.linalg.eigvalsh(c)
    return (np.sqrt(c[0, 0] / c[1, 1]), np.sqrt(lam[1] / lam[0]),
            (np.ptp(x) + d) / (np.ptp(y) + d))


def closest_pair(frames):
    """(smallest in-plane centre distance over all dump frames, its step, the two ids)."""
    best = (np.inf, None, None)
    for frame in frames:
        x, y, ids = frame["x"], frame["y"], frame["id"]
        dist = np.hypot(x[:, None] - x[None, :], y[:, None] - y[None, :])
        np.fill_diagonal(dist, np.inf)
        k = np.unravel_index(np.argmin(dist), dist.shape)
        if dist[k] < best[0]:
            best = (dist[k], frame.step, (int(ids[k[0]]), int(ids[k[1]])))
    return best


def wall_strips(case, times, width, strip=STRIP):
    """Mean vertical fluid velocity in the water (alpha > 0.5) of the strips by the left
    and right walls, at each of the given write times: (n, 2)."""
    centres = read_internal_field(Path(case) / "0" / "C")
    left, right = centres[:, 0] < strip, centres[:, 0] > width - strip
    dirs = dict(time_dirs(case))
    out = []
    for t in times:
        path = dirs[min(dirs, key=lambda s: abs(s - t))]
        u = read_internal_field(path / "U", len(centres))
        water = read_internal_field(path / "alpha.water", len(centres)) > 0.5
        out.append([u[left & water, 1].mean(), u[right & water, 1].mean()])
    return np.array(out)


def analyse(case):
    """One row per write time: the columns of block.csv (see COLUMNS)."""
    case = Path(case)
    hist = read_particles(case / "postProcessing" / "particles.csv")
    times = hist.times
    if len(times) < 2:
        raise EkijokaError(f"{case}: fewer than two write times in particles.csv; run the case first")
    p0 = hist.at(times[0])
    d = 2 * p0["radius"].max()
    off = p0["x"] - p0["x"].mean()
    half = np.abs(off).max()
    side, centre = p0["id"][np.abs(off) >= SIDE * half], p0["id"][np.abs(off) <= CENTRE * half]
    centres = read_internal_field(case / "0" / "C")
    h = np.diff(np.unique(centres[:, 0])[:2])[0]
    width = centres[:, 0].max() + h / 2
    strips = wall_strips(case, times, width)
    rows = []
    for t, (ul, ur) in zip(times, strips):
        p = hist.at(t)
        if len(p["id"]) != len(p0["id"]):
            raise EkijokaError(f"{case}: {len(p['id'])} particles at t = {t:g} s, {len(p0['id'])} at the start")
        a_mom, a_pr, a_box = shape(p["x"], p["y"], d)
        vy = dict(zip(p["id"].astype(int), p["vy"]))
        ys = dict(zip(p["id"].astype(int), p["y"]))
        v_side = np.mean([vy[int(i)] for i in side])
        v_centre = np.mean([vy[int(i)] for i in centre])
        rise = np.mean([ys[int(i)] for i in side]) - np.mean([ys[int(i)] for i in centre])
        rows.append([t, a_mom, a_pr, a_box, p["x"].mean(), p["y"].mean(), (p["y"] - p["radius"]).min(),
                     v_side, v_centre, rise, int((p["vy"] > 0).sum()), ul, ur])
    return np.array(rows), {"d": d, "n": len(p0["id"]), "side": len(side), "centre": len(centre),
                            "width": width}


COLUMNS = ["time", "aspect_moments", "aspect_principal", "aspect_box", "x_centroid", "y_centroid",
           "lowest_bottom", "vy_side", "vy_centre", "side_above_centre", "n_rising",
           "uy_strip_left", "uy_strip_right"]
