"""ekijoka grains FILE: a LIGGGHTS include of grains on a loose 2D lattice to rain from
(create_atoms + set, tags 1..N): N grains across WIDTH, diameters uniform in a range."""
from ..cases import liquefaction as _liquefaction


def add_parser(sub):
    p = sub.add_parser("grains", help="write a LIGGGHTS include of grains on a loose 2D lattice")
    p.add_argument("file")
    p.add_argument("--number", type=int, default=2000)
    p.add_argument("--width", type=float, default=0.2, help="container width [m]")
    p.add_argument("--diameter", type=float, nargs=2, default=(1.8e-3, 2.2e-3), metavar=("MIN", "MAX"))
    p.add_argument("--spacing", type=float, default=2.4e-3, help="lattice spacing [m]")
    p.add_argument("--z", type=float, default=1.25e-3, help="the plane of a 2D scene [m]")
    p.add_argument("--density", type=float, default=2650.0)
    p.add_argument("--seed", type=int, default=4711)


def run(args):
    x, y, z, d = _liquefaction.rain_lattice(args.number, args.width, args.spacing, args.seed,
                                            args.diameter, args.z)
    _liquefaction.write_grains(args.file, x, y, z, d, args.density)
    print(f"ekijoka: {args.number} grains (d {d.min() * 1e3:.2f}-{d.max() * 1e3:.2f} mm, "
          f"{y.max() * 1e3:.1f} mm high lattice) -> {args.file}")
