"""`ekijoka <command> ...`: one module per command in ekijoka.commands."""
import argparse
import sys

from ._errors import EkijokaError
from .commands import bench_advection, bench_drag, bench_settling, clone, foam_error, heights, plot, repose, snapshots

COMMANDS = {"bench-drag": bench_drag, "bench-settling": bench_settling, "clone": clone, "heights": heights, "plot": plot, "snapshots": snapshots, "repose": repose,
            "bench-advection": bench_advection, "foam-error": foam_error}


def main(argv=None):
    parser = argparse.ArgumentParser(prog="ekijoka", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    for name, module in COMMANDS.items():
        module.add_parser(sub)
    args = parser.parse_args(argv)
    try:
        return COMMANDS[args.command].run(args) or 0
    except EkijokaError as err:
        print(f"ekijoka: error: {err}", file=sys.stderr)
        return 1
