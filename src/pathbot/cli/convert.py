"""``pathbot convert``: maps between every format pathbot reads.

The input's format is read from its content. The output's comes from --to, else its
extension: .json (pathbot), .map (MovingAI), .txt (thesis digit grid), .yaml (ROS
map_server, with a .pgm beside it), .png/.bmp (image).
"""

from __future__ import annotations

import argparse

from ..maps.loader import FORMATS
from .args import command


def add_parser(sub) -> None:
    v = command(sub, "convert", "convert maps between every format pathbot reads", __doc__)
    v.add_argument("input")
    v.add_argument("output")
    v.add_argument("--to", choices=tuple(FORMATS),
                   help="output format; 'thesis' writes the thesis app's JSON and digit grid")
    v.add_argument("--cell-size", type=float, help="metres per cell for the output")
    v.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..maps.loader import load_any, save_any
    doc = load_any(args.input)
    if args.cell_size:
        doc.cell_size = args.cell_size
    doc.path = None
    save_any(doc, args.output, args.to)
    print(f"wrote {args.output} ({doc.grid.width}x{doc.grid.height}, "
          f"{len(doc.grid.blocked_cells())} blocked cells)")
    return 0
