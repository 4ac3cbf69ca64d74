"""ekijoka bench-advection OUTDIR: smooth 1-D and 2-D advection, CUL against upwind and
linearUpwind: errors, observed orders and wall times as a table and plots."""
from ..bench import advection


def add_parser(sub):
    p = sub.add_parser("bench-advection",
                       help="smooth-advection accuracy and cost of CUL, upwind, linearUpwind")
    p.add_argument("outdir", help="where results.csv, results.md and the PNG plots go")
    p.add_argument("--quick", action="store_true", help="two small meshes per case (a check, not a result)")
    p.add_argument("--keep-cases", action="store_true", help="keep the case folders in OUTDIR/cases")


def run(args):
    meshes = {1: (16, 32), 2: (16, 32)} if args.quick else None
    rows = advection.run_benchmark(args.outdir, meshes=meshes, keep_cases=args.keep_cases)
    print()
    print(advection.markdown_table(rows))
    print(f"ekijoka: wrote {args.outdir}/results.csv, results.md, error_vs_cells.png, error_vs_walltime.png")
