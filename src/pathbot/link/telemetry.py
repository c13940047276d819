"""One telemetry sample for a session log: the status, and the readings a robot may lack."""

from __future__ import annotations

from typing import Any

from ..session.events import telemetry_event
from .client import RobotClient, RobotError


class TelemetrySampler:
    """Asks robot-sim for its true pose with each sample; a robot that does not know
    ``simTruePose`` is not asked again."""

    def __init__(self, client: RobotClient) -> None:
        self.client = client
        self.sim = True

    def true_pose(self) -> tuple[float, float, float] | None:
        if not self.sim:
            return None
        try:
            return self.client.true_pose()
        except RobotError:
            self.sim = False
            return None

    def event(self, status: dict[str, str]) -> dict[str, Any]:
        """The telemetry event's fields for a getStatus reply already read."""
        return telemetry_event(status, self.true_pose())
