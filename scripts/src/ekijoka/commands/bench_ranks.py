"""ekijoka bench-ranks OUTDIR: the bytes each rank sends and receives per coupling step
with each particle exchange (allToAll, local) on 1, 2 and 4 ranks, and the coupled
2-rank speed-up against stock interFoam's own on the same case and run length (issue 16,
item 3).

The case is bench-cost's 2D block of --n particles (default 315: particleBlock's tank,
mesh and particles), --warmup + --steps fixed steps of 1 ms, decomposed with method
simple (n np 1 1). The timed runs (--np, default 1 2) go in rounds: stock interFoam,
then each exchange, on 1 rank, then on 2; the runs of --bytes-np (default 4; more ranks
than this machine's 2 cores) count for the bytes only. Writes

  OUTDIR/ranks_traffic.csv  exchange, np, rank, sent_bytes, received_bytes, timed
  OUTDIR/ranks_timing.csv   solver, np, s_per_step (wall time per step after the warm-up,
                            from the arrival of the ExecutionTime lines), speedup (over
                            the same solver on the fewest ranks), of_stock_speedup (that
                            speed-up over stock's on as many ranks), the time per part
  OUTDIR/ranks.md           both tables, printed at the end
  OUTDIR/ranks.png          the bytes per rank per exchange, and the speed-ups beside stock's.
The runs stay in OUTDIR/<exchange|stock>_np<N>/; --reuse reads those already finished."""
import csv
import time
from pathlib import Path

from ..bench.cost import WARMUP
from .._errors import EkijokaError
from ..bench.ranks import markdown, plot, run_ranks
from .bench_settling import foam_env


def add_parser(sub):
    p = sub.add_parser("bench-ranks", help="bytes per rank per coupling step and the 2-rank speed-up, per exchange")
    p.add_argument("outdir")
    p.add_argument("--n", type=int, default=315, help="particles (default 315: particleBlock)")
    p.add_argument("--steps", type=int, default=20, help="measured steps (default 20)")
    p.add_argument("--warmup", type=int, default=WARMUP, help=f"steps before the measured ones (default {WARMUP})")
    p.add_argument("--np", nargs="+", type=int, default=[1, 2], help="timed rank counts (default 1 2)")
    p.add_argument("--bytes-np", nargs="*", type=int, default=[4],
                   help="rank counts for the bytes only (default 4; none: no such run)")
    p.add_argument("--exchange", nargs="+", default=["allToAll", "local"],
                   help="exchanges to compare (default allToAll local)")
    p.add_argument("--reuse", action="store_true", help="read runs already finished in OUTDIR")


def write_rows(rows, path):
    names = list(dict.fromkeys(k for r in rows for k in r))
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=names, restval="nan")
        w.writeheader()
        w.writerows(rows)


def run(args):
    if args.n < 2:
        raise EkijokaError(f"--n {args.n}: 2 particles or more")
    if args.steps < 1 or args.warmup < 1:
        raise EkijokaError("--steps and --warmup: at least 1")
    if any(n < 1 for n in args.np + args.bytes_np):
        raise EkijokaError("--np, --bytes-np: at least 1 rank")
    unknown = set(args.exchange) - {"allToAll", "local"}
    if unknown:
        raise EkijokaError(f"--exchange {' '.join(sorted(unknown))}: use allToAll or local")
    out = Path(args.outdir)
    start = time.perf_counter()
    traffic, timing = run_ranks(out, args.n, args.steps, args.warmup, tuple(args.np), tuple(args.bytes_np),
                                tuple(args.exchange), foam_env(), reuse=args.reuse)
    write_rows(traffic, out / "ranks_traffic.csv")
    write_rows(timing, out / "ranks_timing.csv")
    table = markdown(traffic, timing, args.n, args.steps)
    (out / "ranks.md").write_text(table)
    plot(traffic, timing, out / "ranks.png")
    print(table, end="")
    print(f"ekijoka: wrote {out}/ranks_traffic.csv, ranks_timing.csv, ranks.md, ranks.png "
          f"({time.perf_counter() - start:.0f} s)")
