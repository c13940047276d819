"""Map editing in the simulator: paint and erase walls, place and drag markers, zoom and pan."""

from __future__ import annotations

from collections.abc import Callable

import pygame

from ..planning import Grid
from . import colors as C
from .lang import tr, ui
from .terrain import TerrainBrush


class Editor:
    """The map editor, a component of the window: it owns the mouse's stroke or drag, the
    Set start / Set goal placing, the terrain brush and the Shift+click goals. Built with
    the document, view, planner, Explore mode, disc and panel it edits for, the status line,
    and ``forget()``, which drops what belonged to the last map (New)."""

    def __init__(self, document, view, plans, explore, robot, panel, say: Callable[..., None],
                 forget: Callable[[], None]) -> None:
        self.document, self.view, self.plans, self.explore = document, view, plans, explore
        self.robot, self.panel, self.say, self.forget = robot, panel, say, forget
        self.edit_mode = True   # drag draws walls at once, as in PathFinding.js; E toggles view
        self.placing: str | None = None     # "start" or "goal" after a Set button
        self.dragging: str | None = None    # "start", "goal", "paint", "erase" or "pan"
        self.last_cell: tuple[int, int] | None = None
        self.terrain = TerrainBrush()  # walls, or a cost level (keys 0-9)
        self.generated = 0  # Generate's seed: a new map each press
        self.extra_goals: list[tuple[int, int]] = []  # Shift+click adds goals beside the map's

    @property
    def doc(self):
        return self.document.doc

    # -- mouse: editing, markers, zoom and pan ----------------------------------------------
    def on_mouse(self, event: pygame.event.Event) -> None:
        if event.type == pygame.MOUSEWHEEL:
            pos = pygame.mouse.get_pos()
            if self.view.area.collidepoint(pos):
                self.view.zoom(1.15 ** event.y, pos)
            return
        if event.type == pygame.MOUSEBUTTONDOWN:
            if not self.view.area.collidepoint(event.pos):
                return
            cell = self.view.to_cell(event.pos)
            if event.button == 1 and pygame.key.get_mods() & pygame.KMOD_SHIFT:
                self.toggle_goal(cell)
            elif event.button == 1 and self.placing:
                self.document.edit()
                if self.place_marker(self.placing, cell):
                    self.placing = None  # on a wall or off the map: click again
            elif event.button == 1 and cell in (self.doc.start, self.doc.goal):
                self.document.edit()  # the markers drag in any mode
                self.dragging = "start" if cell == self.doc.start else "goal"
            elif event.button == 2 or (event.button == 1 and not self.edit_mode):
                self.dragging = "pan"
            elif event.button in (1, 3) and self.edit_mode:
                self.document.edit()  # one stroke, one undo
                g = self.doc.grid
                on_wall = g.in_bounds(*cell) and not g.is_free(*cell)  # PathFinding.js: from a wall, erase
                walls = self.terrain.level is None
                self.dragging = "paint" if event.button == 1 and not (on_wall and walls) else "erase"
                self.last_cell = cell
                self.paint(cell, cell, self.dragging == "paint")
        elif event.type == pygame.MOUSEMOTION and self.dragging:
            if self.dragging == "pan":
                self.view.pan(*event.rel)
            elif self.dragging in ("start", "goal"):
                cell = self.view.to_cell(event.pos)
                if cell != getattr(self.doc, self.dragging):
                    self.place_marker(self.dragging, cell, quiet=True)
            else:
                cell = self.view.to_cell(event.pos)
                self.paint(self.last_cell or cell, cell, self.dragging == "paint")
                self.last_cell = cell
        elif event.type == pygame.MOUSEBUTTONUP:
            was = self.dragging
            self.dragging = None
            self.last_cell = None
            if self.explore.on:
                pass  # Explore re-plans by itself when it senses the new walls
            elif was in ("paint", "erase", "start", "goal") and self.doc.start and self.doc.goal:
                self.plans.request_plan()  # after every stroke: the old path never lingers
            if was in ("start", "goal"):
                self.check_drop(was, self.view.to_cell(event.pos))  # after the plan's own line

    def place_marker(self, which: str, cell: tuple[int, int], quiet: bool = False) -> bool:
        """Put the start or goal on ``cell``; False (and why, unless quiet) if it cannot go there."""
        g = self.doc.grid
        if not g.in_bounds(*cell):
            if not quiet:
                self.say("off_map", error=True, which=tr("marker." + which))
            return False
        if not g.is_free(*cell):
            if not quiet:
                self.say("on_wall", error=True, which=tr("marker." + which))
            return False
        setattr(self.doc, which, cell)
        self.document.dirty = True
        if self.doc.start and self.doc.goal:
            self.plans.request_plan(preview=self.dragging in ("start", "goal"))  # live while dragged
            if self.plans.result is not None and not self.plans.result.found and self.dragging is None:
                return True  # the status says why there is no path
        else:
            self.robot.load([self.doc.start] if self.doc.start else [])
        self.say("marker_at", which=tr("marker." + which), x=cell[0], y=cell[1])
        return True

    def toggle_goal(self, cell: tuple[int, int]) -> None:
        """Shift+click: one more goal on a free cell (or that one goal less); the plan goes to
        the nearest of the map's goal and these."""
        if cell in self.extra_goals:
            self.extra_goals.remove(cell)
            self.say("goal_removed", x=cell[0], y=cell[1], n=len(self.extra_goals) + 1)
        elif not self.doc.grid.is_free(*cell) or cell == self.doc.goal:
            self.say("on_wall", error=True, which=tr("marker.goal"))
            return
        else:
            self.extra_goals.append(cell)
            self.say("goal_added", x=cell[0], y=cell[1], n=len(self.extra_goals) + 1)
        if self.doc.start and self.doc.goal:
            self.plans.request_plan()

    def check_drop(self, which: str, cell: tuple[int, int]) -> None:
        """A marker let go over a wall stays on the last free cell it passed; say so."""
        at = getattr(self.doc, which)
        g = self.doc.grid
        if cell != at and g.in_bounds(*cell) and not g.is_free(*cell):
            # after the plan's own line, now or when the planning process has it ready
            self.plans.say_after_plan("dropped_on_wall", which=tr("marker." + which), x=at[0], y=at[1])

    def paint(self, a: tuple[int, int], b: tuple[int, int], wall: bool) -> None:
        """Paint with the terrain brush (walls or a cost), or erase, on every cell of the line
        a-b (fast drags leave no gaps). The markers' cells never become walls."""
        g = self.doc.grid
        changed = False
        for x, y in _line(a, b):
            robot = self.explore.explorer.pos if self.explore.on else None
            if not g.in_bounds(x, y):
                continue
            marker = (x, y) in (self.doc.start, self.doc.goal, robot)
            if marker and (self.terrain.level is None and wall):
                continue
            changed |= self.terrain.paint(g, x, y, erase=not wall)
        if changed:
            self.explore.painted()
            self.document.dirty = True
            self.plans.forget()

    def toggle_edit(self) -> None:
        self.edit_mode = not self.edit_mode
        self.panel.edit.set_text(ui("panel.edit_on" if self.edit_mode else "panel.edit_off"))
        self.say("edit_help" if self.edit_mode else "view_help")

    def begin_placing(self, which: str) -> None:
        self.placing = which
        self.say("click_to_place", which=tr("marker." + which))

    def clear_walls(self) -> None:
        self.document.edit()
        self.doc.grid = Grid(self.doc.grid.width, self.doc.grid.height)
        self.document.dirty = True
        self.plans.clear_plan()
        self.say("walls_cleared")

    def _new_size(self) -> tuple[int, int] | None:
        try:
            w, h = int(self.panel.new_w.get_text()), int(self.panel.new_h.get_text())
            if not (2 <= w <= 2048 and 2 <= h <= 2048):
                raise ValueError
        except ValueError:
            self.say("bad_new_size", error=True)
            return None
        return w, h

    def new_map(self, grid: Grid | None = None, start=None, goal=None) -> None:
        """New: an empty map of the panel's size (or the given grid, for Generate)."""
        size = self._new_size() if grid is None else (grid.width, grid.height)
        if size is None:
            return
        w, h = size
        self.document.edit()
        d = self.doc
        d.grid = grid or Grid(w, h)
        d.start, d.goal = (start, goal) if grid is not None else ((0, 0), (w - 1, h - 1))
        # a new map has no file: Save asks where, and never writes over the old one
        d.path, d.grid_name, d.source, d.original = None, None, "pathbot", None
        self.document.dirty = True
        self.forget()
        self.plans.clear_plan()
        self.view.fit(d.grid)
        self.say("new_map", w=w, h=h)

    def generate_map(self) -> None:
        """Generate: a maze, rooms or random map of the panel's size (a new seed each time)."""
        from ..maps.generate import generate
        size = self._new_size()
        if size is None:
            return
        self.generated += 1
        kind = self.panel.generator_name()
        # with Robot body on, passages wide enough for the body and its clearance
        body = self.doc.robot.body(self.doc.cell_size) if self.panel.inflate.get_state() else 0.0
        doc = generate(kind, *size, seed=self.generated, scale=int(2 * body) + 2)
        self.new_map(doc.grid, doc.start, doc.goal)
        if doc.start and doc.goal:
            self.plans.request_plan()


    def undo(self) -> None:
        if self.document.undo():
            self._after_history("undone")
        else:
            self.say("nothing_to_undo")

    def redo(self) -> None:
        if self.document.redo():
            self._after_history("redone")
        else:
            self.say("nothing_to_redo")

    def _after_history(self, what: str) -> None:
        """After undo or redo: re-planned at once, so the path never goes missing."""
        d, img = self.doc, self.view.image
        if img is None or d.grid.width * d.grid.height != img.get_width() * img.get_height():
            self.view.fit(d.grid)
        if d.start and d.goal and self.plans.result is not None:
            self.plans.request_plan()
        else:
            self.plans.clear_plan()
        self.say(what)

    def on_key(self, char: str) -> bool:
        """A digit or W picks the brush in edit mode (True if it did)."""
        if not self.edit_mode or not self.terrain.key(char):
            return False
        level = self.terrain.level
        self.say("brush_walls" if level is None else "brush_level", level=level or 0)
        return True

    def draw(self, screen: pygame.Surface) -> None:
        """The start and goal markers, and the Shift+click goals."""
        for which, color in (("start", C.START), ("goal", C.GOAL)):
            cell = getattr(self.doc, which)
            if cell:
                self.view.mark(screen, cell, color)
        for cell in self.extra_goals:  # Shift+click: more goals, the nearest is planned to
            self.view.mark(screen, cell, C.GOAL)


def _line(a: tuple[int, int], b: tuple[int, int]):
    """Cells of a Bresenham line from a to b."""
    (x0, y0), (x1, y1) = a, b
    dx, dy = abs(x1 - x0), -abs(y1 - y0)
    sx, sy = (1 if x1 > x0 else -1), (1 if y1 > y0 else -1)
    err = dx + dy
    while True:
        yield x0, y0
        if (x0, y0) == (x1, y1):
            return
        e2 = 2 * err
        if e2 >= dy:
            err += dy
            x0 += sx
        if e2 <= dx:
            err += dx
            y0 += sy
