"""The thesis's map format: its JSON, digit grids, bitmaps, saving back and converting."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import ROOT

from pathbot.maps import MapError
from pathbot.maps.loader import load_any, save_any
from pathbot.planning import Grid

SEED = ROOT.parent / "shared" / "seed"
SEED_MAPS = SEED / "maps"

THESIS_JSON = {
    "name": "test", "pixelsPerCm": 5,
    "map": {"sizeX": 5, "sizeY": 3, "tileSizeX": 4, "tileSizeY": 4,
            "txtFile": "maps/data/map09.map", "startPosX": 3, "startPosY": 4,
            "endPosX": 6, "endPosY": 6},
    "robot": {"radius": 10, "maxSpeedX": 0.7, "maxSpeedY": 0.7},
    "notes": "kept",
}
DIGITS = "31121\n1 2 2 1 1\n11114\n"


def thesis_project(tmp_path: Path, data=None, grid=DIGITS) -> Path:
    """The thesis app's layout: PROJECT/maps/m09.json naming maps/data/map09.map."""
    (tmp_path / "maps" / "data").mkdir(parents=True)
    (tmp_path / "maps" / "data" / "map09.map").write_text(grid)
    p = tmp_path / "maps" / "m09.json"
    p.write_text(json.dumps(data or THESIS_JSON, indent=4))
    return p


def test_a_thesis_map_reads_with_pathbot_meanings(tmp_path):
    doc = load_any(thesis_project(tmp_path))
    assert doc.source == "thesis"
    assert (doc.grid.width, doc.grid.height) == (5, 3)
    assert doc.start == (0, 0) and doc.goal == (4, 2)  # from the 3 and 4 codes
    assert not doc.grid.is_free(1, 1) and not doc.grid.is_free(3, 0) and doc.grid.is_free(3, 1)
    assert doc.cell_size == pytest.approx(0.04)       # 4 cm tiles
    assert doc.robot.radius == pytest.approx(0.02)    # 10 px at 5 px/cm
    assert doc.tile_size == 20                        # 5 px/cm x 4 cm
    assert doc.robot.speed == pytest.approx(72.24, abs=0.01)  # 0.7 a frame at 60 fps


def test_txtfile_falls_back_to_the_json_folder(tmp_path):
    (tmp_path / "m.json").write_text(json.dumps(THESIS_JSON))
    (tmp_path / "map09.map").write_text(DIGITS)
    assert load_any(tmp_path / "m.json").goal == (4, 2)
    (tmp_path / "map09.map").unlink()
    with pytest.raises(MapError, match="txtFile 'maps/data/map09.map' not found"):
        load_any(tmp_path / "m.json")


def test_tiles_must_be_square_and_sizes_must_match(tmp_path):
    data = json.loads(json.dumps(THESIS_JSON))
    data["map"]["tileSizeY"] = 5
    with pytest.raises(MapError, match="tiles must be square"):
        load_any(thesis_project(tmp_path / "a", data))
    data["map"]["tileSizeY"], data["map"]["sizeX"] = 4, 6
    with pytest.raises(MapError, match="says 6x3"):
        load_any(thesis_project(tmp_path / "b", data))


def test_digit_grids_load_everywhere_by_content(tmp_path):
    for name in ("g.map", "g.txt", "g"):
        p = tmp_path / name
        p.write_text(DIGITS.replace("\n", "\r\n"))
        doc = load_any(p)
        assert doc.source == "digits" and doc.start == (0, 0) and doc.goal == (4, 2)
    p = tmp_path / "mai.txt"  # a MovingAI map whatever its extension
    p.write_text("type octile\nheight 1\nwidth 3\nmap\n.@.\n")
    assert load_any(p).source == "movingai"
    p = tmp_path / "two.map"
    p.write_text("313\n")
    with pytest.raises(MapError, match="a second start"):
        load_any(p)


def test_saving_back_keeps_the_thesis_format_and_its_keys(tmp_path):
    path = thesis_project(tmp_path)
    doc = load_any(path)
    doc.grid.set_blocked(3, 1)
    doc.goal = (2, 2)
    save_any(doc, doc.path)
    data = json.loads(path.read_text())
    assert data["notes"] == "kept" and data["map"]["startPosX"] == 3
    assert data["map"]["txtFile"] == "maps/data/map09.map" and data["robot"]["radius"] == 10
    assert (tmp_path / "maps/data/map09.map").read_text() == "31121\n12221\n11411\n"
    again = load_any(path)
    assert again.grid == doc.grid and again.goal == (2, 2) and again.source == "thesis"


@pytest.mark.skipif(not (SEED / "original/algorytm/simulation/MapLoader.py").is_file(),
                    reason="../shared/seed/original is not present")
def test_the_thesis_app_still_opens_a_saved_map(tmp_path):
    path = thesis_project(tmp_path)
    doc = load_any(path)
    doc.grid.set_blocked(3, 1)
    save_any(doc, path)
    code = ("import sys; sys.path.insert(0, sys.argv[1]);"
            "from simulation.MapLoader import MapLoader;"
            "m, r = MapLoader.fromJson('maps/m09.json');"
            "print(m.getSize(), sorted((t.x, t.y, t.type) for t in m.getMap()))")
    p = subprocess.run([sys.executable, "-c", code, str(SEED / "original/algorytm")], cwd=tmp_path,
                       capture_output=True, text=True, timeout=60,
                       env={"SDL_VIDEODRIVER": "dummy", "PYGAME_HIDE_SUPPORT_PROMPT": "1",
                            "PATH": "/usr/bin:/bin"})
    assert p.returncode == 0, p.stderr
    assert "(5, 3)" in p.stdout and "(3, 1, 2)" in p.stdout and "(0, 0, 3)" in p.stdout


def run_cli(*args, cwd=ROOT):
    return subprocess.run([sys.executable, "-m", "pathbot.cli", *map(str, args)], cwd=cwd,
                          capture_output=True, text=True, timeout=120)


def test_convert_to_pathbot_and_back(tmp_path):
    src = thesis_project(tmp_path / "t")
    out = tmp_path / "p" / "m.json"
    out.parent.mkdir()
    assert run_cli("convert", src, out).returncode == 0
    doc = load_any(out)
    assert doc.source == "pathbot" and doc.goal == (4, 2) and doc.cell_size == pytest.approx(0.04)
    back = tmp_path / "b" / "maps" / "m.json"
    back.parent.mkdir(parents=True)
    p = run_cli("convert", out, back, "--to", "thesis")
    assert p.returncode == 0, p.stderr
    data = json.loads(back.read_text())
    assert data["map"]["txtFile"] == "maps/data/m.map" and data["pixelsPerCm"] == 5
    again = load_any(back)
    assert again.source == "thesis" and again.grid == doc.grid and again.goal == (4, 2)
    assert again.robot.radius == pytest.approx(0.02)


def test_bitmaps_load_and_convert(tmp_path):
    src = thesis_project(tmp_path / "t")
    for ext in ("png", "bmp"):
        img = tmp_path / f"m.{ext}"
        assert run_cli("convert", src, img).returncode == 0
        assert img.read_bytes()[:2] in (b"\x89P", b"BM")
        assert load_any(img).grid == load_any(src).grid
    # a thesis JSON naming a bmpFile (the loader the thesis planned)
    data = json.loads(json.dumps(THESIS_JSON))
    del data["map"]["txtFile"]
    data["map"]["bmpFile"] = "m.bmp"
    (tmp_path / "b.json").write_text(json.dumps(data))
    assert load_any(tmp_path / "b.json").grid == load_any(src).grid


def test_grey_levels_and_transparency(tmp_path):
    import pygame
    surf = pygame.Surface((4, 1), pygame.SRCALPHA, 32)
    for x, colour in enumerate([(0, 0, 0, 255), (100, 100, 100, 255), (160, 160, 160, 255),
                                (0, 0, 0, 0)]):
        surf.set_at((x, 0), colour)
    pygame.image.save(surf, str(tmp_path / "g.png"))
    assert load_any(tmp_path / "g.png").grid.to_rows() == ["##.."]


@pytest.mark.skipif(not SEED_MAPS.is_dir(), reason="../shared/seed/maps is not present")
def test_the_six_thesis_maps_load_and_plan(tmp_path):
    expected = {"m05.json": ((1, 33), (33, 1)), "m06.json": ((5, 14), (33, 33))}
    for json_file in sorted(SEED_MAPS.glob("m0*.json")):
        doc = load_any(json_file)
        assert doc.start is not None and doc.goal is not None, json_file
        if json_file.name in expected:
            assert (doc.start, doc.goal) == expected[json_file.name]
    for target in (SEED_MAPS / "m05.json", SEED_MAPS / "data" / "map06.map"):
        p = run_cli("plan", target)
        assert p.returncode == 0 and "cost" in p.stdout, p.stderr
    shutil.copytree(SEED_MAPS, tmp_path / "maps")  # a copy: never write into ../shared
    assert isinstance(load_any(tmp_path / "maps" / "m06.json").grid, Grid)


def test_the_simulator_edits_a_thesis_map_and_saves_it_as_one(window, tmp_path):
    path = thesis_project(tmp_path, grid="3111111\n1111111\n1111114\n")
    data = json.loads(path.read_text())
    data["map"]["sizeX"] = 7
    path.write_text(json.dumps(data))
    app, d = window(path, save_on_close=True)
    d.frames(2)
    d.click(app.panel.find)
    assert app.plans.result.found
    d.drag(d.cell_pos(3, 0), d.cell_pos(3, 1), button=1)
    app.close()
    saved = json.loads(path.read_text())
    assert saved["notes"] == "kept" and saved["pixelsPerCm"] == 5
    assert (tmp_path / "maps/data/map09.map").read_text() == "3112111\n1112111\n1111114\n"


def test_a_thesis_map_opened_from_its_own_folder_loads(tmp_path):
    maps = tmp_path / "maps"
    (maps / "data").mkdir(parents=True)
    (maps / "data" / "map02.map").write_text("1111\n1221\n1111\n")
    (maps / "m02.json").write_text(json.dumps({
        "pixelsPerCm": 6, "robot": {"radius": 20, "maxSpeedX": 0.15, "maxSpeedY": 0.15},
        "map": {"sizeX": 4, "sizeY": 3, "tileSizeX": 10, "tileSizeY": 10,
                "txtFile": "maps/data/map02.map", "startPosX": 0, "startPosY": 0,
                "endPosX": 3, "endPosY": 2}}))
    p = subprocess.run([sys.executable, "-m", "pathbot.cli", "plan", "m02.json", "--start", "0,0",
                        "--goal", "3,0"], cwd=maps,
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    assert "map        m02.json (4x3)" in p.stdout


def test_a_relative_thesis_map_still_saves_beside_itself(tmp_path):
    shutil.copy(ROOT / "maps" / "m02.json", tmp_path / "m.json")
    shutil.copy(ROOT / "maps" / "m02.txt", tmp_path / "m02.txt")
    doc = load_any(tmp_path / "m.json")
    save_any(doc, tmp_path / "m.json")
    assert load_any(tmp_path / "m.json").grid == doc.grid


def test_a_thesis_map_its_robot_does_not_fit_opens_with_the_thesiss_plan(window, tmp_path, monkeypatch):
    """m01 opened with "no path for the robot" (Robot body on), and a width that said the way
    was wider than the robot's need. It opens with the grid's plan and says why."""
    import shutil
    seed = ROOT.parent / "shared" / "seed" / "maps"
    if not seed.is_dir():
        pytest.skip("../shared/seed/maps is not present")
    shutil.copytree(seed, tmp_path / "maps")
    monkeypatch.chdir(tmp_path)  # the thesis's txtFile is relative to its project folder
    app, d = window(tmp_path / "maps" / "m01.json")
    app.plans.open_plan()
    d.frames(2)
    assert app.plans.result.found and not app.panel.inflate.get_state()
    assert "the thesis's plan, the grid's" in app.status and "the way is 0.010 m wide" in app.status
    d.click(app.panel.inflate)  # the robot's plan asked for again: it does not fit, and says so
    assert not app.plans.result.found and "0.010 m wide" in app.status and "0.014 m" in app.status
