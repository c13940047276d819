#!/usr/bin/env python3
"""Frame times of the real app with the robot moving: the 35x35 map and the largest bundled map.

Runs ``pathbot sim MAP --plan --simulate --frames N --frame-stats`` in a subprocess per map
(under Xvfb when ``xvfb-run`` is there and no display is set, else the SDL dummy driver).
Then, in this process, on the largest map: the animated search playing (default speed) and a
live marker drag (the goal dragged a cell a frame, re-planning on every move), with real
pygame events. Target: p95 at or under 16.7 ms on all four.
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


def interactive(map_path: Path) -> list[tuple[str, float, float]]:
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
        app.toggle_animation()
        app.find_path()
        app.frame_times.clear()
        while app.animating and len(app.frame_times) < 3000:
            app.frame()
        out.append(("animated search", *app.frame_stats()))
        app.toggle_animation()
        app.toggle_edit()
        gx, gy = app.doc.goal
        cells = [(x, gy) for x in range(gx, max(0, gx - 120), -1) if app.doc.grid.is_free(x, gy)]

        def at(c):
            sx, sy = app.view.to_screen(c[0] + 0.5, c[1] + 0.5)
            return int(sx), int(sy)
        pygame.event.post(pygame.event.Event(pygame.MOUSEBUTTONDOWN, pos=at(cells[0]), button=1))
        app.frame()
        app.frame_times.clear()
        for c in cells[1:]:
            pygame.event.post(pygame.event.Event(pygame.MOUSEMOTION, pos=at(c), rel=(0, 0),
                                                 buttons=(1, 0, 0)))
            app.frame()
        pygame.event.post(pygame.event.Event(pygame.MOUSEBUTTONUP, pos=at(cells[-1]), button=1))
        app.frame()
        out.append((f"marker drag ({len(cells) - 1} re-plans)", *app.frame_stats()))
    finally:
        app.close()
    return out


def main() -> int:
    ok = True
    for path in (ROOT / "maps" / "m02.json", largest_map()):
        med, p95, how = measure(path, 600)
        verdict = "ok" if p95 <= TARGET_MS else "OVER"
        ok &= p95 <= TARGET_MS
        print(f"{path.name:16} 600 frames ({how}): median {med:.2f} ms, p95 {p95:.2f} ms  [{verdict}]")
    for what, med, p95 in interactive(largest_map()):
        verdict = "ok" if p95 <= TARGET_MS else "OVER"
        ok &= p95 <= TARGET_MS
        print(f"{largest_map().name:16} {what}: median {med:.2f} ms, p95 {p95:.2f} ms  [{verdict}]")
    print("target p95 <= 16.7 ms: " + ("met" if ok else "MISSED"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
