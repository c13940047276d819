"""Leftovers of the last red team (issue 20): each a file or a line that used to hurt."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys

import pytest
from conftest import ROOT

from pathbot.link import RobotClient, RobotError
from pathbot.maps import MapError
from pathbot.maps.loader import load_any, save_any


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


def test_sim_stats_checks_its_arguments(robot_sim):
    with RobotClient(robot_sim.host, robot_sim.port) as c:
        assert c.request("simStats").startswith("steps=")
        assert c.request("simStats reset").startswith("steps=")
        for bad in ("simStats now", "simStats reset reset"):
            with pytest.raises(RobotError, match="simStats takes nothing or reset"):
                c.request(bad)


def test_a_relative_thesis_map_still_saves_beside_itself(tmp_path):
    shutil.copy(ROOT / "maps" / "m02.json", tmp_path / "m.json")
    shutil.copy(ROOT / "maps" / "m02.txt", tmp_path / "m02.txt")
    doc = load_any(tmp_path / "m.json")
    save_any(doc, tmp_path / "m.json")
    assert load_any(tmp_path / "m.json").grid == doc.grid


def test_keygen_writes_a_private_random_key(tmp_path):
    import os
    import stat
    a, b = tmp_path / "a.key", tmp_path / "b.key"
    for path in (a, b):
        p = subprocess.run([sys.executable, "-m", "pathbot.cli", "keygen", str(path)],
                           capture_output=True, text=True, timeout=60)
        assert p.returncode == 0 and "128-bit" in p.stdout, p.stderr
        assert stat.S_IMODE(os.stat(path).st_mode) == 0o600
        key = path.read_text()
        assert len(key) == 33 and key.endswith("\n") and int(key, 16) >= 0
    assert a.read_text() != b.read_text()
    p = subprocess.run([sys.executable, "-m", "pathbot.cli", "keygen", str(a)], capture_output=True,
                       text=True, timeout=60)
    assert p.returncode == 2 and "exists already" in p.stderr  # never over a file


def test_weak_key_files_are_warned_about(tmp_path, capsys):
    import os

    from pathbot.link.keys import read_key_file
    key = tmp_path / "k"
    key.write_text("short\n")
    os.chmod(key, 0o644)
    assert read_key_file(str(key)) == b"short"
    err = capsys.readouterr().err
    assert "can be read by other users: chmod 600" in err and "a key of 5 bytes can be guessed" in err
    key.write_text("0123456789abcdef0123\n")
    os.chmod(key, 0o600)
    read_key_file(str(key))
    assert capsys.readouterr().err == ""
    exe = os.environ.get("ROBOT_SIM", str(ROOT / "build" / "host" / "robot-sim"))
    os.chmod(key, 0o640)
    sim = subprocess.Popen([exe, "--port", "0", "--quiet", "--key-file", str(key)],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert sim.stdout.readline().startswith("LISTENING")
    finally:
        sim.terminate()
        _, err = sim.communicate(timeout=10)
    assert "can be read by other users" in err and "can be guessed" not in err


@pytest.mark.parametrize("pose", ["garbage", "1 2", "1 inf 0", "nan 0 0", "1e999 0 0"])
def test_explore_on_a_robot_with_a_malformed_pose_is_one_line(pose):
    from fakeserver import line_server

    def robot(conn, line):
        if line == "simTruePose":
            conn.sendall(pose.encode() + b"\n")
        elif line == "getStatus":
            conn.sendall(b"mode=auto state=idle collisions=0\n")
        elif line.startswith("simScan"):
            conn.sendall(b" ".join([b"1.0"] * 31) + b"\n")
        else:
            conn.sendall(b"ok\n")
    s = line_server(robot)
    try:
        p = subprocess.run([sys.executable, "-m", "pathbot.cli", "explore", "maps/m02.json",
                            "--robot", s.address], cwd=ROOT, capture_output=True, text=True,
                           timeout=60)
    finally:
        s.close()
    assert p.returncode == 2 and p.stderr.count("\n") == 1, p.stderr
    assert "malformed reply" in p.stderr and "Traceback" not in p.stderr


def test_a_frozen_robot_sim_stops_its_motors_as_the_task_watchdog_would(robot_sim):
    """SIGSTOP for 3 s while driving: the ESP32's task watchdog would reset the chip after 1 s;
    robot-sim models it: the motors stop, the robot reports a fault, and it does not drive on."""
    import math
    import os
    import signal
    import time
    with RobotClient(robot_sim.host, robot_sim.port) as c:
        c.set_deadman(0)
        c.set_mode("manual")
        c.drive("forward")
        time.sleep(1.0)
        x0, y0, _ = c.true_pose()
        os.kill(robot_sim.proc.pid, signal.SIGSTOP)
        time.sleep(3.0)
        os.kill(robot_sim.proc.pid, signal.SIGCONT)
        time.sleep(1.0)
        st = c.status()
        x1, y1, _ = c.true_pose()
    assert st["state"] == "fault" and st["reason"] == "watchdog", st
    assert int(st["late_ms"]) >= 2500, st
    assert math.hypot(x1 - x0, y1 - y0) < 0.05  # it stopped (it drove 0.80 m before)


def test_pipelined_scans_do_not_stall_the_control_loop(tmp_path):
    """70 wide scans sent at once on a 100 m map while driving: the io thread is busy for a
    while, and simulated time waits for it (lock-step), so no control step is skipped, the
    watchdog does not trip and the robot drives on as it would have."""
    from conftest import RobotSim
    world = tmp_path / "big.map"
    world.write_text("\n".join(["." * 2000] * 2000) + "\n")
    sim = RobotSim(extra=("--map", str(world), "--cell-size", "0.05"))
    try:
        with RobotClient(sim.host, sim.port, timeout=30) as c:
            c.set_pose(50, 50, 0)
            c.set_deadman(0)
            c.set_mode("manual")
            c.drive("forward")
            c.sock.sendall(b"simScan 360 360 100\n" * 70)
            for _ in range(70):
                assert len(c._read_line().split()) == 360
            status, stats = c.status(), c.request("simStats")
        assert status["state"] == "driving" and status["reason"] == "none", status
        assert status["late_ms"] == "0"
        assert "skipped_steps=0" in stats and "watchdog_trips=0" in stats, stats
    finally:
        sim.stop()
