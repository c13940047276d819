"""Input in the window: pygame and pygame_gui events to actions (buttons, options, keys)."""

from __future__ import annotations

import pygame
import pygame_gui

from .replanning import non_negative
from .saving import FILE_PICKED

DRIVE_KEYS = {pygame.K_w: "forward", pygame.K_s: "backwards", pygame.K_a: "turnLeft",
              pygame.K_d: "turnRight"}


class InputMixin:
    """Event handling of :class:`pathbot.app.app.App`."""

    def handle(self, event: pygame.event.Event) -> None:
        if event.type == pygame.QUIT:
            self.request_close()
            return
        if event.type == pygame.VIDEORESIZE:
            self.resize(event.w, event.h)
        consumed = self.manager.process_events(event)
        if self.tools.handle(event):
            return
        if event.type == pygame_gui.UI_BUTTON_PRESSED:
            if not self.files.on_prompt_button(event.ui_element):
                self.on_button(event.ui_element)
        elif event.type == FILE_PICKED:
            self.files.on_file_picked(event.text)
        elif event.type == pygame_gui.UI_WINDOW_CLOSE:
            self.files.on_window_closed(event.ui_element)
        elif event.type in (pygame_gui.UI_CHECK_BOX_CHECKED, pygame_gui.UI_CHECK_BOX_UNCHECKED):
            self.on_option_changed(event.ui_element)
        elif event.type == pygame_gui.UI_DROP_DOWN_MENU_CHANGED:
            self.on_option_changed(event.ui_element)
        elif event.type == pygame_gui.UI_TEXT_ENTRY_FINISHED and event.ui_element in self.panel.numbers:
            self.on_option_changed(event.ui_element)
        elif event.type == pygame_gui.UI_TEXT_ENTRY_CHANGED and event.ui_element in (
                self.panel.numbers) and non_negative(event.text) is not None:
            self.on_option_changed(event.ui_element)  # as typed: no Enter needed
        elif event.type == pygame_gui.UI_HORIZONTAL_SLIDER_MOVED:
            self.on_slider(event.ui_element)
        elif event.type == pygame_gui.UI_SELECTION_LIST_NEW_SELECTION:
            self.on_robot_picked(self.finder.pick(event))
        if consumed:
            return
        animation_p = event.type == pygame.KEYDOWN and event.key == pygame.K_p and self.animation.playing
        if not animation_p and not self.typing() and self.localization.handle(
                event, self.view, self.doc.cell_size):
            return
        if event.type in (pygame.KEYDOWN, pygame.KEYUP):
            self.on_key(event)
        elif event.type in (pygame.MOUSEBUTTONDOWN, pygame.MOUSEBUTTONUP, pygame.MOUSEMOTION,
                            pygame.MOUSEWHEEL):
            self.on_mouse(event)

    def on_slider(self, slider) -> None:
        if slider is self.panel.speed:
            self.set_manual_speed(self.panel.show_value(slider))
        elif slider is self.panel.turn:
            self.set_turn_speed(self.panel.show_value(slider))

    def on_option_changed(self, element) -> None:
        p = self.panel
        if element is p.time_scale:
            self.set_status("time_scale", scale=f"{p.time_scale_value():g}")
            return
        if element in (p.show_path, p.show_explored):
            self._rebuild()
        elif self.result is not None:
            self.request_plan()  # re-plan so the change shows at once

    def on_button(self, b) -> None:
        p = self.panel
        actions = {
            p.find: self.request_plan, p.clear_path: self.clear_plan,
            p.animate: lambda: self.animation.toggle(self.result),
            p.sim_start: self.start_simulation, p.sim_pause: self.pause_simulation,
            p.sim_reset: self.reset_simulation, p.edit: self.toggle_edit,
            p.explore: lambda: self.explore.toggle(self.doc, self.options()),
            p.set_start: lambda: self.begin_placing("start"),
            p.set_goal: lambda: self.begin_placing("goal"),
            p.clear_walls: self.clear_walls, p.save: self.save, p.new_map: self.new_map,
            p.generate: self.generate_map,
            p.save_as: lambda: self.files.open_dialog("save as", self.doc.path),
            p.open: lambda: self.files.open_dialog("open", self.doc.path),
            p.connect: self.toggle_connect, p.send_path: self.send_path,
            p.find_robots: self.find_robots, self.session.record_button: self.toggle_record,
            self.session.gif_button: self.toggle_gif,
            self.status_line.legend_button: self.status_line.toggle_legend,
            p.robot_start: lambda: self.robot_call("path start", lambda c: c.path_start()),
            p.robot_stop: lambda: self.robot_call("stop", lambda c: c.stop()),
            p.halt: lambda: self.send_drive("noMovment"), p.estop: self.emergency_stop,
            p.fwd: lambda: self.send_drive("forward"), p.back: lambda: self.send_drive("backwards"),
            p.left: lambda: self.send_drive("turnLeft"), p.right: lambda: self.send_drive("turnRight"),
        }
        if b in actions:
            actions[b]()

    def typing(self) -> bool:
        focus = self.manager.get_focus_set() or set()
        return any(isinstance(e, pygame_gui.elements.UITextEntryLine) for e in focus)

    def on_key(self, event: pygame.event.Event) -> None:
        if event.type == pygame.KEYDOWN and event.mod & pygame.KMOD_CTRL:
            self.on_shortcut(event)
            return
        if self.typing():
            return
        if event.key in DRIVE_KEYS:
            cmd = DRIVE_KEYS[event.key]
            send = self.held.press(cmd) if event.type == pygame.KEYDOWN else self.held.release(cmd)
            if send:
                self.send_drive(send)
        elif event.type == pygame.KEYDOWN and self.animation.key(event.unicode or pygame.key.name(event.key)):
            return
        elif event.type == pygame.KEYDOWN and self.edit_mode and self.terrain.key(event.unicode):
            level = self.terrain.level
            self.set_status("brush_walls" if level is None else "brush_level", level=level or 0)
        elif event.type == pygame.KEYDOWN:
            if event.key == pygame.K_SPACE:
                self.request_plan()
            elif event.key == pygame.K_e:
                self.toggle_edit()
            elif event.key == pygame.K_ESCAPE:  # the emergency stop
                self.placing = None
                self.emergency_stop()
            elif event.key == pygame.K_l:
                self.status_line.toggle_legend()
            elif event.key == pygame.K_f:
                self.follow = False
                self.view.fit(self.doc.grid)
            elif event.key == pygame.K_c:
                self.follow = not self.follow
                self.set_status("follow_on" if self.follow else "follow_off")

    def on_shortcut(self, event: pygame.event.Event) -> None:
        """Ctrl+S save, Ctrl+Shift+S save as, Ctrl+O open, Ctrl+Z undo, Ctrl+Y or Ctrl+Shift+Z redo."""
        shift = event.mod & pygame.KMOD_SHIFT
        save_as = lambda: self.files.open_dialog("save as", self.doc.path)  # noqa: E731
        actions = {pygame.K_s: save_as if shift else self.save,
                   pygame.K_o: lambda: self.files.open_dialog("open", self.doc.path),
                   pygame.K_z: self.redo if shift else self.undo, pygame.K_y: self.redo}
        if event.key in actions:
            actions[event.key]()
