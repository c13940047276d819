"""The view that follows the robot (C) or shows the whole map (F)."""

from __future__ import annotations

from collections.abc import Callable


class Follow:
    """Follow mode, a component of the window: while on, the view keeps the robot in its
    centre (its reported pose when connected, else the explorer or the disc). Built with the
    view, the document, the robot panel, Explore mode and the disc it reads, and the status line."""

    def __init__(self, view, document, robot_panel, explore, robot, say: Callable[..., None]) -> None:
        self.view, self.document, self.robot_panel = view, document, robot_panel
        self.explore, self.robot, self.say = explore, robot, say
        self.on = False

    def fit(self) -> None:
        """F: the whole map in view (and the view no longer follows the robot)."""
        self.on = False
        self.view.fit(self.document.doc.grid)

    def toggle(self) -> None:
        """C: follow the robot, or no longer."""
        self.on = not self.on
        self.say("follow_on" if self.on else "follow_off")

    def where(self) -> tuple[float, float] | None:
        """The robot to follow, in cells: reported, exploring or the disc; None if none."""
        t, size, e = self.robot_panel.telemetry, self.document.doc.cell_size, self.explore.explorer
        if t and self.robot_panel.pose_reported():
            return t["x"] / size, t["y"] / size
        if e is not None:
            return e.pos[0] + 0.5, e.pos[1] + 0.5
        if self.robot.waypoints:
            return self.robot.x, self.robot.y
        return None

    def update(self) -> None:
        """Each frame: centre the view on the robot while on."""
        at = self.where() if self.on else None
        if at is None:
            return
        v = self.view
        ox, oy = v.area.centerx - at[0] * v.scale, v.area.centery - at[1] * v.scale
        if abs(ox - v.ox) > 0.5 or abs(oy - v.oy) > 0.5:
            v.pan(ox - v.ox, oy - v.oy)
