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


class SavingMixin:
    """Files and the close prompt of :class:`pathbot.app.app.App`."""

    file_dialog: UIFileDialog | None = None
    file_action: str | None = None       # "save as" or "open"
    prompt: UIWindow | None = None
    prompt_buttons: dict | None = None
    _title = ""

    def update_title(self) -> None:
        d = self.doc
        name = d.path.name if d.path else "new map"
        title = f"pathbot — {name}{' *' if self.unsaved() else ''}"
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
        title = "Save map as" if action == "save as" else "Open map"
        self.file_dialog = UIFileDialog(rect, self.manager, title, initial_file_path=start,
                                        allow_existing_files_only=action == "open",
                                        allow_picking_directories=False)
        self.file_action = action

    def on_file_picked(self, path: str) -> None:
        action, self.file_dialog, self.file_action = self.file_action, None, None
        if action == "save as":
            self.save(Path(path))
        elif action == "open":
            self.open_map(path)

    def open_map(self, path: str) -> None:
        if self.unsaved():
            self.set_status("save or undo your changes first (Ctrl+S), then open", error=True)
            return
        try:
            doc = load_any(path)
        except MapError as e:
            self.set_status(f"could not open: {e}", error=True)
            return
        self.doc = doc
        self.history.undos.clear()
        self.history.redos.clear()
        self.dirty_map = False
        self._apply_doc()
        self.find_path()
        self.set_status(f"opened {path}")

    # -- closing ------------------------------------------------------------------------------
    def request_close(self) -> None:
        """The window's close button: ask first if there are unsaved edits."""
        if not self.unsaved() or not self.ask_on_close:
            self.running = False
            return
        if self.prompt is not None:
            return
        rect = pygame.Rect(0, 0, 420, 150)
        rect.center = self.screen.get_rect().center
        self.prompt = UIWindow(rect, self.manager, "Unsaved changes", object_id="#unsaved")
        name = self.doc.path.name if self.doc.path else "the new map"
        UILabel(pygame.Rect(10, 8, 380, 24), f"Save the changes to {name}?", self.manager,
                container=self.prompt)
        self.prompt_buttons = {}
        for i, label in enumerate(("Save", "Discard", "Cancel")):
            b = UIButton(pygame.Rect(10 + i * 130, 46, 120, 32), label, self.manager, container=self.prompt)
            self.prompt_buttons[b] = label

    def on_prompt_button(self, button) -> bool:
        """A button of the close prompt; True if it was one."""
        if not self.prompt_buttons or button not in self.prompt_buttons:
            return False
        choice = self.prompt_buttons[button]
        self.prompt.kill()
        self.prompt, self.prompt_buttons = None, None
        if choice == "Discard":
            self.running = False
        elif choice == "Save":
            if self.doc.path is None:
                self.set_status("this map has no file yet: use Save as", error=True)
            elif self.save():
                self.running = False
            # a failed save has said why in the status line; the window and the edits stay
        else:
            self.set_status("close cancelled")
        return True

    def on_window_closed(self, window) -> None:
        if window is self.prompt:
            self.prompt, self.prompt_buttons = None, None
        if window is self.file_dialog:
            self.file_dialog, self.file_action = None, None


FILE_PICKED = pygame_gui.UI_FILE_DIALOG_PATH_PICKED
