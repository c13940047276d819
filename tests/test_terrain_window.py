"""The window's new planner choices and the terrain brush, driven with real events: the
objective, the algorithm list, goal tolerance and limits, cost painting (keys 1-9) with its
colours, undo and save, and Generate."""

from __future__ import annotations

import pygame
from gui import Driver, shown

from pathbot.app import colors as C
from pathbot.maps.loader import load_any
from pathbot.planning import NoPath


def planned(window, m02):
    """The window on ``m02`` with its path found by a click on Find path."""
    app, d = window(m02)
    d.frames(2)
    d.click(app.panel.find)
    d.settle()
    return app, d


def test_the_fastest_objective_and_every_algorithm_are_in_the_panel(window, m02):
    app, d = planned(window, m02)
    shortest = app.plans.result
    assert shortest.options.objective == "length" and "drive" in shown(app.panel.readout[2])
    d.choose(app.panel.objective, "Fastest")
    d.settle()
    fast = app.plans.result
    assert fast.options.objective == "time" and fast.found
    assert fast.drive_time["time"] < fast.drive_time["length"]
    for name, algorithm in (("Theta*", "theta"), ("Bidirectional A*", "bidir-astar"), ("BFS", "bfs")):
        d.choose(app.panel.objective, "Shortest")
        d.choose(app.panel.algorithm, name)
        d.settle()
        assert app.plans.result.algorithm == algorithm and app.plans.result.found


def test_tolerance_and_limits_from_the_panel(window, m02):
    app, d = planned(window, m02)
    d.type_into(app.panel.tolerance, "4")
    d.settle()
    r = app.plans.result
    gx, gy = app.document.doc.goal
    assert r.found and r.options.tolerance == 4
    assert (r.reached[0] - gx) ** 2 + (r.reached[1] - gy) ** 2 <= 16
    d.type_into(app.panel.tolerance, "0")
    d.type_into(app.panel.max_expansions, "20")
    d.settle()
    assert not app.plans.result.found and app.plans.result.reason == NoPath.SEARCH_LIMIT
    assert "search limit" in app.status
    d.type_into(app.panel.max_expansions, "x")
    d.settle()
    assert app.status_error and "not 'x'" in app.status


def test_keys_pick_a_cost_brush_that_paints_colours_and_steers_the_plan(window, m02):
    app, d = planned(window, m02)
    before = app.plans.result.cost
    path = list(app.plans.result.path)
    d.key(pygame.K_9, char="9")
    assert app.editor.terrain.level == 9 and "cost 9" in app.status
    a, b = path[len(path) // 3], path[2 * len(path) // 3]
    d.drag(d.cell_pos(*a), d.cell_pos(*b))
    d.settle()
    g = app.document.doc.grid
    assert g.weighted and g.cost(*a) == 9 and g.is_free(*a)
    r = app.plans.result
    painted = {(x, y) for y in range(g.height) for x in range(g.width) if g.cost(x, y) == 9}
    assert r.found and (r.cost > before or not painted & set(r.path))  # paid for, or walked around
    assert r.cost >= before
    tints = (C.I_COST[9], C.EXPLORED_OVER[C.I_COST[9]], C.I_PATH)  # its level, explored or not
    assert app.view.index[a[1] * g.width + a[0]] in tints
    # right-drag erases the cost back to 1
    d.key(pygame.K_3, char="3")
    d.drag(d.cell_pos(*a), d.cell_pos(*a), button=3)
    assert g.cost(*a) == 1
    # undo brings the cost back; save writes the layer; it loads again
    d.key(pygame.K_z, mod=pygame.KMOD_CTRL)
    assert app.document.doc.grid.cost(*a) == 9
    d.key(pygame.K_s, mod=pygame.KMOD_CTRL)
    assert (m02.parent / "m02.costs.txt").exists()
    assert load_any(m02).grid.cost(*a) == 9
    d.key(pygame.K_0, char="0")
    assert app.editor.terrain.level is None and "walls" in app.status


def test_a_cost_stroke_across_a_wall_leaves_the_wall(window, m02):
    """A cost brush used to turn every wall it crossed into a free cell (and robot-sim got
    the holes); it changes the costs of free cells only."""
    app, d = planned(window, m02)
    g = app.document.doc.grid
    wx, y = next((x, y) for y in range(1, g.height - 1) for x in range(3, g.width - 3)
                 if not g.is_free(x, y) and g.is_free(x - 1, y) and g.is_free(x + 1, y))
    d.key(pygame.K_5, char="5")
    d.drag(d.cell_pos(wx - 1, y), d.cell_pos(wx + 1, y))
    d.settle()
    assert not g.is_free(wx, y)  # still a wall
    assert g.cost(wx - 1, y) == 5 and g.cost(wx + 1, y) == 5
    d.key(pygame.K_KP2, char="²")  # a digit that is not 0-9: not a brush, and no error
    assert app.editor.terrain.level == 5


def test_generate_makes_a_maze_of_the_panel_size(window, m02):
    app, d = window(m02)
    d.frames(2)
    d.type_into(app.panel.new_w, "31")
    d.type_into(app.panel.new_h, "21")
    d.choose(app.panel.generator, "Maze")
    d.click(app.panel.generate)
    d.settle()
    g = app.document.doc.grid
    assert (g.width, g.height) == (31, 21) and g.has_walls()
    assert app.plans.result is not None and app.plans.result.found and app.document.doc.path is None
    first = g.to_rows()
    d.click(app.panel.generate)
    d.settle()
    assert app.document.doc.grid.to_rows() != first  # a new seed each press


def test_shift_click_adds_goals_and_the_plan_goes_to_the_nearest(window, m02):
    app, d = planned(window, m02)
    far = app.plans.result.cost
    near = app.plans.result.path[8]  # on the way: free for the body, and nearer than the goal
    shift_click(d, near)
    assert app.editor.extra_goals == [near]
    r = app.plans.result
    assert r.found and r.reached == near and r.cost < far
    shift_click(d, near)
    assert app.editor.extra_goals == [] and app.plans.result.reached == app.document.doc.goal


def shift_click(d: Driver, cell) -> None:
    """A click with Shift held (pygame reads the held modifiers when the event comes)."""
    pygame.key.set_mods(pygame.KMOD_SHIFT)
    try:
        d.click_at(d.cell_pos(*cell))
    finally:
        pygame.key.set_mods(0)
    d.settle()
