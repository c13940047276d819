"""The robot panel's Find button: browse mDNS off the frame loop, list what answered in a
small window, and hand back the address the user picks."""

from __future__ import annotations

import threading

import pygame
import pygame_gui
from pygame_gui.elements import UISelectionList, UIWindow

from ..link.discovery import FoundRobot, browse
from .lang import ui

BROWSE_SECONDS = 2.0


class RobotFinder:
    """One search at a time; ``update()`` each frame returns a status message (a key and its
    values) when one ends."""

    def __init__(self, manager: pygame_gui.UIManager, browse_fn=browse) -> None:
        self.manager = manager
        self.browse_fn = browse_fn
        self.found: list[FoundRobot] | None = None
        self.error: str | None = None
        self.thread: threading.Thread | None = None
        self.window: UIWindow | None = None
        self.list: UISelectionList | None = None

    @property
    def searching(self) -> bool:
        return self.thread is not None and self.thread.is_alive()

    def start(self) -> tuple[str, dict]:
        if self.searching:
            return "still_searching", {}
        self.found, self.error = None, None
        self.thread = threading.Thread(target=self._run, name="pathbot-find", daemon=True)
        self.thread.start()
        return "searching", {"seconds": f"{BROWSE_SECONDS:g}"}

    def _run(self) -> None:
        try:
            self.found = self.browse_fn(BROWSE_SECONDS)
        except Exception as e:  # no network, no multicast: say so, never crash the window
            self.error = f"{type(e).__name__}: {e}"
            self.found = []

    def update(self) -> tuple[str, dict] | None:
        """A status line once a search has ended (and the pick window opened), else None."""
        if self.thread is None or self.searching:
            return None
        self.thread = None
        if self.error:
            return "search_failed", {"why": self.error}
        if not self.found:
            return "none_found", {}
        self._open_window()
        return "found", {"n": len(self.found)}

    def _open_window(self) -> None:
        if self.window is not None:
            self.window.kill()
        rect = pygame.Rect(0, 0, 460, 60 + 26 * min(8, len(self.found)))
        rect.center = (self.manager.window_resolution[0] // 2, self.manager.window_resolution[1] // 3)
        self.window = UIWindow(rect, self.manager, ui("dialog.robots_found"), object_id="#robots_found")
        inner = self.window.get_container().get_rect()
        self.list = UISelectionList(pygame.Rect(0, 0, inner.w, inner.h),
                                    [r.line() for r in self.found], self.manager,
                                    container=self.window)

    def pick(self, event) -> FoundRobot | None:
        """The robot chosen by a UI_SELECTION_LIST_NEW_SELECTION event of the list, if any."""
        if self.list is None or event.ui_element is not self.list:
            return None
        lines = [r.line() for r in self.found or []]
        chosen = next((r for r, line in zip(self.found or [], lines) if line == event.text), None)
        self.window.kill()
        self.window = self.list = None
        return chosen
