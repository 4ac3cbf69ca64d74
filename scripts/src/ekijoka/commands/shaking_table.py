"""ekijoka shaking-table CASE: constant/acceleration.dat (the table of system/fvOptions'
tabulatedAccelerationSource) from constant/shakingProperties, up to endTime."""
from ..cases import liquefaction as _liquefaction


def add_parser(sub):
    p = sub.add_parser("shaking-table", help="the shaking's acceleration table from constant/shakingProperties")
    p.add_argument("case", nargs="?", default=".")


def run(args):
    out, s = _liquefaction.write_table(args.case)
    print(f"ekijoka: shaking {s.amplitude:g} m/s^2 at {s.frequency:g} Hz, {s.cycles:g} cycles "
          f"from {s.start:g} s to {s.end:g} s -> {out}")
