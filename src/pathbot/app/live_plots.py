"""The live plots: the last 30 s of the robot's compact telemetry (getTelemetry, polled at
LIVE_HZ while the window is open): both wheels' speeds against their setpoints, the
cross-track error and the battery voltage, with axes and units."""

from __future__ import annotations

import math
from collections import deque

import pygame
import pygame_gui
from pygame_gui.elements import UIImage, UILabel, UIWindow

from ..link import LinkWorker
from . import colors as C
from .lang import tr, ui
from .plots import LEFT_WHEEL, OTHER, RIGHT_WHEEL, Series, draw_plot, value_range

WINDOW_S = 30.0
LIVE_HZ = 20.0
SIZE = (620, 560)  # on the map, left of the panel
PLOT = (588, 150)


class LivePlots:
    """A window of three plots; samples arrive as the worker's ``sample`` events."""

    def __init__(self, manager: pygame_gui.UIManager, link: LinkWorker) -> None:
        self.link = link
        # on the map, left of the panel: its Send path and Start buttons stay in view
        from .panel import PANEL_W
        x = max(0, manager.window_resolution[0] - PANEL_W - SIZE[0] - 10)
        self.window = UIWindow(pygame.Rect((x, 40), SIZE), manager, ui("plots.title"),
                               object_id="#plots")
        self.font = pygame.font.Font(None, 18)
        self.samples: deque[dict] = deque()
        self.surfaces = [pygame.Surface(PLOT) for _ in range(3)]
        self.images = [UIImage(pygame.Rect((8, 8 + i * (PLOT[1] + 8)), PLOT), s, manager,
                               container=self.window) for i, s in enumerate(self.surfaces)]
        self.rate = UILabel(pygame.Rect(8, 8 + 3 * (PLOT[1] + 8), PLOT[0], 22), ui("plots.waiting"), manager,
                            container=self.window)
        self.dirty = [True, True, True]  # each plot waits for its redraw
        link.fast_interval = 1.0 / LIVE_HZ

    @property
    def alive(self) -> bool:
        return self.window.alive()

    def add(self, sample: dict) -> None:
        self.samples.append(sample)
        end = sample["t_ms"] / 1000.0
        while self.samples and self.samples[0]["t_ms"] / 1000.0 < end - WINDOW_S:
            self.samples.popleft()
        self.dirty = [True, True, True]

    def rate_hz(self) -> float:
        if len(self.samples) < 2:
            return 0.0
        span = (self.samples[-1]["t_ms"] - self.samples[0]["t_ms"]) / 1000.0
        return (len(self.samples) - 1) / span if span > 0 else 0.0

    def series(self, key: str, colour, scale: float = 1.0, dashed: bool = False) -> Series:
        end = self.samples[-1]["t_ms"] / 1000.0 if self.samples else 0.0  # x: seconds before now
        return Series([(s["t_ms"] / 1000.0 - end, s[key] * scale) for s in self.samples], colour, dashed)

    def update(self) -> None:
        """Redraw one plot that new samples changed: one a frame, so that no frame pays for
        all three (a sample comes every third frame at 20 Hz and 60 frames a second)."""
        if not self.alive or not any(self.dirty):
            return
        i = self.dirty.index(True)
        self.dirty[i] = False
        surface = self.surfaces[i]
        rect, x = surface.get_rect(), (-WINDOW_S, 0.0)
        if i == 0:
            wheels = [self.series("set_left", LEFT_WHEEL, dashed=True),
                      self.series("set_right", RIGHT_WHEEL, dashed=True),
                      self.series("left", LEFT_WHEEL), self.series("right", RIGHT_WHEEL)]
            draw_plot(surface, rect, self.font, tr("plots.wheels"), wheels, x, value_range(wheels, floor=1.0))
        elif i == 1:
            xt = [self.series("xtrack", OTHER, 100.0)]
            draw_plot(surface, rect, self.font, tr("plots.xtrack"), xt, x, value_range(xt, floor=1.0))
        else:
            bat = [self.series("battery", C.PLOT_BATTERY)]
            lo, hi = value_range(bat, floor=0.2)
            draw_plot(surface, rect, self.font, tr("plots.battery"), bat, x,
                      (lo, hi) if all(math.isfinite(v) for v in (lo, hi)) else (0, 17))
        self.images[i].set_image(surface)
        if self.samples and i == 2:
            self.rate.set_text(ui("plots.rate"), text_kwargs={"hz": f"{self.rate_hz():.0f}"})

    def close(self) -> None:
        self.link.fast_interval = None
        self.window.kill()
