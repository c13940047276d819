"""A session log as a function of time: what the map, the plan and the robot were at t."""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, field
from typing import Any

from .reader import Session

Point = tuple[float, float]


@dataclass
class Moment:
    """What a replay shows at one instant; poses and trails in metres, map frame."""

    t: float
    map: dict[str, Any] | None = None
    plan: dict[str, Any] | None = None
    sent: dict[str, Any] | None = None  # the last path given to the robot
    telemetry: dict[str, Any] | None = None
    reported: list[Point] = field(default_factory=list)
    true: list[Point] = field(default_factory=list)
    disc: list[Point] = field(default_factory=list)
    explore: dict[str, Any] | None = None
    scan: dict[str, Any] | None = None      # the lidar's last turn and ...
    estimate: dict[str, Any] | None = None  # ... the localizer's estimate from it
    commands: list[dict[str, Any]] = field(default_factory=list)
    status: str = ""


class Timeline:
    """Indexes a session's events by kind and time; ``at(t)`` is cheap (bisection)."""

    def __init__(self, session: Session) -> None:
        self.session = session
        self.duration = session.duration
        self._by_kind: dict[str, list[dict[str, Any]]] = {}
        for e in session.events:
            self._by_kind.setdefault(e["kind"], []).append(e)
        self._times = {k: [e["t"] for e in v] for k, v in self._by_kind.items()}
        tele = self.kind("telemetry")
        self._reported = [(e["x"], e["y"]) for e in tele if _num(e.get("x"), e.get("y"))]
        self._reported_t = [e["t"] for e in tele if _num(e.get("x"), e.get("y"))]
        trues = [e for e in tele if _pose(e.get("true"))]
        self._true = [(e["true"][0], e["true"][1]) for e in trues]
        self._true_t = [e["t"] for e in trues]
        self._disc = [(e["x"], e["y"]) for e in self.kind("disc")]

    def kind(self, kind: str) -> list[dict[str, Any]]:
        return self._by_kind.get(kind, [])

    def _count(self, kind: str, t: float) -> int:
        return bisect.bisect_right(self._times.get(kind, []), t)

    def last(self, kind: str, t: float) -> dict[str, Any] | None:
        """The last event of ``kind`` at or before ``t``, or None."""
        n = self._count(kind, t)
        return self.kind(kind)[n - 1] if n else None

    def at(self, t: float) -> Moment:
        """The state of the session at ``t`` seconds (clamped to the log's span)."""
        t = min(max(t, 0.0), self.duration)
        status = self.last("status", t)
        return Moment(
            t=t, map=self.last("map", t), plan=self.last("plan", t), sent=self.last("sent", t),
            telemetry=self.last("telemetry", t),
            reported=self._reported[:bisect.bisect_right(self._reported_t, t)],
            true=self._true[:bisect.bisect_right(self._true_t, t)],
            disc=self._disc[:self._count("disc", t)], explore=self.last("explore", t),
            scan=self.last("scan", t), estimate=self.last("estimate", t),
            commands=self.kind("command")[max(0, self._count("command", t) - 6):
                                          self._count("command", t)],
            status=(status.get("text") or "") if status else "")

    def events_times(self) -> list[float]:
        """Every event's time, for stepping from one to the next."""
        return [e["t"] for e in self.session.events]


def _num(*values: Any) -> bool:
    return all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
               for v in values)


def _pose(value: Any) -> bool:
    return isinstance(value, list) and len(value) >= 2 and _num(*value[:2])


def distance_to_polyline(p: Point, line: list[Point]) -> float:
    """The shortest distance from ``p`` to a polyline (a point when it has one vertex)."""
    if not line:
        return math.inf
    if len(line) == 1:
        return math.dist(p, line[0])
    best = math.inf
    for (ax, ay), (bx, by) in zip(line, line[1:]):
        dx, dy = bx - ax, by - ay
        n = dx * dx + dy * dy
        u = 0.0 if n == 0 else max(0.0, min(1.0, ((p[0] - ax) * dx + (p[1] - ay) * dy) / n))
        best = min(best, math.hypot(p[0] - ax - u * dx, p[1] - ay - u * dy))
    return best
