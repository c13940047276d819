#!/usr/bin/env python3
"""Make the README screenshots: robot-sim driving the sent path beside the simulated disc,
and (--localization) the localizer's particle cloud, scan and estimate, zoomed in.

Usage: tools/screenshot.py OUT.png [--lang en|pl] [--localization] (the README's are
docs/screenshot.png and, with --localization, docs/localization.png); needs
build/host/robot-sim.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src"))


def main() -> int:
    ap = argparse.ArgumentParser(description="Write the README screenshot.")
    ap.add_argument("out", help="the PNG to write (the README's are docs/screenshot.png and "
                                "docs/localization.png)")
    from pathbot.app.lang import LANGUAGES
    ap.add_argument("--lang", choices=tuple(LANGUAGES), default="en")
    ap.add_argument("--localization", action="store_true",
                    help="the particle cloud a moment after a pose estimate, zoomed in")
    args = ap.parse_args()
    out = args.out
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    from pathbot.app.app import App
    sim = subprocess.Popen([str(ROOT / "build" / "host" / "robot-sim"), "--port", "0", "--quiet",
                            "--time-scale", "2"], stdout=subprocess.PIPE, text=True)
    port = int(sim.stdout.readline().split()[1])
    app = App(str(ROOT / "maps" / "m02.json"), save_on_close=False, robot_address=("127.0.0.1", port),
              lang=args.lang)
    try:
        app.robot_panel.toggle_connect()
        app.plans.find_path()
        until = time.monotonic() + 5
        while not app.robot_panel.telemetry and time.monotonic() < until:
            app.frame()
        app.robot_panel.send_path()
        until = time.monotonic() + 5
        while not app.robot_panel.sent_path and time.monotonic() < until:
            app.frame()
        app.link.call("path start", lambda c: c.path_start())
        if args.localization:
            localization_view(app)
        else:
            app.drive.start()
            for _ in range(60 * 6):
                app.frame()
        app.screenshot(out)
        print(f"wrote {out}")
    finally:
        app.close()
        sim.terminate()
        sim.wait(5)
    return 0


def localization_view(app) -> None:
    """Drive 4 s, then G (a global localization) and shoot at its first scan: the clouds on
    the places where the scan fits, the scan drawn from the strongest."""
    until = time.monotonic() + 4
    while time.monotonic() < until:
        app.frame()
    app.localization.start_global()
    seen = app.localization.version
    while app.localization.version < seen + 1:
        app.frame()
    app.frame()


if __name__ == "__main__":
    sys.exit(main())
