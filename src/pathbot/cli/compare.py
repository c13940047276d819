"""``pathbot compare``: the seed thesis's experiments on one map, in one figure."""

from __future__ import annotations

import argparse
from pathlib import Path

from .args import MAP_HELP


def add_parser(sub) -> None:
    c = sub.add_parser("compare", help="the seed thesis's experiments in one figure",
                       description="Plan the map's query with every setting of the seed's tests "
                                   "and draw the panels side by side.")
    c.add_argument("map", nargs="?", help=MAP_HELP)
    c.add_argument("--out", required=True, help="PNG to write")
    c.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..app.compare import compare
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)  # out/compare.png: out/ is made
    for line in compare(args.map, args.out):
        print(line)
    print(f"wrote {args.out}")
    return 0
