"""ekijoka snapshots CASE_DIR: water (alpha.water = 0.5 contour filled) and particles
at a few write times of a 2D (x-y) run, one PNG panel each."""
from pathlib import Path

import numpy as np

from .._errors import EkijokaError
from .._foam import read_internal_field, time_dirs
from .._particles import read_particles


def add_parser(sub):
    p = sub.add_parser("snapshots", help="water and particles at write times of a 2D run")
    p.add_argument("case_dir")
    p.add_argument("--panels", type=int, default=6, help="number of times shown (default 6)")


def run(args):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle

    case = Path(args.case_dir)
    centres = read_internal_field(case / "0" / "C")
    times = [(t, p) for t, p in time_dirs(case) if (p / "alpha.water").is_file()]
    if not times:
        raise EkijokaError(f"{case}: no time directory with alpha.water (run the case first)")
    pick = np.unique(np.linspace(0, len(times) - 1, min(args.panels, len(times))).round().astype(int))
    csv = case / "postProcessing" / "particles.csv"
    history = read_particles(csv) if csv.is_file() else None

    cols = min(3, len(pick))
    rows = -(-len(pick) // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4 * cols, 4 * rows), squeeze=False)
    for ax, i in zip(axes.flat, pick):
        t, path = times[i]
        alpha = read_internal_field(path / "alpha.water", len(centres))
        ax.tricontourf(centres[:, 0], centres[:, 1], alpha, levels=[0.5, 1.01], colors=["#3b7dd8"])
        if history is not None and len(history.ids):
            p = history.at(t)
            ax.add_collection(PatchCollection(
                [Circle((x, y), r) for x, y, r in zip(p["x"], p["y"], p["radius"])],
                facecolor="#b5651d", edgecolor="k", linewidth=0.3))
        ax.set(title=f"t = {t:g} s", aspect="equal",
               xlim=(centres[:, 0].min(), centres[:, 0].max()), ylim=(centres[:, 1].min(), centres[:, 1].max()))
    for ax in axes.flat[len(pick):]:
        ax.axis("off")
    fig.tight_layout()
    (case / "plots").mkdir(exist_ok=True)
    out = case / "plots" / "snapshots.png"
    fig.savefig(out, dpi=110)
    plt.close(fig)
    print(f"ekijoka: wrote {out}")
