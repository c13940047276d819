"""Hostile and careless map files: each gets a one-line ``file: reason`` error and exit code 2,
in bounded memory and time (the CLI runs under a 1 GiB address-space limit)."""

from __future__ import annotations

import json
import resource
import struct
import subprocess
import sys
import time

import pytest
from conftest import ROOT

from pathbot.maps import MapError
from pathbot.maps.loader import load_any, save_any

LIMIT = 1024 ** 3


def limited():
    resource.setrlimit(resource.RLIMIT_AS, (LIMIT, LIMIT))


def plan(*args, timeout=30):
    t0 = time.monotonic()
    p = subprocess.run([sys.executable, "-m", "pathbot.cli", "plan", *map(str, args)], cwd=ROOT,
                       capture_output=True, timeout=timeout, preexec_fn=limited)
    return p, time.monotonic() - t0


def assert_clean_error(p, path, reason: str):
    err = p.stderr.decode("utf-8")
    assert p.returncode == 2, err
    assert len(err.strip().splitlines()) == 1, err
    assert "Traceback" not in err and "MemoryError" not in err
    assert str(path) in err and reason in err, err
    assert all(c.isprintable() for c in err.strip()), repr(err)


def pathbot_map(tmp_path, grid: str, **map_keys):
    (tmp_path / "g.txt").write_text(grid)
    data = {"map": {"grid": "g.txt", "cell_size": 0.1, **map_keys}, "robot": {}}
    p = tmp_path / "m.json"
    p.write_text(json.dumps(data))
    return p


def test_a_declared_size_far_beyond_the_data(tmp_path):
    p = tmp_path / "big.map"
    p.write_text("type octile\nheight 1\nwidth 400000000\nmap\n..\n")
    assert len(p.read_bytes()) < 60
    r, took = plan(p, "--start", "0,0", "--goal", "1,0")
    assert_clean_error(r, p, "400000000x1 is more than 25,000,000 cells")
    p.write_text("type octile\nheight 1\nwidth 4000000\nmap\n..\n")  # under the cap
    r, _ = plan(p, "--start", "0,0", "--goal", "1,0")
    assert_clean_error(r, p, "row has 2 cells, expected 4000000")


@pytest.mark.parametrize("radius", ["3000", "1e9"])
def test_an_inflation_radius_beyond_the_grid_is_fast(radius):
    r, took = plan("maps/m02.json", "--inflate", radius)
    assert r.returncode == 1 and b"no path" in r.stdout + r.stderr, r.stderr  # all blocked
    assert took < 20


def test_a_robot_radius_of_a_million_metres(tmp_path):
    p = pathbot_map(tmp_path, "#...\n....\n", start=[1, 0], goal=[3, 1])
    data = json.loads(p.read_text())
    data["robot"]["radius"] = 1e6
    data["planner"] = {"inflate": True}
    p.write_text(json.dumps(data))
    r, took = plan(p)
    assert r.returncode == 1 and took < 20


def test_ros_thresholds_and_pgm_values(tmp_path):
    (tmp_path / "m.pgm").write_text("P2\n2 1\n255\n0 300\n")
    y = tmp_path / "m.yaml"
    y.write_text("image: m.pgm\nresolution: 0.05\nfree_thresh: 1.5\n")
    r, _ = plan(y, "--start", "0,0", "--goal", "1,0")
    assert_clean_error(r, y, "free_thresh must be 0..1")
    y.write_text("image: m.pgm\nresolution: 0.05\noccupied_thresh: -0.2\n")
    r, _ = plan(y, "--start", "0,0", "--goal", "1,0")
    assert_clean_error(r, y, "occupied_thresh must be 0..1")
    y.write_text("image: m.pgm\nresolution: 0.05\n")
    r, _ = plan(y, "--start", "0,0", "--goal", "1,0")
    assert_clean_error(r, tmp_path / "m.pgm", "not 0..255")


def test_a_nul_byte_in_a_path(tmp_path):
    p = tmp_path / "m.json"
    p.write_text(json.dumps({"map": {"grid": "g\u0000.txt"}}))
    r, _ = plan(p)
    assert_clean_error(r, p, "NUL byte")
    y = tmp_path / "m.yaml"
    y.write_text('image: "a\u0000b.pgm"\nresolution: 0.05\n')
    r, _ = plan(y, "--start", "0,0", "--goal", "1,0")
    assert_clean_error(r, y, "NUL byte")


def test_errors_never_echo_the_files_bytes(tmp_path):
    evil = "\x1b]0;owned\x07\x1b[2J" + "A" * 5000
    p = tmp_path / "e.map"
    p.write_text(f"type octile\n{evil} x\n")
    r, _ = plan(p, "--start", "0,0", "--goal", "1,0")
    assert r.returncode == 2
    err = r.stderr.decode()
    assert "\x1b" not in err and "\x07" not in err and len(err) < 400, err
    g = pathbot_map(tmp_path, "..\x1b.\n", start=[0, 0], goal=[1, 0])
    r, _ = plan(g)
    assert_clean_error(r, tmp_path / "g.txt", "unknown cell character")
    (tmp_path / "ok.txt").write_text("..\n")
    j = tmp_path / "j.json"
    j.write_text(json.dumps({"map": {"grid": "ok.txt", "cell_size": [evil] * 1000}}))
    r, _ = plan(j)
    assert_clean_error(r, j, "cell_size")
    assert len(r.stderr) < 400
    n = tmp_path / "n.json"
    n.write_text(json.dumps({"map": {"grid": evil[:40] + ".txt"}}))
    r, _ = plan(n)
    assert_clean_error(r, tmp_path, "file not found")  # names the grid file, escaped


def test_a_huge_file_is_refused_without_reading_it_all(tmp_path):
    p = tmp_path / "huge.map"
    with open(p, "wb") as f:
        f.truncate(200 * 1024 * 1024)  # sparse: no disk used
    r, took = plan(p, "--start", "0,0", "--goal", "1,0")
    assert_clean_error(r, p, "larger than 64 MiB")


def test_an_image_declaring_a_huge_size(tmp_path):
    png = tmp_path / "big.png"
    ihdr = struct.pack(">II", 100000, 100000) + b"\x08\x00\x00\x00\x00"
    png.write_bytes(b"\x89PNG\r\n\x1a\n" + struct.pack(">I", 13) + b"IHDR" + ihdr + b"\0" * 8)
    r, _ = plan(png, "--start", "0,0", "--goal", "1,0")
    assert_clean_error(r, png, "more than 25,000,000 cells")
    png.write_bytes(b"\x89PNG\r\n\x1a\n" + b"garbage" * 10)
    r, _ = plan(png, "--start", "0,0", "--goal", "1,0")
    assert_clean_error(r, png, "image")


def test_tile_size_and_deep_json(tmp_path):
    p = pathbot_map(tmp_path, "..\n", tile_size=1e9)
    r, _ = plan(p, "--start", "0,0", "--goal", "1,0")
    assert_clean_error(r, p, "tile_size: must be at most 400")
    d = tmp_path / "deep.json"
    d.write_text("[" * 100000 + "]" * 100000)
    r, _ = plan(d, "--start", "0,0", "--goal", "1,0")
    assert_clean_error(r, d, "nested too deeply")


@pytest.mark.parametrize("yaml_line, pgm, message", [
    ("negate: 2", "P2\n2 1\n255\n0 255\n", "negate must be 0 or 1, got 2"),
    ("negate: 0", "P2\n2 1\n255\n0 -5\n", "pixel 1,0 is -5, not 0..255"),
])
def test_ros_maps_refuse_bad_negate_and_negative_pixels(tmp_path, yaml_line, pgm, message):
    (tmp_path / "a.pgm").write_text(pgm)
    y = tmp_path / "a.yaml"
    y.write_text(f"image: a.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n{yaml_line}\n"
                 "occupied_thresh: 0.65\nfree_thresh: 0.2\n")
    with pytest.raises(MapError, match=message):
        load_any(y)


def test_a_corrupt_png_is_one_line(tmp_path):
    good = tmp_path / "ok.png"
    save_any(load_any(ROOT / "maps" / "m02.json"), good)
    data = bytearray(good.read_bytes())
    for name, bad in (("crc", data[:30] + bytes([data[30] ^ 0xFF]) + data[31:]),  # IHDR's CRC
                      ("cut", data[: len(data) // 2])):
        path = tmp_path / f"{name}.png"
        path.write_bytes(bytes(bad))
        p = subprocess.run([sys.executable, "-m", "pathbot.cli", "plan", str(path), "--start", "1,1",
                            "--goal", "2,2"], capture_output=True, text=True, timeout=60)
        assert p.returncode == 2 and p.stderr.count("\n") == 1, p.stderr  # ours alone, no libpng's
        assert "corrupt PNG" in p.stderr and "libpng" not in p.stderr


def png(w: int, h: int, raw: bytes) -> bytes:
    """A grey 8-bit PNG of ``w`` x ``h`` whose image data inflates to ``raw``."""
    import zlib

    def chunk(kind: bytes, body: bytes) -> bytes:
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    ihdr = struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(raw, 9))
            + chunk(b"IEND", b""))


def test_a_png_zlib_bomb_is_our_one_line_and_no_libpng_line(tmp_path):
    """4x4 pixels whose data inflates to 64 MB: refused by its size, before libpng sees it."""
    path = tmp_path / "bomb.png"
    path.write_bytes(png(4, 4, bytes(64 << 20)))
    assert path.stat().st_size < 200_000
    p, _ = plan(path, "--start", "1,1", "--goal", "2,2")
    assert_clean_error(p, path, "inflates to more than its size holds")
    ok = tmp_path / "ok.png"
    ok.write_bytes(png(4, 4, b"".join(b"\0" + b"\xff" * 4 for _ in range(4))))
    assert load_any(ok).grid.width == 4  # a PNG of the size it says still loads


@pytest.mark.parametrize("name, text, reason", [
    ("nested.yaml", "image: m.pgm\nresolution: 0.1\norigin: " + "[" * 5000 + "]" * 5000 + "\n",
     "origin: expected a number, a text or a flat list, got a list inside a list"),
    ("digits.yaml", "image: m.pgm\nresolution: 0." + "1" * 5000 + "\norigin: [0, 0, 0]\n",
     "resolution: expected a number, a text or a flat list, got a number of 5002 digits"),
])
def test_ros_yaml_nesting_and_long_numbers_are_one_line(tmp_path, name, text, reason):
    path = tmp_path / name
    path.write_text(text)
    p, _ = plan(path, "--start", "1,1", "--goal", "2,2")
    assert_clean_error(p, path, reason)
    assert f"{path}:" in p.stderr.decode()  # with its line


@pytest.mark.parametrize("tile, reason", [
    ("9" * 5000, "bad JSON: a number with too many digits"),
    ("9" * 400, "map.tile_size: expected a number"),
])
def test_huge_numbers_in_a_map_are_one_line(tmp_path, tile, reason):
    (tmp_path / "g.txt").write_text("...\n...\n")
    path = tmp_path / "m.json"
    path.write_text('{"map": {"grid": "g.txt", "cell_size": 0.1, "tile_size": ' + tile + '}, "robot": {}}')
    p, _ = plan(path, "--start", "0,0", "--goal", "2,1")
    assert_clean_error(p, path, reason)


@pytest.mark.parametrize("cost", ["9" * 5000, "²", "٣"])
def test_a_cost_that_is_not_an_ascii_number_is_one_line(tmp_path, cost):
    path = pathbot_map(tmp_path, "...\n", costs="g.costs.txt")
    (tmp_path / "g.costs.txt").write_text(f"1 {cost} 1\n")
    with pytest.raises(MapError) as e:
        load_any(path)
    assert "at column 2: whole numbers 1..255" in str(e.value) and ":1:" in str(e.value)


def test_a_map_that_is_the_key_file_is_refused_and_a_key_never_quoted(tmp_path, monkeypatch):
    key = tmp_path / "robot.key"
    subprocess.run([sys.executable, "-m", "pathbot.cli", "keygen", str(key)], check=True,
                   capture_output=True, timeout=60)
    secret = key.read_text().strip()
    link = tmp_path / "m.map"
    link.symlink_to(key)
    p, _ = plan(link, "--start", "1,1", "--goal", "2,2")  # a key file like any other (mode 0600)
    err = p.stderr.decode()
    assert p.returncode == 2 and secret[:4] not in err and "Traceback" not in err, err
    monkeypatch.setenv("PATHBOT_KEY_FILE", str(key))
    p = subprocess.run([sys.executable, "-m", "pathbot.cli", "plan", str(link), "--start", "1,1",
                        "--goal", "2,2"], capture_output=True, text=True, timeout=60)
    assert p.returncode == 2 and "is the link key file, not a map" in p.stderr, p.stderr
    assert secret[:4] not in p.stderr


# -- property: a pathbot map of any field types is read or refused in one line --------------
MAP_KEYS = ("cell_size", "start", "goal", "tile_size", "costs", "grid", "grid_sha256")
ROBOT_KEYS = ("speed", "radius", "tolerance", "max_speed", "clearance", "sensor_rays", "sensor_fov",
              "sensor_range")
PLANNER_KEYS = ("algorithm", "heuristic", "weight", "diagonal", "corner_correction", "inflate", "objective")


def map_values():
    from hypothesis import strategies as st
    from test_hostile_logs import JSONISH
    huge = st.integers(10 ** 300, 10 ** 310) | st.just(float("inf")) | st.just(-1e308)
    return JSONISH | huge


def test_any_pathbot_map_is_read_or_refused_in_one_line(tmp_path):
    from hypothesis import HealthCheck, given, settings
    from hypothesis import strategies as st
    (tmp_path / "g.txt").write_text("...\n...\n")

    long_run = "PATHBOT_FUZZ_RANDOM" in __import__("os").environ  # make fuzz: new examples each run

    @settings(max_examples=int(__import__("os").environ.get("PATHBOT_FUZZ_EXAMPLES", "300")),
              deadline=None, suppress_health_check=list(HealthCheck), derandomize=not long_run)
    @given(st.dictionaries(st.sampled_from(MAP_KEYS), map_values()),
           st.dictionaries(st.sampled_from(ROBOT_KEYS), map_values()),
           st.dictionaries(st.sampled_from(PLANNER_KEYS), map_values()))
    def check(fields, robot, planner):
        doc = {"map": {"grid": "g.txt", "cell_size": 0.1, **fields}, "robot": robot, "planner": planner}
        path = tmp_path / "m.json"
        try:
            path.write_text(json.dumps(doc))
        except ValueError:
            return  # not JSON at all (a number Python cannot write)
        try:
            load_any(path)
        except MapError as e:  # naming the map, or the file it names (a grid of name "0")
            assert str(e).startswith(str(tmp_path)) and "\n" not in str(e)
    check()


def test_the_properties_hold_in_a_bounded_address_space():
    """Both properties (maps, session logs) in a child limited to 1 GiB of address space."""
    code = ("import resource, sys; resource.setrlimit(resource.RLIMIT_AS, (1 << 30, 1 << 30)); "
            "import pytest; sys.exit(pytest.main(['-q', '-p', 'no:cacheprovider', "
            "'tests/test_hostile_maps.py::test_any_pathbot_map_is_read_or_refused_in_one_line', "
            "'tests/test_hostile_logs.py::test_any_event_is_read_or_refused_in_one_line']))")
    p = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=600,
                       env={**__import__("os").environ, "PATHBOT_FUZZ_EXAMPLES": "100"})
    assert p.returncode == 0 and "2 passed" in p.stdout, p.stdout[-2000:]
