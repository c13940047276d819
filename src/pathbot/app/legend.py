"""The map's legend: every colour and marker the simulator draws, in one corner box."""

from __future__ import annotations

import pygame

from . import colors as C
from .lang import tr

ENTRIES = [  # legend.* keys
    ("free", C.FREE, "cell"), ("wall", C.WALL, "cell"), ("cost", C.COST_RAMP, "ramp"),
    ("inflated", C.INFLATED, "cell"),
    ("explored", C.EXPLORED, "cell"), ("path", C.PATH, "cell"), ("start", C.START, "cell"),
    ("goal", C.GOAL, "cell"), ("waypoints", C.WAYPOINT, "line"), ("disc", C.ROBOT, "disc"),
    ("disc_trail", C.TRAIL, "line"), ("reported", C.REPORTED, "ring"),
    ("reported_trail", C.REPORTED_TRAIL, "line"), ("unseen_wall", C.FAINT_WALL, "cell"),
    ("rays", C.RAY, "line"),
]


KEYS = 5  # legend.keys0 .. keys4: the keys, under the colours


def draw_legend(screen: pygame.Surface, font: pygame.font.Font, area: pygame.Rect) -> None:
    """Two columns in the view's bottom-left corner, on a translucent backing, and the keys."""
    rows = (len(ENTRIES) + 1) // 2
    keys = [tr(f"legend.keys{k}") for k in range(KEYS)]
    w, h = max(300, 16 + max(font.size(t)[0] for t in keys)), 8 + 17 * rows + 6 + 15 * KEYS
    box = pygame.Surface((w, h), pygame.SRCALPHA)
    box.fill((30, 30, 36, 200))
    for i, (name, colour, kind) in enumerate(ENTRIES):
        x, y = 8 + (i // rows) * 150, 6 + (i % rows) * 17
        if kind == "cell":
            pygame.draw.rect(box, colour, (x, y + 2, 11, 11))
        elif kind == "ramp":  # the cost levels, light to dark, in one swatch
            for k, c in enumerate(colour):
                pygame.draw.rect(box, c, (x + k * 2, y + 2, 2, 11))
        elif kind == "line":
            pygame.draw.line(box, colour, (x, y + 8), (x + 11, y + 8), 3)
        elif kind == "disc":
            pygame.draw.circle(box, colour, (x + 6, y + 8), 6)
        else:
            pygame.draw.circle(box, colour, (x + 6, y + 8), 6, 2)
        box.blit(font.render(tr("legend." + name), True, (225, 225, 225)), (x + 17, y))
    for k, text in enumerate(keys):
        box.blit(font.render(text, True, (190, 200, 215)), (8, 12 + 17 * rows + 15 * k))
    screen.blit(box, (area.x + 6, area.bottom - h - 6))
