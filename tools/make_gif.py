#!/usr/bin/env python3
"""Make the README's GIF: on m02, the animated search, then the simulated robot driving the
path, through the window's own GIF recorder (headless, frames at a fixed simulated rate).

Usage: tools/make_gif.py OUT.gif (the README's is docs/m02.gif)
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src"))


def main() -> int:
    ap = argparse.ArgumentParser(description="Write the README's GIF of m02: the animated search, "
                                             "then the robot driving the path.")
    ap.add_argument("out", help="the GIF to write (the README's is docs/m02.gif)")
    out = ap.parse_args().out
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    from pathbot.app.app import App
    from pathbot.app.gif import GifSettings
    app = App(str(ROOT / "maps" / "m02.json"), ask_on_close=False, gif=out,
              gif_settings=GifSettings(fps=10, width=400, max_mb=3))
    dt = 1 / 30
    try:
        app.status_line.show_legend = False  # the key L: the legend would cover a corner of the map
        app.animation.toggle(None)  # Animate: on, so the plan plays its search
        app.plans.find_path()
        while app.animation.playing:
            app.frame(dt)
        for _ in range(15):
            app.frame(dt)
        app.drive.start()
        while not app.robot.arrived:
            app.frame(dt * 2)  # the drive at twice its speed
        for _ in range(20):
            app.frame(dt)
        app.session.toggle_gif()
        print(app.status)
    finally:
        app.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
