"""``pathbot figures``: every planner figure of the thesis's chapter 6, on the thesis's own
maps with its settings, drawn the way the simulator draws, plus a table of the numbers."""

from __future__ import annotations

import math
import os
import statistics
from dataclasses import dataclass
from pathlib import Path

from ..maps.loader import load_any
from ..planning import PlanOptions, plan
from ..planning.travel_time import model_for, path_time
from . import colors as C

# (figure, map file, caption, options, the thesis code's cost): Figs 6.17-6.19 on map05,
# 6.20-6.24 on map06. The last column was measured by running the thesis repository's A*
# (damianbie/projektInzynierskiMechatronika at 9e9bddc, the commit that made the figures,
# algorytm/aStar/a_star.py, findPath2) on the same map with the figure's setting. At that
# commit its steps cost 1 and 1.41 (lines 93-94; the lines with 10 and 14.14 above them are
# commented out), so its K and its heuristics are in pathbot's units (THESIS_WHY).
FIGURES = [
    ("6.17", "m05.json", "diagonal moves, corner correction on", dict(heuristic="euclidean"), 66.971),
    ("6.18", "m05.json", "diagonal moves, corner correction off",
     dict(heuristic="euclidean", corner_correction=False), 60.527),
    ("6.19", "m05.json", "no diagonal moves", dict(heuristic="euclidean", diagonal=False), 74.000),
    ("6.20", "m06.json", "Euclidean K=1", dict(heuristic="euclidean", weight=1.0), 37.870),
    ("6.21", "m06.json", "Euclidean K=10", dict(heuristic="euclidean", weight=10.0), 38.799),
    ("6.22", "m06.json", "Euclidean K=1.41", dict(heuristic="euclidean", weight=1.41), 37.042),
    ("6.23", "m06.json", "Manhattan", dict(heuristic="manhattan"), 37.870),
    ("6.24", "m06.json", "octile, D1=1, D2=1.41", dict(heuristic="octile", d1=1.0, d2=1.41), 37.042),
    # ch. 7's wish: the path the robot drives fastest against the shortest one (travel_time.py)
    ("7.a", "m05.json", "shortest path (length objective)", dict(heuristic="euclidean"), None),
    ("7.b", "m05.json", "fastest drive (time objective)", dict(heuristic="euclidean", objective="time"),
     None),
]
# Why the thesis code's cost differs from the optimum where it does, traced to its lines.
THESIS_WHY = [
    "At 9e9bddc, the commit that made the figures, the thesis code's steps cost 1 and 1.41 "
    "(algorytm/aStar/a_star.py lines 93-94; the lines with 10 and 14.14 above them are "
    "commented out), so its K is pathbot's K and its heuristics are pathbot's.",
    "Figs 6.21 (K = 10) and 6.23 (Manhattan with diagonal moves) have an inadmissible "
    "heuristic: neither the thesis code nor pathbot is optimal there, by the setting itself. "
    "Fig. 6.21's 38.80 is weighted A* in both.",
    "On Fig. 6.20 (K = 1, admissible) the thesis code's 37.870 misses the optimum, 37.042, "
    "because of four lines of findPath2: with all four corrected the same code returns the "
    "optimum, and with any one left as it is 37.870 or worse:",
    "- line 27: `_findNodeOnList` returns `Node(cords)`, a new node, not the one on the open "
    "list, so a cheaper way to a cell already on the list never reaches it;",
    "- line 99: a cell seen for the first time gets `g = COST`, the one step, not the cost of "
    "the way to it;",
    "- line 106: a cell's cost is lowered only when its g + h is at most the current cell's, "
    "which compares two cells' estimates, not two ways' costs;",
    "- line 108: `h = g + heuristic` writes the whole estimate into h, so g + h counts g twice;",
    "- and there is no closed list: a cell taken off the open list can be added again.",
]
K_VALUES = (1.0, 1.41, 10.0)
K_QUERIES = 300  # random start/goal pairs per map for the check of K (seeded)
CELL_PX = 14
CAPTION_H = 46
REPEATS = 5


@dataclass
class Row:
    """One figure's numbers."""

    figure: str
    map_name: str
    caption: str
    cells: int
    cost: float | None
    optimal_cost: float | None
    expanded: int
    ms: float
    turns: int
    drive_s: float = math.nan  # predicted drive time of the path (travel_time.py)
    thesis_cost: float | None = None  # the thesis code's cost for the figure (FIGURES)

    @property
    def optimal(self) -> bool:
        return self.cost is not None and self.optimal_cost is not None and \
            math.isclose(self.cost, self.optimal_cost, rel_tol=1e-9)


def turns(path: list[tuple[int, int]]) -> int:
    """Changes of direction along a cell path."""
    steps = [(b[0] - a[0], b[1] - a[1]) for a, b in zip(path, path[1:])]
    return sum(1 for s, t in zip(steps, steps[1:]) if s != t)


def reproduce(folder: str | Path, out: str | Path) -> list[str]:
    """Plan every figure, write ``fig6_NN.png`` panels, ``figures.png`` and ``table.md``;
    returns the lines of table.md."""
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    import pygame
    pygame.display.init()
    pygame.font.init()
    if pygame.display.get_surface() is None:
        pygame.display.set_mode((1, 1))  # the view's scaled image needs a display format
    folder, out = Path(folder), Path(out)
    out.mkdir(parents=True, exist_ok=True)
    rows, panels = [], []
    for fig, name, caption, over, thesis_cost in FIGURES:
        doc = load_any(folder / name)
        opts = PlanOptions(**over, cell_size=doc.cell_size)
        r = plan(doc.grid, doc.start, doc.goal, opts)
        ms = statistics.median(plan(doc.grid, doc.start, doc.goal, opts).elapsed_s
                               for _ in range(REPEATS)) * 1000.0
        best = plan(doc.grid, doc.start, doc.goal,
                    PlanOptions(algorithm="dijkstra", diagonal=opts.diagonal,
                                corner_correction=opts.corner_correction))
        timed = opts.objective == "time"  # its optimum is in seconds, not cells
        row = Row(fig, name, caption, len(r.path), r.cost, None if timed else best.cost, r.expanded,
                  ms, turns(r.path), path_time(r.path, model_for(opts)), thesis_cost)
        rows.append(row)
        panel = draw_panel(doc, r, row)
        pygame.image.save(panel, str(out / f"fig{fig.replace('.', '_')}.png"))
        panels.append(panel)
    pygame.image.save(montage(panels), str(out / "figures.png"))
    lines = table(rows) + [""] + THESIS_WHY + [""] + k_check(folder)
    (out / "table.md").write_text("\n".join(lines) + "\n")
    return lines


def k_check(folder: str | Path, queries: int = K_QUERIES, seed: int = 1) -> list[str]:
    """Beyond the figures' one query: how often each Euclidean gain K misses the optimum
    on random queries of map05 and map06, as a Markdown table."""
    import random
    out = ["| map | K | queries | longer than optimal | worst excess | mean expanded |",
           "|---|---|---|---|---|---|"]
    for name in ("m05.json", "m06.json"):
        doc = load_any(Path(folder) / name)
        g = doc.grid
        free = [(x, y) for y in range(g.height) for x in range(g.width) if g.is_free(x, y)]
        rng = random.Random(seed)
        pairs = [tuple(rng.sample(free, 2)) for _ in range(queries)]
        best = [plan(g, a, b, PlanOptions(algorithm="dijkstra")).cost for a, b in pairs]
        for k in K_VALUES:
            longer, worst, expanded, n = 0, 0.0, 0, 0
            for (a, b), opt in zip(pairs, best):
                if opt is None:
                    continue
                r = plan(g, a, b, PlanOptions(heuristic="euclidean", weight=k))
                n += 1
                expanded += r.expanded
                if r.cost > opt * (1 + 1e-9):
                    longer += 1
                    worst = max(worst, r.cost / opt - 1)
            out.append(f"| {name} | {k:g} | {n} | {longer} ({100 * longer / n:.0f} %) | "
                       f"+{100 * worst:.1f} % | {expanded / n:.0f} |")
    return out


def draw_panel(doc, result, row: Row):
    """The map as the simulator draws it (MapView), with the figure's caption below."""
    import pygame

    from .view import MapView
    w, h = doc.grid.width * CELL_PX, doc.grid.height * CELL_PX
    surf = pygame.Surface((w, h + CAPTION_H))
    view = MapView(pygame.Rect(0, 0, w, h))
    view.fit(doc.grid)
    view.rebuild(doc.grid, [], result.explored, result.path)
    view.draw(surf)
    view.mark(surf, doc.start, C.START)
    view.mark(surf, doc.goal, C.GOAL)
    surf.fill((255, 255, 255), (0, h, w, CAPTION_H))
    font = pygame.font.Font(None, 20)
    cost = f"cost {row.cost:.2f}" if row.cost is not None else "no path"
    mark = "" if row.optimal or row.optimal_cost is None else " (not optimal)"
    lines = [f"Fig. {row.figure} ({row.map_name}): {row.caption}",
             f"{cost}{mark}, {row.expanded} expanded, {row.turns} turns, drive {row.drive_s:.1f} s"]
    for i, text in enumerate(lines):
        surf.blit(font.render(text, True, (20, 20, 20)), (6, h + 5 + 19 * i))
    return surf


def montage(panels, columns: int = 4):
    import pygame
    pw, ph = panels[0].get_size()
    rows = (len(panels) + columns - 1) // columns
    fig = pygame.Surface((columns * (pw + 8) + 8, rows * (ph + 8) + 8))
    fig.fill((255, 255, 255))
    for i, p in enumerate(panels):
        fig.blit(p, (8 + (i % columns) * (pw + 8), 8 + (i // columns) * (ph + 8)))
    return fig


def table(rows: list[Row]) -> list[str]:
    """The numbers as a Markdown table."""
    out = ["| figure | map | setting | thesis code | path cells | cost | optimal cost | optimal "
           "| expanded | time (ms) | turns | drive (s) |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        cost = f"{r.cost:.2f}" if r.cost is not None else "no path"
        best = f"{r.optimal_cost:.2f}" if r.optimal_cost is not None else "—"
        opt = "—" if r.optimal_cost is None and r.cost is not None else "yes" if r.optimal else "no"
        thesis = f"{r.thesis_cost:.2f}" if r.thesis_cost is not None else "—"
        out.append(f"| {r.figure} | {r.map_name} | {r.caption} | {thesis} | {r.cells} | {cost} | "
                   f"{best} | {opt} | {r.expanded} | {r.ms:.2f} | {r.turns} | {r.drive_s:.1f} |")
    return out
