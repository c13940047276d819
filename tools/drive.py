#!/usr/bin/env python3
"""The seed's small manual-control window: W/A/S/D or buttons, a speed slider, live wheel speeds.

Usage: drive.py [HOST[:PORT]] [--key-file PATH] [--lang en|pl]. As in the thesis's manual window, the host
and port fields and the Connect button at the top connect to another robot at any time.
Holding a key repeats its command every 150 ms (the robot's deadman stops it 500 ms after
the last one); releasing it sends noMovment. A and D turn at the Turn slider's wheel speed
(as the simulator's window does), W and S at the Speed slider's. Esc is the emergency stop.
English or Polish, from --lang or the locale.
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
    """A 420x390 window; ``frame()`` runs one loop iteration (tests call it)."""

    def __init__(self, host: str, port: int, key: bytes | None = None, lang: str | None = None) -> None:
        import pygame
        import pygame_gui
        from pygame_gui.elements import UIButton, UIHorizontalSlider, UILabel, UITextEntryLine

        from pathbot.app.lang import choose, tr, translation_paths, ui, word
        from pathbot.link import HeldDrive, LinkWorker
        from pathbot.link.protocol import format_address
        self.tr, self.ui, self.word = tr, ui, word
        pygame.display.init()
        pygame.font.init()
        self.pg, self.gui = pygame, pygame_gui
        from pathbot.app.panel import TURN_SPEED
        self.screen = pygame.display.set_mode((420, 390))
        self.manager = pygame_gui.UIManager((420, 390), starting_language=choose(lang),
                                            translation_directory_paths=translation_paths())
        pygame.display.set_caption(tr("drive.caption", where=format_address(host, port)))
        self.clock = pygame.time.Clock()
        R = pygame.Rect
        m = self.manager
        self.host = UITextEntryLine(R(10, 8, 200, 30), m)
        self.port = UITextEntryLine(R(216, 8, 80, 30), m)
        self.connect_button = UIButton(R(302, 8, 108, 30), ui("drive.connect"), m)
        self.host.set_text(host)
        self.port.set_text(str(port))
        self.key = key
        top = 44
        self.buttons = {
            "forward": UIButton(R(160, top + 10, 100, 40), ui("drive.forward"), m),
            "turnLeft": UIButton(R(50, top + 60, 100, 40), ui("drive.left"), m),
            "noMovment": UIButton(R(160, top + 60, 100, 40), ui("drive.stop"), m),
            "turnRight": UIButton(R(270, top + 60, 100, 40), ui("drive.right"), m),
            "backwards": UIButton(R(160, top + 110, 100, 40), ui("drive.back"), m),
        }
        self.slider = UIHorizontalSlider(R(50, top + 170, 320, 26), 6.0, (0.0, 15.0), m)
        self.speed_label = UILabel(R(50, top + 196, 320, 20), ui("drive.speed"), m,
                                   text_kwargs={"v": "6.0"})
        start, low, high = TURN_SPEED
        self.turn_slider = UIHorizontalSlider(R(50, top + 220, 320, 26), start, (low, high), m)
        self.turn_label = UILabel(R(50, top + 246, 320, 20), ui("drive.turn"), m,
                                  text_kwargs={"v": f"{start:.1f}"})
        self.turn_speed = start
        self.state = UILabel(R(10, top + 276, 400, 20), ui("drive.connecting"), m)
        self.wheels = UILabel(R(10, top + 300, 400, 20), "", m)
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
            self.state.set_text(self.ui("drive.bad_port"))
            return
        port = int(text)
        where = format_address(host, port)
        self.state.set_text(self.ui("drive.connecting_to"), text_kwargs={"where": where})
        self.pg.display.set_caption(self.tr("drive.caption", where=where))
        self.link.connect(host, port, self.key)

    def send(self, cmd: str) -> None:
        self.held.sent(time.monotonic())
        turn = self.turn_speed if cmd in ("turnLeft", "turnRight") else None
        self.link.call(cmd, lambda c: c.drive_manual(cmd, turn_speed=turn))

    def emergency_stop(self) -> None:
        """Esc: ``stop`` at once; a held key no longer repeats."""
        self.held.cmd = None
        self.link.call("stop", lambda c: c.stop())
        self.state.set_text(self.ui("drive.stopped"))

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
            elif e.type == gui.UI_HORIZONTAL_SLIDER_MOVED and e.ui_element is self.turn_slider:
                self.turn_speed = round(float(self.turn_slider.get_current_value()), 1)
                self.turn_label.set_text(self.ui("drive.turn"), text_kwargs={"v": f"{self.turn_speed:.1f}"})
            elif e.type == gui.UI_HORIZONTAL_SLIDER_MOVED:
                v = round(float(self.slider.get_current_value()), 1)
                self.speed_label.set_text(self.ui("drive.speed"), text_kwargs={"v": f"{v:.1f}"})
                self.link.call("speed", lambda c, v=v: c.set_wheel_speed(v))
            elif e.type == pg.KEYDOWN and e.key == pg.K_ESCAPE:
                self.emergency_stop()
            elif e.type in (pg.KEYDOWN, pg.KEYUP) and pg.key.name(e.key) in KEYS:
                cmd = KEYS[pg.key.name(e.key)]
                send = self.held.press(cmd) if e.type == pg.KEYDOWN else self.held.release(cmd)
                if send:
                    self.send(send)
        again = self.held.due(time.monotonic())
        if again:
            self.send(again)
        for ev in self.link.events():
            self.on_link_event(ev)
        self.manager.update(dt)
        self.screen.fill((36, 38, 44))
        self.manager.draw_ui(self.screen)
        pg.display.flip()

    def on_link_event(self, ev) -> None:
        d, ui = ev.data, self.ui
        if ev.kind == "connected":
            self.state.set_text(ui("drive.connected"), text_kwargs={"ms": f"{d['rtt'] * 1000:.1f}"})
        elif ev.kind == "disconnected":
            self.state.set_text(ui("drive.not_connected"), text_kwargs={"reason": d.get("reason", "")})
        elif ev.kind == "error":
            self.state.set_text(ui("drive.error"), text_kwargs={"message": d["message"][:50]})
        elif ev.kind == "telemetry":
            state = self.word("robot_state", d["status"].get("state", ""))
            self.state.set_text(ui("drive.state"), text_kwargs={"ms": f"{d['rtt'] * 1000:.1f}",
                                                                "state": state})
            self.wheels.set_text(ui("drive.wheels"), text_kwargs={"left": f"{d['left']:+.2f}",
                                                                  "right": f"{d['right']:+.2f}"})

    def close(self) -> None:
        self.link.close()
        self.pg.quit()


def main(argv: list[str] | None = None) -> int:
    from pathbot.app.lang import LANGUAGES
    from pathbot.link.keys import KeyFileError, resolve_key
    from pathbot.link.protocol import parse_address
    ap = argparse.ArgumentParser(description="Manual control window for the pathbot robot.")
    ap.add_argument("address", nargs="?", default="127.0.0.1:3333", help="HOST[:PORT]")
    ap.add_argument("--frames", type=int, help="quit after this many frames (scripts, tests)")
    ap.add_argument("--headless", action="store_true", help="no window (SDL dummy driver)")
    ap.add_argument("--key-file", help="the robot's link key, one line (default $PATHBOT_KEY_FILE)")
    ap.add_argument("--lang", choices=tuple(LANGUAGES), help="English or Polish (default: from the locale)")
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
    w = DriveWindow(host, port, key, lang=args.lang)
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
