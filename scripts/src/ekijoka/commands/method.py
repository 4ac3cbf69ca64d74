"""ekijoka method NAME CASE_DIR: set a case's numerical method to a preset (ekijoka.cases.methods:
default, or seed: CULtangent interface, explicit bounded CUL momentum)."""
from ..cases.methods import PRESETS, apply_preset, preset_entries


def add_parser(sub):
    p = sub.add_parser("method", help="switch a case to a numerical-method preset (default, seed)")
    p.add_argument("name", choices=list(PRESETS))
    p.add_argument("case", nargs="?", default=".")


def run(args):
    apply_preset(args.name, args.case)
    for (f, e), v in preset_entries(args.name).items():
        print(f"ekijoka: method {args.name}: {f}: {e} {v}")
