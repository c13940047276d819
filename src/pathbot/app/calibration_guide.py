"""Calibrate (UMBmark) in the Tuning window. On robot-sim it runs by itself: robot-sim's
walls are cleared for the squares and its true pose is where the robot stopped. On a real
robot it is guided: the robot drives a square, the user enters where its centre stopped
(forward along the first leg and to the right, in cm), then the other square, and the
corrected wheel radii and track width are set (docs/CALIBRATION.md)."""

from __future__ import annotations

from collections.abc import Callable

import pygame
import pygame_gui
from pygame_gui.elements import UIButton, UILabel, UITextEntryLine

from ..link import LinkWorker
from ..link import calibration as K
from ..link import tuning as T
from .lang import tr, ui

FLOOR, FLOOR_CELL = (40, 40), 0.25  # robot-sim's open floor while calibrating: 10 m square
SIDE = 1.0                          # metres: the square's side


class CalibrationGuide:
    """Its button, its result line and, on a real robot, the entry for a measured stop."""

    def __init__(self, manager: pygame_gui.UIManager, container, x: int, y: int, w: int,
                 link: LinkWorker, say: Callable[..., None], resync_world: Callable[[], None],
                 refill: Callable[[list[T.Param]], None]) -> None:
        self.link, self.say, self.resync_world, self.refill = link, say, resync_world, refill
        self.button = UIButton(pygame.Rect(x, y, 200, 28), ui("tuning.calibrate"), manager,
                               container=container)
        self.label = UILabel(pygame.Rect(x + 204, y, w - 204, 28), "", manager, container=container)
        # the measured stop (a real robot): forward cm, right cm, OK; shown while asked
        self.forward = UITextEntryLine(pygame.Rect(x + 204, y, 90, 28), manager, container=container,
                                       placeholder_text=tr("tuning.cm_forward"))
        self.right = UITextEntryLine(pygame.Rect(x + 298, y, 90, 28), manager, container=container,
                                     placeholder_text=tr("tuning.cm_right"))
        self.ok = UIButton(pygame.Rect(x + 392, y, w - 392, 28), ui("tuning.measured"), manager,
                           container=container)
        self.asking: str | None = None     # "cw" or "ccw" while the user measures
        self.errors: dict[str, tuple[float, float]] = {}
        self.geometry: K.Geometry | None = None
        self._ask(None)

    # -- robot-sim: all of it in one job ----------------------------------------------------------
    def start(self) -> None:
        self.errors = {}
        self.label.set_text(tr("tuning.calibrating"))

        def job(c):
            if not K.is_robot_sim(c):
                return "real", K.geometry(c)
            home = c.pose()
            c.load_world([[False] * FLOOR[0]] * FLOOR[1], FLOOR_CELL, 0.07)  # open floor
            c.set_pose(FLOOR[0] * FLOOR_CELL / 2, FLOOR[1] * FLOOR_CELL / 2, 0.0)
            try:
                rounds = K.run_umbmark(c, SIDE)
                after = K.square_error(c, SIDE)
            finally:
                c.stop()
                c.set_pose(*home)
                self.resync_world()  # the window sends the map's walls again
            return "sim", (rounds, after, T.params(c))
        self.link.call("tuning.calibrate", job)

    # -- a real robot: one square, then the user's measurement -----------------------------------
    def _square(self, direction: str) -> None:
        self.label.set_text(tr("tuning.driving_square", direction=tr("tuning." + direction)))

        def job(c):
            K.drive_square(c, SIDE, direction == "cw", lambda *_: (0.0, 0.0))
            return direction
        self.link.call("tuning.square", job)

    def _ask(self, direction: str | None) -> None:
        self.asking = direction
        for e in (self.forward, self.right, self.ok):
            e.show() if direction else e.hide()
        if direction:
            self.label.set_text("")
            self.forward.set_text("")
            self.right.set_text("")
            self.say("calibrate_measure", direction=tr("tuning." + direction))
        else:
            self.label.show()

    def _measured(self) -> None:
        try:
            fwd, right = float(self.forward.get_text()), float(self.right.get_text())
        except ValueError:
            self.say("robot_error", error=True, message=tr("tuning.measure_numbers"))
            return
        self.errors[self.asking] = (fwd / 100.0, right / 100.0)
        done = self.asking
        self._ask(None)
        if done == "cw":
            self._square("ccw")
            return
        corr = K.umbmark(self.errors["cw"], self.errors["ccw"], SIDE, self.geometry)

        def job(c):
            K.set_geometry(c, corr.after)
            return corr, T.params(c)
        self.link.call("tuning.corrected", job)

    # -- events ------------------------------------------------------------------------------------
    def handle(self, event: pygame.event.Event) -> bool:
        if event.type != pygame_gui.UI_BUTTON_PRESSED:
            return False
        if event.ui_element is self.button:
            self.start()
        elif event.ui_element is self.ok and self.asking:
            self._measured()
        else:
            return False
        return True

    def on_done(self, name: str, result) -> bool:
        if name == "tuning.calibrate" and result[0] == "real":
            self.geometry = result[1]
            self._square("cw")
        elif name == "tuning.calibrate":
            rounds, after, params = result[1]
            self.refill(params)
            g = rounds[-1].correction.after
            self.say("calibrated", text=self._show(rounds[0].error, after, g))
        elif name == "tuning.square":
            self._ask(result)
        elif name == "tuning.corrected":
            corr, params = result
            self.refill(params)
            before = K.return_error(self.errors["cw"], self.errors["ccw"])
            self.say("calibrated", text=self._show(before, None, corr.after))
        else:
            return False
        return True

    def _show(self, before: float, after: float | None, g: K.Geometry) -> str:
        text = tr("tuning.calibrated" if after is not None else "tuning.calibrated_real",
                  before=f"{before * 100:.1f}", after=f"{(after or 0) * 100:.2f}",
                  left=f"{g.left_radius * 1000:.2f}", right=f"{g.right_radius * 1000:.2f}",
                  track=f"{g.track * 1000:.1f}")
        self.label.set_text(text)
        return text

    def failed(self) -> None:
        self._ask(None)
        self.label.set_text("")
