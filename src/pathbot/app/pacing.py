"""The frame loop's pace: full rate while something changes, a slow idle rate otherwise,
and the frames' work times measured."""

from __future__ import annotations

import os
import statistics
import time
from collections import deque

import pygame

IDLE_FPS = 20          # the loop's rate while nothing changes (events still answered at once)
IDLE_REDRAW_S = 0.5    # and a redraw this often all the same
IDLE_UI_EVERY = 4      # idle, the widgets' update (hover, tooltips) runs every 4th frame (5 Hz)
FRAMES_KEPT = 100_000  # frame times kept (half an hour at 60 Hz): a long session's stay bounded


def use_native_framebuffer() -> None:
    """Before the display opens: SDL shows the window's surface through X11's shared memory,
    not a software OpenGL texture upload (under Xvfb or without a GPU that took 6.6 ms a
    flip, and a loaded host made it 20 ms; natively 0.4 ms). SDL_FRAMEBUFFER_ACCELERATION
    set by the user wins; where there is no native framebuffer (Wayland) SDL picks its own."""
    os.environ.setdefault("SDL_FRAMEBUFFER_ACCELERATION", "0")


class FramePacer:
    """The pace of the window's frames, a component: it owns the clock, whether the last
    frame changed anything, and the work time of every frame."""

    def __init__(self, fps: int) -> None:
        self.clock = pygame.time.Clock()
        self.fps = fps
        self.busy = True    # the last frame changed something: the next one runs at full rate
        self.frame_times: deque[float] = deque(maxlen=FRAMES_KEPT)  # the newest frames' work
        self.clock_s = 0.0  # the sum of the drawn frames' dt: a GIF's clock
        self._scene: tuple = ()
        self._drawn_at = 0.0
        self._t0 = 0.0
        self._ui_dt, self._ui_skipped = 0.0, 0

    def tick(self) -> float:
        """Wait for the next frame; the real time since the last one, in seconds."""
        real = self.clock.tick(self.fps if self.busy else IDLE_FPS) / 1000.0
        self._t0 = time.perf_counter()
        return real

    def ui_dt(self, dt: float, quiet: bool) -> float | None:
        """The time to update the widgets by this frame, or None to let them be: a quiet
        frame (no event, nothing changing) updates them only every IDLE_UI_EVERY frames, with
        the time passed since (a hover needs a mouse event, and that frame is not quiet)."""
        self._ui_dt += dt
        self._ui_skipped += 1
        if quiet and not self.busy and self._ui_skipped < IDLE_UI_EVERY:
            return None
        dt, self._ui_dt, self._ui_skipped = self._ui_dt, 0.0, 0
        return dt

    def update_widgets(self, manager, dt: float, quiet: bool) -> None:
        """pygame_gui's update for this frame, when ``ui_dt`` says it is due."""
        ui_dt = self.ui_dt(dt, quiet)
        if ui_dt is not None:
            manager.update(ui_dt)

    def due(self, changed: bool, scene: tuple) -> bool:
        """Draw this frame? Yes if something changed (``changed``, or the picture's ``scene``
        key), and twice a second all the same."""
        self.busy = changed or scene != self._scene
        now = time.monotonic()
        if not self.busy and now - self._drawn_at < IDLE_REDRAW_S:
            return False
        self._drawn_at, self._scene = now, scene
        return True

    def drawn(self, dt: float) -> float:
        """A frame was drawn after ``dt`` seconds: the GIF clock, advanced."""
        self.clock_s += dt
        return self.clock_s

    def done(self) -> None:
        """The frame's work ends: its time is kept."""
        self.frame_times.append(time.perf_counter() - self._t0)

    def stats(self) -> tuple[float, float]:
        """Median and 95th percentile of the frame work time, in ms (first frames skipped)."""
        times = list(self.frame_times)
        ts = sorted(times[5:] or times)
        if not ts:
            return 0.0, 0.0
        return statistics.median(ts) * 1000, ts[min(len(ts) - 1, int(0.95 * len(ts)))] * 1000
