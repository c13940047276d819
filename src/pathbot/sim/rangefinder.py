"""A simulated range sensor: N rays over a field of view, cast exactly on the grid
(Amanatides & Woo's cell traversal), each stopping at the first wall or at its range."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from ..planning import Cell, Grid


@dataclass(frozen=True)
class SensorSpec:
    """Rays spread evenly over ``fov`` degrees around the heading, reaching ``range_m``."""

    rays: int = 31
    fov: float = 180.0
    range_m: float = 1.0

    def __post_init__(self) -> None:
        if not 1 <= self.rays <= 3600:
            raise ValueError(f"rays must be 1..3600, got {self.rays}")
        if not (0.0 < self.fov <= 360.0):
            raise ValueError(f"fov must be in (0, 360] degrees, got {self.fov}")
        if not (0.0 < self.range_m < 1e6) or math.isnan(self.range_m):
            raise ValueError(f"range must be a positive number of metres, got {self.range_m}")

    def angles(self, heading: float) -> list[float]:
        if self.rays == 1:
            return [heading]
        span = math.radians(self.fov)
        if self.fov >= 360.0:
            return [heading + span * i / self.rays for i in range(self.rays)]
        return [heading - span / 2 + span * i / (self.rays - 1) for i in range(self.rays)]


@dataclass
class Ray:
    """One ray: its angle, how far it went (cells), the wall it hit (or None), the cells it saw."""

    angle: float
    distance: float
    hit: Cell | None
    seen: list[Cell] = field(default_factory=list)


def cast(grid: Grid, x: float, y: float, angle: float, max_range: float) -> Ray:
    """The ray from point (x, y) in cell units (cell (c, r) spans [c, c+1) x [r, r+1))."""
    dx, dy = math.cos(angle), math.sin(angle)
    cx, cy = math.floor(x), math.floor(y)
    seen: list[Cell] = []
    if not grid.in_bounds(cx, cy):
        return Ray(angle, 0.0, None, seen)
    sx, sy = (1 if dx > 0 else -1), (1 if dy > 0 else -1)
    tdx = abs(1.0 / dx) if abs(dx) > 1e-12 else math.inf
    tdy = abs(1.0 / dy) if abs(dy) > 1e-12 else math.inf
    tx = ((cx + 1 - x) if dx > 0 else (x - cx)) * tdx if tdx < math.inf else math.inf
    ty = ((cy + 1 - y) if dy > 0 else (y - cy)) * tdy if tdy < math.inf else math.inf
    seen.append((cx, cy))
    if not grid.is_free(cx, cy):
        return Ray(angle, 0.0, (cx, cy), seen)
    while True:
        t = min(tx, ty)
        if t > max_range:
            return Ray(angle, max_range, None, seen)
        if abs(tx - ty) < 1e-12:  # through a corner: both side cells are touched
            for side in ((cx + sx, cy), (cx, cy + sy)):
                if grid.in_bounds(*side):
                    seen.append(side)
            sides_blocked = [not grid.is_free(cx + sx, cy), not grid.is_free(cx, cy + sy)]
            if all(sides_blocked):
                hit = (cx + sx, cy)
                return Ray(angle, t, hit if grid.in_bounds(*hit) else None, seen)
            cx, cy, tx, ty = cx + sx, cy + sy, tx + tdx, ty + tdy
        elif tx < ty:
            cx, tx = cx + sx, tx + tdx
        else:
            cy, ty = cy + sy, ty + tdy
        if not grid.in_bounds(cx, cy):
            return Ray(angle, t, None, seen)  # the map's edge
        seen.append((cx, cy))
        if not grid.is_free(cx, cy):
            return Ray(angle, t, (cx, cy), seen)


def scan(grid: Grid, x: float, y: float, heading: float, spec: SensorSpec,
         cell_size: float) -> list[Ray]:
    """Every ray of the sensor from (x, y) facing ``heading`` (radians, from +x towards +y)."""
    reach = spec.range_m / cell_size
    return [cast(grid, x, y, a, reach) for a in spec.angles(heading)]
