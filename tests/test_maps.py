"""Map files: one loader, one error type with file and line, round trips, atomic saves."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from pathbot.maps import MapError
from pathbot.maps.doc import MapDoc, RobotParams
from pathbot.maps.loader import load_any, save_any
from pathbot.maps.mapfile import save_json_map
from pathbot.planning import Grid

ROOT = Path(__file__).resolve().parent.parent

GOOD = {"map": {"grid": "g.txt", "cell_size": 0.1, "tile_size": 20, "start": [0, 0], "goal": [2, 1]},
        "robot": {"speed": 2.0, "radius": 0.05, "tolerance": 0.2, "max_speed": 0.3}}


def write(tmp: Path, data, grid: str = "...\n.#.\n") -> Path:
    (tmp / "g.txt").write_text(grid)
    p = tmp / "m.json"
    p.write_text(data if isinstance(data, str) else json.dumps(data, indent=2))
    return p


def error_of(path) -> MapError:
    with pytest.raises(MapError) as e:
        load_any(path)
    return e.value


def test_good_map(tmp_path):
    doc = load_any(write(tmp_path, GOOD))
    assert doc.grid.to_rows() == ["...", ".#."]
    assert doc.start == (0, 0) and doc.goal == (2, 1) and doc.cell_size == 0.1
    assert doc.robot == RobotParams(2.0, 0.05, 0.2, 0.3)


def test_missing_file(tmp_path):
    e = error_of(tmp_path / "nope.json")
    assert "nope.json" in str(e) and "not found" in e.message


def test_bad_json_names_the_line(tmp_path):
    text = '{\n  "map": {\n    "grid": "g.txt",\n    "cell_size": 0.1,,\n  }\n}\n'
    e = error_of(write(tmp_path, text))
    assert e.line == 4 and "bad JSON" in e.message and "m.json:4" in str(e)


@pytest.mark.parametrize("section, key, value, words", [
    ("map", "cell_size", "big", "expected a number"),
    ("map", "cell_size", 0, "positive"),
    ("map", "start", [1], "expected [x, y]"),
    ("map", "start", [5, 0], "off the 3x2 grid"),
    ("map", "goal", [1, 1], "on a wall"),
    ("map", "grid", 7, "expected a string"),
    ("robot", "speed", True, "expected a number"),
    ("robot", "radius", -1, ">= 0"),
    ("robot", "max_speed", float("inf"), "expected a number"),
])
def test_wrong_fields_name_file_line_and_key(tmp_path, section, key, value, words):
    data = json.loads(json.dumps(GOOD))
    data[section][key] = value
    text = json.dumps(data, indent=2).replace("Infinity", "1e999")
    e = error_of(write(tmp_path, text))
    assert words in e.message and key in e.message
    assert e.line == next(n for n, line in enumerate(text.splitlines(), 1) if f'"{key}"' in line)


def test_grid_errors_name_the_grid_file_and_line(tmp_path):
    e = error_of(write(tmp_path, GOOD, grid="...\n..\n"))
    assert e.path.endswith("g.txt") and e.line == 2 and "2 cells, expected 3" in e.message
    e = error_of(write(tmp_path, GOOD, grid="...\n.x.\n"))
    assert e.line == 2 and "'x'" in e.message and "column 2" in e.message
    e = error_of(write(tmp_path, GOOD, grid=""))
    assert "empty" in e.message


def test_unknown_format(tmp_path):
    p = tmp_path / "m.png"
    p.write_bytes(b"x")
    assert "not a map format pathbot reads" in error_of(p).message


def _doc() -> MapDoc:
    g = Grid.from_rows(["....#", ".##.#", "....."])
    return MapDoc(grid=g, start=(0, 0), goal=(4, 2), cell_size=0.05)


@pytest.mark.parametrize("ext", [".json", ".map", ".yaml"])
def test_round_trip_every_format(tmp_path, ext):
    doc = _doc()
    out = tmp_path / f"x{ext}"
    save_any(doc, out)
    back = load_any(out)
    assert back.grid == doc.grid
    if ext == ".json":
        assert (back.start, back.goal, back.cell_size) == (doc.start, doc.goal, 0.05)
    if ext == ".yaml":
        assert back.cell_size == 0.05 and (tmp_path / "x.pgm").read_bytes().startswith(b"P5")


def test_convert_cli_between_formats(tmp_path):
    import subprocess
    import sys
    src = ROOT / "maps" / "m02.json"
    for a, b in (("m02.json", "m.map"), ("m.map", "m.yaml"), ("m.yaml", "back.json")):
        ia = src if a == "m02.json" else tmp_path / a
        p = subprocess.run([sys.executable, "-m", "pathbot.cli", "convert", str(ia), str(tmp_path / b)],
                           capture_output=True, text=True, timeout=60)
        assert p.returncode == 0, p.stderr
    assert load_any(tmp_path / "back.json").grid == load_any(src).grid


def test_ros_map_thresholds_negate_and_ascii_pgm(tmp_path):
    # 3x1 image: black (occupied), mid-grey (unknown: blocked), white (free)
    (tmp_path / "i.pgm").write_text("P2\n# comment\n3 1\n255\n0 128 254\n")
    (tmp_path / "r.yaml").write_text("image: i.pgm\nresolution: 0.25\norigin: [1.0, 2.0, 0.0]\n"
                                     "occupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n")
    doc = load_any(tmp_path / "r.yaml")
    assert doc.grid.to_rows() == ["##."] and doc.cell_size == 0.25
    (tmp_path / "r.yaml").write_text("image: i.pgm\nresolution: 0.25\nnegate: 1\nmode: trinary\n")
    assert load_any(tmp_path / "r.yaml").grid.to_rows() == [".##"]
    (tmp_path / "r.yaml").write_text("image: i.pgm\nresolution: -1\n")
    e = error_of(tmp_path / "r.yaml")
    assert e.line == 2 and "resolution" in e.message
    (tmp_path / "r.yaml").write_text("image: nothere.pgm\nresolution: 1\n")
    assert "nothere.pgm" in str(error_of(tmp_path / "r.yaml"))


def test_interrupted_save_keeps_the_old_map(tmp_path, monkeypatch):
    doc = _doc()
    target = tmp_path / "keep.json"
    save_json_map(doc, target)
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    doc.grid.set_blocked(0, 2)

    def boom(src, dst):
        raise OSError("disk pulled out")
    monkeypatch.setattr(os, "replace", boom)
    with pytest.raises(OSError):
        save_json_map(doc, target)
    monkeypatch.undo()
    after = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    assert after == before  # old files whole, no temporary file left behind
    assert load_any(target).grid.is_free(0, 2)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.binary(max_size=400))
def test_random_bytes_never_crash_the_loader(tmp_path, data):
    for name in ("r.json", "r.map", "r.yaml"):
        p = tmp_path / name
        p.write_bytes(data)
        try:
            load_any(p)
        except MapError:
            pass


json_values = st.recursive(
    st.none() | st.booleans() | st.integers(-5, 50) | st.floats(allow_nan=False) | st.text(max_size=5),
    lambda inner: st.lists(inner, max_size=3) | st.dictionaries(st.text(max_size=8), inner, max_size=4),
    max_leaves=12)


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.fixed_dictionaries({}, optional={
    "map": st.fixed_dictionaries({}, optional={
        "grid": st.sampled_from(["g.txt", "none.txt", ""]) | json_values,
        "cell_size": json_values, "tile_size": json_values,
        "start": json_values | st.lists(st.integers(-2, 5), min_size=2, max_size=2),
        "goal": json_values}),
    "robot": json_values | st.fixed_dictionaries({}, optional={
        "speed": json_values, "radius": json_values, "tolerance": json_values,
        "max_speed": json_values}),
    "planner": json_values}) | json_values)
def test_random_json_never_crashes_the_loader(tmp_path, data):
    p = write(tmp_path, json.dumps(data))
    try:
        doc = load_any(p)
    except MapError:
        return
    assert doc.grid.width == 3
