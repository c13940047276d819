"""The status line: the message, the cell under the cursor, and its Legend, Record and GIF
buttons at the right end. A component of the window: it owns the message shown (a
``status.*`` key, translated when drawn), the keys shown so far and the Legend's state."""

from __future__ import annotations

from collections import deque
from collections.abc import Callable

import pygame
from pygame_gui.elements import UIButton

from .lang import tr, ui
from .panel import PANEL_W
from .recording import SESSION_BUTTONS_W

STATUS_H = 26
LEGEND_W = 84  # the Legend button in the status line


def status_rect(size: tuple[int, int]) -> pygame.Rect:
    """The status line of a window of ``size``: under the map, left of the panel."""
    return pygame.Rect(0, size[1] - STATUS_H, size[0] - PANEL_W, STATUS_H)


class StatusLine:
    """The message and the Legend button; ``on_message(text, error)`` hears each new one."""

    def __init__(self, on_message: Callable[[str, bool], None]) -> None:
        self.on_message = on_message
        self.key: tuple[str, dict] = ("", {})  # a status.* key and its values
        self.error = False
        self.log: deque[str] = deque(maxlen=64)  # the keys shown, newest last
        self.show_legend = False  # the Legend button (or L) opens it over the map's corner
        self.legend_button: UIButton | None = None

    def build(self, manager, size: tuple[int, int]) -> None:
        self.legend_button = UIButton(self.legend_rect(size), ui("panel.legend"), manager)

    def place(self, size: tuple[int, int]) -> None:
        """After a resize: the Legend button moves with the line."""
        self.legend_button.set_relative_position(self.legend_rect(size).topleft)

    @staticmethod
    def legend_rect(size: tuple[int, int]) -> pygame.Rect:
        """The Legend button: in the status line, left of Record and GIF."""
        r = status_rect(size)
        return pygame.Rect(r.right - SESSION_BUTTONS_W - LEGEND_W, r.y + 2, LEGEND_W - 4, r.h - 4)

    def set(self, name: str, /, error: bool = False, **values: object) -> None:
        """Show the message ``status.<name>`` until the next one; the message already shown
        again changes nothing (held keys repeat theirs)."""
        if (name, values) == self.key and error == self.error:
            return
        self.key, self.error = (name, values), error
        self.log.append(name)
        self.on_message(self.text, error)

    @property
    def text(self) -> str:
        """The message in the window's language."""
        name, values = self.key
        return tr("status." + name, **values) if name else ""

    def toggle_legend(self) -> None:
        self.show_legend = not self.show_legend
        self.legend_button.set_text(ui("panel.legend_close" if self.show_legend else "panel.legend"))

    def draw(self, screen: pygame.Surface, size: tuple[int, int], font, small_font, mode: str,
             cursor: str) -> pygame.Rect:
        """The line: ``[mode] message`` and, at its right, the cursor's cell."""
        rect = status_rect(size)
        screen.fill((28, 28, 32), rect)
        color = (255, 120, 110) if self.error else (216, 216, 216)
        right = rect.w - SESSION_BUTTONS_W - LEGEND_W  # the buttons on the right
        if cursor:
            c = small_font.render(cursor, True, (160, 160, 170))
            right -= c.get_width() + 12
            screen.blit(c, (right + 6, rect.y + 8))
        text = fit_text(font, f"[{tr('mode.' + mode)}] {self.text}", right - 14)
        screen.blit(font.render(text, True, color), (8, rect.y + 5))
        return rect


def fit_text(font, text: str, width: int) -> str:
    """``text`` as it fits in ``width`` pixels: whole, or cut after a word with an ellipsis."""
    if font.size(text)[0] <= width:
        return text
    lo, hi = 0, len(text)
    while lo < hi:  # the longest prefix that fits with its ellipsis
        mid = (lo + hi + 1) // 2
        if font.size(text[:mid] + "…")[0] <= width:
            lo = mid
        else:
            hi = mid - 1
    cut = text[:lo]
    space = cut.rfind(" ")
    if space > lo * 2 // 3:  # at a word's end, unless that throws away a third of it
        cut = cut[:space]
    return cut.rstrip(" ,;:") + "…"


def cursor_text(view, doc) -> str:
    """The cell under the mouse, and its centre in metres; empty off the map."""
    pos = pygame.mouse.get_pos()
    if not view.area.collidepoint(pos):
        return ""
    x, y = view.to_cell(pos)
    if not doc.grid.in_bounds(x, y):
        return ""
    size = doc.cell_size
    return tr("readout.cursor", x=x, y=y, mx=f"{(x + 0.5) * size:.2f}", my=f"{(y + 0.5) * size:.2f}")
