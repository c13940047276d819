"""``pathbot compare``: the seed thesis's experiment chapter as one figure."""

from __future__ import annotations

import os

from ..maps.loader import load_any
from ..planning import PlanOptions, plan
from . import colors as C

# (label, options): the seed's tests 6.1 (moves and the correction) and 6.2 (heuristics)
EXPERIMENTS = [
    ("diagonals off", dict(diagonal=False, heuristic="euclidean")),
    ("diagonals, no correction", dict(corner_correction=False, heuristic="euclidean")),
    ("diagonals + correction", dict(heuristic="euclidean")),
    ("Euclidean K=1", dict(heuristic="euclidean", weight=1.0)),
    ("Euclidean K=1.41", dict(heuristic="euclidean", weight=1.41)),
    ("Euclidean K=10", dict(heuristic="euclidean", weight=10.0)),
    ("Manhattan", dict(heuristic="manhattan")),
    ("octile", dict(heuristic="octile")),
]


def compare(map_path: str, out: str, cell_px: int = 0, columns: int = 4) -> list[str]:
    """Plan every experiment on the map's query, draw them side by side, save a PNG."""
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    import pygame
    pygame.font.init()
    doc = load_any(map_path)
    if doc.start is None or doc.goal is None:
        raise ValueError(f"{map_path}: the map has no start and goal to compare")
    g = doc.grid
    px = cell_px or max(2, min(12, 420 // max(g.width, g.height)))
    pw, ph, label_h = g.width * px, g.height * px, 54
    rows = (len(EXPERIMENTS) + columns - 1) // columns
    fig = pygame.Surface((columns * (pw + 12) + 12, rows * (ph + label_h + 12) + 12))
    fig.fill((255, 255, 255))
    font = pygame.font.Font(None, 20)
    lines = []
    for i, (label, over) in enumerate(EXPERIMENTS):
        r = plan(g, doc.start, doc.goal, PlanOptions(**over))
        ox = 12 + (i % columns) * (pw + 12)
        oy = 12 + (i // columns) * (ph + label_h + 12)
        surf = pygame.Surface((pw, ph))
        surf.fill(C.FREE)
        for x, y in r.explored:
            surf.fill(C.EXPLORED, (x * px, y * px, px, px))
        for x, y in g.blocked_cells():
            surf.fill(C.WALL, (x * px, y * px, px, px))
        for x, y in r.path:
            surf.fill(C.PATH, (x * px, y * px, px, px))
        for (x, y), color in ((doc.start, C.START), (doc.goal, C.GOAL)):
            surf.fill(color, (x * px, y * px, px, px))
        fig.blit(surf, (ox, oy))
        cost = f"cost {r.cost:.2f} ({r.cost * doc.cell_size:.2f} m)" if r.found else "no path"
        text = [label, f"{cost}, {r.expanded} expanded" + ("" if r.admissible else ", inadmissible")]
        for j, t in enumerate(text):
            fig.blit(font.render(t, True, (20, 20, 20)), (ox, oy + ph + 6 + j * 20))
        lines.append(f"{label:26} {cost:28} {r.expanded:6} expanded")
    pygame.image.save(fig, out)
    return lines
