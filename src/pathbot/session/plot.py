"""A session log drawn with matplotlib (the optional ``plot`` extra): four panels."""

from __future__ import annotations

from matplotlib.figure import Figure

from .summary import xtrack_series
from .timeline import Timeline


def _series(events, key):
    pts = [(e["t"], e[key]) for e in events if isinstance(e.get(key), (int, float))]
    return [t for t, _ in pts], [v for _, v in pts]


def plot_session(tl: Timeline) -> Figure:
    """Wheels against setpoints, the trail on the map, cross-track error, battery."""
    fig = Figure(figsize=(12, 8), layout="constrained")
    (wheels, trail), (xtrack, battery) = fig.subplots(2, 2)
    tele = tl.kind("telemetry")
    for key, label, style in (("left", "left", "-"), ("set_left", "left setpoint", "--"),
                              ("right", "right", "-"), ("set_right", "right setpoint", "--")):
        t, v = _series(tele, key)
        if t:
            wheels.plot(t, v, style, label=label)
    wheels.set(title="Wheel speeds", xlabel="time (s)", ylabel="wheel speed (rad/s)")
    _trail_panel(trail, tl)
    series = xtrack_series(tl)
    xtrack.plot([t for t, _ in series], [d * 100 for _, d in series], ".-", label="cross-track")
    xtrack.set(title="Cross-track error", xlabel="time (s)", ylabel="distance from the path (cm)")
    t, v = _series(tele, "battery")
    battery.plot(t, v, label="pack voltage")
    battery.set(title="Battery", xlabel="time (s)", ylabel="voltage (V)")
    for ax in (wheels, xtrack, battery, trail):
        if ax.get_legend_handles_labels()[0]:
            ax.legend(loc="best", fontsize="small")
        ax.grid(True, alpha=0.3)
    return fig


def _shades(m: dict) -> list[list[float]]:
    """Walls dark, free cells white, costlier cells greyer by level (2..9 and up), as the
    window's ramp runs from light to dark."""
    costs = [row.split() for row in m["costs"]] if m.get("costs") else None
    out = []
    for y, row in enumerate(m["rows"]):
        line = []
        for x, c in enumerate(row):
            level = min(int(costs[y][x]), 9) if costs else 1
            line.append(1.0 if c == "#" else 0.1 + 0.5 * (level - 2) / 7 if level > 1 else 0.0)
        out.append(line)
    return out


def _trail_panel(ax, tl: Timeline) -> None:
    end = tl.at(tl.duration)
    m = end.map
    if m is not None:
        walls = _shades(m)
        size = m["cell_size"]
        ax.imshow(walls, cmap="Greys", vmin=0, vmax=1.4, interpolation="nearest",
                  extent=(0, m["width"] * size, m["height"] * size, 0))
    sent = tl.kind("sent")
    path = sent[-1]["metres"] if sent else end.plan["metres"] if end.plan else []
    for pts, style, label in ((path, "o-", "path"), (end.reported, "-", "reported pose"),
                              (end.true, "-", "true pose"), (end.disc, "-", "simulated disc"),
                              ([(e["x"], e["y"]) for e in tl.kind("explore")], "-", "explored")):
        if pts:
            ax.plot([p[0] for p in pts], [p[1] for p in pts], style, label=label,
                    markersize=3, linewidth=1.5)
    ax.set(title="Trail and path", xlabel="x (m)", ylabel="y (m)", aspect="equal")
    if m is None:
        ax.invert_yaxis()
