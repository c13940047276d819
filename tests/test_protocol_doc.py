"""docs/PROTOCOL.md and the firmware's command table say the same: every command the robot
serves (its `help`, generated from command_table.cpp) is documented, and every command the
document lists is served."""

from __future__ import annotations

import re

from conftest import ROOT, RobotSim

from pathbot.link import RobotClient


def help_names(help_line: str) -> set[str]:
    """The command names of a `help` reply: each word outside the usage's parentheses."""
    names, depth = set(), 0
    for word in help_line.removeprefix("commands:").split():
        if depth == 0:
            names.add(re.match(r"[A-Za-z]+", word).group(0))
        depth += word.count("(") - word.count(")")
        if word.startswith("(no"):  # the note a robot without a lidar adds
            break
    return names


def table_names(text: str, heading: str) -> set[str]:
    """The command names in the first column of the table under ``heading``."""
    section = text.split(heading, 1)[1]
    names = set()
    for line in section.splitlines()[1:]:
        if line.startswith("#"):
            break
        if line.startswith("| `"):
            first = line.split(" | ")[0]
            names |= {span.split()[0] for span in re.findall(r"`([^`]+)`", first)}
    return names


def test_the_protocol_document_lists_exactly_the_commands_the_robot_serves():
    sim = RobotSim()
    try:
        with RobotClient(sim.host, sim.port) as c:
            served = help_names(c.request("help"))
    finally:
        sim.stop()
    documented = table_names((ROOT / "docs" / "PROTOCOL.md").read_text(), "\n## Commands\n")
    assert {"ping", "setPose", "path", "getScan", "correctPose", "hello", "auth"} <= served
    assert served - documented == set(), "served but not in docs/PROTOCOL.md's Commands"
    assert documented - served == set(), "in docs/PROTOCOL.md's Commands but not served"


def test_the_documented_status_keys_are_the_robots(robot_sim):
    """PROTOCOL.md's getStatus keys, and its example's, are those robot-sim answers, in order."""
    import re

    from pathbot.link import RobotClient
    doc = (ROOT / "docs" / "PROTOCOL.md").read_text()
    listed = re.search(r"keys, not the order\):\n\n`(mode=[^`]*)`", doc).group(1)
    example = re.search(r"->> getStatus\n\[server\] (mode=.*)\n", doc).group(1)
    with RobotClient(robot_sim.host, robot_sim.port) as c:
        served = c.request("getStatus")
    keys = [w.split("=", 1)[0] for w in served.split()]
    assert [w.split("=", 1)[0] for w in listed.split()] == keys
    assert [w.split("=", 1)[0] for w in example.split()] == keys
