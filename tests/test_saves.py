"""Saves that cannot break a map: real SIGKILLs during saves, an interrupted commit finished
by the next load, permissions and symlinks kept."""

from __future__ import annotations

import os
import random
import signal
import stat
import subprocess
import sys
import time

import pytest
from conftest import ROOT

from pathbot.maps.doc import MapDoc
from pathbot.maps.loader import load_any, save_any
from pathbot.planning import Grid

SAVER = r"""
import sys
from pathbot.maps.loader import load_any, save_any
from pathbot.maps.doc import MapDoc
from pathbot.planning import Grid

def version(n):
    size = 30 + 25 * (n % 2)                 # the two versions differ in size ...
    g = Grid(size, size)
    for x in range(size - 1):
        g.set_blocked(x, size // 2)          # ... and walls
    goal = (size - 1, size - 1)              # a goal off the other version's grid
    return MapDoc(grid=g, start=(0, 0), goal=goal, cell_size=0.05 + 0.01 * (n % 2))

path = sys.argv[1]
print("ready", flush=True)
n = 0
while True:
    save_any(version(n), path, sys.argv[2])
    n += 1
"""


def versions():
    out = []
    for n in (0, 1):
        size = 30 + 25 * n
        g = Grid(size, size)
        for x in range(size - 1):
            g.set_blocked(x, size // 2)
        out.append((g, (size - 1, size - 1)))
    return out


def killed_saves(path, fmt: str, seed: int, times: int = 40):
    """Start a process that saves ``path`` in a loop, SIGKILL it at a random instant, and
    load the map (which must never fail); each loaded map, ``times`` times."""
    rng = random.Random(seed)
    for _ in range(times):
        p = subprocess.Popen([sys.executable, "-c", SAVER, str(path), fmt], cwd=ROOT,
                             stdout=subprocess.PIPE, text=True)
        assert p.stdout.readline().strip() == "ready"
        time.sleep(rng.uniform(0.0, 0.08))
        p.send_signal(signal.SIGKILL)
        p.wait(10)
        yield load_any(path)  # never raises


@pytest.mark.parametrize("fmt,name", [("pathbot", "m.json"), ("thesis", "maps/m.json")])
def test_sigkill_at_any_instant_leaves_the_old_map_or_the_new(tmp_path, fmt, name):
    path = tmp_path / name
    path.parent.mkdir(exist_ok=True)
    first = versions()[0]
    save_any(MapDoc(grid=first[0], start=(0, 0), goal=first[1]), path, fmt)
    good = versions()
    for doc in killed_saves(path, fmt, seed=7):
        assert (doc.grid, doc.goal) in good
        assert doc.source == fmt
    save_any(load_any(path), path, fmt)  # the next save clears what the killed ones left
    assert not list(path.parent.glob(".*.tmp"))


def test_a_load_finishes_a_save_cut_after_its_commit(tmp_path, monkeypatch):
    path = tmp_path / "m.json"
    old = MapDoc(grid=Grid(4, 3), start=(0, 0), goal=(3, 2))
    save_any(old, path)
    new = MapDoc(grid=Grid(9, 9), start=(0, 0), goal=(8, 8))
    real_replace = os.replace
    calls = []

    def crash_after_commit(src, dst):
        calls.append(dst)
        if str(dst).endswith("m.txt"):  # the JSON is in place; the grid is not
            raise KeyboardInterrupt("killed")
        return real_replace(src, dst)
    monkeypatch.setattr(os, "replace", crash_after_commit)
    with pytest.raises(KeyboardInterrupt):
        save_any(new, path)
    monkeypatch.setattr(os, "replace", real_replace)
    assert (tmp_path / ".m.txt.pending").exists()
    doc = load_any(path)
    assert doc.grid == new.grid and doc.goal == (8, 8)
    assert not (tmp_path / ".m.txt.pending").exists()  # the save was finished


def test_a_grid_edited_by_hand_still_loads(tmp_path):
    path = tmp_path / "m.json"
    save_any(MapDoc(grid=Grid(4, 3), start=(0, 0), goal=(3, 2)), path)
    (tmp_path / "m.txt").write_text("..#.\n....\n....\n")
    assert not load_any(path).grid.is_free(2, 0)


def test_saving_keeps_permissions_and_symlinks(tmp_path):
    real = tmp_path / "real"
    real.mkdir()
    path = real / "m.json"
    save_any(MapDoc(grid=Grid(4, 3), start=(0, 0), goal=(3, 2)), path)
    os.chmod(path, 0o640)
    os.chmod(real / "m.txt", 0o604)
    link = tmp_path / "link.json"
    link.symlink_to(path)
    doc = load_any(link)
    doc.grid.set_blocked(1, 1)
    save_any(doc, link)
    assert link.is_symlink() and os.readlink(link) == str(path)
    assert not load_any(path).grid.is_free(1, 1)
    assert stat.S_IMODE(path.stat().st_mode) == 0o640
    grid_link = tmp_path / "link.txt"
    assert not grid_link.exists()  # the grid went beside the real file, under its own name
    assert stat.S_IMODE((real / "m.txt").stat().st_mode) == 0o604


def test_a_failed_save_leaves_the_old_map(tmp_path):
    path = tmp_path / "m.json"
    save_any(MapDoc(grid=Grid(4, 3), start=(0, 0), goal=(3, 2)), path)
    (tmp_path / ".m.txt.pending" / "x").mkdir(parents=True)  # the pending grid cannot be written
    with pytest.raises(OSError):
        save_any(MapDoc(grid=Grid(9, 9), start=(0, 0), goal=(8, 8)), path)
    assert load_any(path).grid == Grid(4, 3)
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]  # no litter


def test_sigkill_at_any_instant_leaves_the_old_ros_pair_or_the_new(tmp_path):
    """The YAML and its PGM are one crash-safe pair: never a new grid with an old resolution."""
    path = tmp_path / "m.yaml"
    first = versions()[0]
    save_any(MapDoc(grid=first[0], start=(0, 0), goal=first[1], cell_size=0.05), path, "ros")
    good = {(versions()[0][0].width, 0.05), (versions()[1][0].width, 0.06)}
    for doc in killed_saves(path, "ros", seed=11):
        assert (doc.grid.width, round(doc.cell_size, 6)) in good
        assert doc.grid in [g for g, _ in versions()]


def test_a_save_removes_the_temporary_files_of_interrupted_saves(tmp_path):
    path = tmp_path / "m.json"
    save_any(MapDoc(grid=Grid(4, 3), start=(0, 0), goal=(3, 2)), path)
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True).stdout.strip()
    stale = [tmp_path / f".m.json.{dead}.abc123.tmp", tmp_path / f"..m.txt.pending.{dead}.x.tmp"]
    live = tmp_path / f".m.json.{os.getpid()}.busy.tmp"  # a save still running here
    for f in (*stale, live):
        f.write_bytes(b"half a map")
    save_any(MapDoc(grid=Grid(5, 3), start=(0, 0), goal=(4, 2)), path)
    assert not any(f.exists() for f in stale) and live.exists()
    assert load_any(path).grid == Grid(5, 3)
