"""robot-sim's lifecycle for the launchers (``pathbot sim --robot-sim``, the tests): start it
knowing a map's walls, advertise it over mDNS, place its robot on the map's start."""

from __future__ import annotations

import os
import sys
from pathlib import Path

from ..maps import MapError


def world_doc(map_path: str):
    """The map robot-sim is to know, read once for the launcher; None (and a note) if not."""
    from ..maps.loader import load_any
    try:
        return load_any(map_path)
    except MapError as e:
        print(f"robot-sim runs without walls: {e}", file=sys.stderr)
        return None


def world_args(doc) -> list[str]:
    """robot-sim's --map for a map of any format: its grid converted to a MovingAI file."""
    import atexit
    import tempfile

    from ..maps.loader import save_any
    fd, tmp = tempfile.mkstemp(prefix="pathbot-world-", suffix=".map")
    os.close(fd)
    atexit.register(lambda: os.path.exists(tmp) and os.unlink(tmp))
    save_any(doc, tmp, "movingai")
    return ["--map", tmp, "--cell-size", repr(doc.cell_size), "--radius", repr(doc.robot.radius)]


def robot_sim_state_dir() -> Path:
    """Where the started robot-sim keeps its saved parameters, as a robot keeps them in flash:
    $XDG_STATE_HOME/pathbot/robot-sim (~/.local/state/pathbot/robot-sim)."""
    base = os.environ.get("XDG_STATE_HOME") or str(Path.home() / ".local" / "state")
    return Path(base) / "pathbot" / "robot-sim"


def start_robot_sim(exe: str, port: int = 3333, world=None, state_dir: str | None = None):
    """Start robot-sim on 127.0.0.1 (port 3333, or any free one if taken), knowing the walls
    of the map ``world`` when one is given, keeping saveParams in ``state_dir`` (default
    robot_sim_state_dir(); "none": not kept); (process, port)."""
    import subprocess
    extra = []
    state = None if state_dir == "none" else Path(state_dir) if state_dir else robot_sim_state_dir()
    if state is not None:
        try:
            state.mkdir(parents=True, exist_ok=True)
            extra += ["--state-dir", str(state)]
        except OSError as e:
            print(f"robot-sim keeps no parameters: {state}: {e.strerror}", file=sys.stderr)
    if world is not None:
        try:
            extra += world_args(world)
        except (MapError, OSError) as e:
            print(f"robot-sim runs without walls: {e}", file=sys.stderr)
    for p in (port, 0):
        proc = subprocess.Popen([exe, "--port", str(p), "--quiet", *extra], stdout=subprocess.PIPE,
                                text=True)
        words = proc.stdout.readline().split()
        if len(words) == 2 and words[0] == "LISTENING":
            print(f"robot-sim listening on 127.0.0.1:{words[1]}")
            return proc, int(words[1])
        proc.wait(5)
    raise OSError(f"could not start {exe}")


def advertise_robot_sim(port: int):
    """Announce the started robot-sim over mDNS as the robot announces itself, so that the
    Find button and ``pathbot robots`` list it; None (and a note) if that cannot be done."""
    import socket

    from ..link import RobotClient
    from ..link.discovery import Advertiser
    try:
        with RobotClient("127.0.0.1", port, timeout=2.0) as c:
            fw, proto = c.version()
        return Advertiser(f"robot-sim on {socket.gethostname()}", "127.0.0.1", port, fw, proto)
    except Exception as e:  # no network, no multicast, a zeroconf error: the sim still runs
        print(f"robot-sim is not advertised over mDNS: {type(e).__name__}: {e}", file=sys.stderr)
        return None


def place_robot(port: int, doc) -> None:
    """Put robot-sim's robot on the map's start cell, facing +x (it starts at 0, 0)."""
    from ..link import LinkError, RobotClient
    if doc.start is None:
        return
    try:
        with RobotClient("127.0.0.1", port, timeout=2.0) as c:
            c.set_pose((doc.start[0] + 0.5) * doc.cell_size, (doc.start[1] + 0.5) * doc.cell_size, 0.0)
    except (LinkError, OSError):
        pass
