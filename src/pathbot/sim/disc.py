"""A disc robot that drives from waypoint to waypoint under a P controller, in cell units."""

from __future__ import annotations

import math
from dataclasses import dataclass, field


@dataclass
class DiscRobot:
    """Position in cells (centre of cell (c, r) is (c + 0.5, r + 0.5)); velocity = K * error.

    ``gain`` is the P gain (1/s), ``max_speed`` caps the speed (cells/s), and a waypoint
    counts as reached within ``tolerance`` cells. ``step`` integrates with the real dt.
    """

    gain: float = 2.0
    max_speed: float = 3.0
    tolerance: float = 0.2
    x: float = 0.0
    y: float = 0.0
    waypoints: list[tuple[float, float]] = field(default_factory=list)
    index: int = 0
    running: bool = False
    trail: list[tuple[float, float]] = field(default_factory=list)
    distance: float = 0.0

    def load(self, cells: list[tuple[int, int]]) -> None:
        """Place the robot on the first cell and aim at the rest."""
        self.waypoints = [(c + 0.5, r + 0.5) for c, r in cells]
        self.index = 1 if len(self.waypoints) > 1 else 0
        self.x, self.y = self.waypoints[0] if self.waypoints else (0.0, 0.0)
        self.trail = [(self.x, self.y)]
        self.running = False
        self.distance = 0.0

    @property
    def arrived(self) -> bool:
        return bool(self.waypoints) and self.index >= len(self.waypoints)

    def step(self, dt: float) -> None:
        """Advance dt seconds (split into steps of at most 20 ms for stability)."""
        while self.running and dt > 0 and not self.arrived:
            h = min(dt, 0.02)
            dt -= h
            tx, ty = self.waypoints[self.index]
            ex, ey = tx - self.x, ty - self.y
            err = math.hypot(ex, ey)
            last = self.index == len(self.waypoints) - 1
            if err <= self.tolerance:
                self.index += 1
                if self.arrived:
                    self.running = False
                continue
            # P control on the position error; intermediate waypoints are not slowed for
            speed = self.gain * err if last else max(self.gain * err, self.max_speed)
            speed = min(speed, self.max_speed)
            move = min(speed * h, err)
            self.x += ex / err * move
            self.y += ey / err * move
            self.distance += move
            if not self.trail or math.hypot(self.x - self.trail[-1][0],
                                            self.y - self.trail[-1][1]) > 0.1:
                self.trail.append((self.x, self.y))
