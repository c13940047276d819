"""Hold-to-drive: repeat while held, stop on release, ignore the release of another key."""

from pathbot.link import HeldDrive


def test_press_repeat_release():
    h = HeldDrive(repeat_s=0.15)
    assert h.press("forward") == "forward"
    h.sent(10.0)
    assert h.due(10.1) is None
    assert h.due(10.2) == "forward"
    h.sent(10.2)
    assert h.due(10.3) is None
    assert h.release("turnLeft") is None  # not the held key: keep driving
    assert h.cmd == "forward"
    assert h.release("forward") == "noMovment"
    assert h.due(99.0) is None


def test_a_second_key_takes_over():
    h = HeldDrive()
    h.press("forward")
    h.press("turnRight")
    assert h.release("forward") is None
    assert h.release("turnRight") == "noMovment"
