"""A session log drawn with matplotlib (the optional ``plot`` extra): four panels."""

from __future__ import annotations

from matplotlib.figure import Figure

from .summary import xtrack_series
from .timeline import Timeline

MAX_SIDE = 1000  # pixels a side of the map's image in the trail panel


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


def _shades(m: dict):
    """Walls dark, free cells white, costlier cells greyer by level (2..9 and up), as the
    window's ramp runs from light to dark; a map over MAX_SIDE cells a side is drawn with one
    pixel for a block of cells (its darkest), so a plot's memory and time stay bounded."""
    import numpy as np
    walls = np.frombuffer("".join(m["rows"]).encode("ascii", "replace"), dtype=np.uint8) == ord("#")
    shade = np.zeros(walls.size, dtype=np.float32)
    if m.get("costs"):
        levels = np.minimum(np.array(" ".join(m["costs"]).split(), dtype=np.int32), 9)
        if levels.size == walls.size:
            shade = np.where(levels > 1, 0.1 + 0.5 * (levels - 2) / 7, 0.0).astype(np.float32)
    shade[walls] = 1.0
    grid = shade.reshape(len(m["rows"]), len(m["rows"][0]))
    k = max(1, -(-max(grid.shape) // MAX_SIDE))  # cells per pixel, rounded up
    if k > 1:
        h, w = -(-grid.shape[0] // k) * k, -(-grid.shape[1] // k) * k
        padded = np.zeros((h, w), dtype=np.float32)
        padded[:grid.shape[0], :grid.shape[1]] = grid
        grid = padded.reshape(h // k, k, w // k, k).max(axis=(1, 3))
    return grid, k


def _trail_panel(ax, tl: Timeline) -> None:
    end = tl.at(tl.duration)
    m = end.map
    if m is not None:
        walls, k = _shades(m)
        size = m["cell_size"] * k  # metres a pixel
        ax.imshow(walls, cmap="Greys", vmin=0, vmax=1.4, interpolation="nearest",
                  extent=(0, walls.shape[1] * size, walls.shape[0] * size, 0))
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
