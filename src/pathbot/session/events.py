"""The fields of the session log's events, built from pathbot's own objects."""

from __future__ import annotations

from dataclasses import asdict
from typing import Any

from ..maps.costs import format_costs, parse_costs
from ..planning.grid import Grid

MAX_EXPLORED = 200_000  # explored cells kept in a plan event; beyond, only their count


def map_event(doc) -> dict[str, Any]:
    """A map in full: its grid as rows of ``.`` and ``#``, cell size, markers, robot section,
    and on a weighted map its cost layer (rows as in the map's ``.costs.txt``)."""
    g = doc.grid
    event = {"name": str(doc.path) if doc.path else None, "width": g.width, "height": g.height,
             "cell_size": doc.cell_size, "start": list(doc.start) if doc.start else None,
             "goal": list(doc.goal) if doc.goal else None, "robot": asdict(doc.robot),
             "rows": g.to_rows("#", ".")}
    if g.weighted:
        event["costs"] = format_costs(g).splitlines()
    return event


def map_grid(event: dict[str, Any], path: str = "session log") -> Grid:
    """The grid of a map event, its costs included (MapError for a bad cost row)."""
    grid = Grid.from_rows(event["rows"])
    if event.get("costs") is not None:
        parse_costs("\n".join(event["costs"]), grid, path)
    return grid


def plan_event(result, waypoints: list[tuple[int, int]], cell_size: float) -> dict[str, Any]:
    """A plan's options, its summary, its path cells and its waypoints (cells and metres)."""
    from ..planning import to_metres
    explored = result.explored if len(result.explored) <= MAX_EXPLORED else []
    return {"options": asdict(result.options),
            "found": result.found, "cost": result.cost,
            "cost_m": result.cost_m(cell_size), "expanded": result.expanded,
            "ms": round(result.elapsed_s * 1000, 3), "algorithm": result.algorithm,
            "admissible": result.admissible,
            "reason": result.reason.name.lower() if result.reason else None, "note": result.note,
            "path": [list(c) for c in result.path], "explored": [list(c) for c in explored],
            "waypoints": [list(c) for c in waypoints],
            "metres": [list(p) for p in to_metres(waypoints, cell_size)] if waypoints else []}


def telemetry_event(status: dict[str, str], true: tuple[float, float, float] | None = None,
                    battery: tuple[float, float] | None = None, leds=None) -> dict[str, Any]:
    """One telemetry sample from a getStatus reply (pose, wheel speeds and setpoints, state,
    battery), with robot-sim's true pose and the LEDs when known."""
    def num(key: str) -> float | None:
        try:
            return float(status[key])
        except (KeyError, ValueError):
            return None
    out: dict[str, Any] = {k: num(k) for k in ("x", "y", "theta", "left", "right",
                                               "set_left", "set_right", "battery")}
    out.update(state=status.get("state"), mode=status.get("mode"),
               reason=status.get("reason"), battery_level=status.get("battery_level"),
               collisions=int(num("collisions") or 0), wp=int(num("wp") or 0),
               wps=int(num("wps") or 0))
    out["true"] = list(true) if true else None
    if battery:
        out["battery"], out["battery_percent"] = battery
    if leds:
        colours, pattern = leds
        out["leds"] = [f"{r:02x}{g:02x}{b:02x}" for r, g, b in colours]
        out["pattern"] = pattern
    return out


def scan_event(scan) -> dict[str, Any]:
    """A lidar turn (localize.Scan): its number, robot time, raw odometry and 360 ranges in mm."""
    return {"seq": scan.seq, "stamp_us": scan.stamp_us, "raw": list(scan.raw),
            "ranges_mm": [int(round(r * 1000)) for r in scan.ranges]}


def estimate_event(est) -> dict[str, Any]:
    """The localizer's answer for that scan (localize.Estimate)."""
    return {"x": est.x, "y": est.y, "theta": est.theta, "sd_xy": est.sd_xy, "sd_theta": est.sd_theta,
            "fit": est.fit, "particles": est.particles, "status": est.status, "stamp_us": est.stamp_us,
            "returns": est.returns}


class ExploreEvents:
    """The ``explore`` events of one exploration: after each step, where the robot is (metres),
    the walls it learned since the last event, its plan and its counts."""

    def __init__(self, recorder, cell_size: float) -> None:
        self.recorder, self.cell_size = recorder, cell_size
        self.known: set[tuple[int, int]] = set()

    def attach(self, explorer) -> ExploreEvents:
        """Record the explorer's start, then each of its steps."""
        self(explorer)
        explorer.on_step = self
        return self

    def __call__(self, explorer) -> None:
        walls = set(explorer.known_walls())
        new, self.known = sorted(walls - self.known), walls
        r, s = explorer.report, self.cell_size
        self.recorder.event("explore", x=(explorer.pos[0] + 0.5) * s, y=(explorer.pos[1] + 0.5) * s,
                            cell=list(explorer.pos), walls=[list(c) for c in new],
                            path=[list(c) for c in explorer.path], replans=r.replans,
                            collisions=r.collisions, reached=r.reached, done=explorer.done,
                            reason=r.reason)
