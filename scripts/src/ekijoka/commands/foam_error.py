"""ekijoka foam-error LOG [--case DIR]: the one-line cause of a failed run (our error line,
OpenFOAM's FatalError condensed, or LIGGGHTS's ERROR); exit 1 if the log has none."""
import sys
from pathlib import Path

from .._errors import EkijokaError
from ..analysis.foam_error import condense


def add_parser(sub):
    p = sub.add_parser("foam-error", help="the one-line cause of a failed run, from its log")
    p.add_argument("log")
    p.add_argument("--case", help="case folder (default: the log's folder)")


def run(args):
    log = Path(args.log)
    if not log.is_file():
        raise EkijokaError(f"{log}: not found")
    line = condense(log.read_text(errors="replace"), args.case or log.parent)
    if line is None:
        return 1
    print(line, file=sys.stderr)
    return 0
