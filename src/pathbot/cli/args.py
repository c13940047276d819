"""The command line's shared arguments: cells, planner options, addresses, the link key and
the map query, one definition each."""

from __future__ import annotations

import argparse
import math
import sys

from ..planning import ALGORITHMS, HEURISTICS, PlanOptions
from ..planning.result import OBJECTIVES

MAP_HELP = "map file, any format pathbot reads (default: the bundled m02.json)"


LANG_HELP = ("the window's language: en (English) or pl (Polish); default: from the locale "
             "(LC_ALL, LC_MESSAGES, LANG), else English")
KEY_HELP = ("file whose one line is the robot's link key (default: $PATHBOT_KEY_FILE; "
            "docs/SECURITY.md)")


def command(sub, name: str, summary: str, doc: str) -> argparse.ArgumentParser:
    """The parser of command ``name``: ``summary`` in ``pathbot --help``, and its module's
    docstring ``doc`` after the first paragraph as the description of its own help."""
    _, _, rest = doc.partition("\n\n")
    return sub.add_parser(name, help=summary, description=" ".join(rest.split()) or None)


def add_robot_option(p: argparse.ArgumentParser) -> None:
    """``--robot HOST:PORT``, the robot-sim a local `make run` starts by default."""
    p.add_argument("--robot", default="127.0.0.1:3333", help="HOST:PORT (default 127.0.0.1:3333)")


def cell(text: str) -> tuple[int, int]:
    try:
        x, y = (int(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected X,Y (two whole numbers), got {text!r}") from None
    return x, y


def add_planner_options(p: argparse.ArgumentParser) -> None:
    """The planner options shared by every subcommand that plans."""
    g = p.add_argument_group("planner")
    g.add_argument("--algorithm", "-a", choices=ALGORITHMS, default=None,
                   help="search algorithm (default astar)")
    g.add_argument("--heuristic", choices=HEURISTICS, default=None,
                   help="heuristic (default octile)")
    g.add_argument("--weight", "-k", type=float, default=None,
                   help="gain K on the heuristic; K > 1 is weighted A* (default 1)")
    g.add_argument("--d1", type=float, default=None, help="octile straight cost D1 (default 1)")
    g.add_argument("--d2", type=float, default=None,
                   help="octile diagonal cost D2 (default sqrt 2)")
    g.add_argument("--no-diagonal", dest="diagonal", action="store_false", default=None,
                   help="4-connected moves only")
    g.add_argument("--no-correction", dest="corner_correction", action="store_false",
                   default=None, help="allow diagonals to cut between blocked corners")
    g.add_argument("--inflate", dest="inflation", type=float, default=None,
                   help="robot radius in cells: walls grow by it before planning")
    g.add_argument("--inflate-m", type=float, default=None,
                   help="robot radius in metres (needs a cell size from the map or --cell-size)")
    g.add_argument("--objective", choices=OBJECTIVES, default=None,
                   help="length: the shortest path; time: the fastest to drive (default length)")
    g.add_argument("--tolerance", type=distance, default=None, metavar="R",
                   help="accept any cell within R of the goal: cells, or metres as 0.3m")
    g.add_argument("--nearest", action="store_true", default=None,
                   help="when the goal cannot be reached, plan to the reachable cell nearest it")
    g.add_argument("--max-expansions", type=int, default=None, metavar="N",
                   help="end the search after N expansions (reason: search limit)")
    g.add_argument("--time-limit", type=float, default=None, metavar="S",
                   help="end the search after S seconds (reason: search limit; IDA* 10 s)")


def distance(text: str) -> tuple[float, bool]:
    """A tolerance: (value, in metres)."""
    metres = text.endswith("m")
    try:
        v = float(text[:-1] if metres else text)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected a distance in cells or metres (0.3m), got {text!r}") from None
    if not (v >= 0 and math.isfinite(v)):
        raise argparse.ArgumentTypeError(f"a tolerance is >= 0, got {text!r}")
    return v, metres


def options_from_args(args: argparse.Namespace, base: PlanOptions | None = None,
                      cell_size: float | None = None) -> PlanOptions:
    """PlanOptions from parsed arguments, over ``base`` for the ones not given."""
    fields = dict((base or PlanOptions()).__dict__)
    for name in ("algorithm", "heuristic", "weight", "d1", "d2", "diagonal",
                 "corner_correction", "inflation", "objective", "nearest", "max_expansions",
                 "time_limit"):
        v = getattr(args, name, None)
        if v is not None:
            fields[name] = v
    tolerance = getattr(args, "tolerance", None)
    if tolerance is not None:
        value, metres = tolerance
        if metres and not cell_size:
            raise ValueError("a tolerance in metres needs a cell size: use a .json map or --cell-size")
        fields["tolerance"] = value / cell_size if metres else value
    if cell_size:
        fields["cell_size"] = cell_size
    radius_m = getattr(args, "inflate_m", None)
    if radius_m is not None:
        if not cell_size:
            raise ValueError("--inflate-m needs a cell size: use a .json map or --cell-size")
        fields["inflation"] = radius_m / cell_size
    return PlanOptions(**fields)


def map_query(args: argparse.Namespace):
    """The map of args.map and its query: --start and --goal, else the map's; None (the error
    printed) when either is missing."""
    from ..maps.loader import load_any
    doc = load_any(args.map)
    goals = args.goal if isinstance(args.goal, list) else [args.goal] if args.goal else []
    start, goals = args.start or doc.start, goals or ([doc.goal] if doc.goal else [])
    if start is None or not goals:
        print("error: give --start X,Y and --goal X,Y (this map has none)", file=sys.stderr)
        return None
    return doc, start, goals


def timeout_ok(args: argparse.Namespace) -> bool:
    """--timeout is a finite number of seconds > 0; else the error is printed."""
    if args.timeout > 0 and math.isfinite(args.timeout):
        return True
    print("error: --timeout takes seconds > 0", file=sys.stderr)
    return False


def address(text: str) -> tuple[str, int]:
    from ..link.protocol import parse_address
    try:
        return parse_address(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected HOST[:PORT], got {text!r}") from None


def link_key(args: argparse.Namespace) -> bytes | None:
    """The key of --key-file or $PATHBOT_KEY_FILE; a bad key file exits 2 with one line."""
    from ..link.keys import KeyFileError, resolve_key
    try:
        return resolve_key(args.key_file)
    except KeyFileError as e:
        print(f"error: key file {e}", file=sys.stderr)
        raise SystemExit(2) from None
