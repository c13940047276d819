#!/usr/bin/env python3
"""Regenerate the bundled maps in maps/ (deterministic; run from the repository root)."""

from __future__ import annotations

import random
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src"))

from pathbot.maps.doc import MapDoc, RobotParams  # noqa: E402
from pathbot.maps.mapfile import save_json_map  # noqa: E402
from pathbot.planning import Grid  # noqa: E402


def rect(g: Grid, x0: int, y0: int, x1: int, y1: int) -> None:
    """Block the inclusive rectangle (x0, y0)-(x1, y1)."""
    for y in range(y0, y1 + 1):
        for x in range(x0, x1 + 1):
            g.set_blocked(x, y)


def m02() -> MapDoc:
    """35x35 like the seed's test map: a corner squeeze, a U trap and scattered pillars."""
    g = Grid(35, 35)
    rect(g, 0, 0, 34, 0), rect(g, 0, 34, 34, 34), rect(g, 0, 0, 0, 34), rect(g, 34, 0, 34, 34)
    # A wall whose two halves touch only at a corner: diagonals without the
    # correction squeeze through at (8,16)/(9,17); with it, the path goes round below.
    rect(g, 8, 1, 8, 16)
    rect(g, 9, 17, 9, 29)
    # A U open towards the start: greedy heuristics (K = 10) run into it.
    rect(g, 16, 8, 24, 8)
    rect(g, 16, 26, 24, 26)
    rect(g, 24, 8, 24, 26)
    # Pillars near the goal, in a diagonal row, so the corner rule matters there too.
    for i in range(4):
        g.set_blocked(27 + i, 10 + i)
        g.set_blocked(28 + i, 10 + i)
    rect(g, 28, 20, 29, 21)
    rect(g, 30, 24, 31, 25)
    return MapDoc(grid=g, start=(3, 12), goal=(31, 17), cell_size=0.1, tile_size=20,
                  robot=RobotParams(speed=2.0, radius=0.07, tolerance=0.2, max_speed=0.3))


def warehouse() -> MapDoc:
    """120x80 warehouse: shelf aisles, a cross aisle and a loading dock."""
    w, h = 120, 80
    g = Grid(w, h)
    rect(g, 0, 0, w - 1, 0), rect(g, 0, h - 1, w - 1, h - 1)
    rect(g, 0, 0, 0, h - 1), rect(g, w - 1, 0, w - 1, h - 1)
    for x in range(10, 100, 6):  # shelves two cells deep, aisles four wide
        rect(g, x, 6, x + 1, 34)
        rect(g, x, 42, x + 1, 72)
    rect(g, 104, 6, 104, 60)  # dock wall with two doors
    for y in (20, 21, 22, 48, 49, 50):
        g.set_blocked(104, y, False)
    return MapDoc(grid=g, start=(3, 3), goal=(112, 70), cell_size=0.25, tile_size=8,
                  robot=RobotParams(speed=2.0, radius=0.2, tolerance=0.3, max_speed=1.0))


def campus() -> MapDoc:
    """256x256 rooms with doors and random clutter (seeded)."""
    rnd = random.Random(2012)
    n = 256
    g = Grid(n, n)
    rect(g, 0, 0, n - 1, 0), rect(g, 0, n - 1, n - 1, n - 1)
    rect(g, 0, 0, 0, n - 1), rect(g, n - 1, 0, n - 1, n - 1)
    for k in range(32, n - 1, 32):
        rect(g, k, 1, k, n - 2)
        rect(g, 1, k, n - 2, k)
    for k in range(32, n - 1, 32):  # doors in every wall segment
        for j in range(0, n - 1, 32):
            d = j + rnd.randint(4, 26)
            for t in range(3):
                g.set_blocked(k, d + t, False)
            d = j + rnd.randint(4, 26)
            for t in range(3):
                g.set_blocked(d + t, k, False)
    for _ in range(900):  # clutter, away from the doors' cross aisles
        x, y = rnd.randint(2, n - 4), rnd.randint(2, n - 4)
        if x % 32 > 2 and y % 32 > 2:
            rect(g, x, y, x + rnd.randint(0, 2), y + rnd.randint(0, 2))
    start, goal = (5, 5), (250, 250)
    for x, y in (start, goal):
        rect(g, x - 1, y - 1, x + 1, y + 1)
        for yy in range(y - 1, y + 2):
            for xx in range(x - 1, x + 2):
                g.set_blocked(xx, yy, False)
    return MapDoc(grid=g, start=start, goal=goal, cell_size=0.5, tile_size=4,
                  robot=RobotParams(speed=2.0, radius=0.3, tolerance=0.3, max_speed=1.5))


def main() -> None:
    out = ROOT / "maps"
    out.mkdir(exist_ok=True)
    for name, make in (("m02", m02), ("warehouse", warehouse), ("campus256", campus)):
        save_json_map(make(), out / f"{name}.json")
        print(f"wrote maps/{name}.json")


if __name__ == "__main__":
    main()
