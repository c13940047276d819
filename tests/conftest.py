"""Shared test fixtures: where the shared MovingAI benchmark data lives."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
os.environ["LC_ALL"] = "C.UTF-8"  # the window's language follows the locale: tests read English
# a robot-sim that pathbot sim starts keeps its parameters here, not in the user's own state
os.environ["XDG_STATE_HOME"] = __import__("tempfile").mkdtemp(prefix="pathbot-state-")
MOVINGAI = ROOT.parent / "shared" / "benchmarks" / "movingai"


@pytest.fixture
def movingai_dir() -> Path:
    if not MOVINGAI.is_dir():
        pytest.skip("../shared/benchmarks/movingai is not present")
    return MOVINGAI


import subprocess  # noqa: E402


class RobotSim:
    """A running robot-sim process on an ephemeral loopback port."""

    def __init__(self, time_scale: float = 1.0, seed: int = 1, extra: tuple[str, ...] = (),
                 preexec_fn=None, bind: str = "127.0.0.1", scan_pace: bool | None = None) -> None:
        # faster than real time, simulated time waits for a localizer over 3 turns behind (as
        # a laptop at real time never is): no outcome depends on how busy the host is
        if scan_pace if scan_pace is not None else time_scale > 1:
            extra = ("--scan-pace", *extra)
        exe = Path(os.environ.get("ROBOT_SIM", ROOT / "build" / "host" / "robot-sim"))
        if not exe.exists():
            pytest.fail(f"{exe} is missing: run 'make firmware' (make test does it)")
        self.proc = subprocess.Popen(
            [str(exe), "--port", "0", "--bind", bind, "--time-scale", str(time_scale),
             "--seed", str(seed), "--quiet", *extra],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, preexec_fn=preexec_fn)
        line = self.proc.stdout.readline().split()
        if len(line) != 2 or line[0] != "LISTENING":
            self.stop()
            pytest.fail(f"robot-sim did not start: {line} {self.proc.stderr.read()}")
        self.host, self.port = bind, int(line[1])
        self.time_scale = time_scale

    @property
    def address(self) -> str:
        return f"[{self.host}]:{self.port}" if ":" in self.host else f"{self.host}:{self.port}"

    def stop(self) -> None:
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(5)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(5)


@pytest.fixture
def robot_sim():
    sim = RobotSim(time_scale=1.0)
    yield sim
    sim.stop()


@pytest.fixture
def fast_sim():
    """robot-sim with simulated time 10 times faster than real time."""
    sim = RobotSim(time_scale=10.0)
    yield sim
    sim.stop()


@pytest.fixture
def m02(tmp_path):
    """A copy of the bundled m02 map (JSON and grid) that a test may edit and save."""
    shutil.copy(ROOT / "maps" / "m02.json", tmp_path / "m02.json")
    shutil.copy(ROOT / "maps" / "m02.txt", tmp_path / "m02.txt")
    return tmp_path / "m02.json"


# `make test-fast` runs what is not slow: the tests that drive the window, robot-sim or a
# robot run are slow, and so is any test that allows itself more than a minute.
SLOW_MODULES = {
    "test_app", "test_app_link", "test_arrival", "test_battery_leds", "test_editor_window",
    "test_explore", "test_hostile_server", "test_languages_and_status",
    "test_live_editor", "test_localization_link", "test_never_lose_work", "test_owner_slots",
    "test_recording_window", "test_relay", "test_replay", "test_terrain_window", "test_thesis_firmware",
    "test_thesis_maps", "test_tuning", "test_tuning_window", "test_window_localization", "test_movingai",
    "test_firmware_check", "test_discovery_flood", "test_package", "test_saves", "test_link",
    "test_auth", "test_robot_sim", "test_travel_time", "test_framing", "test_hold", "test_inputs",
    "test_protocol_doc", "test_figures",
}


def pytest_configure(config) -> None:
    config.addinivalue_line("markers",
                            "slow: drives the window, robot-sim or a long run (make test-fast skips it)")


def pytest_collection_modifyitems(config, items) -> None:
    for item in items:
        timeout = item.get_closest_marker("timeout")
        if item.module.__name__.rsplit(".", 1)[-1] in SLOW_MODULES or (
                timeout is not None and timeout.args and timeout.args[0] > 60):
            item.add_marker(pytest.mark.slow)


@pytest.fixture
def window():
    """Opens the real window: ``window(map, **App options)`` gives the App and a Driver that
    posts events to it (the bundled m02 by default, never saved over). Every window it opened
    is closed after the test, whatever happened in it."""
    from gui import Driver

    from pathbot.app.app import App
    opened = []

    def open_window(map_path=ROOT / "maps" / "m02.json", **options):
        options.setdefault("save_on_close", False)
        app = App(str(map_path), **options)
        opened.append(app)
        return app, Driver(app)
    yield open_window
    for app in opened:
        app.close()
