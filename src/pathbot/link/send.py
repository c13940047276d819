"""Plan a map for the robot's body, send the path, and optionally wait for the end: what
``pathbot send`` does, returned as a ``SendResult`` (the CLI prints it). Progress goes to a
``say(text, warning)`` callback as it happens."""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field

from ..maps.loader import load_any
from ..planning import plan_body, plan_waypoints, to_metres
from ..session.events import map_event, plan_event
from ..sim.world import walls_of
from .client import LinkError, RobotClient
from .localizer import LostWatch, RobotLocalizer, lost_text
from .protocol import format_address
from .stops import stop_reason
from .telemetry import TelemetrySampler

ENDED = ("arrived", "stopped", "idle", "blocked", "fault")
Say = Callable[[str, bool], None]  # a line of progress; True: a warning or an error


@dataclass
class SendResult:
    """How a send ended: the exit status (0 sent, and with wait arrived within the map's
    tolerance; 1 not; 2 an error) and, after a wait, the robot's last state and pose."""

    code: int
    state: str = ""
    pose: tuple[float, float, float] | None = None
    distance: float | None = None  # m from the goal
    tolerance: float | None = None
    stopped: str = ""              # why the robot stopped, when it did
    said: list[str] = field(default_factory=list)  # every progress line, in order

    def summary(self) -> str:
        """The final line: state, pose and the distance to the goal."""
        x, y, th = self.pose
        return (f"state {self.state or 'unknown'}; final pose {x:.3f} {y:.3f} {th:+.3f}; "
                f"{self.distance:.3f} m from the goal (tolerance {self.tolerance:.3f} m)")


def _silent(text: str, warning: bool) -> None:
    pass


def send_map(map_path: str, address: tuple[str, int], wait: bool = False, timeout: float = 120.0,
             shortcut_on: bool = False, key: bytes | None = None, recorder=None,
             localize: bool = True, say: Say = _silent) -> SendResult:
    """Send ``map_path``'s plan to the robot at ``address``; with ``wait``, until it ends.

    ``timeout`` bounds everything: planning, connecting, authenticating, upload and waiting.
    robot-sim is given the map's walls first; a real robot is not asked. A session
    ``recorder`` gets the map, the plan, every command and, while waiting, the telemetry.
    While waiting, with ``localize``, the robot's lidar scans are matched to the map (Monte
    Carlo localization) and the estimates sent back; a robot that is lost is stopped."""
    deadline = time.monotonic() + timeout
    said: list[str] = []

    def tell(text: str, warning: bool = True) -> None:
        said.append(text)
        say(text, warning)

    doc = load_any(map_path)
    if doc.start is None or doc.goal is None:
        tell(f"error: {map_path} has no start and goal")
        return SendResult(2, said=said)
    r = plan_body(doc.grid, doc.start, doc.goal, doc.options, doc.robot.body(doc.cell_size))
    if not r.found:
        tell(f"no path: {r.reason_text(doc.cell_size)}")
        return SendResult(1, said=said)
    cells = plan_waypoints(r, shortcut_on)
    points = to_metres(cells, doc.cell_size)
    rec = recorder
    if rec is not None:
        rec.event("map", **map_event(doc))
        rec.event("plan", **plan_event(r, cells, doc.cell_size))
    host, port = address
    where = format_address(host, port)
    c = RobotClient(host, port, timeout=5.0, key=key, deadline=deadline)
    c.tap = rec.command if rec is not None else None
    try:
        with c:
            c.load_world(walls_of(doc.grid), doc.cell_size, doc.robot.radius)
            localizing = wait and localize
            c.send_path(points, start=not localizing)  # the localizer starts before the robot
            loc = None
            if localizing:
                loc = RobotLocalizer(c.request, walls_of(doc.grid), doc.cell_size,
                                     on_scan=_recording(rec))
                loc.start_at(c.pose())
                c.path_start()
            if rec is not None:
                rec.event("sent", metres=[list(p) for p in points])
            tell(f"sent {len(points)} waypoints ({r.cost * doc.cell_size:.3f} m) to {where}", False)
            if not wait:
                return SendResult(0, said=said)
            sampler = TelemetrySampler(c)
            wait_for_end(c, deadline, rec, sampler, loc, lambda est: _replan(doc, est, shortcut_on),
                         say=tell)
            status = c.status()  # the final pose: the same reading as the log's last sample
            if rec is not None:
                rec.event("telemetry", **sampler.event(status))
            x, y, th = _pose_of(status) or c.pose()
    except LinkError as e:
        tell(f"error: {e}")
        return SendResult(2, said=said)
    state = status.get("state", "")
    gx, gy = points[-1]
    dist = math.hypot(x - gx, y - gy)
    tol = doc.robot.tolerance * doc.cell_size
    stopped = stop_reason(status) if state in ("blocked", "fault", "stopped") else ""
    return SendResult(0 if state == "arrived" and dist <= tol else 1, state, (x, y, th), dist, tol,
                      stopped, said)


def _replan(doc, est, shortcut_on: bool) -> list[tuple[float, float]] | None:
    """The robot's way on to the goal from where the localizer found it (metres), or None."""
    cell = (int(est.x / doc.cell_size), int(est.y / doc.cell_size))
    r = plan_body(doc.grid, cell, doc.goal, doc.options, doc.robot.body(doc.cell_size))
    if not r.found:
        return None
    return to_metres(plan_waypoints(r, shortcut_on), doc.cell_size)[1:] or None


def _recover(c: RobotClient, loc: RobotLocalizer, deadline: float, replan, say: Say,
             robot_seconds: float = 60.0) -> bool:
    """The robot stands, lost: localize (globally, once the cloud is nowhere near) until it
    is found again and its pose agrees, then drive on from there. False if not found in
    ``robot_seconds`` of the robot's clock."""
    first = None
    found = 0
    for est in loc.estimates(deadline):
        first = est.stamp_us if first is None else first
        if (est.stamp_us - first) / 1e6 > robot_seconds:
            return False
        found = found + 1 if est.status == "localized" else 0
        if found >= 10:  # ten corrections in: the robot's own pose has followed
            x, y, _ = c.pose()
            if math.hypot(x - est.x, y - est.y) < 0.02:
                break
    else:
        return False
    points = replan(est)
    if not points:
        return False
    say(f"found again at {est.x:.2f} {est.y:.2f}: driving on to the goal", True)
    c.send_path(points, set_start=False)
    return True


def wait_for_end(c: RobotClient, deadline: float, rec, sample: TelemetrySampler,
                  loc: RobotLocalizer | None = None, replan=None, say: Say = _silent) -> dict[str, str]:
    """Poll until the robot ends its run (arrived, blocked, fault, ...) or time is up; each
    status poll is a telemetry sample for the recorder (with robot-sim's true pose). With a
    localizer, every new scan is matched in between; a robot adrift for LOST_SCANS turns
    (``LostWatch``) is stopped and, once found again (with ``replan``), sent on (three times at most)."""
    watch = LostWatch()
    recoveries = 0
    next_status = 0.0
    said = ""
    while True:
        est = loc.poll() if loc is not None and loc.available is not False else None
        if loc is not None and loc.problem != said:  # no lidar, or a lidar that stalled: once
            said = loc.problem
            if said:
                say(f"warning: {said}", True)
        if est is not None and watch.turn(est):
            c.stop()
            say(f"the robot is lost: {lost_text(est)}; stopped it rather than drive blind", True)
            if replan is not None and recoveries < 3 and _recover(c, loc, deadline, replan, say):
                recoveries += 1
                watch.reset()
        now = time.monotonic()
        if now >= next_status or (est is None and loc is None):
            next_status = now + 0.1
            status = c.status()
            if rec is not None:
                rec.event("telemetry", **sample.event(status))
            if status.get("state", "") in ENDED or now + 0.1 >= deadline:
                return status
        if est is None:
            time.sleep(0.01 if loc is not None and loc.available else 0.1)


def _recording(rec):
    """The localizer's hook that logs each scan and estimate (docs/SESSION_LOG.md)."""
    if rec is None:
        return None
    from ..session.events import estimate_event, scan_event

    def on_scan(scan, est) -> None:
        rec.event("scan", **scan_event(scan))
        rec.event("estimate", **estimate_event(est))
    return on_scan


def _pose_of(status: dict[str, str]) -> tuple[float, float, float] | None:
    try:
        return float(status["x"]), float(status["y"]), float(status["theta"])
    except (KeyError, ValueError):
        return None
