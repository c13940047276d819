"""Jump Point Search (Harabor and Grastien 2011), no-corner-cutting form, 8-connected.

A diagonal step needs both orthogonal cells it passes to be free, as in the
MovingAI convention. Successors follow the canonical order of that rule, diagonal
moves before straight ones: after a diagonal move a node keeps its two components
and the diagonal; after a straight move it keeps straight on, plus a side move and
the diagonal towards that side only where the side cell is free and the one behind
it is blocked (a forced neighbour). Every pruned move has an equally short
diagonal-first alternative, so JPS returns the same cost as A* (the property tests
check it against an independent search). A diagonal jump does not queue the cells where
its straight scans find jump points (intermediate nodes, Harabor and Grastien 2014): it
files those jump points itself, with the ray cell as their parent, and goes on; on random
25 % maps that expands a third fewer nodes.

Straight jumps never loop over cells in Python: the per-grid index (gridindex)
marks the cells where a jump along a row must stop, and a jump is one
``bytes.find``; columns are rows of a transposed copy. As in A*, the loop is
generated once per heuristic with every jump inline.
"""

from __future__ import annotations

import textwrap
from array import array
from functools import cache
from heapq import heappop, heappush

from .grid import Grid
from .gridindex import DIRECTIONS, jump_index
from .heuristics import SQRT2
from .searchcode import LOOP_CONSISTENT, LOOP_GENERAL, parent_chain, relax, search_kind, setup

# Headings are move numbers (gridindex.DIRECTIONS); 8 = none, the start.
_BIT = {d: i for i, d in enumerate(DIRECTIONS)}


@cache
def _successors() -> list[tuple[int, ...]]:
    """Canonical successor headings, indexed by heading * 256 + the neighbourhood byte.

    After a diagonal move: its two components where free, and the diagonal where both are.
    After a straight move: straight on where free, and on each side whose cell is free
    while the cell behind it is blocked (a forced neighbour), that side and the diagonal
    towards it. Heading 8 is the start, which expands every direction.
    """
    table: list[tuple[int, ...]] = []
    for dx, dy in DIRECTIONS:
        for code in range(256):
            free = {d: code >> i & 1 for d, i in _BIT.items()}
            out: list[tuple[int, int]] = []
            if dx and dy:
                out += [(0, dy)] if free[0, dy] else []
                out += [(dx, 0)] if free[dx, 0] else []
                out += [(dx, dy)] if free[0, dy] and free[dx, 0] else []
            else:
                out += [(dx, dy)] if free[dx, dy] else []
                for sx, sy in ((dy, dx), (-dy, -dx)):  # the two sides
                    if free[sx, sy] and not free[sx - dx, sy - dy]:
                        out += [(sx, sy)]
                        out += [(dx + sx, dy + sy)] if free[dx, dy] else []
            table.append(tuple(_BIT[d] for d in out))
    table += [tuple(range(8))] * 256
    return table


_HEAD = '''
def search(cells, nbhd, tcells, fwd, back, tfwd, tback, start, goal, stride, tstride, a, b, k):
    size = len(cells)
{SETUP}
    heading = bytearray(b"\\x08") * size
    tgoal = gx * tstride + gy
    efind, wfind, sfind, nfind = fwd.find, back.rfind, tfwd.find, tback.rfind
    S, N = stride, -stride
    SE, NE, SW, NW = stride + 1, 1 - stride, stride - 1, -stride - 1
    TSE, TNE, TSW, TNW = tstride + 1, tstride - 1, 1 - tstride, -tstride - 1
'''

_BODY = '''
        hd = heading[cur]
        cy, cx = divmod(cur, stride)
        tcur = cx * tstride + cy
        dirs = succ[hd << 8 | nbhd[cur]]
        for d in dirs:
{JUMPS}
{RELAX}
    return None, None, expanded
'''

# Straight jumps: one find in the stop row; the goal stops a jump that passes it.
_STRAIGHT = {
    0: '''nb = cur + 1 if fwd[cur + 1] else efind(1, cur + 2)
if cur < goal < nb:
    nb = goal
elif not cells[nb]:
    continue
ng = gc + (nb - cur)''',
    1: '''nb = cur - 1 if back[cur - 1] else wfind(1, 0, cur - 1)
if nb < goal < cur:
    nb = goal
elif not cells[nb]:
    continue
ng = gc + (cur - nb)''',
    2: '''t = tcur + 1 if tfwd[tcur + 1] else sfind(1, tcur + 2)
if tcur < tgoal < t:
    t = tgoal
elif not tcells[t]:
    continue
ng = gc + (t - tcur)
nb = cur + (t - tcur) * stride''',
    3: '''t = tcur - 1 if tback[tcur - 1] else nfind(1, 0, tcur - 1)
if t < tgoal < tcur:
    t = tgoal
elif not tcells[t]:
    continue
ng = gc + (tcur - t)
nb = cur - (tcur - t) * stride''',
}

# A diagonal jump steps while both cells it passes are free. Where a straight scan along
# either of its components finds a jump point (or the goal), the ray cell is not queued as
# an intermediate node, to be expanded later only to repeat those scans: it takes its cost
# and parent at once, the scans' jump points are filed with it as their parent, and the ray
# goes on (Harabor and Grastien 2014, "Improving Jump Point Search"). A ray cell already
# reached as cheaply another way ends the ray, as its queued node would have: that way
# scans on. The cells a step looks at come from the neighbourhood byte: one lookup for all
# three.
_DIAGONAL = '''p = cur
t = tcur
steps = 0
n = nbhd[p]
while n & {M} == {M}:
    p += {XY}
    t += {TXY}
    steps += 1
    if p == goal:
        nb = p
        ng = gc + steps * SQRT2
        {RELAX_GOAL}
        break
    n = nbhd[p]
    found = 0
    if n & {BX}:
        {HSCAN}
    if n & {BY}:
        {VSCAN}
    if found:
        gp = gc + steps * SQRT2
        if gp >= g[p]:
            break
        g[p] = gp
        parent[p] = cur
        heading[p] = d
        if found & 1:
            {HGEN}
        if found & 2:
            {VGEN}
continue'''

# The scans from a ray cell p: q (a row index) and u (a column index of the transposed
# copy) are the jump point found, or the goal where the scan passes it. A scan that stops
# at once (the next cell is a stop: common among scattered walls) skips the find.
_SCAN = """{V} = {FIND}
if {BETWEEN}:
    {V} = {GOAL}
    found |= {BIT}
elif {CELLS}[{V}]:
    found |= {BIT}"""


def _scan(v: str, find: str, between: str) -> str:
    """A scan from the ray cell setting ``v`` (q along the row, u along the column)."""
    goal, cells, bit = ("goal", "cells", "1") if v == "q" else ("tgoal", "tcells", "2")
    return (_SCAN.replace("{V}", v).replace("{FIND}", find).replace("{BETWEEN}", between)
            .replace("{GOAL}", goal).replace("{CELLS}", cells).replace("{BIT}", bit))


_HSCAN = {1: _scan("q", "p + 1 if fwd[p + 1] else efind(1, p + 2)", "p < goal < q"),
          -1: _scan("q", "p - 1 if back[p - 1] else wfind(1, 0, p - 1)", "q < goal < p")}
_VSCAN = {1: _scan("u", "t + 1 if tfwd[t + 1] else sfind(1, t + 2)", "t < tgoal < u"),
          -1: _scan("u", "t - 1 if tback[t - 1] else nfind(1, 0, t - 1)", "u < tgoal < t")}
_HSTEP = {1: "nb = q\nng = gp + (q - p)", -1: "nb = q\nng = gp + (p - q)"}
_VSTEP = {1: "nb = p + (u - t) * stride\nng = gp + (u - t)",
          -1: "nb = p - (t - u) * stride\nng = gp + (t - u)"}


def _block(code: str, spaces: int) -> str:
    pad = " " * spaces
    return "\n".join(pad + line for line in code.splitlines())


def _jump(d: int, heuristic: str, consistent: bool) -> str:
    """The code that sets ``nb`` and ``ng`` for a straight jump in direction ``d`` (or
    continues); a diagonal jump files what it finds itself and continues."""
    if d < 4:
        return _STRAIGHT[d]
    dx, dy = DIRECTIONS[d]
    name = ("S" if dy > 0 else "N") + ("E" if dx > 0 else "W")
    bx, by = 1 << _BIT[dx, 0], 1 << _BIT[0, dy]

    def filed(step: str, parent: str, head: str) -> str:
        code = relax(heuristic, "ng", consistent, f"heading[nb] = {head}", parent=parent)
        return _block(step + "\n" + textwrap.dedent(code).strip("\n"), 12).strip()

    return _DIAGONAL.format(
        M=str(bx | by | 1 << d), BX=str(bx), BY=str(by), XY=name, TXY="T" + name,
        HSCAN=_block(_HSCAN[dx], 8).strip(), VSCAN=_block(_VSCAN[dy], 8).strip(),
        RELAX_GOAL=_block(textwrap.dedent(relax(heuristic, "ng", consistent, "heading[nb] = d"))
                          .strip("\n"), 8).strip(),
        HGEN=filed(_HSTEP[dx], "p", str(_BIT[dx, 0])), VGEN=filed(_VSTEP[dy], "p", str(_BIT[0, dy])))


def _dispatch(ds: range, spaces: int, heuristic: str, consistent: bool) -> str:
    """The jumps for headings ``ds`` as a binary decision on d (3 tests, not up to 8)."""
    pad = " " * spaces
    if len(ds) == 1:
        return _block(_jump(ds[0], heuristic, consistent), spaces)
    mid = ds[len(ds) // 2]
    lo, hi = (_dispatch(part, spaces + 4, heuristic, consistent)
              for part in (ds[:len(ds) // 2], ds[len(ds) // 2:]))
    return f"{pad}if d < {mid}:\n{lo}\n{pad}else:\n{hi}"


@cache
def _compile(heuristic: str, consistent: bool):
    """Build the search function for one heuristic."""
    jumps = [_dispatch(range(8), 12, heuristic, consistent)]
    src = (_HEAD.replace("{SETUP}", setup(heuristic))
           + (LOOP_CONSISTENT if consistent else LOOP_GENERAL)
           + _BODY.replace("{JUMPS}", "\n".join(jumps))
           .replace("{RELAX}", relax(heuristic, "ng", consistent, "heading[nb] = d")))
    scope = {"heappush": heappush, "heappop": heappop, "SQRT2": SQRT2, "array": array, "succ": _successors()}
    exec(compile(src, f"<jps {heuristic} cons={consistent}>", "exec"), scope)
    return scope["search"]


def _variant(heuristic: str, weight: float, d1: float, d2: float):
    return _compile(*search_kind(heuristic, weight, True, d1, d2))


def prepare(heuristic: str, weight: float, d1: float = 1.0, d2: float = SQRT2) -> None:
    """Build (once) the search function these options will use."""
    _variant(heuristic, weight, d1, d2)


def jps_search(grid: Grid, start: int, goal: int, heuristic: str, weight: float,
               d1: float = 1.0, d2: float = SQRT2) -> tuple[list[int], float | None, list[int]]:
    """Search from flat index ``start`` to ``goal``; returns (path, cost, expanded order)."""
    search = _variant(heuristic, weight, d1, d2)
    k = float(weight)
    parent, cost, expanded = search(grid.cells, *jump_index(grid), start, goal, grid.stride,
                                    grid.height + 2, k * d1, k * (d2 - 2.0 * d1), k)
    if parent is None:
        return [], None, expanded
    return _expand_path(parent, start, goal, grid.stride), cost, expanded


def _sign(v: int) -> int:
    return (v > 0) - (v < 0)


def _expand_path(parent: list[int], start: int, goal: int, stride: int) -> list[int]:
    """Cells of the path, filling in the straight or diagonal runs between jump points."""
    points = parent_chain(parent, start, goal)
    path = [points[0]]
    for a, b in zip(points, points[1:]):
        ay, ax = divmod(a, stride)
        by, bx = divmod(b, stride)
        step = _sign(bx - ax) + _sign(by - ay) * stride
        n = a
        while n != b:
            n += step
            path.append(n)
    return path
