#!/usr/bin/env python3
"""Random maps of 25 % walls at 512², 1024² and 2048²: pathbot's A* and JPS against the
compiled reference A* (``compiled_astar.py``, C++ -O2) and tcod's A* (compiled C, the
``bench`` extra) on the same queries, and each planner's peak memory per cell, measured as a
fresh process's peak RSS over the cells (as issue 22 measured it). Each time is the fastest
of --repeat interleaved runs.

Targets: JPS never slower than pathbot's A* (issue 22) and at least 2x faster (issue 35); at
most 40 bytes a cell at 2048² for A* and JPS; A* within 4x of the compiled A* at 2048²."""

from __future__ import annotations

import argparse
import json
import random
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src"))
sys.path.insert(0, str(ROOT / "benchmarks"))


def queries(grid, n: int, seed: int):
    """n start/goal pairs far apart (opposite corners' regions) in the largest region."""
    from pathbot.planning.distance_map import distance_map
    rng = random.Random(seed)
    w, h = grid.width, grid.height
    free = [(x, y) for y in range(h // 8) for x in range(w // 8) if grid.is_free(x, y)]
    start = rng.choice(free)
    reach = distance_map(grid, start)
    far = [c for c in reach if c[0] > w * 7 // 8 and c[1] > h * 7 // 8]
    near = [c for c in reach if c[0] < w // 8 and c[1] < h // 8]
    return [(rng.choice(near), rng.choice(far)) for _ in range(n)]


def peak(map_file: Path, size: int, algorithm: str, query) -> float:
    """The peak RSS of a fresh process that reads the map and plans once, per cell."""
    code = f"""
import sys, json
sys.path.insert(0, {str(ROOT / 'src')!r})
from pathbot.maps.movingai import load_map
from pathbot.planning import plan
class doc:
    grid = load_map({str(map_file)!r})
q = json.loads(sys.argv[1])
r = plan(doc.grid, tuple(q[0]), tuple(q[1]), algorithm={algorithm!r})
# VmHWM, not ru_maxrss: ru_maxrss carries over the parent's peak through fork and exec
hwm = next(int(line.split()[1]) for line in open("/proc/self/status") if line.startswith("VmHWM"))
print(hwm * 1024 / ({size} * {size}), r.found)
"""
    out = subprocess.run([sys.executable, "-c", code, json.dumps(list(query))], capture_output=True,
                         text=True, check=True).stdout.split()
    return float(out[0])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="*", default=[512, 1024, 2048])
    ap.add_argument("--queries", type=int, default=3)
    ap.add_argument("--repeat", type=int, default=3, help="interleaved runs; the fastest counts")
    args = ap.parse_args()
    from compiled_astar import run_compiled
    from planner_vs_peers import run_pathbot, run_tcod

    from pathbot.maps.generate import generate
    from pathbot.maps.movingai import Scenario, save_map
    ok_jps, ok_jps2, ratio_2048, mem = True, True, None, {}
    print(f"{'map':18s} {'A* s':>8s} {'JPS s':>8s} {'C++ s':>8s} {'tcod s':>8s} {'A*/C++':>7s} "
          f"{'JPS/C++':>8s} {'JPS/A*':>7s} {'A* B/cell':>9s} {'JPS B/cell':>10s}")
    for size in args.sizes:
        doc = generate("random", size, size, density=0.25, seed=size)
        scens = [Scenario(i, 0, "", size, size, a, b, 0.0, "0") for i, (a, b) in
                 enumerate(queries(doc.grid, args.queries, size))]
        ta = tj = tt = tc = float("inf")
        for _ in range(args.repeat):  # interleaved, the fastest of each: load on the host only adds
            ca, t = run_pathbot(doc.grid, scens, "astar")
            ta = min(ta, t)
            cj, t = run_pathbot(doc.grid, scens, "jps")
            tj = min(tj, t)
            cc, t = run_compiled(doc.grid, scens)
            tc = min(tc, t)
            try:
                ct, t = run_tcod(doc.grid, scens)
                tt = min(tt, t)
            except ImportError:
                ct, tt = ca, float("nan")
        assert all(abs(x - y) < 1e-6 for x, y in zip(ca, cj)), (ca, cj)
        assert all(abs(x - y) < 1e-6 for x, y in zip(ca, cc)), (ca, cc)
        assert all(abs(x - y) <= 1e-5 * x for x, y in zip(ca, ct)), (ca, ct)  # tcod: integer costs
        with tempfile.TemporaryDirectory() as tmp:
            save_map(doc.grid, Path(tmp) / "r.map")
            ma, mj = (peak(Path(tmp) / "r.map", size, a, (scens[0].start, scens[0].goal))
                      for a in ("astar", "jps"))
        ok_jps &= tj <= ta
        ok_jps2 &= 2 * tj <= ta
        if size == 2048:
            ratio_2048, mem = ta / tc, {"astar": ma, "jps": mj}
        print(f"random {size}² 25%   {ta:8.2f} {tj:8.2f} {tc:8.2f} {tt:8.2f} {ta / tc:7.2f} {tj / tc:8.2f} "
              f"{tj / ta:7.2f} {ma:9.1f} {mj:10.1f}", flush=True)
    print(f"target JPS never slower than A*: {'met' if ok_jps else 'MISSED'}")
    print(f"target JPS at least 2x faster than A*: {'met' if ok_jps2 else 'MISSED'}")
    if ratio_2048 is not None:
        print(f"target A* within 4x of the compiled A* at 2048²: {'met' if ratio_2048 <= 4 else 'MISSED'} "
              f"({ratio_2048:.2f}x)")
        worst = max(mem.values())
        print(f"target at most 40 B a cell at 2048²: {'met' if worst <= 40 else 'MISSED'} "
              f"(A* {mem['astar']:.1f}, JPS {mem['jps']:.1f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
