"""ekijoka bench-vof OUTDIR: Zalesak's slotted disk and the Rider-Kothe single vortex
for the volume-fraction methods MULES, isoAdvector, CUL, CULtangent (vofAdvectionFoam):
shape error, volume error, boundedness, interface thickness and wall time."""
from ..bench import vof
from .._errors import EkijokaError
from ..cases.vof import BENCHMARKS, METHODS


def add_parser(sub):
    p = sub.add_parser("bench-vof", help="Zalesak and Rider-Kothe interface advection for the VoF methods")
    p.add_argument("outdir", help="where results.csv, results.md, shapes.png and error_vs_walltime.png go")
    p.add_argument("--meshes", default="32,64,128", help="cells per side, comma-separated (default 32,64,128)")
    p.add_argument("--benchmarks", default=",".join(BENCHMARKS), help="zalesak,riderKothe (default both)")
    p.add_argument("--methods", default=",".join(METHODS),
                   help=f"comma-separated, of {','.join(METHODS)} (default all)")
    p.add_argument("--quick", action="store_true", help="meshes 16,32 (a check, not a result)")
    p.add_argument("--keep-cases", action="store_true", help="keep the case folders in OUTDIR/cases")


def run(args):
    try:
        meshes = (16, 32) if args.quick else tuple(int(s) for s in args.meshes.split(","))
    except ValueError:
        raise EkijokaError(f"--meshes: {args.meshes!r}: not integers; fix: e.g. --meshes 32,64,128") from None
    names = [s for s in args.benchmarks.split(",") if s]
    for s in names:
        if s not in BENCHMARKS:
            raise EkijokaError(f"--benchmarks: {s}: unknown; fix: use {','.join(BENCHMARKS)}")
    methods = [s for s in args.methods.split(",") if s]
    for m in methods:
        if m not in METHODS:
            raise EkijokaError(f"--methods: {m}: unknown; fix: use {','.join(METHODS)}")
    rows = vof.run_benchmark(args.outdir, meshes=meshes, methods=tuple(methods), benchmarks=names,
                             keep_cases=args.keep_cases)
    print()
    print(vof.markdown_table(rows))
    print(f"ekijoka: wrote {args.outdir}/results.csv, results.md, shapes.png, error_vs_walltime.png")
