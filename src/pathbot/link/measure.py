"""Drive a path on robot-sim and measure how long it took in simulated seconds (its
``simStats`` clock), so the travel-time model can be checked whatever the host's load."""

from __future__ import annotations

import re

from .client import LinkError, RobotClient
from .localizer import RobotLocalizer
from .send import ENDED


def sim_seconds(c: RobotClient) -> float:
    """robot-sim's simulated clock in seconds."""
    m = re.search(r"\bsim_s=([0-9.eE+-]+)", c.request("simStats"))
    if m is None:
        raise LinkError("simStats: no sim_s (not robot-sim?)")
    return float(m.group(1))


def timed_drive(c: RobotClient, points: list[tuple[float, float]], max_sim_s: float = 600.0,
                walls: list[list[bool]] | None = None,
                cell_size: float = 0.1) -> tuple[float, dict[str, str]]:
    """Send ``points`` (metres) and wait until the run ends: (simulated seconds from the
    start command to the end, the final status). Polls as fast as the link answers; with
    the map's ``walls`` the robot is localized on them meanwhile, as ``send --wait`` does."""
    c.stop()
    c.send_path(points, start=False)
    loc = None
    if walls is not None:
        loc = RobotLocalizer(c.request, walls, cell_size)
        loc.start_at(c.pose())
    t0 = sim_seconds(c)
    c.path_start()
    while True:
        if loc is not None:
            loc.poll()
        status = c.status()
        now = sim_seconds(c)
        if status.get("state") in ENDED and status.get("state") != "idle":
            return now - t0, status
        if now - t0 > max_sim_s:
            raise LinkError(f"the robot did not finish within {max_sim_s:g} simulated seconds")
