#!/usr/bin/env python3
"""The compiled reference A* (astar_ref.cpp): built with g++ -O2 into build/bench/, run on the
same map and queries as pathbot's planners, so that a speed is a ratio measured in one run.

``python benchmarks/compiled_astar.py --build`` builds it (``make bench`` does)."""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SOURCE = ROOT / "benchmarks" / "astar_ref.cpp"
BINARY = ROOT / "build" / "bench" / "astar-ref"


def build() -> Path:
    """The reference's binary, compiled if missing or older than its source."""
    if BINARY.exists() and BINARY.stat().st_mtime >= SOURCE.stat().st_mtime:
        return BINARY
    cxx = shutil.which("g++") or shutil.which("c++")
    if cxx is None:
        raise RuntimeError("no C++ compiler: apt-get install g++")
    BINARY.parent.mkdir(parents=True, exist_ok=True)
    subprocess.run([cxx, "-O2", "-std=c++17", "-o", str(BINARY), str(SOURCE)], check=True)
    return BINARY


def run_compiled(grid, scens) -> tuple[list[float | None], float]:
    """Each scenario's cost (None: no path) and the searches' total time in seconds."""
    from pathbot.maps.movingai import save_map
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "m.map"
        save_map(grid, path)
        queries = "".join(f"{s.start[0]} {s.start[1]} {s.goal[0]} {s.goal[1]}\n" for s in scens)
        out = subprocess.run([str(build()), str(path)], input=queries, capture_output=True, text=True,
                             check=True).stdout.split("\n")
    costs, total = [], 0.0
    for line in out[:len(scens)]:
        cost, us = (float(v) for v in line.split())
        costs.append(None if cost < 0 else cost)
        total += us / 1e6
    return costs, total


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", action="store_true", help="build it (if out of date) and say where")
    if ap.parse_args().build:
        print(f"compiled reference A*: {build()}")
    return 0


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT / "src"))
    sys.exit(main())
