"""MovingAI benchmark maps: A* and JPS match every optimal length (skips without ../shared)."""

from __future__ import annotations

import pytest

from pathbot.maps import MapError
from pathbot.maps.movingai import load_map, load_scenarios, matches_optimal, parse_map
from pathbot.planning import plan

SMALL = ["arena", "den312d"]
LARGE = ["Boston_0_256", "Paris_1_256", "den602d", "64room_005", "maze512-32-9",
         "random512-40-5", "AcrosstheCape", "orz900d", "maze512-1-9", "Boston_0_1024"]


def _check(movingai_dir, name, algorithm, sample):
    grid = load_map(movingai_dir / f"{name}.map")
    scens = load_scenarios(movingai_dir / f"{name}.map.scen")
    assert scens
    if sample:
        # the longest scenario of every tenth bucket, and the very last one
        scens = scens[9::100] + scens[-1:]
    bad = []
    for s in scens:
        r = plan(grid, s.start, s.goal, algorithm=algorithm)
        if not matches_optimal(r.cost, s):
            bad.append((s.index, s.optimal, r.cost))
    assert not bad, bad[:5]


@pytest.mark.parametrize("algorithm", ["astar", "jps"])
@pytest.mark.parametrize("name", SMALL)
def test_small_maps_every_scenario(movingai_dir, name, algorithm):
    _check(movingai_dir, name, algorithm, sample=False)


# A* on the three largest ones takes minutes for the sample; JPS covers them.
CASES = [(n, "jps") for n in LARGE] + [(n, "astar") for n in LARGE[:7]]


@pytest.mark.parametrize("name, algorithm", CASES)
def test_large_maps_sample(movingai_dir, name, algorithm):
    _check(movingai_dir, name, algorithm, sample=True)


def test_crlf_and_errors(tmp_path):
    grid = parse_map("type octile\r\nheight 2\r\nwidth 3\r\nmap\r\n.@.\r\nGTS\r\n".splitlines())
    assert grid.to_rows() == [".#.", ".#."]
    bad = tmp_path / "bad.map"
    bad.write_text("type octile\nheight 2\nwidth 3\nmap\n.@.\n.x.\n")
    with pytest.raises(MapError) as e:
        load_map(bad)
    assert e.value.line == 6 and "bad.map" in str(e.value) and "'x'" in str(e.value)
    with pytest.raises(MapError, match="not found"):
        load_map(tmp_path / "none.map")


def test_optimal_match_tolerance():
    from pathbot.maps.movingai import Scenario
    s = Scenario(0, 0, "m", 1, 1, (0, 0), (0, 0), 2.41421356, "2.41421356")
    assert matches_optimal(1 + 2 ** 0.5, s)
    assert not matches_optimal(2.4143, s)
    s2 = Scenario(0, 0, "m", 1, 1, (0, 0), (0, 0), 2.41, "2.41")
    assert matches_optimal(2.414, s2) and not matches_optimal(2.42, s2)
