"""Every command in the README's ``sh`` blocks runs as shown, in a fresh folder, in order (a
later one reads what an earlier one wrote), or is named here with the test that drives it:
a window, the CI itself, the ESP-IDF tool."""

from __future__ import annotations

import re
import shlex
import subprocess
import sys

import pytest
from conftest import ROOT, RobotSim

# commands that open a window or need what a test cannot have, with the test that covers
# each: as written, or (ending in a space) every command that starts so
ELSEWHERE = {
    "make run": "tests/test_battery_leds.py",              # the window on m02 with robot-sim
    "make test": ".ci/run",                                # it is the CI
    "pathbot explore maps/warehouse.json": "tests/test_explore.py",
    "pathbot explore MAP --robot HOST:PORT": "tests/test_explore.py",
    "pathbot replay run.jsonl": "tests/test_replay.py",
    "pathbot figures": "tests/test_figures.py",            # ../shared/seed/maps
    "pathbot figures path/to/maps --out figs": "tests/test_figures.py",
    "pathbot bench ../shared/benchmarks/movingai/den312d.map ": "tests/test_movingai.py",  # ../shared
    "cd firmware": "tests/test_firmware_check.py", "idf.py ": "tests/test_firmware_check.py",
}
SHARED = ROOT.parent / "shared"
# a window command run for a few frames without a display, as the window tests run it
HEADLESS = {"pathbot sim": ["--headless", "--frames", "30"]}


def readme_commands() -> list[str]:
    """The READMEs' ``sh`` blocks, one command a line (continuations joined, comments cut)."""
    text = "".join((ROOT / f).read_text(encoding="utf-8") for f in ("README.md", "firmware/README.md"))
    out = []
    for block in re.findall(r"^```sh\n(.*?)^```", text, flags=re.S | re.M):
        for line in block.replace("\\\n", " ").splitlines():
            line = line.split("  #")[0].strip()
            if line:
                out.append(re.sub(r"^\.venv/bin/", "", line))
    return out


def elsewhere(cmd: str) -> str | None:
    return next((t for c, t in ELSEWHERE.items() if cmd == c or (c.endswith(" ") and cmd.startswith(c))),
                None)


def test_the_readmes_commands_are_each_run_here_or_named_with_their_test():
    cmds = readme_commands()
    assert len(cmds) >= 25, cmds  # 23 in README.md, 4 in firmware/README.md
    for cmd in cmds:
        where = elsewhere(cmd)
        assert where is None or (ROOT / where).exists(), (cmd, where)
        assert where is not None or cmd.startswith("pathbot "), f"not run nor named: {cmd}"


@pytest.mark.slow
@pytest.mark.timeout(900)
def test_the_readmes_commands_run_as_shown(tmp_path):
    (tmp_path / "maps").symlink_to(ROOT / "maps")
    from pathbot.link.robot_sim import world_args
    from pathbot.maps.loader import load_any
    sim = RobotSim(time_scale=8.0, extra=tuple(world_args(load_any(ROOT / "maps" / "m02.json"))))
    ran = []
    try:
        for cmd in readme_commands():
            if elsewhere(cmd):
                continue
            if "../shared/" in cmd and not SHARED.is_dir():
                continue  # the benchmark maps beside the checkout: not on every machine
            cmd = cmd.replace("../shared/", f"{SHARED}/")  # run here, in the fresh folder
            args = shlex.split(cmd.replace("127.0.0.1:3333", sim.address))[1:]
            args += HEADLESS.get(" ".join(cmd.split()[:2]), [])
            p = subprocess.run([sys.executable, "-m", "pathbot.cli", *args], cwd=tmp_path,
                               capture_output=True, text=True, timeout=600,
                               env={**__import__("os").environ, "SDL_VIDEODRIVER": "dummy"})
            assert p.returncode == 0, (cmd, p.stdout[-2000:], p.stderr[-2000:])
            assert "Traceback" not in p.stderr, (cmd, p.stderr)
            ran.append(cmd)
    finally:
        sim.stop()
    made = {p.name for p in tmp_path.rglob("*") if p.is_file()}
    for name in ("maze.json", "rooms.json", "r.map", "maze.scen", "compare.png", "run.jsonl",
                 "session.jsonl", "explore.jsonl", "run.png", "run.gif"):
        assert name in made, (name, sorted(made))
    assert len(ran) >= 15, ran


def test_the_readmes_python_example_runs():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    code = re.search(r"^```python\n(.*?)^```", text, flags=re.S | re.M).group(1)
    env: dict = {}
    exec(compile(code, "README.md", "exec"), env)  # noqa: S102 - the README's own example
    r = env["r"]
    assert r.path[0] == (0, 0) and r.path[-1] == (4, 2) and r.admissible
