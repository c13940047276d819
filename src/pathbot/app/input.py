"""Input in the window: pygame and pygame_gui events to the components' handlers, through
two tables (a widget to its handler, a key to its handler)."""

from __future__ import annotations

from collections.abc import Callable

import pygame
import pygame_gui

from .replanning import non_negative
from .saving import FILE_PICKED

DRIVE_KEYS = {pygame.K_w: "forward", pygame.K_s: "backwards", pygame.K_a: "turnLeft",
              pygame.K_d: "turnRight"}
OPTION_EVENTS = (pygame_gui.UI_CHECK_BOX_CHECKED, pygame_gui.UI_CHECK_BOX_UNCHECKED,
                 pygame_gui.UI_DROP_DOWN_MENU_CHANGED)


class Input:
    """The window's event handling. It holds no state of its own: each event goes to the
    component whose widget or key it is (``w`` is the window, which holds the components)."""

    def __init__(self, w) -> None:
        self.w = w

    def buttons(self) -> dict[object, Callable[[], None]]:
        """Every button of the window and its handler (read at each press: the panel's
        widgets are new after Open)."""
        w = self.w
        p, plans, ed, rp, drive = w.panel, w.plans, w.editor, w.robot_panel, w.drive
        return {
            p.find: plans.request_plan, p.clear_path: plans.clear_plan,
            p.animate: lambda: w.animation.toggle(plans.result),
            p.sim_start: drive.start, p.sim_pause: drive.pause, p.sim_reset: drive.reset,
            p.edit: ed.toggle_edit,
            p.explore: lambda: w.explore.toggle(w.document.doc, plans.options()),
            p.set_start: lambda: ed.begin_placing("start"), p.set_goal: lambda: ed.begin_placing("goal"),
            p.clear_walls: ed.clear_walls, p.save: w.save, p.new_map: ed.new_map,
            p.generate: ed.generate_map, p.save_as: lambda: self.file_dialog("save as"),
            p.open: lambda: self.file_dialog("open"),
            p.connect: rp.toggle_connect, p.send_path: rp.send_path, p.find_robots: rp.find_robots,
            w.session.record_button: lambda: w.session.toggle_record(w.link, w.document.doc),
            w.session.gif_button: w.session.toggle_gif,
            w.status_line.legend_button: w.status_line.toggle_legend,
            p.robot_start: lambda: rp.robot_call("path start", lambda c: c.path_start()),
            p.robot_stop: lambda: rp.robot_call("stop", lambda c: c.stop()),
            p.halt: lambda: rp.send_drive("noMovment"), p.estop: rp.emergency_stop,
            p.fwd: lambda: rp.send_drive("forward"), p.back: lambda: rp.send_drive("backwards"),
            p.left: lambda: rp.send_drive("turnLeft"), p.right: lambda: rp.send_drive("turnRight"),
        }

    def keys(self) -> dict[int, Callable[[], None]]:
        """The single keys (outside a text field, after the drive keys, the animation's and
        the terrain brush's)."""
        w, rp = self.w, self.w.robot_panel
        return {pygame.K_SPACE: w.plans.request_plan, pygame.K_e: w.editor.toggle_edit,
                pygame.K_ESCAPE: self.escape, pygame.K_l: w.status_line.toggle_legend,
                pygame.K_f: w.follow.fit, pygame.K_c: w.follow.toggle,
                pygame.K_k: rp.toggle_connect, pygame.K_t: rp.send_path,  # the robot panel's buttons
                pygame.K_r: lambda: rp.robot_call("path start", lambda c: c.path_start()),
                pygame.K_m: self.disc}

    def disc(self) -> None:
        """M: the simulated disc starts, or pauses and resumes (Start drive, Pause)."""
        robot, drive = self.w.robot, self.w.drive
        started = robot.running or (len(robot.trail) > 1 and not robot.arrived)
        drive.pause() if started else drive.start()

    def fields(self) -> list:
        """The panel's text fields in their Tab order, top to bottom."""
        p = self.w.panel
        return [p.gain, p.d1, p.d2, p.tolerance, p.max_expansions, p.time_limit, p.new_w, p.new_h,
                p.host, p.port, p.key]

    def tab(self, back: bool) -> None:
        """Tab: focus the next text field (Shift+Tab the one before) that takes input."""
        fields = [f for f in self.fields() if f.is_enabled]
        focus = self.w.manager.get_focus_set() or set()
        at = next((i for i, f in enumerate(fields) if f in focus), -1)
        nxt = fields[(at + (-1 if back else 1)) % len(fields)] if at >= 0 else fields[-1 if back else 0]
        for f in fields:
            f.unfocus()
        self.w.manager.set_focus_set(nxt)
        nxt.focus()

    def shortcuts(self, shift: bool) -> dict[int, Callable[[], None]]:
        """Ctrl+S save, Ctrl+Shift+S save as, Ctrl+O open, Ctrl+Z undo, Ctrl+Y or Ctrl+Shift+Z redo."""
        w = self.w
        return {pygame.K_s: (lambda: self.file_dialog("save as")) if shift else w.save,
                pygame.K_o: lambda: self.file_dialog("open"),
                pygame.K_z: w.editor.redo if shift else w.editor.undo, pygame.K_y: w.editor.redo}

    def file_dialog(self, action: str) -> None:
        self.w.files.open_dialog(action, self.w.document.doc.path)

    def escape(self) -> None:
        """Esc: the emergency stop (and no marker is being placed)."""
        self.w.editor.placing = None
        self.w.robot_panel.emergency_stop()

    def typing(self) -> bool:
        focus = self.w.manager.get_focus_set() or set()
        return any(isinstance(e, pygame_gui.elements.UITextEntryLine) for e in focus)

    def handle(self, event: pygame.event.Event) -> None:
        w = self.w
        if event.type == pygame.QUIT:
            w.request_close()
            return
        if event.type == pygame.VIDEORESIZE:
            w.resize(event.w, event.h)
        consumed = w.manager.process_events(event)
        if w.tools.handle(event):
            return
        self.on_widget(event)
        if event.type in (pygame.KEYDOWN, pygame.KEYUP) and w.files.on_key(event):
            return  # a dialog's keys are the dialog's
        if event.type == pygame.KEYDOWN and event.key == pygame.K_TAB:
            self.tab(bool(event.mod & pygame.KMOD_SHIFT))
            return
        if consumed:
            return
        animation_p = event.type == pygame.KEYDOWN and event.key == pygame.K_p and w.animation.playing
        if not animation_p and not self.typing() and w.localization.handle(
                event, w.view, w.document.doc.cell_size):
            return
        if event.type in (pygame.KEYDOWN, pygame.KEYUP):
            self.on_key(event)
        elif event.type in (pygame.MOUSEBUTTONDOWN, pygame.MOUSEBUTTONUP, pygame.MOUSEMOTION,
                            pygame.MOUSEWHEEL):
            w.editor.on_mouse(event)

    def on_widget(self, event: pygame.event.Event) -> None:
        """A pygame_gui event: a button, a picked file, an option, a slider, a found robot."""
        w, t = self.w, event.type
        numbers = w.panel.numbers
        if t == pygame_gui.UI_BUTTON_PRESSED:
            if not w.files.on_prompt_button(event.ui_element):
                self.buttons().get(event.ui_element, lambda: None)()
        elif t == FILE_PICKED:
            w.files.on_file_picked(event.text)
        elif t == pygame_gui.UI_WINDOW_CLOSE:
            w.files.on_window_closed(event.ui_element)
        elif t in OPTION_EVENTS or (t == pygame_gui.UI_TEXT_ENTRY_FINISHED and event.ui_element in numbers):
            w.plans.on_option_changed(event.ui_element)
        elif t == pygame_gui.UI_TEXT_ENTRY_CHANGED and event.ui_element in numbers and (
                non_negative(event.text) is not None):
            w.plans.on_option_changed(event.ui_element)  # as typed: no Enter needed
        elif t == pygame_gui.UI_HORIZONTAL_SLIDER_MOVED:
            w.robot_panel.on_slider(event.ui_element)
        elif t == pygame_gui.UI_SELECTION_LIST_NEW_SELECTION:
            w.robot_panel.on_robot_picked(w.finder.pick(event))

    def on_key(self, event: pygame.event.Event) -> None:
        w = self.w
        if event.type == pygame.KEYDOWN and event.mod & pygame.KMOD_CTRL:
            self.shortcuts(bool(event.mod & pygame.KMOD_SHIFT)).get(event.key, lambda: None)()
            return
        if self.typing():
            return
        if event.key in DRIVE_KEYS:
            cmd, held = DRIVE_KEYS[event.key], w.robot_panel.held
            send = held.press(cmd) if event.type == pygame.KEYDOWN else held.release(cmd)
            if send:
                w.robot_panel.send_drive(send)
        elif event.type != pygame.KEYDOWN:
            return
        elif w.animation.key(event.unicode or pygame.key.name(event.key)):
            return
        elif not w.editor.on_key(event.unicode):
            self.keys().get(event.key, lambda: None)()
