"""Heuristics: euclidean, manhattan, octile(D1, D2), chebyshev, zero; all scaled by a gain K."""

from __future__ import annotations

import math
from collections.abc import Callable

SQRT2 = math.sqrt(2.0)
NAMES = ("euclidean", "manhattan", "octile", "chebyshev", "zero")

Distance = Callable[[int, int], float]


def euclidean(dx: int, dy: int) -> float:
    """sqrt(dx^2 + dy^2)."""
    return math.sqrt(dx * dx + dy * dy)


def manhattan(dx: int, dy: int) -> float:
    """|dx| + |dy|."""
    return float(abs(dx) + abs(dy))


def octile(dx: int, dy: int, d1: float = 1.0, d2: float = SQRT2) -> float:
    """D1 * (dx + dy) + (D2 - 2 * D1) * min(dx, dy), on absolute values."""
    dx, dy = abs(dx), abs(dy)
    return d1 * (dx + dy) + (d2 - 2.0 * d1) * min(dx, dy)


def chebyshev(dx: int, dy: int) -> float:
    """max(|dx|, |dy|)."""
    return float(max(abs(dx), abs(dy)))


def zero(dx: int, dy: int) -> float:
    """Always 0: A* becomes Dijkstra."""
    return 0.0


def distance_function(name: str, d1: float = 1.0, d2: float = SQRT2) -> Distance:
    """The unscaled heuristic called ``name`` as a function of (dx, dy)."""
    if name == "octile":
        return lambda dx, dy: octile(dx, dy, d1, d2)
    table = {"euclidean": euclidean, "manhattan": manhattan,
             "chebyshev": chebyshev, "zero": zero}
    if name not in table:
        raise ValueError(f"unknown heuristic {name!r}; choose one of {', '.join(NAMES)}")
    return table[name]


def is_admissible(name: str, weight: float, diagonal: bool,
                  d1: float = 1.0, d2: float = SQRT2) -> bool:
    """True if weight * heuristic never overestimates the true cost for these moves."""
    if name == "zero":
        return True
    if weight > 1.0 or weight < 0.0:
        return False
    if name in ("euclidean", "chebyshev"):
        return True
    if name == "manhattan":
        return not diagonal
    if name == "octile":
        # h = D1 * (max - min) + D2 * min; true cost is (max - min) + c * min
        # with c = sqrt(2) (8-connected) or 2 (4-connected).
        c = SQRT2 if diagonal else 2.0
        return 0.0 <= weight * d1 <= 1.0 + 1e-12 and 0.0 <= weight * d2 <= c + 1e-12
    raise ValueError(f"unknown heuristic {name!r}")
