"""The ``pathbot`` command line: one module per command (each with ``add_parser``), the
shared arguments in ``args``; this builds the parser and runs the command chosen."""

from __future__ import annotations

import argparse
import os
import sys

from ..maps import MapError
from ..session import LogError
from . import (
    bench,
    calibrate,
    compare,
    convert,
    explore,
    figures,
    generate,
    keygen,
    localize,
    mapf,
    plan,
    plot,
    replay,
    robots,
    send,
    sim,
)

# in the order `pathbot --help` lists them
COMMANDS = (plan, bench, mapf, sim, compare, explore, robots, figures, convert, send, keygen)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="pathbot", description=(
        "Plan paths on grid maps, simulate a robot driving them, and send them to the robot."))
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for command in COMMANDS:
        command.add_parser(sub)
    replay.add_parser(sub)
    plot.add_parser(sub)
    generate.add_parsers(sub)
    calibrate.add_parser(sub)
    localize.add_parser(sub)
    return parser


def _default_maps(args: argparse.Namespace) -> None:
    """Commands run without a MAP use the bundled m02.json, found from any folder."""
    if getattr(args, "map", "") is None and args.func is not sim.run:
        from ..maps.bundled import bundled_map
        args.map = str(bundled_map())
        args.untitled = True  # the bundled map: never saved over


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``pathbot`` console script."""
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    args = build_parser().parse_args(argv)
    _default_maps(args)
    try:
        return args.func(args)
    except BrokenPipeError:  # `pathbot plan … | head`: the reader has what it wanted
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())  # so that Python's own flush at exit is quiet too
        return 0
    except (MapError, LogError) as e:
        print(e, file=sys.stderr)  # one line: "file: reason"
        return 2
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
