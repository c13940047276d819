"""Input files are regular files only: a FIFO (or a symlink to one) is refused at once by
every reader, and robot-sim reads a 64 MiB map in bounded memory."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import threading
from pathlib import Path

import pytest
from conftest import ROOT

from pathbot.files import InputError, read_input


def finishes(fn, seconds: float = 10.0) -> tuple[bool, str]:
    """Run ``fn`` on a thread: (it returned in time, the text of what it raised)."""
    out: list[str] = []

    def run():
        try:
            fn()
            out.append("")
        except Exception as e:  # noqa: BLE001  (each reader has its own error type)
            out.append(f"{type(e).__name__}: {e}")
    t = threading.Thread(target=run, daemon=True)
    t.start()
    t.join(seconds)
    return not t.is_alive(), out[0] if out else ""


@pytest.fixture
def fifo(tmp_path) -> Path:
    p = tmp_path / "fifo"
    os.mkfifo(p)
    return p


def readers(tmp_path: Path, fifo: Path):
    """(what, a call that reads the FIFO through one reader) for every input pathbot reads."""
    from pathbot.link.keys import read_key_file
    from pathbot.maps.loader import load_any
    from pathbot.session import read_log

    def named(name: str) -> Path:
        link = tmp_path / name
        link.symlink_to(fifo)
        return link
    json_map = tmp_path / "m.json"
    json_map.write_text(json.dumps({"map": {"grid": named("g.txt").name, "cell_size": 0.1}}))
    thesis_txt = tmp_path / "t1.json"
    thesis_txt.write_text(json.dumps({
        "pixelsPerCm": 6, "robot": {"radius": 20, "maxSpeedX": 0.15, "maxSpeedY": 0.15},
        "map": {"sizeX": 10, "sizeY": 10, "tileSizeX": 10, "tileSizeY": 10,
                "txtFile": named("t1.txt").name, "startPosX": 3, "startPosY": 4, "endPosX": 6,
                "endPosY": 6}}))
    ros = tmp_path / "r.yaml"
    ros.write_text(f"image: {named('r.pgm').name}\nresolution: 0.05\norigin: [0, 0, 0]\n"
                   "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n")
    return [("a map", lambda: load_any(fifo)), ("a symlink to a FIFO", lambda: load_any(named("l.map"))),
            ("a PNG", lambda: load_any(named("i.png"))), ("a map's grid", lambda: load_any(json_map)),
            ("a thesis map's grid", lambda: load_any(thesis_txt)), ("a ROS image", lambda: load_any(ros)),
            ("a key file", lambda: read_key_file(str(fifo))), ("a session log", lambda: read_log(fifo))]


def test_every_reader_refuses_a_fifo_at_once(tmp_path, fifo):
    for what, call in readers(tmp_path, fifo):
        done, error = finishes(call)
        assert done, f"{what}: still waiting in open()"
        assert "FIFO" in error or "not a regular file" in error or "not found" in error, (what, error)


def test_read_input_bounds_and_kinds(tmp_path, fifo):
    f = tmp_path / "f"
    f.write_bytes(b"x" * 100)
    assert read_input(f, 100) == b"x" * 100
    with pytest.raises(InputError, match="larger than 99 bytes"):
        read_input(f, 99)
    with pytest.raises(InputError, match="is a directory"):
        read_input(tmp_path, 10)
    with pytest.raises(InputError, match="is a FIFO, not a regular file"):
        read_input(fifo, 10)
    with pytest.raises(InputError, match="is a device"):
        read_input("/dev/null", 10)


def robot_sim() -> str:
    return os.environ.get("ROBOT_SIM", str(ROOT / "build" / "host" / "robot-sim"))


@pytest.mark.parametrize("flag", ["--map", "--key-file"])
def test_robot_sim_refuses_a_fifo(fifo, flag):
    p = subprocess.run([robot_sim(), "--port", "0", flag, str(fifo)], capture_output=True,
                       text=True, timeout=20)
    assert p.returncode != 0 and "is a FIFO, not a regular file" in p.stderr


def test_robot_sim_reads_a_64_mib_map_in_bounded_memory(tmp_path):
    big = tmp_path / "lines.map"
    with open(big, "wb") as f:
        f.write(b"\n" * (64 * 1024 * 1024 - 16))
    # a fresh Python whose one child is robot-sim: its children's peak is robot-sim's own
    probe = ("import resource, subprocess, sys; p = subprocess.run(sys.argv[1:], capture_output=True,"
             " text=True); print(p.returncode, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss);"
             " print(p.stderr)")
    out = subprocess.run([sys.executable, "-c", probe, robot_sim(), "--port", "0", "--map", str(big)],
                         capture_output=True, text=True, timeout=60).stdout
    code, peak_kb = (int(v) for v in out.split("\n", 1)[0].split())
    assert code != 0 and "no grid rows" in out
    assert peak_kb < 300 * 1024  # KiB: the file's 64 MiB and little more (was 2.2 GB)
