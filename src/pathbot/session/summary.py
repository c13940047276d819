"""``pathbot replay --headless``: what a session log says happened, one ``key value`` a line."""

from __future__ import annotations

import math

from .timeline import Timeline, distance_to_polyline


def _pose_word(v: float | None, sign: str) -> str:
    """One number of a pose as the summary prints it; a missing one is ``nan``."""
    return "nan" if v is None else f"{v:{sign}.3f}"


def _driven(points: list[tuple[float, float]]) -> float:
    return sum(math.dist(a, b) for a, b in zip(points, points[1:]))


def xtrack_series(tl: Timeline) -> list[tuple[float, float]]:
    """(t, metres): the robot's distance (true pose, else reported) from the path it was
    sent, while it drove that path; for the window's simulated disc, from the plan."""
    out = []
    for e in tl.kind("telemetry"):
        line = tl.last("sent", e["t"])
        pose = e.get("true") or ([e["x"], e["y"]] if None not in (e.get("x"), e.get("y")) else None)
        if line is None or pose is None or e.get("mode") != "auto" or e.get("state") not in (
                "driving", "arrived"):
            continue
        out.append((e["t"], distance_to_polyline((pose[0], pose[1]),
                                                 [tuple(p) for p in line["metres"]])))
    for e in tl.kind("disc"):
        plan = tl.last("plan", e["t"])
        if plan is not None and plan["metres"]:
            out.append((e["t"], distance_to_polyline((e["x"], e["y"]),
                                                     [tuple(p) for p in plan["metres"]])))
    return out


def summarize(tl: Timeline) -> list[tuple[str, str]]:
    """The summary's (key, value) pairs, in a fixed order."""
    tele = tl.kind("telemetry")
    explore = tl.kind("explore")
    end = tl.at(tl.duration)
    trail = end.true or end.reported or end.disc or [(e["x"], e["y"]) for e in explore]
    last = tele[-1] if tele else None
    if last is not None:
        state = last.get("state") or "unknown"
    elif tl.kind("disc"):
        state = "arrived" if tl.kind("disc")[-1].get("arrived") else "driving"
    elif explore:
        state = "arrived" if explore[-1].get("reached") else "not arrived"
    else:
        state = "no robot"
    counts = [int(e.get("collisions") or 0) for e in tele or explore]
    faults = sorted({e.get("reason") or e.get("state") for e in tele
                     if e.get("state") in ("fault", "blocked")})
    series = xtrack_series(tl)
    xt = max(d for _, d in series) if series else None
    out = [("duration", f"{tl.duration:.2f} s"),
           ("distance", f"{_driven(trail):.3f} m"),
           ("arrived", "yes" if state == "arrived" else "no"),
           ("state", state),
           ("collisions", str(max(counts) - min(counts[:1] or [0]) if counts else 0)),
           ("xtrack_max", f"{xt:.3f} m" if xt is not None else "none"),
           ("faults", ",".join(f for f in faults if f) or "none"),
           ("plans", str(len(tl.kind("plan")))),
           ("commands", str(len(tl.kind("command")))),
           ("command_errors", str(sum(1 for e in tl.kind("command")
                                     if e.get("error") or str(e.get("reply")).startswith("error"))))]
    if last is not None and last.get("x") is not None:
        out.append(("final_pose", " ".join(_pose_word(last[k], sign) for k, sign in
                                           (("x", ""), ("y", ""), ("theta", "+")))))
    if last is not None and last.get("true"):
        x, y, th = last["true"][:3]
        out.append(("true_pose", f"{x:.3f} {y:.3f} {th:+.3f}"))
    if tl.session.truncated:
        out.append(("truncated", "yes: the last line was cut and is left out"))
    return out
