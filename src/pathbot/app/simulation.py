"""The simulated disc in the window: Start drive, Pause / Resume, Reset, and the disc drawn
with its trail and heading."""

from __future__ import annotations

import math
from collections.abc import Callable

import pygame

from . import colors as C
from .lang import ui


class DiscDrive:
    """The disc's drive, a component of the window: it runs the P-controlled disc (``robot``)
    along the planner's waypoints. Built with the planner, panel and document it reads and
    the status line."""

    def __init__(self, robot, plans, panel, document, say: Callable[..., None]) -> None:
        self.robot, self.plans, self.panel, self.document, self.say = robot, plans, panel, document, say
        self.was_running = False

    def start(self) -> None:
        if not self.plans.robot_plan():
            return
        if self.robot.arrived or not self.robot.trail:
            self.robot.load(self.plans.waypoints)
        self.robot.running = True
        self.say("simulating")
        self.show_pause()

    def pause(self) -> None:
        """Pause, or resume a paused drive (the button says which it will do)."""
        self.robot.running = not self.robot.running and not self.robot.arrived
        self.say("simulating" if self.robot.running else "paused")
        self.show_pause()

    def show_pause(self) -> None:
        paused = not self.robot.running and not self.robot.arrived and len(self.robot.trail) > 1
        self.panel.sim_pause.set_text(ui("panel.resume" if paused else "panel.pause"))

    def reset(self) -> None:
        d = self.document.doc
        self.robot.load(self.plans.waypoints or ([d.start] if d.start else []))
        self.say("sim_reset")
        self.show_pause()

    def update(self, dt: float) -> None:
        """Each frame: the disc steps on the panel's time scale; its arrival is told."""
        self.robot.step(dt * self.panel.time_scale_value())
        if self.was_running and self.robot.arrived:
            self.say("arrived", cells=f"{self.robot.distance:.1f}")
        self.was_running = self.robot.running

    def draw(self, screen: pygame.Surface, view) -> None:
        """The disc's trail, and the disc with its heading."""
        r, s = self.robot, view.scale
        if len(r.trail) > 1:
            pts = [view.to_screen(x, y) for x, y in r.trail]
            pygame.draw.lines(screen, C.TRAIL, False, pts, max(1, int(s / 8)))
        if not r.waypoints:
            return
        d = self.document.doc
        centre = view.to_screen(r.x, r.y)
        radius = max(3.0, (d.robot.radius / d.cell_size or 0.4) * s)
        pygame.draw.circle(screen, C.ROBOT, centre, radius)
        pygame.draw.circle(screen, C.ROBOT_EDGE, centre, radius, 1)
        heading = r.heading()
        tip = (centre[0] + radius * math.cos(heading), centre[1] + radius * math.sin(heading))
        pygame.draw.line(screen, C.ROBOT_EDGE, centre, tip, 2)
