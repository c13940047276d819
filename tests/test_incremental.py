"""Incremental updates of what the searches derive from a grid, against full rebuilds."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from pathbot.planning import Grid, PlanOptions, plan
from pathbot.planning.grid import changed_indices
from pathbot.planning.gridindex import jump_index
from pathbot.planning.incremental import apply_cells
from pathbot.planning.inflate import inflate
from pathbot.planning.planner import inflated_grid


@st.composite
def grids_and_edits(draw):
    w, h = draw(st.integers(2, 24)), draw(st.integers(2, 24))
    walls = draw(st.lists(st.booleans(), min_size=w * h, max_size=w * h))
    g = Grid.from_blocked(w, h, [(i % w, i // w) for i, b in enumerate(walls) if b])
    n = draw(st.integers(1, 6))
    edits = [(draw(st.integers(0, w - 1)), draw(st.integers(0, h - 1)), draw(st.booleans()))
             for _ in range(n)]
    return g, edits


@settings(max_examples=150, deadline=None)
@given(grids_and_edits(), st.floats(0.3, 2.6), st.booleans())
def test_apply_cells_matches_a_full_rebuild(case, radius, edge):
    g, edits = case
    jump_index(g)  # the caches an editor session has built
    work = inflated_grid(g, radius, edge)
    jump_index(work)
    new = g.copy()
    for x, y, wall in edits:
        new.set_blocked(x, y, wall)
    changed = apply_cells(g, new.cells)
    assert g.cells == new.cells and len(changed) <= len(edits)
    fresh = new.copy()
    assert jump_index(g) == jump_index(fresh)  # carried, not rebuilt
    assert inflated_grid(g, radius, edge) is work  # the same copy, brought up to date
    assert work.cells == inflate(fresh, radius, edge).cells
    assert jump_index(work) == jump_index(inflate(fresh, radius, edge))


def test_the_caches_are_carried_not_rebuilt(monkeypatch):
    import pathbot.planning.gridindex as gi
    g = Grid(64, 64)
    opts = PlanOptions(algorithm="jps", inflation=1.0)
    plan(g, (1, 1), (60, 60), opts)
    calls = []
    real = gi.transpose
    monkeypatch.setattr(gi, "transpose", lambda grid: calls.append(1) or real(grid))
    new = g.copy()
    for x in range(10, 20):
        new.set_blocked(x, 30)
    apply_cells(g, new.cells)
    r = plan(g, (1, 1), (60, 60), opts)
    assert calls == []  # neither the grid's nor the inflated copy's index was rebuilt
    assert r.cost == plan(new, (1, 1), (60, 60), opts).cost


def test_big_changes_drop_the_caches():
    g = Grid(20, 20)
    jump_index(g)
    new = Grid.from_blocked(20, 20, [(x, y) for x in range(20) for y in range(0, 20, 2)])  # 200
    apply_cells(g, new.cells)
    assert g._derived is None and jump_index(g) == jump_index(new)


def test_changed_indices():
    a = bytes(10)
    b = bytearray(a)
    b[3] = 1
    b[7] = 5
    assert changed_indices(a, b) == [3, 7] and changed_indices(a, a) == []
