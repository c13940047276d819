"""The simulator's Explore mode: the disc drives a map it does not know, senses with its
range sensor and re-plans with D* Lite. The true map is drawn faint, the known map solid,
with the rays and the current plan; walls painted meanwhile are obstacles it must find."""

from __future__ import annotations

import math
from collections.abc import Callable

import pygame

from ..planning import PlanOptions
from ..sim.explore import Explorer
from ..sim.rangefinder import SensorSpec
from . import colors as C
from .lang import ui

CELLS_PER_S = 12.0  # how fast the exploring disc moves on screen


class ExploreMode:
    """Explore mode, a component of the window: it owns the exploring robot while the mode
    is on. Built with the panel and view it uses and the window's callbacks (the status
    line, the map redrawn, a new exploration's recording)."""

    def __init__(self, panel, view, say: Callable[..., None], redraw: Callable[[], None],
                 on_start: Callable[[Explorer], None]) -> None:
        self.panel, self.view, self.say = panel, view, say
        self.redraw, self.on_start = redraw, on_start
        self.explorer: Explorer | None = None
        self.carry = 0.0

    @property
    def on(self) -> bool:
        return self.explorer is not None

    def toggle(self, doc, opts: PlanOptions) -> bool:
        """Explore, or end it; False when the map lacks a start or a goal (and said so)."""
        if self.explorer is not None:
            self.stop("explore_stopped")
            return True
        if doc.start is None or doc.goal is None:
            self.say("need_markers", error=True)
            return False
        r = doc.robot
        self.start(doc, doc.start, doc.goal, SensorSpec(r.sensor_rays, r.sensor_fov, r.sensor_range), opts)
        return True

    def start(self, doc, start, goal, sensor: SensorSpec, opts: PlanOptions) -> None:
        self.explorer = Explorer(doc.grid, start, goal, opts, sensor, doc.cell_size)
        self.on_start(self.explorer)
        self.carry = 0.0
        self.panel.explore.set_text(ui("panel.end_explore"))
        self.say("exploring", rays=sensor.rays, fov=f"{sensor.fov:g}", range=f"{sensor.range_m:g}")
        self.redraw()

    def stop(self, message: str) -> None:
        """Leave Explore mode, with ``message`` (a status key) in the status line."""
        self.explorer = None
        self.panel.explore.set_text(ui("panel.explore"))
        self.say(message)
        self.redraw()

    def update(self, dt: float) -> None:
        e = self.explorer
        if e is None or e.done:
            return
        self.carry += dt * CELLS_PER_S
        stepped = False
        while self.carry >= 1.0 and not e.done:
            self.carry -= 1.0
            e.step()
            stepped = True
        if stepped:
            self.redraw()
        if e.done:
            r = e.report
            if r.reached:
                self.say("explore_reached", driven=f"{r.driven:.1f}", optimal=f"{r.optimal:.1f}",
                         replans=r.replans, collisions=r.collisions)
            else:
                self.say("explore_failed", error=True, reason=r.reason)
            # the mode stays [explore] (its result on screen) until End exploration is pressed

    def painted(self) -> None:
        """The user painted the true map: the exploring robot may meet new walls."""
        if self.explorer is not None:
            self.explorer.truth_changed()

    def rebuild(self) -> None:
        e = self.explorer
        self.view.rebuild_layers(e.truth, e.known_walls(), e.trail, e.path)

    def draw(self, screen: pygame.Surface) -> None:
        e, s = self.explorer, self.view.scale
        cx, cy = self.view.to_screen(e.pos[0] + 0.5, e.pos[1] + 0.5)
        for ray in e.rays:
            end = self.view.to_screen(e.pos[0] + 0.5 + math.cos(ray.angle) * ray.distance,
                                      e.pos[1] + 0.5 + math.sin(ray.angle) * ray.distance)
            pygame.draw.line(screen, C.RAY, (cx, cy), end, 1)
        radius = max(3.0, (e.opts.inflation or 0.4) * s)
        pygame.draw.circle(screen, C.ROBOT, (cx, cy), radius)
        pygame.draw.circle(screen, C.ROBOT_EDGE, (cx, cy), radius, 1)
