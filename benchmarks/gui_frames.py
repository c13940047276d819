#!/usr/bin/env python3
"""Frame times of the real app with the robot moving: the 35x35 map and the largest bundled map.

Runs ``pathbot sim MAP --plan --simulate --frames N --frame-stats`` in a subprocess per map
(under Xvfb when ``xvfb-run`` is there and no display is set, else the SDL dummy driver).
Then, in this process, on the largest map: the animated search playing (default speed) and a
live marker drag (the goal dragged a cell a frame, re-planning on every move), with real
pygame events, and the live plots open and full. Target: p95 at or under 16.7 ms on all
five, and with the live plots every frame.

Then on MovingAI's maze512-32-9 (from ../shared; skipped without it) a paint stroke, with
JPS and with A*: the time from the mouse release to the frame that shows the new plan
(target 100 ms with JPS) and the frame p95 meanwhile (target 16.7 ms while A* runs); what the
incremental update of JPS's index and the inflated grid saves over rebuilding them; and the
idle CPU of the window with nothing changing, not connected and connected to a still
robot-sim (target 5 % of a core, every thread).
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TARGET_MS = 16.7
ROBOT_SIM = ROOT / "build" / "host" / "robot-sim"


def largest_map() -> Path:
    maps = [p for p in (ROOT / "maps").glob("*.json")]

    def cells(p: Path) -> int:
        grid = json.loads(p.read_text())["map"]["grid"]
        rows = (p.parent / grid).read_text().splitlines()
        return len(rows) * len(rows[0])
    return max(maps, key=cells)


def measure(map_path: Path, frames: int) -> tuple[float, float, str]:
    cmd = [sys.executable, "-m", "pathbot.cli", "sim", str(map_path), "--plan", "--simulate",
           "--frames", str(frames), "--frame-stats", "--no-save"]
    env = dict(os.environ)
    how = "SDL dummy driver"
    if not env.get("DISPLAY") and shutil.which("xvfb-run"):
        cmd = ["xvfb-run", "-a", "-s", "-screen 0 1280x800x24"] + cmd
        how = "Xvfb"
    elif not env.get("DISPLAY"):
        cmd.insert(cmd.index("--plan"), "--headless")
    out = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=600)
    m = re.search(r"median ([\d.]+) ms\s+p95 ([\d.]+) ms", out.stdout)
    if not m:
        raise RuntimeError(f"no frame stats from {cmd}:\n{out.stdout}\n{out.stderr}")
    return float(m.group(1)), float(m.group(2)), how


def interactive(map_path: Path) -> list[tuple[str, float, float, float | None]]:
    """Frame-time median and p95 (ms) while the search animates and while a marker is dragged."""
    if not os.environ.get("DISPLAY"):
        os.environ["SDL_VIDEODRIVER"] = "dummy"
    sys.path.insert(0, str(ROOT / "src"))
    import pygame

    from pathbot.app.app import App
    app = App(str(map_path), save_on_close=False, ask_on_close=False)
    out = []
    try:
        app.frame()
        app.animation.toggle(None)
        app.plans.find_path()
        app.pacer.frame_times.clear()
        while app.animation.playing and len(app.pacer.frame_times) < 3000:
            app.frame()
        out.append(("animated search", *app.pacer.stats(), None))
        app.animation.toggle(None)
        app.editor.toggle_edit()
        gx, gy = app.document.doc.goal
        cells = [(x, gy) for x in range(gx, max(0, gx - 120), -1) if app.document.doc.grid.is_free(x, gy)]

        def at(c):
            sx, sy = app.view.to_screen(c[0] + 0.5, c[1] + 0.5)
            return int(sx), int(sy)
        pygame.event.post(pygame.event.Event(pygame.MOUSEBUTTONDOWN, pos=at(cells[0]), button=1))
        app.frame()
        app.pacer.frame_times.clear()
        for c in cells[1:]:
            pygame.event.post(pygame.event.Event(pygame.MOUSEMOTION, pos=at(c), rel=(0, 0),
                                                 buttons=(1, 0, 0)))
            app.frame()
        pygame.event.post(pygame.event.Event(pygame.MOUSEBUTTONUP, pos=at(cells[-1]), button=1))
        app.frame()
        out.append((f"marker drag ({len(cells) - 1} re-plans)", *app.pacer.stats(), None))
        med, p95, worst, bare = live_plots(app)
        out.append((f"live plots, 30 s of 20 Hz telemetry ({bare:.1f} ms the worst frame with them "
                    f"closed)", med, p95, worst))
    finally:
        app.close()
    return out


def live_plots(app) -> tuple[float, float, float, float]:
    """The Plots window open and full (600 samples of three plots), a new sample every third
    frame as 20 Hz telemetry arrives at 60 frames a second: frame median, p95 and max (ms),
    and the max of as many frames with the plots closed (what the rest of the frame costs)."""
    from pathbot.app.live_plots import LivePlots
    app.pacer.frame_times.clear()
    for _ in range(300):
        app.frame()
    bare = max(list(app.pacer.frame_times)[5:]) * 1000
    plots = app.tools.plots = LivePlots(app.manager, app.link)
    try:
        for i in range(600):
            plots.add(sample(i))
        app.pacer.frame_times.clear()
        for f in range(300):
            if f % 3 == 0:
                plots.add(sample(600 + f // 3))
            app.frame()
        return (*app.pacer.stats(), max(list(app.pacer.frame_times)[5:]) * 1000, bare)
    finally:
        plots.close()
        app.tools.plots = None
        app.link.fast_interval = None


def sample(i: int) -> dict:
    import math
    t = i * 50
    return {"t_ms": t, "set_left": 6.0, "left": 6 + math.sin(i / 7), "duty_left": 0.4, "set_right": 5.0,
            "right": 5 + math.cos(i / 5), "duty_right": 0.35, "xtrack": 0.01 * math.sin(i / 20),
            "battery": 16.5 - i * 1e-4, "state": "driving"}


MAZE = ROOT.parent / "shared" / "benchmarks" / "movingai" / "maze512-32-9.map"


def stroke(algorithm: str) -> tuple[float, float, int]:
    """Release-to-plan ms, frame p95 ms meanwhile, and frames meanwhile, for a six-cell
    stroke on the maze with ``algorithm`` (the query: its last scenario)."""
    import time

    import pygame

    from pathbot.app.app import App
    from pathbot.maps.movingai import load_scenarios
    app = App(str(MAZE), save_on_close=False, ask_on_close=False)
    try:
        s = load_scenarios(str(MAZE) + ".scen")[-1]
        app.document.doc.start, app.document.doc.goal = s.start, s.goal
        if algorithm == "jps":
            app.panel.algorithm.selected_option = ("JPS", "JPS")
        app.plans.find_path()
        for _ in range(5):
            app.frame()
        y = 256
        free = [(x, y) for x in range(200, 320) if app.document.doc.grid.is_free(x, y)][:6]

        def at(c):
            sx, sy = app.view.to_screen(c[0] + 0.5, c[1] + 0.5)
            return int(sx), int(sy)
        pygame.event.post(pygame.event.Event(pygame.MOUSEBUTTONDOWN, pos=at(free[0]), button=1))
        app.frame()
        for c in free[1:]:
            pygame.event.post(pygame.event.Event(pygame.MOUSEMOTION, pos=at(c), rel=(1, 0),
                                                 buttons=(1, 0, 0)))
            app.frame()
        pygame.event.post(pygame.event.Event(pygame.MOUSEBUTTONUP, pos=at(free[-1]), button=1))
        gen0 = app.plans.worker.generation
        t0 = time.perf_counter()
        app.pacer.frame_times.clear()
        while True:  # the release's frame asks for the plan; then frames until it is shown
            app.frame()
            if app.plans.worker.generation > gen0 and not app.plans.worker.pending and app.plans.result:
                break
            if time.perf_counter() - t0 > 60:
                raise RuntimeError("no plan after 60 s")
        shown = (time.perf_counter() - t0) * 1000
        ts = sorted(app.pacer.frame_times)
        return shown, ts[min(len(ts) - 1, int(0.95 * len(ts)))] * 1000, len(ts)
    finally:
        app.close()


def incremental_saving() -> tuple[float, float]:
    """ms to bring JPS's index and the robot's inflated grid up to date after a stroke on the
    maze: incrementally, and rebuilt."""
    import time

    from pathbot.maps.loader import load_any
    from pathbot.planning.gridindex import jump_index
    from pathbot.planning.incremental import apply_cells
    from pathbot.planning.planner import inflated_grid
    doc = load_any(MAZE)
    g, radius = doc.grid, doc.robot.body(doc.cell_size) + 0.6  # a body that blocks cells
    jump_index(inflated_grid(g, radius, True))
    jump_index(g)
    new = g.copy()
    for x in range(200, 320):
        if new.is_free(x, 256):
            new.set_blocked(x, 256)
            break
    t0 = time.perf_counter()
    apply_cells(g, new.cells)
    jump_index(inflated_grid(g, radius, True))
    jump_index(g)
    inc = (time.perf_counter() - t0) * 1000
    fresh = new.copy()
    t0 = time.perf_counter()
    jump_index(inflated_grid(fresh, radius, True))
    jump_index(fresh)
    return inc, (time.perf_counter() - t0) * 1000


def idle_cpu(map_path: Path, connect: bool, seconds: float = 8.0) -> float:
    """Percent of a core the window's whole process (every thread) uses with nothing changing;
    ``connect``: connected to a still robot-sim with the map's walls (telemetry, scans, the
    localizer all running)."""
    import time

    from pathbot.app.app import App
    from pathbot.link.robot_sim import start_robot_sim
    from pathbot.maps.loader import load_any
    sim = None
    app = App(str(map_path), save_on_close=False, ask_on_close=False)
    try:
        if connect:
            sim, port = start_robot_sim(str(ROBOT_SIM), 0, load_any(map_path), state_dir="none")
            app.link.connect("127.0.0.1", port, None)
        app.plans.find_path()
        t0 = time.monotonic()
        while time.monotonic() - t0 < 3:  # connected, localized, settled
            app.frame()
        if connect and not app.link.connected:
            raise RuntimeError("the window did not connect to robot-sim")
        c0, t0 = time.process_time(), time.monotonic()
        while time.monotonic() - t0 < seconds:
            app.frame()
        return (time.process_time() - c0) / (time.monotonic() - t0) * 100
    finally:
        app.close()
        if sim is not None:
            sim.terminate()
            sim.wait(5)


def busy_loops(n: int) -> list:
    """``n`` processes that each keep a core busy (a loaded host), ended with this one."""
    import multiprocessing
    procs = [multiprocessing.Process(target=_spin, daemon=True) for _ in range(n)]
    for p in procs:
        p.start()
    return procs


def _spin() -> None:
    while True:
        pass


def main() -> int:
    import argparse
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 epilog="Prints each measure against its target; exit 1 if one is "
                                        "missed.")
    ap.add_argument("--load", type=int, default=0, metavar="N",
                    help="run N busy loops beside the window while measuring (default 0)")
    args = ap.parse_args()
    loops = busy_loops(args.load)
    if args.load:
        print(f"measured with {args.load} busy loop(s) beside the window, on {os.cpu_count()} cores")
    try:
        return measure_all()
    finally:
        for p in loops:
            p.terminate()


def measure_all() -> int:
    ok = True
    for path in (ROOT / "maps" / "m02.json", largest_map()):
        med, p95, how = measure(path, 600)
        verdict = "ok" if p95 <= TARGET_MS else "OVER"
        ok &= p95 <= TARGET_MS
        print(f"{path.name:16} 600 frames ({how}): median {med:.2f} ms, p95 {p95:.2f} ms  [{verdict}]")
    for what, med, p95, worst in interactive(largest_map()):
        good = p95 <= TARGET_MS and (worst is None or worst <= TARGET_MS)  # the plots: every frame
        ok &= good
        most = "" if worst is None else f", max {worst:.2f} ms"
        print(f"{largest_map().name:16} {what}: median {med:.2f} ms, p95 {p95:.2f} ms{most}  "
              f"[{'ok' if good else 'OVER'}]")
    print("target p95 <= 16.7 ms (the live plots: every frame): " + ("met" if ok else "MISSED"))
    if MAZE.exists():
        for algorithm, target in (("jps", 100.0), ("astar", None)):
            shown, p95, n = stroke(algorithm)
            fine = p95 <= TARGET_MS and (target is None or shown <= target)
            ok &= fine
            limit = f", target {target:.0f} ms" if target else ""
            print(f"maze512-32-9 stroke, {algorithm}: new plan drawn {shown:.0f} ms after the release"
                  f"{limit}; {n} frames meanwhile, p95 {p95:.2f} ms  [{'ok' if fine else 'OVER'}]")
        inc, full = incremental_saving()
        print(f"maze512-32-9 stroke: JPS index and inflated grid updated in {inc:.2f} ms, "
              f"rebuilt in {full:.2f} ms ({full / max(inc, 1e-6):.1f}x)")
    else:
        print(f"skipped the maze stroke: {MAZE} is not there")
    for name in ("m02", "warehouse"):
        for connect in ((False, True) if ROBOT_SIM.exists() else (False,)):
            cpu = idle_cpu(ROOT / "maps" / f"{name}.json", connect)
            ok &= cpu <= 5.0
            how = "connected to a still robot-sim" if connect else "not connected"
            print(f"{name} idle, {how}: {cpu:.1f} % of a core (every thread), target 5 %  "
                  f"[{'ok' if cpu <= 5 else 'OVER'}]")
    print("all targets: " + ("met" if ok else "MISSED"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
