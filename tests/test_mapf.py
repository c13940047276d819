"""Multi-agent path finding: every solution free of vertex and edge conflicts, CBS's optimum
equal to an independent brute force over joint states, the others never better than it, the
corridor swap prioritized planning cannot do and LaCAM and CBS can, and ``pathbot mapf``."""

from __future__ import annotations

import heapq
import itertools
import json
import subprocess
import sys

import pytest
from conftest import ROOT
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from pathbot.planning import Grid
from pathbot.planning.mapf import SOLVERS, conflicts, from_grid, solve, solve_instance

MAPF = ROOT.parent / "shared" / "benchmarks" / "mapf"


def brute_sum_of_costs(walls: list[list[bool]], starts, goals) -> int | None:
    """Dijkstra over joint states (every agent's cell, and which agents have finished: a
    finished agent stays at its goal and costs nothing more), from the definitions alone:
    4-neighbour moves or a wait, no two agents in one cell, no swap along an edge."""
    h, w = len(walls), len(walls[0])

    def moves(c):
        x, y = c
        for nx, ny in ((x, y), (x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
            if 0 <= nx < w and 0 <= ny < h and not walls[ny][nx]:
                yield nx, ny
    n = len(starts)
    # an agent that starts at its goal may still have to step aside: finished is a choice
    first = (tuple(starts), (False,) * n)
    best = {first: 0}
    heap = [(0, first)]
    while heap:
        d, (cfg, done) = heapq.heappop(heap)
        if d > best[(cfg, done)]:
            continue
        if all(done):
            return d
        # finish any subset of the agents standing on their goals, at no cost
        for k, (c, fin) in enumerate(zip(cfg, done)):
            if not fin and c == goals[k]:
                nd = done[:k] + (True,) + done[k + 1:]
                if best.get((cfg, nd), 1 << 30) > d:
                    best[(cfg, nd)] = d
                    heapq.heappush(heap, (d, (cfg, nd)))
        options = [[c] if fin else list(moves(c)) for c, fin in zip(cfg, done)]
        step = sum(1 for fin in done if not fin)
        for nxt in itertools.product(*options):
            if len(set(nxt)) < n:
                continue
            if any(nxt[i] == cfg[j] and nxt[j] == cfg[i] and i != j for i in range(n) for j in range(n)):
                continue
            state = (tuple(nxt), done)
            if best.get(state, 1 << 30) > d + step:
                best[state] = d + step
                heapq.heappush(heap, (d + step, state))
    return None


@st.composite
def instances(draw, max_agents: int = 3):
    w, h = draw(st.integers(2, 4)), draw(st.integers(2, 4))
    walls = [[draw(st.booleans()) and draw(st.booleans()) for _ in range(w)] for _ in range(h)]
    free = [(x, y) for y in range(h) for x in range(w) if not walls[y][x]]
    if len(free) < 4:  # room for two agents and a cell to pass by
        walls = [[False] * w for _ in range(h)]
        free = [(x, y) for y in range(h) for x in range(w)]
    n = draw(st.integers(2, min(max_agents, len(free) - 1)))
    starts = draw(st.permutations(free))[:n]
    goals = draw(st.permutations(free))[:n]
    return walls, list(starts), list(goals)


def grid_of(walls) -> Grid:
    return Grid.from_rows(["".join("#" if c else "." for c in row) for row in walls])


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(instances())
def test_every_solver_is_conflict_free_and_cbs_is_optimal_against_brute_force(case):
    walls, starts, goals = case
    grid = grid_of(walls)
    try:
        inst = from_grid(grid, starts, goals)
    except ValueError:  # a goal out of reach: not an instance
        return
    best = brute_sum_of_costs(walls, starts, goals)
    if best is None:  # no solution: LaCAM, complete, says so (CBS would search on)
        r = solve_instance(inst, "lacam", time_limit=20)
        assert not r.solved and "no solution" in r.reason, r
        return
    r = solve_instance(inst, "cbs", time_limit=20)
    assert r.solved and r.sum_of_costs == best, (r.sum_of_costs, best, r.reason)
    for name in SOLVERS:
        o = solve_instance(inst, name, time_limit=20)
        if o.solved:  # prioritized may fail; lacam is complete
            idx = {c: v for v, c in enumerate(inst.cells)}
            assert conflicts(inst, [[idx[c] for c in p] for p in o.paths]) == []
            assert o.sum_of_costs >= best
        else:
            assert not SOLVERS[name].complete, (name, o.reason)


CORRIDOR = ["#.###",
            "....."]


def test_a_swap_in_a_corridor_needs_the_alcove_prioritized_fails_lacam_and_cbs_do_not():
    grid = Grid.from_rows(CORRIDOR)
    starts, goals = [(0, 1), (4, 1)], [(4, 1), (0, 1)]
    assert not solve(grid, starts, goals, "prioritized").solved
    assert "prioritized planning" in solve(grid, starts, goals, "prioritized").reason
    for name in ("lacam", "cbs"):
        r = solve(grid, starts, goals, name)
        assert r.solved, r.reason
        assert (1, 0) in r.paths[0] or (1, 0) in r.paths[1]  # one of them steps into the alcove
    assert solve(grid, starts, goals, "cbs").sum_of_costs == brute_sum_of_costs(
        [[c == "#" for c in row] for row in CORRIDOR], starts, goals)


def test_an_unsolvable_swap_is_said_so_by_lacam_and_cbs_stops_at_its_time_limit():
    grid = Grid.from_rows(["...."])  # no alcove: two agents cannot pass each other
    r = solve(grid, [(0, 0), (3, 0)], [(3, 0), (0, 0)], "lacam", time_limit=5)
    assert not r.solved and "no solution" in r.reason, r.reason
    # CBS cannot prove there is none (its constraints can always grow): it says it ran out
    r = solve(grid, [(0, 0), (3, 0)], [(3, 0), (0, 0)], "cbs", time_limit=0.5)
    assert not r.solved and "time limit" in r.reason and r.elapsed_s < 5, r


def test_bad_instances_are_one_line_errors():
    grid = Grid.from_rows(["..#", "..."])
    for starts, goals, words in (([(2, 0)], [(0, 0)], "not a free cell"),
                                 ([(0, 0), (0, 0)], [(1, 0), (1, 1)], "share a start"),
                                 ([(0, 0)], [(9, 9)], "not a free cell")):
        with pytest.raises(ValueError, match=words):
            solve(grid, starts, goals)


def _write_scen(path, map_name, pairs, w, h):
    lines = ["version 1"] + [f"0\t{map_name}\t{w}\t{h}\t{s[0]}\t{s[1]}\t{g[0]}\t{g[1]}\t0" for s, g in pairs]
    path.write_text("\n".join(lines) + "\n")


def test_pathbot_mapf_prints_the_summary_and_writes_valid_paths(tmp_path):
    from pathbot.maps.movingai import save_map
    grid = Grid.from_rows(["........", ".##..##.", "........", ".##..##.", "........"])
    save_map(grid, tmp_path / "m.map")
    pairs = [((0, 0), (7, 4)), ((7, 0), (0, 4)), ((0, 4), (7, 0)), ((7, 4), (0, 0))]
    _write_scen(tmp_path / "m-random-1.scen", "m.map", pairs, 8, 5)
    p = subprocess.run([sys.executable, "-m", "pathbot.cli", "mapf", str(tmp_path / "m.map"), "--agents",
                        "4", "--gap", "--json", str(tmp_path / "out.json")], capture_output=True, text=True,
                       timeout=120)
    assert p.returncode == 0, p.stderr
    assert "solved        4 of 4" in p.stdout and "gap" in p.stdout
    out = json.loads((tmp_path / "out.json").read_text())
    inst = from_grid(grid, [s for s, _ in pairs], [g for _, g in pairs])
    idx = {c: v for v, c in enumerate(inst.cells)}
    assert conflicts(inst, [[idx[tuple(c)] for c in path] for path in out["paths"]]) == []
    assert out["sum_of_costs"] == sum(len(path) - 1 for path in out["paths"])
    bad = subprocess.run([sys.executable, "-m", "pathbot.cli", "mapf", str(tmp_path / "m.map"), "-n", "9"],
                         capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1 and "4 agents, not 9" in bad.stderr


@pytest.mark.skipif(not MAPF.is_dir(), reason="../shared/benchmarks/mapf is not present")
@pytest.mark.parametrize("name, agents", [("random-32-32-10", 100), ("room-32-32-4", 50),
                                          ("maze-32-32-2", 30), ("den312d", 100)])
def test_lacam_solves_the_movingai_mapf_scenarios_conflict_free(name, agents):
    from pathbot.maps.movingai import load_map, load_scenarios
    grid = load_map(MAPF / f"{name}.map")
    scens = load_scenarios(MAPF / f"{name}-random-1.scen")[:agents]
    r = solve(grid, [s.start for s in scens], [s.goal for s in scens], "lacam", time_limit=60)
    assert r.solved, r.reason  # solve() has checked it for conflicts
    inst = from_grid(grid, [s.start for s in scens], [s.goal for s in scens])
    alone = sum(inst.dist(i)[inst.starts[i]] for i in range(inst.agents))
    assert r.sum_of_costs >= alone  # never better than each agent alone


def test_pathbot_mapf_without_a_scenario_places_agents_at_random_the_same_for_a_seed():
    def run(seed: str) -> str:
        p = subprocess.run([sys.executable, "-m", "pathbot.cli", "mapf", "maps/warehouse.json", "-n", "20",
                            "--seed", seed], cwd=ROOT, capture_output=True, text=True, timeout=120)
        assert p.returncode == 0, p.stderr
        assert "placed at random (seed " + seed in p.stdout and "solved        20 of 20" in p.stdout
        return p.stdout.split("sum_of_costs")[1]
    assert run("3") == run("3")
    assert run("3") != run("4")
