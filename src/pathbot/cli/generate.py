"""``pathbot generate`` (mazes, rooms, random maps) and ``pathbot scen`` (a MovingAI scenario
file for any map)."""

from __future__ import annotations

import argparse
from pathlib import Path


def add_parsers(sub) -> None:
    g = sub.add_parser("generate", help="write a maze, rooms or random map",
                       description="Generate a map to test on: maze (recursive division), rooms "
                                   "(the same, stopped at rooms, with doors), or random "
                                   "obstacles. The format follows OUT's extension.")
    g.add_argument("kind", choices=("maze", "rooms", "random"))
    g.add_argument("width", type=int)
    g.add_argument("height", type=int)
    g.add_argument("out", help="map file to write (.json, .map, .yaml, .png, ...)")
    g.add_argument("--density", type=float, default=0.25, help="random: share of blocked cells")
    g.add_argument("--seed", type=int, default=0, help="random seed (the same seed, the same map)")
    g.add_argument("--room", type=int, default=8, help="rooms: the smallest room side in cells")
    g.add_argument("--cell-size", type=float, default=0.1, help="metres per cell")
    g.add_argument("--scale", type=int, default=1,
                   help="passages and walls K cells wide (generated K times smaller, scaled up)")
    g.set_defaults(func=run_generate)

    s = sub.add_parser("scen", help="write a MovingAI .scen file for a map",
                       description="Scenarios in buckets by optimal length (Dijkstra, 8-connected, "
                                   "no corner cutting), for pathbot bench and other planners.")
    s.add_argument("map", help="any map pathbot reads")
    s.add_argument("out", help=".scen file to write")
    s.add_argument("--per-bucket", type=int, default=10, help="scenarios in each bucket")
    s.add_argument("--seed", type=int, default=0)
    s.set_defaults(func=run_scen)


def run_generate(args: argparse.Namespace) -> int:
    from ..maps.generate import generate
    from ..maps.loader import save_any
    doc = generate(args.kind, args.width, args.height, args.density, args.seed, args.room,
                   max(1, args.scale))
    doc.cell_size = args.cell_size
    save_any(doc, Path(args.out))
    walls = sum(1 for y in range(doc.grid.height) for x in range(doc.grid.width)
                if not doc.grid.is_free(x, y))
    print(f"wrote {args.out}: {args.kind} {args.width}x{args.height}, {walls} walls, "
          f"start {doc.start}, goal {doc.goal}")
    return 0


def run_scen(args: argparse.Namespace) -> int:
    from ..maps.loader import load_any
    from ..maps.scen import write_scen
    doc = load_any(args.map)
    n, named = write_scen(doc.grid, Path(args.map), Path(args.out), args.per_bucket, args.seed)
    print(f"wrote {args.out}: {n} scenarios on {named}")
    return 0
