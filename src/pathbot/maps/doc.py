"""What a map file holds, whatever its format: ``MapDoc`` and the robot it is for."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from ..planning import Grid, PlanOptions

# The margin (m) a robot's plan keeps between its disc and the walls, beyond its radius:
# what the odometry drifts and the follower strays on the bundled maps (README, "Arrival").
DEFAULT_CLEARANCE = 0.04


@dataclass
class RobotParams:
    """The ``robot`` section: P gain, radius (m), arrival tolerance (cells), top speed (m/s),
    clearance (m, kept beyond the radius by every path sent to a robot)."""

    speed: float = 2.0
    radius: float = 0.0
    tolerance: float = 0.3
    max_speed: float = 0.5
    sensor_rays: int = 31          # the range sensor of `pathbot explore`: rays,
    sensor_fov: float = 180.0      # field of view in degrees,
    sensor_range: float = 1.0      # and reach in metres
    clearance: float = DEFAULT_CLEARANCE

    def body(self, cell_size: float) -> float:
        """The body a robot plan keeps off the walls: radius plus clearance, in cells."""
        return (self.radius + self.clearance) / cell_size


@dataclass
class MapDoc:
    """Everything a map file holds; the path is never stored, it is computed."""

    grid: Grid
    start: tuple[int, int] | None = None
    goal: tuple[int, int] | None = None
    cell_size: float = 0.1
    tile_size: int = 20
    robot: RobotParams = field(default_factory=RobotParams)
    options: PlanOptions = field(default_factory=PlanOptions)
    path: Path | None = None
    grid_name: str | None = None
    # The format the map was read in ("pathbot", "thesis", "digits", "movingai", "ros",
    # "image"): saving to the same file writes that format again.
    source: str = "pathbot"
    # A thesis map's JSON as read, so that a save keeps the keys pathbot does not use.
    original: dict | None = None
