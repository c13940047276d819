"""``pathbot send``: plan a map, send the path to the robot, and optionally wait for arrival."""

from __future__ import annotations

import math
import sys
import time

from ..maps.loader import load_any
from ..planning import plan, plan_waypoints, to_metres
from .client import LinkError, RobotClient
from .protocol import format_address


def send_map(map_path: str, address: tuple[str, int], wait: bool = False, timeout: float = 120.0,
             shortcut_on: bool = False, key: bytes | None = None) -> int:
    """Exit status: 0 sent (and with wait, arrived within the map's tolerance), 1 not, 2 error.

    ``timeout`` bounds everything: planning, connecting, authenticating, upload and waiting."""
    deadline = time.monotonic() + timeout
    doc = load_any(map_path)
    if doc.start is None or doc.goal is None:
        print(f"error: {map_path} has no start and goal", file=sys.stderr)
        return 2
    r = plan(doc.grid, doc.start, doc.goal, doc.options)
    if not r.found:
        print(f"no path: {r.reason.value}", file=sys.stderr)
        return 1
    points = to_metres(plan_waypoints(r, shortcut_on), doc.cell_size)
    host, port = address
    where = format_address(host, port)
    try:
        with RobotClient(host, port, timeout=5.0, key=key, deadline=deadline) as c:
            c.send_path(points)
            print(f"sent {len(points)} waypoints ({r.cost * doc.cell_size:.3f} m) to {where}")
            if not wait:
                return 0
            state = ""
            while True:
                state = c.status().get("state", "")
                if state in ("arrived", "stopped", "idle") or time.monotonic() + 0.1 >= deadline:
                    break
                time.sleep(0.1)
            x, y, th = c.pose()
    except LinkError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    gx, gy = points[-1]
    dist = math.hypot(x - gx, y - gy)
    tol = doc.robot.tolerance * doc.cell_size
    print(f"state {state or 'unknown'}; final pose {x:.3f} {y:.3f} {th:+.3f}; "
          f"{dist:.3f} m from the goal (tolerance {tol:.3f} m)")
    return 0 if state == "arrived" and dist <= tol else 1
