"""What the window draws, in layers, and what its picture depends on."""

from __future__ import annotations

import pygame

from . import colors as C
from .legend import draw_legend


class Scene:
    """The window's picture, a component: each part draws its own layer, in this order (the
    map, the plan, the disc or the explorer, the markers, the robot, the status line).
    Built with the window's components; it holds no state of its own."""

    def __init__(self, w) -> None:
        self.w = w

    def key(self) -> tuple:
        """What the picture depends on that can change without an event: a new status,
        plan, telemetry, view, legend or cursor cell means a redraw."""
        w, v, rp = self.w, self.w.view, self.w.robot_panel
        return (w.status_line.key, w.status_line.error, id(w.plans.result), rp.picture_key(),
                len(rp.reported_trail), v.ox, v.oy, v.scale, id(v.image), v.dirty,
                w.localization.version, w.localization.drag,
                w.status_line.show_legend, w.cursor_text(), rp.link_state, w.size)

    def draw(self, screen: pygame.Surface) -> None:
        w, view, rp = self.w, self.w.view, self.w.robot_panel
        screen.fill(C.BACKGROUND, w.panel.rect)  # labels draw on a transparent background
        view.draw(screen)
        clip = screen.get_clip()
        screen.set_clip(view.area)
        w.plans.draw(screen)
        if w.explore.on:
            w.explore.draw(screen)
        else:
            w.drive.draw(screen, view)
        w.editor.draw(screen)  # the markers, above the disc
        rp.draw_pose(screen, view)
        w.localization.draw(screen, view, w.document.doc.cell_size, rp.true_pose())
        rp.draw_contact(screen, view)
        if w.status_line.show_legend:
            draw_legend(screen, w.small_font, view.area)
        screen.set_clip(clip)
        rp.draw_lights(screen, w.font)
        mode = "explore" if w.explore.on else "edit" if w.editor.edit_mode else "view"
        w.status_line.draw(screen, w.size, w.font, w.small_font, mode, w.cursor_text())
        w.manager.draw_ui(screen)
