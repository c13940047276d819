"""One telemetry sample for a session log: the status, and the readings a robot may lack."""

from __future__ import annotations

from typing import Any

from ..session.events import telemetry_event
from .client import RobotClient, RobotError

TELEMETRY_FIELDS = ("t_ms", "set_left", "left", "duty_left", "set_right", "right", "duty_right",
                    "xtrack", "battery")


def parse_telemetry(reply: str) -> dict[str, Any]:
    """``getTelemetry``'s ``T_MS SET_L SPEED_L DUTY_L SET_R SPEED_R DUTY_R XTRACK BATTERY
    STATE`` to a dict (the battery is nan when the robot has no reading)."""
    parts = reply.split()
    if len(parts) != len(TELEMETRY_FIELDS) + 1:
        raise ValueError(f"not a telemetry line: {reply[:80]!r}")
    out: dict[str, Any] = {k: float(v) for k, v in zip(TELEMETRY_FIELDS, parts)}
    out["state"] = parts[-1]
    return out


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
