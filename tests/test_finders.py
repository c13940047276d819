"""Every search against an independent brute force (tests/brute.py) on random small maps with
random costs, moves and corner rules; goal sets, tolerance, nearest and limits."""

from __future__ import annotations

import math

import pytest
from brute import brute_weighted, inflate_walls, legal_step, segment_hits_wall
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from pathbot.planning import Grid, NoPath, PlanOptions, plan
from pathbot.planning.searches import SEARCHES

# every search that says it is optimal is held to it (a new one is covered by its record)
OPTIMAL = sorted(s.name for s in SEARCHES.values() if s.optimal)


@st.composite
def maps(draw, max_size: int = 8):
    w, h = draw(st.integers(1, max_size)), draw(st.integers(1, max_size))
    density = draw(st.sampled_from([0.0, 0.2, 0.35]))
    walls = [[draw(st.floats(0, 1)) < density for _ in range(w)] for _ in range(h)]
    weighted = draw(st.booleans())
    costs = [[draw(st.integers(1, 6)) for _ in range(w)] for _ in range(h)] if weighted else None
    cells = st.tuples(st.integers(0, w - 1), st.integers(0, h - 1))
    start = draw(cells)
    goals = draw(st.lists(cells, min_size=1, max_size=3))
    for x, y in [start, *goals]:
        walls[y][x] = False
    return walls, costs, start, goals


def build(walls, costs) -> Grid:
    g = Grid.from_rows(walls)
    if costs:
        for y, row in enumerate(costs):
            for x, c in enumerate(row):
                g.set_cost(x, y, c)
    return g


def step_cost(costs, a, b):
    length = math.dist(a, b)
    if not costs:
        return length
    return length * (costs[a[1]][a[0]] + costs[b[1]][b[0]]) / 2


def check_grid_path(walls, costs, path, start, opts, cost):
    assert path[0] == start
    for a, b in zip(path, path[1:]):
        assert legal_step(walls, a, b, opts.diagonal, opts.corner_correction), (a, b)
    assert sum(step_cost(costs, a, b) for a, b in zip(path, path[1:])) == pytest.approx(cost, abs=1e-9)


options = st.builds(
    PlanOptions,
    heuristic=st.sampled_from(["octile", "euclidean", "manhattan", "chebyshev", "zero"]),
    diagonal=st.booleans(),
    corner_correction=st.booleans(),
    inflation=st.sampled_from([0.0, 0.0, 0.5]),
)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(maps(), options, st.sampled_from(OPTIMAL))
def test_every_optimal_search_finds_the_optimal_cost(case, opts, algorithm):
    walls, costs, start, goals = case
    opts = PlanOptions(**{**opts.__dict__, "algorithm": algorithm})
    grid = build(walls, costs)
    eff = inflate_walls(walls, opts.inflation)
    r = plan(grid, start, goals[0], opts, goals=goals[1:])
    usable = not eff[start[1]][start[0]] and not any(eff[y][x] for x, y in goals)
    dist = brute_weighted(eff, costs, [start], opts.diagonal, opts.corner_correction) if usable else {}
    best = min((dist.get(g, math.inf) for g in goals), default=math.inf)
    assert r.found == (best < math.inf), (r.reason, r.note)
    if not r.found:
        return
    assert r.reached in goals
    check_grid_path(eff, costs, r.path, start, opts, r.cost)
    if r.admissible:
        assert r.cost == pytest.approx(best, abs=1e-9)
    else:  # an inadmissible heuristic (manhattan on 8 moves): a real path, no shorter than the best
        assert r.cost >= best - 1e-9
    if grid.weighted and algorithm == "jps" and opts.diagonal and opts.corner_correction:
        assert r.algorithm == "astar" and "uniform costs" in r.note


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(maps(), st.booleans(), st.booleans(), st.sampled_from(["bfs", "greedy"]))
def test_bfs_and_greedy_find_a_real_path_when_there_is_one(case, diagonal, correction, algorithm):
    walls, costs, start, goals = case
    opts = PlanOptions(algorithm=algorithm, diagonal=diagonal, corner_correction=correction)
    r = plan(build(walls, costs), start, goals[0], opts, goals=goals[1:])
    dist = brute_weighted(walls, costs, [start], diagonal, correction)
    best = min(dist.get(g, math.inf) for g in goals)
    assert r.found == (best < math.inf)
    if r.found:
        check_grid_path(walls, costs, r.path, start, opts, r.cost)
        assert r.cost >= best - 1e-9
        uniform = not build(walls, costs).weighted
        if algorithm == "bfs" and not diagonal and uniform:
            assert r.admissible and r.cost == pytest.approx(best)
        elif algorithm == "bfs" and not uniform:
            assert r.algorithm == "astar" and "BFS is for uniform costs" in r.note
        else:
            assert not r.admissible


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(maps(), st.booleans(), st.sampled_from(["theta", "lazy-theta"]), st.sampled_from([0.0, 0.5]))
def test_any_angle_paths_are_clear_and_never_longer_than_the_8_grid(case, correction, algorithm, inflation):
    walls, costs, start, goals = case
    opts = PlanOptions(algorithm=algorithm, corner_correction=correction, inflation=inflation)
    r = plan(build(walls, costs), start, goals[0], opts, goals=goals[1:])
    eff = inflate_walls(walls, inflation)
    usable = not eff[start[1]][start[0]] and not any(eff[y][x] for x, y in goals)
    dist = brute_weighted(eff, costs, [start], True, correction) if usable else {}
    best = min((dist.get(g, math.inf) for g in goals), default=math.inf)
    assert r.found == (best < math.inf)
    if not r.found:
        return
    assert not r.admissible  # any-angle: not the grid graph's optimum
    assert r.cost <= best + 1e-9
    for a, b in zip(r.path, r.path[1:]):
        assert not segment_hits_wall(eff, a, b, correction), (a, b)
    if not costs:
        assert r.cost == pytest.approx(sum(math.dist(a, b) for a, b in zip(r.path, r.path[1:])))


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(maps(), st.sampled_from([0.5, 1.0, 1.5, 2.5]), st.sampled_from(["astar", "bidir-astar", "theta"]))
def test_a_tolerance_reaches_the_cheapest_cell_that_close(case, tolerance, algorithm):
    walls, costs, start, goals = case
    goal = goals[0]
    r = plan(build(walls, costs), start, goal, PlanOptions(algorithm=algorithm, tolerance=tolerance))
    dist = brute_weighted(walls, costs, [start], True, True)
    near = [c for c in dist if math.dist(c, goal) <= tolerance + 1e-9]
    best = min(dist[c] for c in near)
    assert r.found == (best < math.inf)
    if r.found:
        assert math.dist(r.reached, goal) <= tolerance + 1e-9
        if algorithm != "theta":
            assert r.cost == pytest.approx(best, abs=1e-9)
        else:
            assert r.cost <= best + 1e-9


def test_nearest_plans_to_the_reachable_cell_nearest_the_goal():
    walls = Grid.from_rows(["....#...",
                            "....#...",
                            "....#..."])
    r = plan(walls, (0, 1), (6, 1), PlanOptions())
    assert not r.found and r.reason == NoPath.UNREACHABLE
    r = plan(walls, (0, 1), (6, 1), PlanOptions(nearest=True))
    assert r.found and r.reached == (3, 1)
    assert "nearest reachable cell 3,1" in r.note and "another connected region" in r.note
    on_wall = plan(walls, (0, 1), (4, 1), PlanOptions(nearest=True))
    assert on_wall.found and on_wall.reached == (3, 1) and "on a wall" in on_wall.note


def test_several_goals_plan_to_the_nearest_one():
    g = Grid(20, 3)
    r = plan(g, (10, 1), (0, 1), PlanOptions(), goals=[(19, 1), (13, 2)])
    assert r.reached == (13, 2)


@pytest.mark.parametrize("algorithm", ["astar", "dijkstra", "jps", "bfs", "greedy", "bidir-astar",
                                       "bidir-dijkstra", "ida", "theta", "lazy-theta"])
def test_limits_end_a_search_with_the_reason(algorithm):
    n = 12 if algorithm == "ida" else 60  # IDA* repeats its rounds: a small map
    g = Grid(n, n)
    for y in range(n - 1):
        g.set_blocked(n // 2, y)
    r = plan(g, (0, 0), (n - 1, 0), PlanOptions(algorithm=algorithm, max_expansions=50))
    assert not r.found and r.reason == NoPath.SEARCH_LIMIT and r.reason.value == "search limit"
    assert "50 expansions" in r.note and r.expanded == 50  # what it did, not 0
    ok = plan(g, (0, 0), (n - 1, 0), PlanOptions(algorithm=algorithm, max_expansions=10**7,
                                                  time_limit=60))
    assert ok.found


def test_a_time_limit_ends_ida_star():
    g = Grid(120, 120)
    for y in range(119):
        g.set_blocked(60, y)
    r = plan(g, (0, 60), (119, 60), PlanOptions(algorithm="ida", time_limit=0.2))
    assert r.reason == NoPath.SEARCH_LIMIT and "0.2 s" in r.note and r.expanded > 0


def test_weighted_costs_steer_the_path_around_a_swamp():
    g = Grid(11, 5)
    for y in range(5):
        for x in range(3, 8):
            g.set_cost(x, y, 9)
    for y in range(4):
        g.set_cost(5, y, 9)
    g.set_cost(5, 4, 1)
    for x in range(3, 8):
        g.set_cost(x, 4, 1)
    straight = plan(g, (0, 2), (10, 2), PlanOptions())
    assert (5, 4) in straight.path  # around through the cheap row, not through the swamp
    uniform = plan(Grid(11, 5), (0, 2), (10, 2), PlanOptions())
    assert straight.cost > uniform.cost


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(maps(), st.booleans())
def test_dstar_lite_uses_the_costs(case, diagonal):
    from pathbot.planning.dstar_lite import DStarLite
    walls, costs, start, goals = case
    d = DStarLite(build(walls, costs), start, goals[0], PlanOptions(diagonal=diagonal))
    path, cost, _ = d.plan()
    best = brute_weighted(walls, costs, [start], diagonal, True).get(goals[0], math.inf)
    assert (cost is not None) == (best < math.inf)
    if cost is not None:
        assert cost == pytest.approx(best, abs=1e-9)
        assert sum(step_cost(costs, a, b) for a, b in zip(path, path[1:])) == pytest.approx(cost, abs=1e-9)


def test_of_several_goals_the_unusable_ones_are_left_out_and_said():
    g = Grid.from_rows(["..........",
                        "....#.....",
                        ".........."])
    r = plan(g, (0, 0), (4, 1), PlanOptions(), goals=[(9, 2), (20, 0)])
    assert r.found and r.reached == (9, 2)
    assert "goal 4,1 is on a wall" in r.note and "goal 20,0 is off the grid" in r.note
    wide = Grid.from_rows(["..........", "..........", "....#.....", "..........", ".........."])
    r = plan(wide, (0, 0), (5, 2), PlanOptions(inflation=0.8), goals=[(9, 0)])
    assert r.found and r.reached == (9, 0) and "5,2 is inside the inflation" in r.note
    only = plan(g, (0, 0), (4, 1), PlanOptions())
    assert not only.found and only.reason == NoPath.GOAL_BLOCKED


@pytest.mark.parametrize("algorithm", ["theta", "lazy-theta"])
def test_lazy_theta_queues_a_cell_again_when_its_line_proves_blocked(algorithm):
    # found by hypothesis in CI: Lazy Theta* assumed the line (7,0)-(5,1), found it blocked on
    # expansion, took the dear diagonal through the cost-4 cell and stopped at 6.04 > 6.0
    walls = [[True] * 5 + [False] * 3, [True] * 5 + [False, True, True]] + [[True] * 8] * 4
    costs = [[1] * 8 for _ in range(6)]
    costs[0][6] = 4
    r = plan(build(walls, costs), (7, 0), (5, 1), PlanOptions(algorithm=algorithm, corner_correction=False))
    assert r.cost == pytest.approx(6.0)
    assert r.path == [(7, 0), (5, 0), (5, 1)]


def test_lazy_theta_never_lets_an_expanded_cells_cost_rise():
    # found by hypothesis: a cell expanded once, reopened along an unchecked line that proved
    # blocked, rose above the cost its children were built on: a 6.83 path reported as 6.65
    walls = [[True] * 7, [False] + [True] * 6, [False] + [True] * 6, [True, False, False] + [True] * 4,
             [True, True, False, False, False, False, True], [True] * 7]
    r = plan(build(walls, None), (5, 4), (0, 1), PlanOptions(algorithm="lazy-theta", corner_correction=False))
    assert r.cost == pytest.approx(sum(math.dist(a, b) for a, b in zip(r.path, r.path[1:])))
    assert r.cost == pytest.approx(6.650281539872885)


def test_every_search_record_reaches_the_planner_the_panel_and_the_cli():
    """A search is one record: plan() runs it, the panel lists its label, the CLI its name."""
    from pathbot.app.panel import ALGORITHMS as PANEL
    from pathbot.cli import build_parser
    assert set(OPTIMAL) >= {"astar", "dijkstra", "jps", "ida"}
    walls = [[False] * 6 for _ in range(5)]
    walls[2][1:5] = [True] * 4
    for s in SEARCHES.values():
        assert PANEL[s.label] == s.name
        assert build_parser().parse_args(["plan", "maps/m02.json", "-a", s.name]).algorithm == s.name
        r = plan(build(walls, None), (0, 0), (5, 4), PlanOptions(algorithm=s.name))
        assert r.found and r.algorithm == s.name, (s.name, r.note)
        assert r.admissible == s.is_optimal(PlanOptions(), False)
        if s.any_angle:
            assert r.cost <= math.dist((0, 0), (5, 4)) + 2.0
