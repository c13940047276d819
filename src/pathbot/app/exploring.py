"""The simulator's Explore mode: the disc drives a map it does not know, senses with its
range sensor and re-plans with D* Lite. The true map is drawn faint, the known map solid,
with the rays and the current plan; walls painted meanwhile are obstacles it must find."""

from __future__ import annotations

import math

import pygame

from ..planning import PlanOptions
from ..sim.explore import Explorer
from ..sim.rangefinder import SensorSpec
from . import colors as C
from .lang import ui

CELLS_PER_S = 12.0  # how fast the exploring disc moves on screen


class ExploreMixin:
    """Explore-mode state and actions of :class:`pathbot.app.app.App`."""

    explorer: Explorer | None = None
    _explore_carry = 0.0

    def toggle_explore(self) -> None:
        if self.explorer is not None:
            self.stop_explore("explore_stopped")
            return
        d = self.doc
        if d.start is None or d.goal is None:
            self.set_status("need_markers", error=True)
            return
        r = d.robot
        self.start_explore(d.start, d.goal, SensorSpec(r.sensor_rays, r.sensor_fov, r.sensor_range),
                           self.options())

    def start_explore(self, start, goal, sensor: SensorSpec, opts: PlanOptions) -> None:
        self.robot.running = False
        self.explorer = Explorer(self.doc.grid, start, goal, opts, sensor, self.doc.cell_size)
        self.session.recording.on_explore_start(self.explorer, self.doc.cell_size)
        self._explore_carry = 0.0
        self.panel.explore.set_text(ui("panel.end_explore"))
        self.set_status("exploring", rays=sensor.rays, fov=f"{sensor.fov:g}", range=f"{sensor.range_m:g}")
        self._rebuild()

    def stop_explore(self, message: str) -> None:
        """Leave Explore mode, with ``message`` (a status key) in the status line."""
        self.explorer = None
        self.panel.explore.set_text(ui("panel.explore"))
        self.set_status(message)
        self._rebuild()

    def update_explore(self, dt: float) -> None:
        e = self.explorer
        if e is None or e.done:
            return
        self._explore_carry += dt * CELLS_PER_S
        stepped = False
        while self._explore_carry >= 1.0 and not e.done:
            self._explore_carry -= 1.0
            e.step()
            stepped = True
        if stepped:
            self._rebuild()
        if e.done:
            r = e.report
            if r.reached:
                self.set_status("explore_reached", driven=f"{r.driven:.1f}", optimal=f"{r.optimal:.1f}",
                                replans=r.replans, collisions=r.collisions)
            else:
                self.set_status("explore_failed", error=True, reason=r.reason)
            # the mode stays [explore] (its result on screen) until End exploration is pressed

    def painted_while_exploring(self) -> None:
        if self.explorer is not None:
            self.explorer.truth_changed()

    def rebuild_explore(self) -> None:
        e = self.explorer
        self.view.rebuild_layers(e.truth, e.known_walls(), e.trail, e.path)

    def draw_explore(self) -> None:
        e, s = self.explorer, self.view.scale
        cx, cy = self.view.to_screen(e.pos[0] + 0.5, e.pos[1] + 0.5)
        for ray in e.rays:
            end = self.view.to_screen(e.pos[0] + 0.5 + math.cos(ray.angle) * ray.distance,
                                      e.pos[1] + 0.5 + math.sin(ray.angle) * ray.distance)
            pygame.draw.line(self.screen, C.RAY, (cx, cy), end, 1)
        radius = max(3.0, (self.explorer.opts.inflation or 0.4) * s)
        pygame.draw.circle(self.screen, C.ROBOT, (cx, cy), radius)
        pygame.draw.circle(self.screen, C.ROBOT_EDGE, (cx, cy), radius, 1)
