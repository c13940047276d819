#!/usr/bin/env python3
"""Plan the same MovingAI scenarios with pathbot and its peers in one run; print time ratios.

Peers (the optional ``bench`` extra): python-pathfinding (AStarFinder, octile,
only_when_no_obstacle), networkx (astar_path_length on the same 8-connected,
no-corner-cutting graph) and tcod (CustomGraph with the same edges, integer
costs scaled by 10^4). Costs are checked against each other and the file's
optimal length. The compiled reference (``compiled_astar.py``: a plain C++ A*, binary heap,
octile, corners not cut, g++ -O2) runs the same queries. Targets: pathbot A* >= 4x
python-pathfinding and >= 3x networkx; pathbot JPS >= 20x python-pathfinding; and against
the compiled A*, the median over the maps of each map's time ratio: JPS at least 2x faster,
A* within 4x.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from functools import partial
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src"))

sys.path.insert(0, str(ROOT / "benchmarks"))

from compiled_astar import run_compiled  # noqa: E402

from pathbot.maps.movingai import load_map, load_scenarios, matches_optimal  # noqa: E402
from pathbot.planning import Grid, plan  # noqa: E402
from pathbot.planning.gridindex import jump_index, legal_moves  # noqa: E402

DATA = ROOT.parent / "shared" / "benchmarks" / "movingai"
MAPS = ["Boston_0_256", "Paris_1_256", "den602d", "64room_005", "random512-40-5", "maze512-32-9"]
SMALL = "arena"


def pick(scens, n):
    """n scenarios spread evenly over the file (so over its length buckets)."""
    step = max(1, len(scens) // n)
    return scens[step - 1::step][:n]


def matrix(grid: Grid) -> list[list[int]]:
    return [[1 if grid.is_free(x, y) else 0 for x in range(grid.width)] for y in range(grid.height)]


def run_pathbot(grid, scens, algorithm):
    costs, t = [], 0.0
    for s in scens:
        r = plan(grid, s.start, s.goal, algorithm=algorithm)
        t += r.elapsed_s
        costs.append(r.cost)
    return costs, t


def run_pathfinding(grid, scens):
    from pathfinding.core.diagonal_movement import DiagonalMovement
    from pathfinding.core.grid import Grid as PFGrid
    from pathfinding.core.heuristic import octile
    from pathfinding.finder.a_star import AStarFinder
    pf = PFGrid(matrix=matrix(grid))
    finder = AStarFinder(diagonal_movement=DiagonalMovement.only_when_no_obstacle, heuristic=octile)
    costs, t = [], 0.0
    for s in scens:
        pf.cleanup()
        t0 = time.perf_counter()
        path, _ = finder.find_path(pf.node(*s.start), pf.node(*s.goal), pf)
        t += time.perf_counter() - t0
        costs.append(sum(math.hypot(b.x - a.x, b.y - a.y) for a, b in zip(path, path[1:])))
    return costs, t


def nx_graph(grid):
    import networkx as nx
    g = nx.Graph()
    for y in range(grid.height):
        for x in range(grid.width):
            if not grid.is_free(x, y):
                continue
            for dx, dy in ((1, 0), (0, 1), (1, 1), (-1, 1)):
                nx_, ny = x + dx, y + dy
                if not grid.is_free(nx_, ny):
                    continue
                if dx and dy and not (grid.is_free(x + dx, y) and grid.is_free(x, y + dy)):
                    continue
                g.add_edge((x, y), (nx_, ny), weight=math.sqrt(2) if dx and dy else 1.0)
    return g


def run_networkx(graph, scens):
    import networkx as nx

    def h(a, b):
        dx, dy = abs(a[0] - b[0]), abs(a[1] - b[1])
        return max(dx, dy) + (math.sqrt(2) - 1) * min(dx, dy)
    costs, t = [], 0.0
    for s in scens:
        t0 = time.perf_counter()
        c = nx.astar_path_length(graph, s.start, s.goal, heuristic=h, weight="weight")
        t += time.perf_counter() - t0
        costs.append(c)
    return costs, t


def run_tcod(grid, scens):
    import numpy as np
    import tcod.path
    free = np.array(matrix(grid), dtype=np.int8)  # [y, x]
    graph = tcod.path.CustomGraph(free.shape)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            if (dx, dy) == (0, 0):
                continue
            if dx and dy:
                cond = np.zeros_like(free)
                h, w = free.shape
                ys, xs = slice(max(0, -dy), h - max(0, dy)), slice(max(0, -dx), w - max(0, dx))
                ys2 = slice(max(0, dy), h - max(0, -dy))
                xs2 = slice(max(0, dx), w - max(0, -dx))
                cond[ys, xs] = free[ys2, xs] & free[ys, xs2]
                graph.add_edge((dy, dx), 14142, cost=free, condition=cond)
            else:
                graph.add_edge((dy, dx), 10000, cost=free)
    graph.set_heuristic(cardinal=10000, diagonal=14142)
    costs, t = [], 0.0
    for s in scens:
        t0 = time.perf_counter()
        pf = tcod.path.Pathfinder(graph)
        pf.add_root((s.start[1], s.start[0]))
        pf.resolve((s.goal[1], s.goal[0]))
        c = int(pf.distance[s.goal[1], s.goal[0]]) / 10000.0
        t += time.perf_counter() - t0
        costs.append(c)
    return costs, t


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--per-map", type=int, default=12, help="scenarios per map")
    ap.add_argument("--maps", nargs="*", default=MAPS)
    ap.add_argument("--repeat", type=int, default=3,
                    help="runs per planner and map; the fastest counts (the machine is noisy)")
    args = ap.parse_args()
    if not DATA.is_dir():
        print(f"skipped: {DATA} is not present")
        return 0
    peers = {}
    for name in ("pathfinding", "networkx", "tcod"):
        try:
            __import__(name)
            peers[name] = True
        except ImportError:
            print(f"peer {name} not installed (pip install -e '.[bench]'); left out")
    totals: dict[str, float] = {}
    prep: dict[str, tuple[float, float]] = {}
    mismatches = 0
    per_map: list[tuple[float, float]] = []  # (A* / C++ A*, C++ A* / JPS) a map
    print(f"{'map':16} {'n':>3} " + " ".join(f"{k:>12}" for k in
          ["pathbot A*", "pathbot JPS", "C++ A*",
           *[p for p in ("pathfinding", "networkx", "tcod") if p in peers]]))
    for name in args.maps:
        grid = load_map(DATA / f"{name}.map")
        scens = pick(load_scenarios(DATA / f"{name}.map.scen"), args.per_map)
        # per-map preparation (kept with the grid), like the peers' graphs: reported apart
        t0 = time.perf_counter()
        legal_moves(grid, True, True)
        t1 = time.perf_counter()
        jump_index(grid)
        prep[name] = (t1 - t0, time.perf_counter() - t1)
        jobs = {"pathbot A*": partial(run_pathbot, grid, scens, "astar"),
                "pathbot JPS": partial(run_pathbot, grid, scens, "jps"),
                "C++ A*": partial(run_compiled, grid, scens)}
        if "pathfinding" in peers:
            jobs["pathfinding"] = partial(run_pathfinding, grid, scens)
        if "networkx" in peers:
            jobs["networkx"] = partial(run_networkx, nx_graph(grid), scens)
        if "tcod" in peers:
            jobs["tcod"] = partial(run_tcod, grid, scens)
        runs = {}
        for _ in range(args.repeat):  # interleaved repeats; keep each one's fastest
            for label, job in jobs.items():
                costs, t = job()
                if label not in runs or t < runs[label][1]:
                    runs[label] = (costs, t)
        for label, (costs, t) in runs.items():
            totals[label] = totals.get(label, 0.0) + t
            tol = 1e-3 if label == "tcod" else 1e-6
            for s, c in zip(scens, costs):
                if c is None or abs(c - s.optimal) > max(tol * s.optimal, 1e-6) and not (
                        label != "tcod" and matches_optimal(c, s)):
                    mismatches += 1
                    print(f"  cost mismatch: {label} {name} #{s.index}: {c} vs {s.optimal}")
        print(f"{name:16} {len(scens):>3} " + " ".join(f"{runs[k][1] * 1000:10.0f}ms" for k in runs))
        ref = runs["C++ A*"][1]
        per_map.append((runs["pathbot A*"][1] / ref, ref / runs["pathbot JPS"][1]))
    print("\ntotal planning time and ratios (peer time / pathbot time, higher is better for pathbot):")
    for label, t in totals.items():
        print(f"  {label:12} {t:8.2f} s")
    a, j = totals["pathbot A*"], totals["pathbot JPS"]
    for peer in ("C++ A*", "pathfinding", "networkx", "tcod"):
        if peer in totals:
            print(f"  A*  vs {peer:11}: {totals[peer] / a:6.2f}x    JPS vs {peer:11}: "
                  f"{totals[peer] / j:6.2f}x")
    print("\nper-map preparation, once per map and not in the times above (the peers build "
          "their grids, graphs or node objects once per map too, untimed):")
    for k, (ta, tj) in prep.items():
        print(f"  {k:16} A* legal moves {ta * 1000:5.1f} ms   JPS index {tj * 1000:5.1f} ms")
    ta, tj = (sum(v[i] for v in prep.values()) for i in (0, 1))
    print(f"  with it counted: A* vs pathfinding {totals.get('pathfinding', 0) / (a + ta):.2f}x, "
          f"JPS vs pathfinding {totals.get('pathfinding', 0) / (j + tj):.2f}x")
    small = load_map(DATA / f"{SMALL}.map")
    sc = pick(load_scenarios(DATA / f"{SMALL}.map.scen"), 50)
    _, ts = run_pathbot(small, sc, "astar")
    print(f"\n{SMALL} (49x49): A* mean {ts / len(sc) * 1000:.3f} ms per plan")
    print(f"cost mismatches: {mismatches}")
    goals = [("A* vs pathfinding", "pathfinding", a, 4.0), ("A* vs networkx", "networkx", a, 3.0),
             ("JPS vs pathfinding", "pathfinding", j, 20.0)]
    ok = not mismatches
    for what, peer, mine, want in goals:
        if peer in totals:
            got = totals[peer] / mine
            ok &= got >= want
            print(f"target {what} >= {want:g}x: {got:.1f}x {'met' if got >= want else 'MISSED'}")
    import statistics
    slower = statistics.median(r[0] for r in per_map)
    faster = statistics.median(r[1] for r in per_map)
    print("per map, against the compiled A*: " + ", ".join(
        f"{m} A* {a:.1f}x slower, JPS {j:.2f}x faster" for m, (a, j) in zip(args.maps, per_map)))
    ok &= slower <= 4.0 and faster >= 2.0
    print(f"target JPS >= 2x faster than the compiled A* (median over the maps): {faster:.2f}x "
          f"{'met' if faster >= 2 else 'MISSED'}")
    print(f"target A* within 4x of the compiled A* (median over the maps): {slower:.1f}x "
          f"{'met' if slower <= 4 else 'MISSED'}")
    print(f"target no cost mismatch: {'met' if not mismatches else 'MISSED'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
