"""Why the robot stopped, in plain words, from its getStatus fields (docs/PROTOCOL.md)."""

from __future__ import annotations

REASONS = {
    "collision": "it touched a wall (collision)",
    "watchdog": "the motor watchdog stopped the motors: the control loop ran {late_ms} ms late",
    "battery_cutoff": "the battery reached its cutoff voltage",
    "deadman": "no drive command came within the deadman time",
    "disconnect": "the client driving it disconnected",
    "stop": "it was told to stop",
    "mode": "its mode was changed",
    "test_done": "a wheel test ended",
    "encoder_dead_left": "fault: the left wheel was driven but its encoder gave no pulses "
                         "(encoder dead or unplugged, or the wheel stalled)",
    "encoder_dead_right": "fault: the right wheel was driven but its encoder gave no pulses "
                          "(encoder dead or unplugged, or the wheel stalled)",
    "reversed_left": "fault: the left wheel turned the wrong way (encoder or motor reversed)",
    "reversed_right": "fault: the right wheel turned the wrong way (encoder or motor reversed)",
    "runaway_left": "fault: the left wheel ran far faster than its setpoint (runaway)",
    "runaway_right": "fault: the right wheel ran far faster than its setpoint (runaway)",
}


def stop_reason(status: dict[str, str]) -> str:
    """A sentence for the ``reason=`` (and ``late_ms=``) fields; the bare state if none."""
    key = status.get("reason", "")
    text = REASONS.get(key)
    if text is None:
        return f"state {status.get('state', 'unknown')}" + (f", reason {key}" if key else "")
    return text.format(late_ms=status.get("late_ms", "?"))
