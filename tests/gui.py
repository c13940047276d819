"""Drive the real app headless with real pygame events (no method calls on the widgets)."""

from __future__ import annotations

import os
import time

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
os.environ.setdefault("SDL_AUDIODRIVER", "dummy")

import pygame  # noqa: E402
from pygame_gui.core.utility import translate  # noqa: E402


def shown(element) -> str:
    """The text a pygame_gui element shows: its key translated, with its values filled in."""
    return translate(element.text, **(getattr(element, "text_kwargs", None) or {}))


class Driver:
    """Posts mouse and keyboard events to the app and runs its frames."""

    def __init__(self, app) -> None:
        self.app = app

    def frames(self, n: int = 1, dt: float = 1 / 60) -> None:
        for _ in range(n):
            self.app.frame(dt)
        self.settle()

    def settle(self, seconds: float = 120) -> None:
        """Wait for a plan the window asked its worker for (it plans off the frame loop), as a
        user waits for the path to appear: frames that advance no simulated time."""
        plans = getattr(self.app, "plans", None)
        planner = plans.worker if plans is not None else None
        end = time.monotonic() + seconds
        while planner is not None and planner.pending and time.monotonic() < end:
            time.sleep(0.002)
            self.app.frame(0.0)

    def move(self, pos, buttons=(0, 0, 0), rel=(0, 0)) -> None:
        pygame.mouse.set_pos(pos)
        pygame.event.post(pygame.event.Event(pygame.MOUSEMOTION, pos=pos, rel=rel, buttons=buttons))
        self.frames()

    def press(self, pos, button: int = 1) -> None:
        self.move(pos)
        pygame.event.post(pygame.event.Event(pygame.MOUSEBUTTONDOWN, pos=pos, button=button))
        self.frames()

    def release(self, pos, button: int = 1) -> None:
        pygame.event.post(pygame.event.Event(pygame.MOUSEBUTTONUP, pos=pos, button=button))
        self.frames(2)  # pygame_gui posts its own events; they arrive a frame later

    def click_at(self, pos, button: int = 1) -> None:
        self.press(pos, button)
        self.release(pos, button)

    def click(self, element) -> None:
        """Click a pygame_gui element (a dropdown's closed button, a checkbox, a button)."""
        self.click_at(element.rect.center)

    def choose(self, dropdown, option: str) -> None:
        self.click(dropdown.current_state.selected_option_button)
        items = dropdown.current_state.options_selection_list.item_list
        target = next(i for i in items if option in (i["text"], translate(i["text"])))
        self.click(target["button_element"])
        self.frames(3)  # the list closes and reports its selection over the next frames

    def drag(self, a, b, button: int = 1, steps: int = 8) -> None:
        self.press(a, button)
        held = tuple(1 if i + 1 == button else 0 for i in range(3))
        prev = a
        for k in range(1, steps + 1):
            p = (a[0] + (b[0] - a[0]) * k // steps, a[1] + (b[1] - a[1]) * k // steps)
            self.move(p, buttons=held, rel=(p[0] - prev[0], p[1] - prev[1]))
            prev = p
        self.release(b, button)

    def type_into(self, entry, text: str, enter: bool = True) -> None:
        self.click(entry)
        for _ in range(len(entry.get_text()) + 2):
            self.key(pygame.K_BACKSPACE)
        self.key(pygame.K_END)
        for _ in range(len(entry.get_text()) + 2):
            self.key(pygame.K_BACKSPACE)
        for ch in text:
            pygame.event.post(pygame.event.Event(pygame.TEXTINPUT, text=ch))
            self.frames()
        if enter:
            self.key(pygame.K_RETURN)

    def key(self, key: int, up: bool = True, mod: int = 0, char: str = "") -> None:
        pygame.event.post(pygame.event.Event(pygame.KEYDOWN, key=key, mod=mod, unicode=char,
                                             scancode=0))
        self.frames()
        if up:
            self.key_up(key)

    def quit(self) -> None:
        """The window's close button."""
        pygame.event.post(pygame.event.Event(pygame.QUIT))
        self.frames(2)

    def key_up(self, key: int) -> None:
        pygame.event.post(pygame.event.Event(pygame.KEYUP, key=key, mod=0, unicode="", scancode=0))
        self.frames()

    def cell_pos(self, x: int, y: int):
        sx, sy = self.app.view.to_screen(x + 0.5, y + 0.5)
        return int(sx), int(sy)
