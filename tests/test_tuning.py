"""Runtime parameters, wheel tests, telemetry and injected faults, against the real robot-sim."""

from __future__ import annotations

import socket
import subprocess
import time

import pytest
from conftest import ROOT, RobotSim

from pathbot.link import RobotClient, RobotError
from pathbot.link import tuning as T
from pathbot.link.telemetry import parse_telemetry

WHEEL_STEP = ROOT / "build" / "host" / "wheel-step"


def other_value(p: T.Param) -> float:
    """A value in p's range that is not its current one (a whole number for whole ones)."""
    v = p.value + (p.high - p.low) * 0.1
    if v > p.high:
        v = p.value - (p.high - p.low) * 0.1
    return float(round(v)) if p.name.endswith("_ms") or p.name == "feedforward" else v


def wait_state(c: RobotClient, state: str, timeout: float = 60.0) -> dict[str, str]:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        st = c.status()
        if st["state"] == state:
            return st
        time.sleep(0.02)
    raise AssertionError(f"state {state} not reached: {st}")


def test_every_parameter_is_set_saved_kept_over_a_restart_and_reset(tmp_path):
    sim = RobotSim(time_scale=10.0, extra=("--state-dir", str(tmp_path)))
    try:
        with RobotClient(sim.host, sim.port) as c:
            defaults = {p.name: p for p in T.params(c)}
            assert len(defaults) >= 20
            wanted = {}
            for p in defaults.values():
                v = 1.0 if p.name == "feedforward" else other_value(p)
                if p.name == "battery_cutoff":
                    v = defaults["battery_low"].value - 1.0
                # a geometry this far from the hardware's must be confirmed (it is refused otherwise)
                T.set_param(c, p.name, v, confirm=p.name in ("wheel_radius_left", "wheel_radius_right",
                                                           "track_width"))
                wanted[p.name] = v
            got = T.param_values(c)
            for name, v in wanted.items():
                assert got[name] == pytest.approx(v, abs=1e-6), name
            T.save_params(c)
    finally:
        sim.stop()
    assert (tmp_path / "params.txt").read_text().startswith("pathbot-params 1\n")
    sim = RobotSim(time_scale=10.0, extra=("--state-dir", str(tmp_path)))
    try:
        with RobotClient(sim.host, sim.port) as c:
            kept = T.param_values(c)
            for name, v in wanted.items():
                assert kept[name] == pytest.approx(v, abs=1e-6), name
            assert c.request("paramsInfo") == "schema=1 stored=1 storage=yes reset=none"
            assert c.status()["deadman"] == str(int(wanted["deadman_ms"]))  # in force, not only listed
            T.reset_params(c)
            assert T.param_values(c) == {n: p.value for n, p in defaults.items()}
    finally:
        sim.stop()
    assert not (tmp_path / "params.txt").exists()
    sim = RobotSim(time_scale=10.0, extra=("--state-dir", str(tmp_path)))
    try:
        with RobotClient(sim.host, sim.port) as c:
            assert T.params(c)[0].value == defaults["pid_kp"].value  # the reset was kept too
    finally:
        sim.stop()


def test_a_broken_params_file_gets_the_defaults_and_a_message(tmp_path):
    (tmp_path / "params.txt").write_bytes(b"\x00\xff" * 5000)
    sim = RobotSim(time_scale=10.0, extra=("--state-dir", str(tmp_path)))
    try:
        with RobotClient(sim.host, sim.port) as c:
            assert "error=unreadable" in c.request("paramsInfo")
            assert c.request("ping") == "pong"
    finally:
        sim.stop()


def test_out_of_range_and_unknown_parameters_are_refused(fast_sim):
    with RobotClient(fast_sim.host, fast_sim.port) as c:
        before = c.request("params")
        for line, reason in [("setParam pid_kp -1", "out of range: pid_kp takes 0..1000 %/(rad/s)"),
                             ("setParam top_speed 1e9", "out of range: top_speed takes 0.5..50 rad/s"),
                             ("setParam deadman_ms 2.5", "out of range: deadman_ms takes whole 0..60000 ms"),
                             ("setParam pid_kp inf", "bad number: inf"),
                             ("setParam warp 1", "unknown parameter: warp"),
                             ("getParam warp", "unknown parameter: warp"),
                             ("setParam battery_cutoff 15",
                              "out of range: battery_cutoff must be below battery_low")]:
            with pytest.raises(RobotError) as e:
                c._ok(line)
            assert e.value.reason == reason
        assert c.request("params") == before
        with pytest.raises(RobotError, match="no parameter storage"):
            T.save_params(c)


def wheel_step_trace(kp: float, ki: float, kd: float, target: float,
                     seconds: float) -> list[tuple[float, float]]:
    out = subprocess.run([str(WHEEL_STEP), "--kp", str(kp), "--ki", str(ki), "--kd", str(kd), "--target",
                          str(target), "--seconds", str(seconds), "--trace"],
                         capture_output=True, text=True, check=True).stdout.splitlines()
    return [tuple(map(float, line.split())) for line in out if len(line.split()) == 2]


@pytest.mark.parametrize("kp", [0.610352, 3.0])
def test_the_step_test_matches_the_wheel_step_benchmark(fast_sim, kp):
    """stepTest's measured speeds are the benchmark model's true speed averaged over each
    control period (what a 14-pulse encoder sees), within its quantisation and noise."""
    with RobotClient(fast_sim.host, fast_sim.port) as c:
        T.set_param(c, "pid_kp", kp)
        gains = T.param_values(c)
        r = T.step_test(c, "L", 8.0, 1500)
        assert c.status()["state"] == "idle" and c.status()["reason"] == "test_done"
    assert len(r.samples) == 15
    assert [s.t for s in r.samples] == pytest.approx([0.1 * i for i in range(15)])
    assert r.samples[-1].setpoint == pytest.approx(8.0)
    trace = wheel_step_trace(gains["pid_kp"], gains["pid_ki"], gains["pid_kd"], 8.0, 1.5)
    for k, s in enumerate(r.samples[1:], start=1):
        window = [v for t, v in trace if (k - 1) * 0.1 < t <= k * 0.1 + 1e-9]
        mean = sum(window) / len(window)
        assert s.speed == pytest.approx(mean, abs=0.35), (k, s.speed, mean)
    m = r.metrics()
    assert m["rise_s"] is not None and m["overshoot_pct"] is not None


def test_higher_gain_changes_the_step_response(fast_sim):
    with RobotClient(fast_sim.host, fast_sim.port) as c:
        soft = T.step_test(c, "R", 8.0, 1500).metrics()
        T.set_param(c, "pid_kp", 10.0)
        stiff = T.step_test(c, "R", 8.0, 1500).metrics()
    assert stiff["overshoot_pct"] < soft["overshoot_pct"]


def test_step_test_refuses_what_it_cannot_do(fast_sim):
    with RobotClient(fast_sim.host, fast_sim.port) as c:
        for line, reason in [("stepTest X 8 1000", "out of range: stepTest takes the wheel L or R"),
                             ("stepTest L 99 1000", "out of range: stepTest takes a speed of 0 < |SPEED| "
                                                    "<= top_speed (15.000000)"),
                             ("stepTest L 8 99999",
                              "out of range: stepTest takes whole milliseconds 100..5000"),
                             ("stepTest L 8", "wrong number of arguments: stepTest takes 3")]:
            with pytest.raises(RobotError) as e:
                c._ok(line)
            assert e.value.reason == reason
        c.set_mode("auto")
        with pytest.raises(RobotError, match="wrong mode"):
            c._ok("stepTest L 8 1000")
        c.set_mode("manual")
        c._ok("stepTest L 8 3000")
        with pytest.raises(RobotError, match="busy"):
            c.drive("forward")
        c.stop()
        assert c.request("testResult") == "aborted"


def test_self_test_sees_each_encoder_count_and_its_direction():
    sim = RobotSim(time_scale=10.0, extra=("--encoder", "ab"))
    try:
        with RobotClient(sim.host, sim.port) as c:
            good = T.self_test(c)
            c._ok("simFault encoder-reversed R")
            bad = T.self_test(c)
            c._ok("simFault clear")
            c._ok("simFault encoder-dead L")
            dead = T.self_test(c)
    finally:
        sim.stop()
    for w in ("L", "R"):
        fwd, back = map(int, good[w]["pulses"].split(","))
        assert fwd > 100 and back < -100 and good[w]["dir"] == "ok"
        assert float(good[w]["ppr"]) == pytest.approx(14, rel=0.15)
    assert bad["R"]["dir"] == "reversed" and bad["L"]["dir"] == "ok"
    assert dead["L"]["pulses"] == "0,0" and dead["L"]["dir"] == "none"


def test_a_dead_encoder_stops_the_robot_until_the_fault_is_cleared(fast_sim):
    with RobotClient(fast_sim.host, fast_sim.port) as c:
        c._ok("simFault encoder-dead L")
        c.set_deadman(0)
        c.drive("forward")
        st = wait_state(c, "fault")
        assert st["reason"] == "encoder_dead_left" and st["fault"] == "encoder_dead_left"
        t = parse_telemetry(c.request("getTelemetry"))  # both wheels stopped: no setpoint, no duty
        assert (t["set_left"], t["duty_left"], t["set_right"], t["duty_right"]) == (0, 0, 0, 0)
        with pytest.raises(RobotError, match="fault: encoder_dead_left"):
            c.drive("forward")
        c._ok("simFault clear")
        c._ok("clearFault")
        c.drive("forward")
        assert c.status()["state"] == "driving"


def test_a_reversed_encoder_is_a_fault_on_a_two_channel_robot_and_refused_on_channel_a(fast_sim):
    with RobotClient(fast_sim.host, fast_sim.port) as c:
        with pytest.raises(RobotError, match="needs two channels"):
            c._ok("simFault encoder-reversed R")
    sim = RobotSim(time_scale=10.0, extra=("--encoder", "ab"))
    try:
        with RobotClient(sim.host, sim.port) as c:
            c._ok("simFault encoder-reversed R")
            c.set_mode("auto")
            c.send_path([(0.0, 0.0), (1.0, 0.0)])
            st = wait_state(c, "fault")
            assert st["reason"] == "reversed_right"
    finally:
        sim.stop()


def test_telemetry_is_compact_and_follows_the_wheels(fast_sim):
    with RobotClient(fast_sim.host, fast_sim.port) as c:
        first = parse_telemetry(c.request("getTelemetry"))
        assert first["state"] == "idle" and first["set_left"] == 0
        c.set_speed(5.0, 5.0)
        for _ in range(2000):  # until the ramped setpoint is up and the wheel follows it
            t = parse_telemetry(c.request("getTelemetry"))
            if t["left"] > 2.0 and t["set_left"] == pytest.approx(5.0):
                break
            c.set_speed(5.0, 5.0)
        assert t["t_ms"] > first["t_ms"] and t["set_left"] == pytest.approx(5.0) and t["left"] > 2.0
        assert t["state"] == "driving" and 12.0 < t["battery"] < 17.0
        assert len(c.request("getTelemetry")) < 80


def test_with_a_key_parameters_need_authentication(tmp_path):
    key = tmp_path / "robot.key"
    key.write_text("correct horse battery\n")
    sim = RobotSim(time_scale=10.0, extra=("--key-file", str(key)))
    try:
        with socket.create_connection((sim.host, sim.port), timeout=5) as s:  # no key: refused
            f = s.makefile("rw")
            for line in ("setParam pid_kp 2", "saveParams", "stepTest L 8 1000", "params"):
                f.write(line + "\n")
                f.flush()
                assert f.readline().strip() == "error unauthorized"
        with RobotClient(sim.host, sim.port, key=b"correct horse battery") as c:
            T.set_param(c, "pid_kp", 2.0)
            assert c.request("getParam pid_kp") == "2.000000"
    finally:
        sim.stop()


@pytest.mark.parametrize("fault", ["radius L 1.03", "radius R 0.98"])
def test_umbmark_on_a_mis_set_radius_cuts_the_square_error_five_times(fault):
    """robot-sim's left (right) wheel is really 3 % larger (2 % smaller) than configured;
    after the guided run the square's return error is at least 5 times smaller."""
    from pathbot.link import calibration as K
    sim = RobotSim(time_scale=20.0)
    try:
        with RobotClient(sim.host, sim.port) as c:
            c._ok("simFault " + fault)
            rounds = K.run_umbmark(c)
            after = K.square_error(c)
            fix = c.request("getParam fix_gain")
    finally:
        sim.stop()
    before = rounds[0].error
    print(f"{fault}: return error {before * 100:.2f} cm -> {after * 100:.2f} cm ({before / after:.1f}x)")
    assert before > 0.05 and after * 5 <= before
    g = rounds[-1].correction.after
    truth = 1.03 if fault.startswith("radius L") else 1 / 0.98  # left over right, really
    assert g.left_radius / g.right_radius == pytest.approx(truth, rel=0.005)
    assert fix == "0.100000"  # the pose fix is back on after the run


def test_umbmark_formulas_recover_a_known_geometry():
    """The closed form against a kinematic square driven on odometry: first order, so exact
    for small errors."""
    import math

    from pathbot.link.calibration import Geometry, umbmark

    def drive(side, cw, ratio, track_scale, b=0.15, n=400):
        cl, cr = 2 / (ratio + 1), 2 / (1 / ratio + 1)
        x = y = th = 0.0
        for _ in range(4):
            for dl, dr in [(side / n, side / n)] * n + [((1 if cw else -1) * math.pi / 4 * b / n,
                                                         -(1 if cw else -1) * math.pi / 4 * b / n)] * n:
                dl, dr = dl * cl, dr * cr
                ds, dth = (dl + dr) / 2, (dl - dr) / (b * track_scale)
                x, y, th = x + ds * math.cos(th + dth / 2), y + ds * math.sin(th + dth / 2), th + dth
        return x, y

    for ratio, scale in [(1.002, 1.0), (1.0, 1.004), (0.998, 0.997)]:
        c = umbmark(drive(1.0, True, ratio, scale), drive(1.0, False, ratio, scale), 1.0,
                    Geometry(0.032, 0.032, 0.15))
        assert c.ratio == pytest.approx(ratio, abs=2e-4)
        assert c.track_scale == pytest.approx(scale, abs=5e-4)


def test_the_robot_sim_that_pathbot_sim_starts_keeps_its_parameters(tmp_path, monkeypatch):
    """make run's robot-sim keeps saveParams in ~/.local/state/pathbot/robot-sim (here a
    temporary XDG_STATE_HOME): a restart finds them, as a robot finds them in flash."""
    from pathbot.link.robot_sim import robot_sim_state_dir, start_robot_sim
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path))
    exe = str(ROOT / "build" / "host" / "robot-sim")
    for expect in (None, "3.000000"):
        proc, port = start_robot_sim(exe, port=0)
        try:
            with RobotClient("127.0.0.1", port) as c:
                if expect is None:
                    T.set_param(c, "pid_kp", 3.0)
                    T.save_params(c)
                else:
                    assert c.request("getParam pid_kp") == expect
        finally:
            proc.terminate()
            proc.wait(5)
    assert (robot_sim_state_dir() / "params.txt").is_file()
