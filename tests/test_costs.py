"""The cost layer in every map format: pathbot's JSON (a crash-safe companion file), ROS grey
levels, MovingAI swamp and water; and bad cost files as one-line errors."""

from __future__ import annotations

import json

import pytest

from pathbot.maps import MapError
from pathbot.maps.costs import SWAMP_COST, WATER_COST
from pathbot.maps.doc import MapDoc
from pathbot.maps.loader import load_any, save_any
from pathbot.maps.rosmap import MAX_GREY_COST, pixel_cost
from pathbot.planning import Grid, PlanOptions, plan


def weighted_doc() -> MapDoc:
    g = Grid(6, 4)
    g.set_blocked(2, 2)
    for x, c in enumerate([1, 2, 5, 9, 40, 255]):
        g.set_cost(x, 0, c)
    return MapDoc(grid=g, start=(0, 3), goal=(5, 3), cell_size=0.05)


def test_pathbot_maps_keep_their_costs(tmp_path):
    doc = weighted_doc()
    save_any(doc, tmp_path / "w.json")
    data = json.loads((tmp_path / "w.json").read_text())
    assert data["map"]["costs"] == "w.costs.txt" and len(data["map"]["costs_sha256"]) == 64
    assert (tmp_path / "w.costs.txt").read_text().splitlines()[0] == "1 2 5 9 40 255"
    back = load_any(tmp_path / "w.json")
    assert back.grid == doc.grid and back.grid.weighted
    # a uniform map writes no layer
    save_any(MapDoc(grid=Grid(3, 3), start=(0, 0), goal=(2, 2)), tmp_path / "u.json")
    assert "costs" not in json.loads((tmp_path / "u.json").read_text())["map"]


@pytest.mark.parametrize("text, message", [
    ("1 2 3 4 5 6\n" * 3, "3 rows of costs"),
    ("1 2 3 4 5\n" * 4, "5 costs in the row"),
    ("1 2 3 4 5 0\n" * 4, "cost '0' at column 6"),
    ("1 2 3 4 5 256\n" * 4, "cost '256'"),
    ("1 2 3 4 5 x\n" * 4, "cost 'x'"),
])
def test_a_bad_cost_layer_is_one_line_naming_the_file(tmp_path, text, message):
    save_any(weighted_doc(), tmp_path / "w.json")
    (tmp_path / "w.costs.txt").write_text(text)
    data = json.loads((tmp_path / "w.json").read_text())
    del data["map"]["costs_sha256"]
    (tmp_path / "w.json").write_text(json.dumps(data))
    with pytest.raises(MapError) as e:
        load_any(tmp_path / "w.json")
    assert "w.costs.txt" in str(e.value) and message in str(e.value) and "\n" not in str(e.value)


def test_ros_grey_levels_are_costs_in_scale_mode(tmp_path):
    assert pixel_cost(254, 255, 0, "scale", 0.196, 0.65) == 1
    assert pixel_cost(0, 255, 0, "scale", 0.196, 0.65) == 0
    mid = pixel_cost(150, 255, 0, "scale", 0.196, 0.65)
    assert 2 <= mid <= MAX_GREY_COST
    assert pixel_cost(150, 255, 0, "trinary", 0.196, 0.65) == 0  # unknown: a wall
    assert pixel_cost(50, 255, 0, "raw", 0.196, 0.65) > 1 and pixel_cost(101, 255, 0, "raw", 0.196, 0.65) == 0
    doc = weighted_doc()
    with pytest.raises(MapError, match="cannot hold this map's cell costs"):
        save_any(doc, tmp_path / "w.yaml")  # 255 has no grey level of its own
    assert not (tmp_path / "w.yaml").exists()
    doc.grid.set_cost(5, 0, MAX_GREY_COST)
    save_any(doc, tmp_path / "w.yaml")
    assert "mode: scale" in (tmp_path / "w.yaml").read_text()
    back = load_any(tmp_path / "w.yaml").grid
    assert [back.cost(x, 0) for x in range(6)] == [1, 2, 5, 9, 40, MAX_GREY_COST]
    assert not back.is_free(2, 2)


def test_movingai_swamp_and_water_are_costs(tmp_path):
    p = tmp_path / "t.map"
    p.write_text("type octile\nheight 1\nwidth 5\nmap\n.SW@.\n")
    g = load_any(p).grid
    assert [g.cost(x, 0) for x in range(3)] == [1, SWAMP_COST, WATER_COST] and not g.is_free(3, 0)
    from pathbot.maps.movingai import load_map
    bench = load_map(p)  # the benchmark's rules: S free, W a wall
    assert bench.is_free(1, 0) and not bench.is_free(2, 0) and not bench.weighted
    save_any(load_any(p), tmp_path / "t2.map")
    assert (tmp_path / "t2.map").read_text().splitlines()[-1] == ".SW@."


def test_a_weighted_map_plans_over_its_costs_end_to_end(tmp_path):
    doc = weighted_doc()
    save_any(doc, tmp_path / "w.json")
    back = load_any(tmp_path / "w.json")
    r = plan(back.grid, (0, 0), (5, 0), PlanOptions())
    assert r.found and r.cost > 5.0  # the expensive cells of row 0 are avoided or paid for
    assert (3, 0) not in r.path


@pytest.mark.parametrize("name", ["w.png", "w.txt", "w.map"])
def test_a_format_without_costs_refuses_to_lose_them(tmp_path, name):
    with pytest.raises(MapError) as e:
        save_any(weighted_doc(), tmp_path / name)
    assert "cannot hold this map's cell costs" in str(e.value) and str(tmp_path / name) in str(e.value)
    assert not (tmp_path / name).exists()
