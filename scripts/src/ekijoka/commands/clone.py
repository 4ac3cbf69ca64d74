"""ekijoka clone CASE DEST: copy a case and its LIGGGHTS deck into a run folder."""
from ..cases.clone import clone_case


def add_parser(sub):
    p = sub.add_parser("clone", help="copy openfoam-cases/CASE and its deck to DEST")
    p.add_argument("case")
    p.add_argument("dest")


def run(args):
    dest = clone_case(args.case, args.dest)
    print(f"ekijoka: {args.case} -> {dest}")
