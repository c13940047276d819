#!/usr/bin/env python3
"""The seed's small manual-control window: W/A/S/D or buttons, a speed slider, live wheel speeds.

Usage: drive.py [HOST[:PORT]] [--key-file PATH]. As in the thesis's manual window, the host
and port fields and the Connect button at the top connect to another robot at any time.
Holding a key repeats its command every 150 ms (the robot's deadman stops it 500 ms after
the last one); releasing it sends noMovment.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "src"))

KEYS = {"w": "forward", "s": "backwards", "a": "turnLeft", "d": "turnRight"}


class DriveWindow:
    """A 420x340 window; ``frame()`` runs one loop iteration (tests call it)."""

    def __init__(self, host: str, port: int, key: bytes | None = None) -> None:
        import pygame
        import pygame_gui
        from pygame_gui.elements import UIButton, UIHorizontalSlider, UILabel, UITextEntryLine

        from pathbot.link import HeldDrive, LinkWorker
        from pathbot.link.protocol import format_address
        pygame.display.init()
        pygame.font.init()
        pygame.display.set_caption(f"pathbot drive — {format_address(host, port)}")
        self.pg, self.gui = pygame, pygame_gui
        self.screen = pygame.display.set_mode((420, 340))
        self.manager = pygame_gui.UIManager((420, 340))
        self.clock = pygame.time.Clock()
        R = pygame.Rect
        m = self.manager
        self.host = UITextEntryLine(R(10, 8, 200, 30), m)
        self.port = UITextEntryLine(R(216, 8, 80, 30), m)
        self.connect_button = UIButton(R(302, 8, 108, 30), "Connect", m)
        self.host.set_text(host)
        self.port.set_text(str(port))
        self.key = key
        top = 44
        self.buttons = {
            "forward": UIButton(R(160, top + 10, 100, 40), "W forward", m),
            "turnLeft": UIButton(R(50, top + 60, 100, 40), "A left", m),
            "noMovment": UIButton(R(160, top + 60, 100, 40), "stop", m),
            "turnRight": UIButton(R(270, top + 60, 100, 40), "D right", m),
            "backwards": UIButton(R(160, top + 110, 100, 40), "S back", m),
        }
        self.slider = UIHorizontalSlider(R(50, top + 170, 320, 26), 6.0, (0.0, 15.0), m)
        self.speed_label = UILabel(R(50, top + 196, 320, 20), "speed 6.0 rad/s", m)
        self.state = UILabel(R(10, top + 226, 400, 20), "connecting…", m)
        self.wheels = UILabel(R(10, top + 250, 400, 20), "", m)
        self.link = LinkWorker(poll_interval=0.25)
        self.link.connect(host, port, key)
        self.held = HeldDrive()
        self.running = True
        self.last_speed = 6.0

    def reconnect(self) -> None:
        """The Connect button: the address in the fields, now."""
        from pathbot.link.protocol import format_address
        host = self.host.get_text().strip().strip("[]") or "127.0.0.1"
        text = self.port.get_text().strip()
        if not text.isdigit() or not 0 < int(text) < 65536:
            self.state.set_text("error: the port is a whole number 1..65535")
            return
        port = int(text)
        self.state.set_text(f"connecting to {format_address(host, port)}…")
        self.pg.display.set_caption(f"pathbot drive — {format_address(host, port)}")
        self.link.connect(host, port, self.key)

    def send(self, cmd: str) -> None:
        self.held.sent(time.monotonic())
        self.link.call(cmd, lambda c: c.drive_manual(cmd))

    def frame(self, dt: float = 1 / 60) -> None:
        pg, gui = self.pg, self.gui
        self.clock.tick(60)
        for e in pg.event.get():
            if e.type == pg.QUIT:
                self.running = False
            self.manager.process_events(e)
            if e.type == gui.UI_BUTTON_PRESSED and e.ui_element is self.connect_button:
                self.reconnect()
            elif e.type == gui.UI_BUTTON_PRESSED:
                cmd = next((k for k, b in self.buttons.items() if b is e.ui_element), None)
                if cmd:
                    self.send(cmd)
            elif e.type == gui.UI_HORIZONTAL_SLIDER_MOVED:
                v = round(float(self.slider.get_current_value()), 1)
                self.speed_label.set_text(f"speed {v:.1f} rad/s")
                self.link.call("speed", lambda c, v=v: c.set_wheel_speed(v))
            elif e.type in (pg.KEYDOWN, pg.KEYUP) and pg.key.name(e.key) in KEYS:
                cmd = KEYS[pg.key.name(e.key)]
                send = self.held.press(cmd) if e.type == pg.KEYDOWN else self.held.release(cmd)
                if send:
                    self.send(send)
        again = self.held.due(time.monotonic())
        if again:
            self.send(again)
        for ev in self.link.events():
            if ev.kind == "connected":
                self.state.set_text(f"connected, rtt {ev.data['rtt'] * 1000:.1f} ms")
            elif ev.kind == "disconnected":
                self.state.set_text(f"not connected: {ev.data.get('reason', '')}")
            elif ev.kind == "error":
                self.state.set_text(f"error: {ev.data['message']}"[:60])
            elif ev.kind == "telemetry":
                self.state.set_text(f"connected, rtt {ev.data['rtt'] * 1000:.1f} ms, "
                                    f"{ev.data['status'].get('state', '')}")
                self.wheels.set_text(f"wheels  L {ev.data['left']:+.2f}   R {ev.data['right']:+.2f} rad/s")
        self.manager.update(dt)
        self.screen.fill((36, 38, 44))
        self.manager.draw_ui(self.screen)
        pg.display.flip()

    def close(self) -> None:
        self.link.close()
        self.pg.quit()


def main(argv: list[str] | None = None) -> int:
    from pathbot.link.keys import KeyFileError, resolve_key
    from pathbot.link.protocol import parse_address
    ap = argparse.ArgumentParser(description="Manual control window for the pathbot robot.")
    ap.add_argument("address", nargs="?", default="127.0.0.1:3333", help="HOST[:PORT]")
    ap.add_argument("--frames", type=int, help="quit after this many frames (scripts, tests)")
    ap.add_argument("--headless", action="store_true", help="no window (SDL dummy driver)")
    ap.add_argument("--key-file", help="the robot's link key, one line (default $PATHBOT_KEY_FILE)")
    args = ap.parse_args(argv)
    try:
        host, port = parse_address(args.address)
        key = resolve_key(args.key_file)
    except (KeyFileError, ValueError) as e:
        print(f"drive: {e}", file=sys.stderr)
        return 1
    if args.headless:
        os.environ["SDL_VIDEODRIVER"] = "dummy"
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    w = DriveWindow(host, port, key)
    n = 0
    try:
        while w.running and (args.frames is None or n < args.frames):
            w.frame()
            n += 1
    finally:
        w.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
