"""The status line: the message, the cell under the cursor, and its Legend, Record and GIF
buttons at the right end."""

from __future__ import annotations

import pygame

from .lang import tr, ui
from .panel import PANEL_W
from .recording import SESSION_BUTTONS_W

STATUS_H = 26
LEGEND_W = 84  # the Legend button in the status line


class StatusLineMixin:
    """The status line of :class:`pathbot.app.app.App` (its message is ``set_status``'s)."""

    def legend_rect(self) -> pygame.Rect:
        """The Legend button: in the status line, left of Record and GIF."""
        r = self.status_rect()
        return pygame.Rect(r.right - SESSION_BUTTONS_W - LEGEND_W, r.y + 2, LEGEND_W - 4, r.h - 4)

    def toggle_legend(self) -> None:
        self.show_legend = not self.show_legend
        self.legend_button.set_text(ui("panel.legend_close" if self.show_legend else "panel.legend"))

    def status_rect(self) -> pygame.Rect:
        return pygame.Rect(0, self.size[1] - STATUS_H, self.size[0] - PANEL_W, STATUS_H)

    def draw_status(self) -> pygame.Rect:
        rect = self.status_rect()
        self.screen.fill((28, 28, 32), rect)
        color = (255, 120, 110) if self.status_error else (216, 216, 216)
        mode = "explore" if self.explorer is not None else "edit" if self.edit_mode else "view"
        text = f"[{tr('mode.' + mode)}] {self.status}"
        img = self.font.render(text[:150], True, color)
        right = rect.w - SESSION_BUTTONS_W - LEGEND_W  # the buttons on the right
        cursor = self.cursor_text()
        if cursor:
            c = self.small_font.render(cursor, True, (160, 160, 170))
            right -= c.get_width() + 12
            self.screen.blit(c, (right + 6, rect.y + 8))
        self.screen.blit(img, (8, rect.y + 5), pygame.Rect(0, 0, right - 14, img.get_height()))
        return rect

    def cursor_text(self) -> str:
        """The cell under the mouse, and its centre in metres; empty off the map."""
        pos = pygame.mouse.get_pos()
        if not self.view.area.collidepoint(pos):
            return ""
        x, y = self.view.to_cell(pos)
        if not self.doc.grid.in_bounds(x, y):
            return ""
        size = self.doc.cell_size
        return tr("readout.cursor", x=x, y=y, mx=f"{(x + 0.5) * size:.2f}", my=f"{(y + 0.5) * size:.2f}")
