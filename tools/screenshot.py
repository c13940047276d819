#!/usr/bin/env python3
"""Make the README screenshot: robot-sim driving the sent path beside the simulated disc.

Usage: tools/screenshot.py [OUT.png] [--lang en|pl] (default docs/screenshot.png, English);
needs build/host/robot-sim.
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
    ap.add_argument("out", nargs="?", default=str(ROOT / "docs" / "screenshot.png"))
    from pathbot.app.lang import LANGUAGES
    ap.add_argument("--lang", choices=tuple(LANGUAGES), default="en")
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
        app.toggle_connect()
        app.find_path()
        until = time.monotonic() + 5
        while not app.telemetry and time.monotonic() < until:
            app.frame()
        app.send_path()
        until = time.monotonic() + 5
        while not app.sent_path and time.monotonic() < until:
            app.frame()
        app.link.call("path start", lambda c: c.path_start())
        app.start_simulation()
        for _ in range(60 * 6):
            app.frame()
        app.screenshot(out)
        print(f"wrote {out}")
    finally:
        app.close()
        sim.terminate()
        sim.wait(5)
    return 0


if __name__ == "__main__":
    sys.exit(main())
