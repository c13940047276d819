"""``pathbot bench``: every scenario of a MovingAI .scen file, against its optimal lengths."""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from pathlib import Path

from ..planning import plan
from .args import add_planner_options, options_from_args


def add_parser(sub) -> None:
    b = sub.add_parser("bench", help="run every scenario of a MovingAI .scen file",
                       description="Plan every scenario of a MovingAI scenario file and "
                                   "compare with its optimal lengths.")
    b.add_argument("map", help="MovingAI .map file")
    b.add_argument("scen", help="MovingAI .scen file")
    b.add_argument("--limit", type=int, help="only the first N scenarios")
    b.add_argument("--json", help="write per-scenario results to this JSON file")
    b.add_argument("--quiet", "-q", action="store_true", help="no progress bar on stderr")
    add_planner_options(b)
    b.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..maps.movingai import load_map, load_scenarios, matches_optimal
    grid = load_map(args.map)
    scens = load_scenarios(args.scen)
    if args.limit:
        scens = scens[:args.limit]
    opts = options_from_args(args)
    results = []
    show = not args.quiet
    for n, s in enumerate(scens, 1):
        r = plan(grid, s.start, s.goal, opts)
        results.append({"index": s.index, "start": list(s.start), "goal": list(s.goal),
                        "expected": s.optimal, "cost": r.cost, "expanded": r.expanded,
                        "ms": r.elapsed_s * 1000.0, "matched": matches_optimal(r.cost, s)})
        if show and (n == len(scens) or n % max(1, len(scens) // 100) == 0):
            done = int(30 * n / len(scens))
            print(f"\r[{'#' * done}{'.' * (30 - done)}] {n}/{len(scens)}", end="",
                  file=sys.stderr, flush=True)
    if show:
        print(file=sys.stderr)
    times = [r["ms"] for r in results]
    summary = {"scenarios": len(results), "matched": sum(r["matched"] for r in results),
               "median_ms": statistics.median(times) if times else 0.0,
               "total_ms": sum(times), "expanded": sum(r["expanded"] for r in results),
               "algorithm": opts.algorithm, "heuristic": opts.heuristic}
    print(f"map        {args.map}")
    print(f"scenarios  {summary['scenarios']}")
    print(f"matched    {summary['matched']} of {summary['scenarios']} optimal lengths")
    print(f"median     {summary['median_ms']:.3f} ms")
    print(f"total      {summary['total_ms']:.1f} ms")
    print(f"expanded   {summary['expanded']}")
    if args.json:
        Path(args.json).write_text(json.dumps({"summary": summary, "results": results}, indent=1))
    return 0
