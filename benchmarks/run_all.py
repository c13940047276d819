#!/usr/bin/env python3
"""Run every benchmark, each to its end whatever the others did, then print a summary: each
benchmark's own target lines (``target ...: met`` or ``MISSED``) and its exit status.

Exit status 1 if any benchmark missed its target or failed."""

from __future__ import annotations

import argparse
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def benchmarks(build: Path) -> list[tuple[str, list[str]]]:
    sim = str(build / "robot-sim")
    return [
        ("compiled_astar", ["--build"]),  # the reference every planner speed is a ratio to
        ("planner_vs_peers", []),
        ("scaling", []),
        ("mapf", []),
        ("robot_sim_load", ["--robot-sim", sim]),
        ("wheel_step_response", ["--wheel-step", str(build / "wheel-step")]),
        ("gui_frames", []),
        ("replanning", []),
        ("arrival", ["--robot-sim", sim]),
        ("localization", ["--robot-sim", sim]),
        ("travel_time", ["--robot-sim", sim]),
        ("arrival", ["--robot-sim", sim, "--busy", "2", "--queries", "10"]),
    ]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", type=Path, default=ROOT / "build" / "host")
    args = ap.parse_args()
    results = []
    for name, extra in benchmarks(args.build):
        title = " ".join([name, *[a for a in extra if not a.startswith("/")]])
        print(f"\n=== {title}", flush=True)
        t0 = time.monotonic()
        proc = subprocess.Popen([sys.executable, str(ROOT / "benchmarks" / f"{name}.py"), *extra],
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        targets = []
        for line in proc.stdout:
            print(line, end="", flush=True)
            if "target" in line.lower() and ("met" in line or "MISSED" in line):
                targets.append(line.strip())
        rc = proc.wait()
        results.append((title, rc, targets, time.monotonic() - t0))
    print("\n=== summary")
    for title, rc, targets, secs in results:
        print(f"{'ok    ' if rc == 0 else 'FAILED'} {title} ({secs:.0f} s)")
        for t in targets or ["(no target line)"]:
            print(f"       {t}")
    failed = [r for r in results if r[1] != 0]
    print(f"{len(results) - len(failed)} of {len(results)} benchmarks met their targets")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
