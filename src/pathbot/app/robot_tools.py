"""The robot's tools in the window: the Tuning window, the live plots and robot-sim's Faults
menu. The App creates one, passes it events and link events, and calls update each frame."""

from __future__ import annotations

from collections.abc import Callable

import pygame
import pygame_gui

from ..link import LinkWorker
from .live_plots import LivePlots
from .panel import FAULTS, Panel, selected
from .tuning import TuningWindow

WHEEL_TESTS = ("tuning.step", "tuning.self_test")
CALIBRATION_JOBS = ("tuning.calibrate", "tuning.square", "tuning.corrected")  # calibration_guide's


class RobotTools:
    def __init__(self, manager: pygame_gui.UIManager, link: LinkWorker, panel: Panel,
                 say: Callable[..., None], resync_world: Callable[[], None] = lambda: None) -> None:
        self.m, self.link, self.panel, self.say = manager, link, panel, say
        self.resync_world = resync_world
        self.tuning: TuningWindow | None = None
        self.plots: LivePlots | None = None

    def open_tuning(self) -> None:
        if not self.link.connected:
            self.say("not_connected", error=True)
            return
        if self.tuning is None or not self.tuning.alive:
            self.tuning = TuningWindow(self.m, self.link, self.say, self.resync_world)

    def toggle_plots(self) -> None:
        if self.plots is not None and self.plots.alive:
            self.plots.close()
            self.plots = None
        else:
            self.plots = LivePlots(self.m, self.link)

    def inject(self, fault: str) -> None:
        """robot-sim's simFault FAULT; "clear" also clears the robot's latched fault
        (clearFault, which a real robot answers too), so that it may drive again."""
        if not fault:
            return
        if not self.link.connected:
            self.say("not_connected", error=True)
            return
        if fault == "clear":
            self.link.call("clearFault", clear_fault)
            return
        self.link.call("simFault", lambda c: c._ok("simFault " + fault) or fault)

    def handle(self, event: pygame.event.Event) -> bool:
        """True when the event was one of ours."""
        if event.type == pygame_gui.UI_BUTTON_PRESSED and event.ui_element is self.panel.tuning_open:
            self.open_tuning()
            return True
        if event.type == pygame_gui.UI_BUTTON_PRESSED and event.ui_element is self.panel.plots_open:
            self.toggle_plots()
            return True
        if event.type == pygame_gui.UI_DROP_DOWN_MENU_CHANGED and event.ui_element is self.panel.faults:
            fault = FAULTS.get(selected(self.panel.faults), "")
            if fault:
                self.inject(fault)
                self.panel.reset_faults()
            return True
        return self.tuning is not None and self.tuning.alive and self.tuning.handle(event)

    def on_link_event(self, ev) -> bool:
        if ev.kind == "sample":
            if self.plots is not None and self.plots.alive:
                self.plots.add(ev.data)
            return True
        name = ev.data.get("name", "") if ev.kind == "done" else ev.data.get("job", "")
        if ev.kind == "done" and name == "simFault":
            self.say("fault_injected", fault=ev.data["result"])
            return True
        if ev.kind == "done" and name == "clearFault":
            self.say("fault_cleared" if ev.data["result"] else "no_fault")
            return True
        if ev.kind == "done" and self.tuning is not None and self.tuning.alive:
            return self.tuning.on_done(name, ev.data["result"])
        if ev.kind == "error" and name in WHEEL_TESTS + CALIBRATION_JOBS:
            if name in CALIBRATION_JOBS and self.tuning is not None and self.tuning.alive:
                self.tuning.calibration.failed()
            self.say("test_failed", error=True, why=ev.data["message"])
            return True
        return False

    def update(self) -> None:
        if self.plots is not None:
            if self.plots.alive:
                self.plots.update()
            else:  # closed with its title bar's X
                self.plots.close()
                self.plots = None


def clear_fault(c) -> bool:
    """The link job of "clear faults": robot-sim's injected faults go (a real robot has none
    to clear), then the robot's latched fault; True if there was one."""
    from ..link import RobotError
    try:
        c._ok("simFault clear")
    except RobotError:
        pass  # not robot-sim
    try:
        c._ok("clearFault")
    except RobotError as e:
        if "no fault" not in e.reason:
            raise
        return False
    return True
