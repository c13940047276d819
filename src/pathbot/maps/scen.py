"""Write a MovingAI scenario file for any map, so other planners can be benchmarked on it.

Scenarios are grouped in buckets by optimal length (bucket = floor(length / 4), as the
MovingAI sets are), up to ``per_bucket`` in each. Starts are drawn at random among the free
cells; for each, one Dijkstra gives the optimal length to every cell (8-connected, no corner
cutting: the MovingAI rules), and goals are drawn from the buckets still short of scenarios.
"""

from __future__ import annotations

import random
from pathlib import Path

from ..files import atomic_write
from ..planning.distance_map import distance_map
from ..planning.grid import Grid

BUCKET = 4.0


def make_scenarios(grid: Grid, per_bucket: int = 10, starts: int = 40, seed: int = 0,
                   ) -> list[tuple[int, tuple[int, int], tuple[int, int], float]]:
    """(bucket, start, goal, optimal length) for scenarios on ``grid``, by bucket."""
    rng = random.Random(seed)
    free = [(x, y) for y in range(grid.height) for x in range(grid.width) if grid.is_free(x, y)]
    if len(free) < 2:
        return []
    found: dict[int, list] = {}
    for start in rng.sample(free, min(starts, len(free))):
        by_bucket: dict[int, list] = {}
        for cell, d in distance_map(grid, start).items():
            if d > 0:
                by_bucket.setdefault(int(d // BUCKET), []).append((cell, d))
        for b, cells in by_bucket.items():
            have = found.setdefault(b, [])
            if len(have) < per_bucket:
                goal, d = rng.choice(cells)
                have.append((b, start, goal, d))
    return [s for b in sorted(found) for s in found[b]]


def format_scen(scenarios, map_name: str, grid: Grid) -> str:
    lines = ["version 1"]
    for b, (sx, sy), (gx, gy), d in scenarios:
        lines.append(f"{b}\t{map_name}\t{grid.width}\t{grid.height}\t{sx}\t{sy}\t{gx}\t{gy}\t{d:.8f}")
    return "\n".join(lines) + "\n"


def write_scen(grid: Grid, map_path: Path, out: Path, per_bucket: int = 10,
               seed: int = 0) -> tuple[int, Path]:
    """Write OUT.scen for ``grid``; a map that is not a .map file is also written as OUT's
    .map beside it (what the scenarios name). Returns (scenarios, the .map they name)."""
    from .movingai import save_map
    if map_path.suffix == ".map":
        named = map_path
    else:
        named = out.with_suffix(".map")
        save_map(grid, named)
    scenarios = make_scenarios(grid, per_bucket, seed=seed)
    atomic_write(out, format_scen(scenarios, named.name, grid).encode("ascii"))
    return len(scenarios), named
