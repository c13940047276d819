"""A disc robot that drives from waypoint to waypoint under a P controller, in cell units."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

STEP = 0.005  # s, the fixed integration step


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
    _carry: float = 0.0

    def load(self, cells: list[tuple[int, int]]) -> None:
        """Place the robot on the first cell and aim at the rest."""
        self.waypoints = [(c + 0.5, r + 0.5) for c, r in cells]
        self.index = 1 if len(self.waypoints) > 1 else 0
        self.x, self.y = self.waypoints[0] if self.waypoints else (0.0, 0.0)
        self.trail = [(self.x, self.y)]
        self.running = False
        self.distance = 0.0
        self._carry = 0.0

    def heading(self) -> float:
        """Radians, from +x towards +y: towards the waypoint being driven to (or the last)."""
        if not self.waypoints:
            return 0.0
        i = min(self.index, len(self.waypoints) - 1)
        tx, ty = self.waypoints[i]
        if (tx, ty) == (self.x, self.y) and i > 0:
            (px, py), (tx, ty) = self.waypoints[i - 1], self.waypoints[i]
            return math.atan2(ty - py, tx - px)
        return math.atan2(ty - self.y, tx - self.x)

    @property
    def arrived(self) -> bool:
        return bool(self.waypoints) and self.index >= len(self.waypoints)

    def step(self, dt: float) -> None:
        """Advance dt seconds of real frame time, in fixed 5 ms steps (so any frame rate
        gives the same motion; the remainder carries over to the next frame)."""
        if not self.running:
            return
        self._carry += dt
        while self.running and self._carry >= STEP and not self.arrived:
            self._carry -= STEP
            self._substep(STEP)

    def _substep(self, h: float) -> None:
        while True:
            tx, ty = self.waypoints[self.index]
            ex, ey = tx - self.x, ty - self.y
            err = math.hypot(ex, ey)
            if err <= self.tolerance:
                self.index += 1
                if self.arrived:
                    self.running = False
                    return
                continue
            # P control on the error to the current waypoint, as in the seed, capped
            speed = min(self.gain * err, self.max_speed)
            move = min(speed * h, err)
            self.x += ex / err * move
            self.y += ey / err * move
            self.distance += move
            if not self.trail or math.hypot(self.x - self.trail[-1][0],
                                            self.y - self.trail[-1][1]) > 0.1:
                self.trail.append((self.x, self.y))
            return
