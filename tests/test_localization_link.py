"""Localization on a live robot-sim with its honest defaults (a lidar, uncalibrated wheels,
no oracle): the robot arrives where it should in truth, a kidnapping is noticed, a robot
without a lidar says so, and ``pathbot localize`` finds the robot from nowhere."""

from __future__ import annotations

import math
import re
import subprocess
import sys
import threading

import pytest
from conftest import ROOT, RobotSim

from pathbot.link import RobotClient, RobotError
from pathbot.link.send import send_map
from pathbot.maps.loader import load_any


def goal_of(path: str) -> tuple[float, float]:
    doc = load_any(path)
    return (doc.goal[0] + 0.5) * doc.cell_size, (doc.goal[1] + 0.5) * doc.cell_size


def true_distance_to_goal(sim: RobotSim, path: str) -> tuple[float, dict[str, str]]:
    gx, gy = goal_of(path)
    with RobotClient(sim.host, sim.port) as c:
        x, y, _ = c.true_pose()
        return math.hypot(x - gx, y - gy), c.status()


@pytest.mark.timeout(900)
@pytest.mark.parametrize("path,scale", [("maps/m02.json", 4.0), ("maps/warehouse.json", 8.0)])
def test_send_wait_arrives_within_3_cm_in_truth(path, scale):
    sim = RobotSim(time_scale=scale)
    try:
        r = send_map(path, (sim.host, sim.port), wait=True, timeout=800)
        assert r.code == 0, r.said
        dist, st = true_distance_to_goal(sim, path)
        assert st["state"] == "arrived" and st["collisions"] == "0", st
        assert dist <= 0.03, dist
        assert int(st["corrections"]) > 10, st  # the localizer, not luck, kept it on course
    finally:
        sim.stop()


@pytest.mark.timeout(600)
def test_odometry_alone_misses_where_localization_arrives():
    """The same run without the localizer ends off the goal: the defaults' wheel errors are real."""
    sim = RobotSim(time_scale=8.0)
    try:
        send_map("maps/warehouse.json", (sim.host, sim.port), wait=True, timeout=500, localize=False)
        dist, st = true_distance_to_goal(sim, "maps/warehouse.json")
        assert st["state"] != "arrived" or dist > 0.05, (dist, st)
    finally:
        sim.stop()


@pytest.mark.timeout(600)
def test_a_kidnapping_mid_path_is_noticed_and_never_ends_in_a_wall():
    path = "maps/m02.json"
    sim = RobotSim(time_scale=2.0)
    result: list[int] = []
    try:
        t = threading.Thread(target=lambda: result.append(
            send_map(path, (sim.host, sim.port), wait=True, timeout=400)))  # a SendResult
        t.start()
        with RobotClient(sim.host, sim.port, timeout=10) as c:
            while int(c.status().get("wp", "0")) < 3:  # wait for a state: three waypoints done
                if not t.is_alive():
                    break
            # carried into the middle of the open floor (no look-alike place in m02), turned
            c.request("simKidnap 1.7 1.75 1.0")
        t.join(420)
        assert not t.is_alive() and result
        out = "\n".join(result[0].said)
        dist, st = true_distance_to_goal(sim, path)
        assert st["collisions"] == "0", st
        assert "the robot is lost" in out, out  # noticed
        if result[0].code == 0:
            assert "found again at" in out, out
            assert dist <= 0.03, (dist, out)
        else:
            assert "the robot is lost" in out, out
            assert "found again" not in out, out
            assert st["state"] == "stopped", st
    finally:
        sim.stop()


@pytest.mark.timeout(300)
def test_a_robot_without_a_lidar_says_so_and_drives_on_odometry():
    sim = RobotSim(time_scale=8.0, extra=("--lidar", "none", "--ideal-wheels"))
    try:
        r = send_map("maps/m02.json", (sim.host, sim.port), wait=True, timeout=200)
        assert r.code == 0
        assert "warning: the robot has no lidar: driving on odometry alone" in r.said
        with RobotClient(sim.host, sim.port) as c:
            assert c.status()["lidar"] == "none"
    finally:
        sim.stop()


@pytest.mark.timeout(300)
def test_pathbot_localize_finds_the_robot_from_nowhere():
    sim = RobotSim(time_scale=2.0)
    try:
        with RobotClient(sim.host, sim.port) as c:
            c.set_pose(0.35, 1.25, 0.0)           # what the odometry believes ...
            c.request("simKidnap 2.65 1.65 1.0")  # ... and where the robot truly is (a
            # place only one of: the top and bottom rooms of m02 look alike from inside)
        p = subprocess.run([sys.executable, "-m", "pathbot.cli", "localize", "maps/m02.json", "--robot",
                            sim.address, "--global", "--seconds", "10"], cwd=ROOT, capture_output=True,
                           text=True, timeout=250)
        assert p.returncode == 0, p.stdout + p.stderr
        assert p.stdout.startswith("localized: "), p.stdout
        err = float(re.search(r"error ([0-9.]+) cm", p.stdout).group(1))
        assert err < 10, p.stdout
    finally:
        sim.stop()


@pytest.mark.timeout(300)
def test_the_scan_stream_is_sealed_like_every_line(tmp_path):
    """With a link key the turns and the corrections travel sealed, and send --wait still
    localizes the robot to its goal."""
    key = tmp_path / "robot.key"
    key.write_text("correct horse battery\n")
    sim = RobotSim(time_scale=8.0, extra=("--key-file", str(key)))
    try:
        r = send_map("maps/m02.json", (sim.host, sim.port), wait=True, timeout=200,
                     key=b"correct horse battery")
        assert r.code == 0, r.said
        with RobotClient(sim.host, sim.port, key=b"correct horse battery") as c:
            assert c.channel is not None  # sealed
            assert len(c.request("getScan").split()) == 6
            assert int(c.status()["corrections"]) > 10
    finally:
        sim.stop()


@pytest.mark.timeout(300)
def test_a_lidar_that_stops_turning_is_said_once_and_the_robot_drives_on():
    sim = RobotSim(time_scale=8.0, extra=("--ideal-wheels",))
    try:
        with RobotClient(sim.host, sim.port) as c:
            c.request("simFault lidar-stopped")
        r = send_map("maps/m02.json", (sim.host, sim.port), wait=True, timeout=200)
        assert r.code == 0, r.said
        assert sum("warning: lidar: lidar stalled" in line for line in r.said) == 1, r.said
    finally:
        sim.stop()


def test_scan_pace_holds_simulated_time_for_a_lidar_reader_behind():
    """--scan-pace: robot-sim at 50x waits for a slow reader of getScan, 3 turns at most."""
    import time as _time
    for paced, most in ((True, 4), (False, 20)):
        sim = RobotSim(time_scale=50.0, scan_pace=paced)
        try:
            with RobotClient(sim.host, sim.port) as c:
                seq = lambda: int(c.request("getScan").split()[0])  # noqa: E731
                while True:  # wait for a state: the first turn
                    try:
                        first = seq()
                        break
                    except RobotError:
                        continue
                _time.sleep(0.5)  # a busy laptop: 25 s of robot time at 50x
                jump = seq() - first
                held = int(dict(kv.split("=") for kv in c.request("simStats").split())["scan_held_ms"])
            assert (jump <= most and held > 0) if paced else (jump > most and held == 0), (jump, held)
        finally:
            sim.stop()
