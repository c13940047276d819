"""Prioritized planning (Silver 2005, "Cooperative pathfinding"): agents planned one after
another with space-time A*, each around the paths of those before it. Fast, not complete:
a later agent may find no way around the earlier ones (a swap in a corridor)."""

from __future__ import annotations

from .instance import Instance, Path
from .space_time import Reservations, search


def solve(inst: Instance, deadline: float) -> tuple[list[Path] | None, str]:
    """Farthest agent first (the usual order); (paths, "") or (None, why)."""
    order = sorted(range(inst.agents), key=lambda i: -inst.dist(i)[inst.starts[i]])
    res = Reservations()
    for i in order:  # the goals of those not yet planned stay free until they are
        res.block(inst.starts[i], 0)
    paths: list[Path | None] = [None] * inst.agents
    for k, i in enumerate(order):
        res.vertex.discard((inst.starts[i], 0))
        path = search(inst, i, res, deadline)
        if path is None:
            return None, (f"prioritized planning: agent {i} (number {k + 1} in its order) found no "
                          "way around the paths before it")
        paths[i] = path
        res.reserve(path)
    return paths, ""  # type: ignore[return-value]
