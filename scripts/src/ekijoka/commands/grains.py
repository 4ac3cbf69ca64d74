"""ekijoka grains FILE: a LIGGGHTS include of grains on a loose 2D lattice to rain from
(create_atoms + set, tags 1..N): N grains across WIDTH, diameters uniform in a range;
with --floor a rough floor first, one row of the same grains on the floor (tags before
the rain's, the group floor, held by the decks)."""
import numpy as np

from ..cases import liquefaction as _liquefaction


def add_parser(sub):
    p = sub.add_parser("grains", help="write a LIGGGHTS include of grains on a loose 2D lattice")
    p.add_argument("file")
    p.add_argument("--number", type=int, default=2000, help="grains to rain (the floor's besides)")
    p.add_argument("--width", type=float, default=0.2, help="container width [m]")
    p.add_argument("--diameter", type=float, nargs=2, default=(1.8e-3, 2.2e-3), metavar=("MIN", "MAX"))
    p.add_argument("--spacing", type=float, default=2.4e-3, help="lattice spacing [m]")
    p.add_argument("--z", type=float, default=1.25e-3, help="the plane of a 2D scene [m]")
    p.add_argument("--density", type=float, default=2650.0)
    p.add_argument("--seed", type=int, default=4711)
    p.add_argument("--floor", action="store_true",
                   help="a rough floor: a row of the same grains on the floor, held (group floor)")


def run(args):
    x, y, z, d = _liquefaction.rain_lattice(args.number, args.width, args.spacing, args.seed,
                                            args.diameter, args.z)
    floor = 0
    if args.floor:
        fx, fy, fz, fd = _liquefaction.floor_row(args.width, args.diameter, args.seed, args.z)
        floor = len(fx)
        y = y + fd.max()                # the lattice above the floor's row
        x, y, z, d = (np.concatenate(p) for p in ((fx, x), (fy, y), (fz, z), (fd, d)))
    _liquefaction.write_grains(args.file, x, y, z, d, args.density, floor=floor)
    print(f"ekijoka: {args.number} grains (d {d.min() * 1e3:.2f}-{d.max() * 1e3:.2f} mm, "
          f"{y.max() * 1e3:.1f} mm high lattice)" + (f" on a rough floor of {floor}" if floor else "")
          + f" -> {args.file}")
