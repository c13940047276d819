"""The map view: a cached 1-pixel-per-cell image scaled to the screen, zoom and pan."""

from __future__ import annotations

import math

import pygame

from ..planning import Grid
from . import colors as C
from .layers import compose_index


class MapView:
    """Maps cells to screen pixels inside ``area``; rebuilds its image only when told."""

    def __init__(self, area: pygame.Rect) -> None:
        self.area = area
        self.scale = 10.0       # pixels per cell
        self.ox = float(area.x)  # screen position of the map's top-left corner
        self.oy = float(area.y)
        self.image: pygame.Surface | None = None
        self.scaled: pygame.Surface | None = None
        self.scaled_at: tuple[int, int] = (0, 0)
        self.dirty = True

    def fit(self, grid: Grid) -> None:
        """Scale the whole map into the area and centre it."""
        self.scale = max(0.5, min(self.area.w / grid.width, self.area.h / grid.height))
        self.ox = self.area.x + (self.area.w - grid.width * self.scale) / 2
        self.oy = self.area.y + (self.area.h - grid.height * self.scale) / 2
        self.dirty = True

    def to_cell(self, pos: tuple[int, int]) -> tuple[int, int]:
        return math.floor((pos[0] - self.ox) / self.scale), math.floor((pos[1] - self.oy) / self.scale)

    def to_screen(self, x: float, y: float) -> tuple[float, float]:
        """Screen point of a map point in cell units (cell centres are at +0.5)."""
        return self.ox + x * self.scale, self.oy + y * self.scale

    def zoom(self, factor: float, about: tuple[int, int]) -> None:
        new = min(80.0, max(0.5, self.scale * factor))
        f = new / self.scale
        self.ox = about[0] - (about[0] - self.ox) * f
        self.oy = about[1] - (about[1] - self.oy) * f
        self.scale = new
        self.dirty = True

    def pan(self, dx: float, dy: float) -> None:
        self.ox += dx
        self.oy += dy
        self.dirty = True

    MARK_MIN = 9  # pixels: a marker stays visible when a cell is a speck

    def mark(self, screen: pygame.Surface, cell: tuple[int, int], color) -> None:
        """A start or goal marker: the cell filled in ``color``, at least MARK_MIN wide."""
        x, y = self.to_screen(cell[0] + 0.5, cell[1] + 0.5)
        s = max(self.MARK_MIN, math.ceil(self.scale))
        pygame.draw.rect(screen, color, (round(x - s / 2), round(y - s / 2), s, s))
        if s > self.scale:
            pygame.draw.rect(screen, (20, 20, 20), (round(x - s / 2), round(y - s / 2), s, s), 1)

    def rebuild(self, grid: Grid, inflated: list, explored: list, path: list) -> None:
        """Render the map layers into the 1-pixel-per-cell palette image."""
        self._compose(grid, C.I_WALL, ((inflated, C.I_INFLATED), (explored, C.I_EXPLORED),
                                       (path, C.I_PATH)))

    def rebuild_layers(self, truth: Grid, known_walls: list, trail: list, path: list) -> None:
        """Explore mode: the true map's walls faint, the known walls solid, trail and plan."""
        self._compose(truth, C.I_FAINT, ((trail, C.I_EXPLORED), (path, C.I_PATH),
                                         (known_walls, C.I_WALL)))

    def _compose(self, grid: Grid, wall: int, layers) -> None:
        self.show_index(compose_index(grid, wall, layers), grid.width)

    def show_index(self, index: bytearray, w: int) -> None:
        """Show palette indices composed elsewhere (the planning worker's)."""
        self.index, self.index_w = index, w
        self._image_from_index(w, len(index) // w)

    def paint(self, cells: list, value: int) -> None:
        """Colour a few more cells of the last rebuild (the animated search, frame by frame)."""
        index, w = self.index, self.index_w
        for x, y in cells:
            index[y * w + x] = value
        self._image_from_index(w, len(index) // w)

    def _image_from_index(self, w: int, h: int) -> None:
        img = pygame.image.frombuffer(bytes(self.index), (w, h), "P")
        img.set_palette(C.PALETTE)
        self.image = img
        self.dirty = True

    def draw(self, screen: pygame.Surface, grid_lines: bool = True) -> None:
        """Blit the visible part of the map image, scaled (re-scaled only after a change)."""
        screen.fill(C.BACKGROUND, self.area)
        if self.image is None:
            return
        w, h = self.image.get_size()
        x0 = max(0, math.floor((self.area.x - self.ox) / self.scale))
        y0 = max(0, math.floor((self.area.y - self.oy) / self.scale))
        x1 = min(w, math.ceil((self.area.right - self.ox) / self.scale))
        y1 = min(h, math.ceil((self.area.bottom - self.oy) / self.scale))
        if x1 <= x0 or y1 <= y0:
            return
        if self.dirty or self.scaled is None:
            crop = self.image.subsurface((x0, y0, x1 - x0, y1 - y0))
            size = (round((x1 - x0) * self.scale), round((y1 - y0) * self.scale))
            self.scaled = pygame.transform.scale(crop, size).convert()
            if grid_lines and self.scale >= 8:
                for i in range(x1 - x0 + 1):
                    px = round(i * self.scale)
                    pygame.draw.line(self.scaled, C.GRID_LINE, (px, 0), (px, size[1]))
                for j in range(y1 - y0 + 1):
                    py = round(j * self.scale)
                    pygame.draw.line(self.scaled, C.GRID_LINE, (0, py), (size[0], py))
            self.scaled_at = (round(self.ox + x0 * self.scale), round(self.oy + y0 * self.scale))
            self.dirty = False
        clip = screen.get_clip()
        screen.set_clip(self.area)
        screen.blit(self.scaled, self.scaled_at)
        screen.set_clip(clip)
