"""The window's session recording (``pathbot sim --record FILE`` and the Record button):
the map whenever it changes, every plan, what is sent to the robot and every command, the
telemetry, the simulated disc and the status line."""

from __future__ import annotations

import time
from datetime import datetime
from pathlib import Path

from ..session import Recorder, map_event, plan_event, telemetry_event
from ..session.events import ExploreEvents

DISC_INTERVAL = 0.1  # seconds between samples of the simulated disc
SESSION_BUTTONS_W = 184  # the Record and GIF buttons at the right end of the status line


def default_log_name() -> str:
    return datetime.now().strftime("pathbot-session-%Y%m%d-%H%M%S.jsonl")


class Recording:
    """Off until ``start``; every ``on_*`` does nothing while off."""

    def __init__(self, path: str | None = None) -> None:
        self.path = path  # --record FILE; the Record button otherwise names a new file
        self.rec: Recorder | None = None
        self._map_key: object = None
        self._next_disc = 0.0
        self._disc_running = False
        self.explore_events: ExploreEvents | None = None

    @property
    def on(self) -> bool:
        return self.rec is not None

    def start(self, link, doc) -> Path:
        """Open the log (OSError if it cannot be written), tap the link, write the map."""
        self.rec = Recorder(self.path or default_log_name(), "sim")
        link.tap = self.rec.command
        self._map_key = None
        self.on_map(doc)
        return self.rec.path

    def stop(self, link) -> Path | None:
        """Close the log; its path, or None if none was open."""
        if self.rec is None:
            return None
        link.tap = None
        path, lines = self.rec.path, self.rec.lines
        self.rec.close(events=lines)
        self.rec = None
        self.path = None  # the next Record makes a new file; never over this one
        return path

    def on_map(self, doc) -> None:
        """The map, in full, when its cells, markers or size changed since the last one."""
        if self.rec is None:
            return
        key = (doc.grid.content_token(), doc.start, doc.goal,
               doc.cell_size, id(doc))
        if key != self._map_key:
            self._map_key = key
            self.rec.event("map", **map_event(doc))

    def on_plan(self, result, waypoints, cell_size: float) -> None:
        if self.rec is not None:
            self.rec.event("plan", **plan_event(result, waypoints, cell_size))

    def on_sent(self, points) -> None:
        if self.rec is not None:
            self.rec.event("sent", metres=[list(p) for p in points])

    def on_localized(self, scan, estimate) -> None:
        """A lidar turn and the localizer's estimate from it."""
        if self.rec is not None:
            from ..session.events import estimate_event, scan_event
            self.rec.event("scan", **scan_event(scan))
            self.rec.event("estimate", **estimate_event(estimate))

    def on_telemetry(self, data: dict) -> None:
        if self.rec is not None:
            self.rec.event("telemetry", **telemetry_event(
                data["status"], data.get("true"), data.get("battery"), data.get("leds")))

    def on_disc(self, robot, cell_size: float) -> None:
        """The simulated disc, ten times a second while it drives, and where it stopped."""
        if self.rec is None:
            return
        now = time.monotonic()
        if robot.running and now < self._next_disc:
            return
        if not robot.running and not self._disc_running:
            return
        self._disc_running = robot.running
        self._next_disc = now + DISC_INTERVAL
        self.rec.event("disc", x=robot.x * cell_size, y=robot.y * cell_size,
                       theta=robot.heading(), arrived=robot.arrived)

    def on_status(self, text: str, error: bool) -> None:
        if self.rec is not None:
            self.rec.event("status", text=text, error=error)

    def on_explore_start(self, explorer, cell_size: float) -> None:
        if self.rec is not None:
            self.explore_events = ExploreEvents(self.rec, cell_size).attach(explorer)


def default_gif_name() -> str:
    return datetime.now().strftime("pathbot-%Y%m%d-%H%M%S.gif")


class SessionControls:
    """The panel's Record and GIF buttons (and --record, --gif): one log and one GIF at a
    time. ``status(name, error=False, **values)`` is the window's status line."""

    def __init__(self, record_path: str | None, gif_path: str | None, gif_settings, status) -> None:
        self.recording = Recording(record_path)
        self.gif_path = gif_path
        self.gif_settings = gif_settings
        self.gif = None
        self.status = status

    def build(self, manager, status_rect) -> None:
        """The Record and GIF buttons, at the right end of the status line."""
        from pygame_gui.elements import UIButton

        from .lang import ui
        self.record_button = UIButton(self._rect(status_rect, 1), ui("panel.record"), manager)
        self.gif_button = UIButton(self._rect(status_rect, 0), ui("panel.gif"), manager)

    @staticmethod
    def _rect(status_rect, slot: int):
        import pygame
        w = (96, 80)[slot]
        right = status_rect.right - 2 - (0 if slot == 0 else 82)
        return pygame.Rect(right - w, status_rect.y + 2, w, status_rect.h - 4)

    def place(self, status_rect) -> None:
        """The window was resized: the buttons follow the status line."""
        self.record_button.set_relative_position(self._rect(status_rect, 1).topleft)
        self.gif_button.set_relative_position(self._rect(status_rect, 0).topleft)

    def show_state(self) -> None:
        from .lang import ui
        self.record_button.set_text(ui("panel.stop_record" if self.recording.on else "panel.record"))
        self.gif_button.set_text(ui("panel.stop_gif" if self.gif is not None else "panel.gif"))

    def toggle_record(self, link, doc) -> bool:
        """Start or stop the session log (the buttons say which); True while it records."""
        on = self._toggle_record(link, doc)
        self.show_state()
        return on

    def _toggle_record(self, link, doc) -> bool:
        if self.recording.on:
            n = self.recording.rec.lines
            path = self.recording.stop(link)
            self.status("recorded", n=n + 1, path=path)
            return False
        try:
            path = self.recording.start(link, doc)
        except OSError as e:
            self.status("record_failed", error=True, why=e.strerror or e)
            return False
        self.status("recording", path=path)
        return True

    def toggle_gif(self) -> bool:
        """Start the GIF, or write it (the buttons say which); True while it records."""
        on = self._toggle_gif()
        self.show_state()
        return on

    def _toggle_gif(self) -> bool:
        if self.gif is not None:
            self.write_gif()
            return False
        from .gif import GifRecorder, GifSettings
        try:
            self.gif = GifRecorder(self.gif_settings or GifSettings())
        except ImportError:
            self.status("gif_failed", error=True, why="Pillow is not installed: "
                                                       "pip install 'pathbot[plot]'")
            return False
        s = self.gif.settings
        self.status("gif_started", view=s.view, fps=f"{s.fps:g}")
        return True

    def write_gif(self):
        """Write the GIF being recorded (to --gif, else a new file); its result or None."""
        gif, self.gif = self.gif, None
        if gif is None:
            return None
        path, self.gif_path = self.gif_path or default_gif_name(), None
        try:
            result = gif.write(path)
        except (OSError, ValueError) as e:
            self.status("gif_failed", error=True, why=getattr(e, "strerror", None) or e)
            return None
        note = f" ({'; '.join(result.notes)})" if result.notes else ""
        self.status("gif_written", path=result.path, frames=result.frames,
                    size=f"{result.size[0]}x{result.size[1]}, {result.bytes / 1e6:.2f} MB",
                    note=note)
        return result

    def after_draw(self, screen, map_area, t: float) -> None:
        if self.gif is not None:
            surface = screen if self.gif.settings.view == "window" else screen.subsurface(
                map_area.clip(screen.get_rect()))
            self.gif.capture(surface, t)

    def close(self, link) -> None:
        self.write_gif()
        if self.recording.on:
            self.recording.stop(link)
