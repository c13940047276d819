"""Never losing work: Save As / Open through pygame_gui's file dialog, and the Save / Discard /
Cancel question when the window closes with unsaved edits. A component of the window: it owns
the dialog and the prompt while they are open; what a choice does is the window's callbacks."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pygame
import pygame_gui
from pygame_gui.elements import UIButton, UILabel, UIWindow
from pygame_gui.windows import UIFileDialog

from .lang import tr, ui

FILE_PICKED = pygame_gui.UI_FILE_DIALOG_PATH_PICKED


class FileDialogs:
    """The file dialog and the close prompt. ``save(path)`` saves (to the map's own file
    with None) and says whether it did; ``open_map(path)`` opens; ``close()`` ends the
    window; ``discard()`` drops the edits for good (no save on close)."""

    def __init__(self, manager, screen: Callable[[], pygame.Surface], say: Callable[..., None],
                 save: Callable[[Path | None], bool], open_map: Callable[[str], None],
                 close: Callable[[], None], discard: Callable[[], None]) -> None:
        self.manager, self.screen, self.say = manager, screen, say
        self.save, self.open_map, self.close, self.discard = save, open_map, close, discard
        self.file_dialog: UIFileDialog | None = None
        self.file_action: str | None = None       # "save as" or "open"
        self.prompt: UIWindow | None = None
        self.prompt_buttons: dict | None = None
        self.close_after_save = False  # the prompt's Save on an untitled map: close once saved
        self._untitled = False         # the prompt is about a map without a file

    @property
    def open(self) -> bool:
        """A dialog or the prompt is on screen."""
        return self.prompt is not None or self.file_dialog is not None

    def open_dialog(self, action: str, current: Path | None) -> None:
        """Save as or Open, starting at ``current`` (the map's file)."""
        if self.file_dialog is not None:
            self.file_dialog.kill()
        start = str(current) if current else str(Path.cwd() / "map.json")
        rect = pygame.Rect(0, 0, 520, 420)
        rect.center = self.screen().get_rect().center
        title = ui("dialog.save_as" if action == "save as" else "dialog.open")
        self.file_dialog = UIFileDialog(rect, self.manager, title, initial_file_path=start,
                                        allow_existing_files_only=action == "open",
                                        allow_picking_directories=False)
        self.file_action = action

    def on_file_picked(self, path: str) -> None:
        action, self.file_dialog, self.file_action = self.file_action, None, None
        if action == "save as":
            if self.save(Path(path)) and self.close_after_save:
                self.close()
            self.close_after_save = False
        elif action == "open":
            self.open_map(path)

    def ask_before_close(self, name: Path | None) -> None:
        """Save / Discard / Cancel for the map ``name`` (None: untitled)."""
        if self.prompt is not None:
            return
        rect = pygame.Rect(0, 0, 420, 150)
        rect.center = self.screen().get_rect().center
        self.prompt = UIWindow(rect, self.manager, ui("dialog.unsaved"), object_id="#unsaved")
        shown = name.name if name else tr("dialog.the_new_map")
        UILabel(pygame.Rect(10, 8, 380, 24), ui("dialog.save_changes"), self.manager,
                container=self.prompt, text_kwargs={"name": shown})
        self.prompt_buttons = {}
        for i, choice in enumerate(("Save", "Discard", "Cancel")):
            b = UIButton(pygame.Rect(10 + i * 130, 46, 120, 32), ui("dialog." + choice.lower()),
                         self.manager, container=self.prompt)
            self.prompt_buttons[b] = choice
        self._untitled = name is None

    def on_prompt_button(self, button) -> bool:
        """A button of the close prompt; True if it was one."""
        if not self.prompt_buttons or button not in self.prompt_buttons:
            return False
        choice = self.prompt_buttons[button]
        self.prompt.kill()
        self.prompt, self.prompt_buttons = None, None
        if choice == "Discard":
            self.discard()  # discarded means discarded, --autosave or not
            self.close()
        elif choice == "Save":
            if self._untitled:  # an untitled map: choose where, then close
                self.close_after_save = True
                self.open_dialog("save as", None)
            elif self.save(None):
                self.close()
            # a failed save has said why in the status line; the window and the edits stay
        else:
            self.say("close_cancelled")
        return True

    def on_key(self, event: pygame.event.Event) -> bool:
        """A key while a dialog or the prompt is open is theirs (True): Esc cancels, Enter
        takes the file dialog's path; none reaches the window's keys or the robot's drive."""
        if not self.open:
            return False
        if event.type != pygame.KEYDOWN:
            return True
        dialog = self.file_dialog
        if event.key == pygame.K_ESCAPE and dialog is not None:
            dialog.kill()
            self.on_window_closed(dialog)
        elif event.key == pygame.K_ESCAPE:
            self.prompt.kill()
            self.prompt, self.prompt_buttons = None, None
            self.say("close_cancelled")
        elif event.key in (pygame.K_RETURN, pygame.K_KP_ENTER) and dialog is not None:
            if dialog.ok_button.is_enabled:  # as its OK button: the path picked, the dialog closed
                press = {"ui_element": dialog.ok_button}
                dialog.process_event(pygame.event.Event(pygame_gui.UI_BUTTON_PRESSED, press))
        return True

    def on_window_closed(self, window) -> None:
        if window is self.prompt:
            self.prompt, self.prompt_buttons = None, None
        if window is self.file_dialog:
            self.file_dialog, self.file_action = None, None
            self.close_after_save = False
