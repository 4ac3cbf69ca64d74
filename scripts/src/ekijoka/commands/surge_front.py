"""ekijoka surge-front CASE_DIR: the surge front of a damBreakWaterAir run against Martin &
Moyce (1952) → CASE_DIR/plots/surge_front.png, and the front error on stdout."""
from pathlib import Path

import numpy as np

from .._dambreak import A, T_SCALE, DamBreakRun, reference


def add_parser(sub):
    p = sub.add_parser("surge-front", help="dam-break surge front against Martin & Moyce (1952)")
    p.add_argument("case_dir")


def run(args):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    case = Path(args.case_dir)
    r = DamBreakRun(case, 0, "")
    tf = r.front()
    err = r.front_error()
    ref = reference()
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(ref[:, 0], ref[:, 1], "ks", ms=5, label="Martin & Moyce (1952), a = 2.25 in")
    ax.plot(tf[:, 0] * T_SCALE, tf[:, 1] / A, "-", label=case.resolve().name)
    ax.set(xlabel="T = t (2g/a)$^{1/2}$", ylabel="Z = x/a", title="dam break surge front")
    ax.legend(fontsize=8)
    fig.tight_layout()
    (case / "plots").mkdir(exist_ok=True)
    fig.savefig(case / "plots" / "surge_front.png", dpi=120)
    dz = err[:, 2] - err[:, 1]
    print(f"ekijoka: surge front: {len(err)} measured points, rms(Z - Z_exp) = "
          f"{np.sqrt(np.mean(dz ** 2)):.3f} a, mean {np.mean(dz):+.3f} a; plots/surge_front.png")
