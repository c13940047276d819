"""Line plots drawn with pygame: axes with ticks and units, solid or dashed series. Used by
the Tuning window (a step response) and the live plots (the last 30 s of telemetry)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import pygame

from . import colors as C

AXIS, GRID, TEXT = C.PLOT_AXIS, C.PLOT_GRID, C.PLOT_TEXT
LEFT_WHEEL, RIGHT_WHEEL, OTHER = C.PLOT_LEFT, C.PLOT_RIGHT, C.PLOT_OTHER


@dataclass
class Series:
    points: list[tuple[float, float]]
    colour: tuple[int, int, int]
    dashed: bool = False


def nice_ticks(lo: float, hi: float, count: int = 4) -> list[float]:
    """Round tick values covering lo..hi."""
    if not (math.isfinite(lo) and math.isfinite(hi)) or hi <= lo:
        return [lo]
    raw = (hi - lo) / count
    mag = 10 ** math.floor(math.log10(raw))
    step = next(m * mag for m in (1, 2, 5, 10) if m * mag >= raw)
    first = math.ceil(lo / step) * step
    return [first + i * step for i in range(int((hi - first) / step + 1e-9) + 1)]


def value_range(series: list[Series], pad: float = 0.1, floor: float = 1e-3) -> tuple[float, float]:
    ys = [y for s in series for _, y in s.points if math.isfinite(y)]
    if not ys:
        return 0.0, 1.0
    lo, hi = min(ys), max(ys)
    span = max(hi - lo, floor)
    return lo - pad * span, hi + pad * span


def draw_plot(surface: pygame.Surface, rect: pygame.Rect, font: pygame.font.Font, title: str,
              series: list[Series], x_range: tuple[float, float], y_range: tuple[float, float],
              x_unit: str = "s") -> None:
    """One plot in rect: title, y ticks on the left, x ticks below, then each series."""
    pygame.draw.rect(surface, C.BACKGROUND, rect)
    area = pygame.Rect(rect.x + 44, rect.y + 18, rect.w - 52, rect.h - 38)
    surface.blit(font.render(title, True, TEXT), (rect.x + 4, rect.y + 2))
    (x0, x1), (y0, y1) = x_range, y_range
    if x1 <= x0 or y1 <= y0:
        return

    def px(x: float, y: float) -> tuple[float, float]:
        return (area.x + (x - x0) / (x1 - x0) * area.w, area.bottom - (y - y0) / (y1 - y0) * area.h)

    for t in nice_ticks(y0, y1):
        _, y = px(x0, t)
        pygame.draw.line(surface, GRID, (area.x, y), (area.right, y))
        label = font.render(f"{t:g}", True, TEXT)
        surface.blit(label, (area.x - label.get_width() - 4, y - label.get_height() / 2))
    for t in nice_ticks(x0, x1, 5):
        x, _ = px(t, y0)
        pygame.draw.line(surface, GRID, (x, area.y), (x, area.bottom))
        label = font.render(f"{t:g}", True, TEXT)
        surface.blit(label, (x - label.get_width() / 2, area.bottom + 2))
    unit = font.render(x_unit, True, TEXT)  # the x axis's unit, top right
    surface.blit(unit, (rect.right - unit.get_width() - 8, rect.y + 2))
    pygame.draw.rect(surface, AXIS, area, 1)
    clip = surface.get_clip()
    surface.set_clip(area)
    sx, sy = area.w / (x1 - x0), area.h / (y1 - y0)
    for s in series:
        pts = [(area.x + (x - x0) * sx, area.bottom - (y - y0) * sy) for x, y in s.points if math.isfinite(y)]
        if len(pts) < 2:
            continue
        if s.dashed:
            dashed_lines(surface, s.colour, pts)
        else:
            pygame.draw.lines(surface, s.colour, False, pts, 2)
    surface.set_clip(clip)


def dashed_lines(surface: pygame.Surface, colour, pts: list[tuple[float, float]], on: float = 6.0,
                 off: float = 4.0) -> None:
    """A polyline drawn in dashes of ``on`` pixels with ``off`` pixel gaps, the pattern
    running on across the vertices."""
    phase = 0.0  # distance into the current on+off period
    for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
        length = math.hypot(x1 - x0, y1 - y0)
        d = 0.0
        while d < length:
            step = min((on - phase) if phase < on else (on + off - phase), length - d)
            if phase < on:
                a, b = d / length, (d + step) / length
                pygame.draw.line(surface, colour, (x0 + (x1 - x0) * a, y0 + (y1 - y0) * a),
                                 (x0 + (x1 - x0) * b, y0 + (y1 - y0) * b), 2)
            d += step
            phase = (phase + step) % (on + off)
