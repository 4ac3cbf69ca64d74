"""ekijoka hard-cases OUTDIR: run the stability suite's hard cases (the builders the
tests use, ekijoka.cases.hard) and write what was measured on each to
OUTDIR/hard_cases.md and OUTDIR/hard_cases.csv."""
import csv
from dataclasses import asdict
from pathlib import Path

from ..cases.hard import CASES, case_notes
from .bench_settling import foam_env


def add_parser(sub):
    p = sub.add_parser("hard-cases", help="the stability suite's hard cases: boundedness measured")
    p.add_argument("outdir")
    p.add_argument("--cases", nargs="+", default=list(CASES), choices=list(CASES), metavar="CASE",
                   help="default: all of " + " ".join(CASES))


def run(args):
    out = Path(args.outdir)
    out.mkdir(parents=True, exist_ok=True)
    env = foam_env()
    rows = []
    for name in args.cases:
        hc = CASES[name](out / name)
        proc = hc.run(env, check=False)
        row = dict(case=name, returncode=proc.returncode)
        try:
            row.update(asdict(hc.measure()))
            row.update(case_notes(name, hc))
        except Exception as err:        # a blown-up run: say so and go on with the others
            row["error"] = str(err).splitlines()[0]
        rows.append(row)
        print(", ".join(f"{k} {v:.3g}" if isinstance(v, float) else f"{k} {v}" for k, v in row.items()),
              flush=True)
    keys = list(dict.fromkeys(k for r in rows for k in r))
    with (out / "hard_cases.csv").open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    fmt = lambda v: f"{v:.3g}" if isinstance(v, float) else str(v)  # noqa: E731
    lines = ["| " + " | ".join(keys) + " |", "|" + "---|" * len(keys)]
    lines += ["| " + " | ".join(fmt(r.get(k, "")) for k in keys) + " |" for r in rows]
    (out / "hard_cases.md").write_text("\n".join(lines) + "\n")
    print(f"ekijoka: wrote {out / 'hard_cases.md'} and hard_cases.csv")
    return 0 if all(r["returncode"] == 0 and "error" not in r for r in rows) else 1
