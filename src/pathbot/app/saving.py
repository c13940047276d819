"""Never losing work: the title's unsaved mark, Save / Save As / Open through pygame_gui's
file dialog, and the Save / Discard / Cancel question when the window closes."""

from __future__ import annotations

from pathlib import Path

import pygame
import pygame_gui
from pygame_gui.elements import UIButton, UILabel, UIWindow
from pygame_gui.windows import UIFileDialog

from ..maps.errors import MapError
from ..maps.loader import load_any
from .lang import tr, ui


class SavingMixin:
    """Files and the close prompt of :class:`pathbot.app.app.App`."""

    file_dialog: UIFileDialog | None = None
    file_action: str | None = None       # "save as" or "open"
    prompt: UIWindow | None = None
    prompt_buttons: dict | None = None
    _title = ""
    close_after_save = False  # the close prompt's Save on an untitled map: close once saved

    def update_title(self) -> None:
        d = self.doc
        name = d.path.name if d.path else tr("title.new_map")
        title = tr("title.window", name=name, mark=" *" if self.unsaved() else "")
        if title != self._title:
            self._title = title
            pygame.display.set_caption(title)

    def unsaved(self) -> bool:
        return self.dirty_map

    # -- dialogs ------------------------------------------------------------------------------
    def open_file_dialog(self, action: str) -> None:
        if self.file_dialog is not None:
            self.file_dialog.kill()
        start = str(self.doc.path) if self.doc.path else str(Path.cwd() / "map.json")
        rect = pygame.Rect(0, 0, 520, 420)
        rect.center = self.screen.get_rect().center
        title = ui("dialog.save_as" if action == "save as" else "dialog.open")
        self.file_dialog = UIFileDialog(rect, self.manager, title, initial_file_path=start,
                                        allow_existing_files_only=action == "open",
                                        allow_picking_directories=False)
        self.file_action = action

    def on_file_picked(self, path: str) -> None:
        action, self.file_dialog, self.file_action = self.file_action, None, None
        if action == "save as":
            if self.save(Path(path)) and self.close_after_save:
                self.running = False
            self.close_after_save = False
        elif action == "open":
            self.open_map(path)

    def open_map(self, path: str) -> None:
        if self.unsaved():
            self.set_status("open_unsaved", error=True)
            return
        try:
            doc = load_any(path)
        except MapError as e:
            self.set_status("open_failed", error=True, why=e)
            return
        self.doc = doc
        self.history.clear()
        self.dirty_map = False
        self.load_error = None
        self._apply_doc()
        self.reset_for_new_map(doc.options)
        self.find_path()  # the new map's plan, at once
        self.set_status("opened", path=path)

    # -- closing ------------------------------------------------------------------------------
    def request_close(self) -> None:
        """The window's close button: ask first if there are unsaved edits (with --autosave
        they are saved on close without asking)."""
        if not self.unsaved() or not self.ask_on_close or self.save_on_close:
            self.running = False
            return
        if self.prompt is not None:
            return
        rect = pygame.Rect(0, 0, 420, 150)
        rect.center = self.screen.get_rect().center
        self.prompt = UIWindow(rect, self.manager, ui("dialog.unsaved"), object_id="#unsaved")
        name = self.doc.path.name if self.doc.path else tr("dialog.the_new_map")
        UILabel(pygame.Rect(10, 8, 380, 24), ui("dialog.save_changes"), self.manager,
                container=self.prompt, text_kwargs={"name": name})
        self.prompt_buttons = {}
        for i, choice in enumerate(("Save", "Discard", "Cancel")):
            b = UIButton(pygame.Rect(10 + i * 130, 46, 120, 32), ui("dialog." + choice.lower()),
                         self.manager, container=self.prompt)
            self.prompt_buttons[b] = choice

    def on_prompt_button(self, button) -> bool:
        """A button of the close prompt; True if it was one."""
        if not self.prompt_buttons or button not in self.prompt_buttons:
            return False
        choice = self.prompt_buttons[button]
        self.prompt.kill()
        self.prompt, self.prompt_buttons = None, None
        if choice == "Discard":
            self.save_on_close = False  # discarded means discarded, --autosave or not
            self.running = False
        elif choice == "Save":
            if self.doc.path is None:  # an untitled map: choose where, then close
                self.close_after_save = True
                self.open_file_dialog("save as")
            elif self.save():
                self.running = False
            # a failed save has said why in the status line; the window and the edits stay
        else:
            self.set_status("close_cancelled")
        return True

    def on_window_closed(self, window) -> None:
        if window is self.prompt:
            self.prompt, self.prompt_buttons = None, None
        if window is self.file_dialog:
            self.file_dialog, self.file_action = None, None
            self.close_after_save = False


FILE_PICKED = pygame_gui.UI_FILE_DIALOG_PATH_PICKED
