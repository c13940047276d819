"""pathbot generate (recursive-division mazes, rooms, random maps) and pathbot scen."""

from __future__ import annotations

import subprocess
import sys

import pytest
from conftest import ROOT

from pathbot.maps.generate import generate
from pathbot.maps.loader import load_any
from pathbot.maps.movingai import load_map, load_scenarios, matches_optimal
from pathbot.planning import PlanOptions, plan


def free_cells(grid):
    return [(x, y) for y in range(grid.height) for x in range(grid.width) if grid.is_free(x, y)]


def four_edges(grid):
    return sum(1 for x, y in free_cells(grid) for nb in ((x + 1, y), (x, y + 1)) if grid.is_free(*nb))


@pytest.mark.parametrize("w, h, seed", [(21, 21, 0), (31, 17, 5), (40, 9, 2), (3, 3, 1)])
def test_a_maze_is_perfect_one_way_between_any_two_cells(w, h, seed):
    g = generate("maze", w, h, seed=seed).grid
    cells = free_cells(g)
    # connected and a tree in the 4-neighbour graph: edges = cells - 1
    assert four_edges(g) == len(cells) - 1
    start = cells[0]
    for c in cells[:: max(1, len(cells) // 15)]:
        assert plan(g, start, c, PlanOptions(diagonal=False)).found


def test_the_same_seed_makes_the_same_map():
    a = generate("rooms", 40, 30, seed=7).grid
    assert a == generate("rooms", 40, 30, seed=7).grid
    assert a != generate("rooms", 40, 30, seed=8).grid


def test_rooms_are_joined_and_random_has_its_density():
    doc = generate("rooms", 60, 40, seed=1, room=6)
    assert plan(doc.grid, doc.start, doc.goal, PlanOptions()).found
    r = generate("random", 100, 100, density=0.3, seed=3).grid
    share = 1 - len(free_cells(r)) / 10000
    assert 0.27 < share < 0.33
    with pytest.raises(ValueError, match="density"):
        generate("random", 10, 10, density=1.0)


def test_scen_writes_scenarios_bench_matches(tmp_path):
    run = lambda *a: subprocess.run([sys.executable, "-m", "pathbot.cli", *a], cwd=ROOT,  # noqa: E731
                                    capture_output=True, text=True, timeout=120)
    p = run("generate", "random", "48", "32", str(tmp_path / "r.json"), "--density", "0.2", "--seed", "4")
    assert p.returncode == 0, p.stderr
    p = run("scen", str(tmp_path / "r.json"), str(tmp_path / "r.scen"), "--per-bucket", "5")
    assert p.returncode == 0 and "scenarios on" in p.stdout, p.stderr
    scens = load_scenarios(tmp_path / "r.scen")
    assert len({s.bucket for s in scens}) >= 5 and all(s.bucket == int(s.optimal // 4) for s in scens)
    grid = load_map(tmp_path / "r.map")
    assert grid == load_any(tmp_path / "r.json").grid
    for s in scens[::7]:
        assert matches_optimal(plan(grid, s.start, s.goal, PlanOptions(algorithm="dijkstra")).cost, s)
    p = run("bench", str(tmp_path / "r.map"), str(tmp_path / "r.scen"), "-q")
    assert f"matched    {len(scens)} of {len(scens)}" in p.stdout
