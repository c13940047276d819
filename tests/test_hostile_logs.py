"""Hostile session logs: each is read or refused in one line naming the file and the line,
never a traceback, in bounded memory, by the reader and by every command that uses a log
(replay --headless, plot, --gif)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from pathbot.session import LogError, read_log
from pathbot.session.schema import SCHEMA
from pathbot.session.summary import summarize
from pathbot.session.timeline import Timeline

HEADER = {"t": 0, "kind": "header", "format": "pathbot-session", "version": 1, "tool": "send"}
MAP = {"t": 0.1, "kind": "map", "width": 3, "height": 2, "cell_size": 0.1, "rows": ["...", ".#."]}
SENT = {"t": 0.2, "kind": "sent", "metres": [[0.05, 0.05], [0.25, 0.05]]}
TELE = {"t": 0.3, "kind": "telemetry", "x": 0.1, "y": 0.05, "theta": 0.0, "mode": "auto",
        "state": "driving", "true": [0.1, 0.05, 0.0], "collisions": 0}


def write(path: Path, *events: dict | str) -> Path:
    lines = [e if isinstance(e, str) else json.dumps(e) for e in (HEADER, *events)]
    path.write_text("\n".join(lines) + "\n")
    return path


def run_cli(*args: str, limit_mb: int | None = None) -> subprocess.CompletedProcess:
    """``pathbot ARGS`` in a child, its address space bounded to ``limit_mb`` if given."""
    pre = ""
    if limit_mb:
        pre = (f"import resource; resource.setrlimit(resource.RLIMIT_AS, ({limit_mb << 20}, "
               f"{limit_mb << 20})); ")
    code = pre + "import sys; from pathbot.cli import main; sys.exit(main(sys.argv[1:]))"
    return subprocess.run([sys.executable, "-c", code, *args], capture_output=True, text=True,
                          timeout=120, env={"SDL_VIDEODRIVER": "dummy", "SDL_AUDIODRIVER": "dummy",
                                            "MPLBACKEND": "Agg", "PATH": "/usr/bin:/bin",
                                            "LC_ALL": "C.UTF-8"})


# each one a finding of the red team: the event, and what the error says
FIELD_CASES = [
    ({**TELE, "collisions": float("inf")}, "'collisions' must be a whole number"),
    ({"t": 0.4, "kind": "sent"}, "'metres' missing"),
    ({"t": 0.4, "kind": "sent", "metres": [[1.0]]}, "'metres' must be a list of [x, y] points"),
    ({**TELE, "x": "0.1"}, "'x' must be a number"),
    ({**MAP, "t": 0.4, "cell_size": 1e308}, "'cell_size' must be a number"),
    ({"t": 0.4, "kind": "explore", "x": 0.1, "y": 0.1, "walls": [[10 ** 18, 0]]},
     "'walls' must be a list of [x, y] cells"),
    ({**TELE, "true": [0.1, float("inf"), 0.0]}, "'true' must be a list of 3 numbers"),
    ({"t": 0.4, "kind": "plan", "found": True, "waypoints": [[0, 0]], "metres": [[0, 0]],
      "expanded": -1}, "'expanded' must be a whole number"),
]


@pytest.mark.parametrize("event, message", FIELD_CASES)
def test_a_field_of_the_wrong_type_is_one_line_with_its_line(tmp_path, event, message):
    log = write(tmp_path / "bad.jsonl", MAP, SENT, event)
    with pytest.raises(LogError) as e:
        read_log(log)
    assert message in str(e.value) and str(e.value).startswith(f"{log}:4: ")
    for args in (("replay", str(log), "--headless"), ("plot", str(log), "-o", str(tmp_path / "o.png"))):
        p = run_cli(*args)
        assert p.returncode == 2 and "Traceback" not in p.stderr, p.stderr
        assert p.stderr.strip().count("\n") == 0 and f"{log}:4:" in p.stderr


@pytest.mark.parametrize("line, message", [
    ('{"t": 1e308, "kind": "status"}', "'t' must be seconds 0..1e+09"),
    ('{"t": 1, "kind": "telemetry", "x": ' + "9" * 5000 + "}", "bad JSON: a number too long"),
    ('{"t": 1, "kind": "map", "width": 5000, "height": 5000, "cell_size": 0.1, "rows": []}',
     "map event: 0 rows for a 5000x5000 map"),
])
def test_huge_numbers_are_one_line(tmp_path, line, message):
    log = write(tmp_path / "big.jsonl", line, MAP)
    with pytest.raises(LogError) as e:
        read_log(log)
    assert message in str(e.value)


def test_missing_optional_fields_replay_plot_and_render(tmp_path):
    """telemetry without theta, a plan without a path, explore without walls: the commands
    draw what there is."""
    pytest.importorskip("matplotlib")
    pytest.importorskip("PIL")
    log = write(tmp_path / "thin.jsonl", MAP, SENT, {"t": 0.3, "kind": "telemetry", "x": 0.1, "y": 0.1},
                {"t": 0.4, "kind": "plan", "found": True, "waypoints": [[0, 0]], "metres": [[0.05, 0.05]]},
                {"t": 0.5, "kind": "explore", "x": 0.15, "y": 0.05})
    session = read_log(log)
    assert session.of("telemetry")[0]["theta"] is None  # missing: None, for every reader
    assert dict(summarize(Timeline(session)))["distance"]
    for args in (("replay", str(log), "--headless"), ("plot", str(log), "-o", str(tmp_path / "o.png")),
                 ("replay", str(log), "--gif", str(tmp_path / "o.gif"))):
        p = run_cli(*args)
        assert p.returncode == 0 and "Traceback" not in p.stderr, (args, p.stderr)


def test_a_long_log_renders_a_bounded_gif(tmp_path):
    """A log that says it lasted ten years renders a GIF of a bounded number of frames, soon."""
    pytest.importorskip("PIL")
    log = write(tmp_path / "long.jsonl", MAP, {"t": 3.2e8, "kind": "disc", "x": 0.15, "y": 0.05})
    p = run_cli("replay", str(log), "--gif", str(tmp_path / "o.gif"))
    assert p.returncode == 0 and "frames" in p.stdout, p.stderr


def test_a_valid_log_reads_in_a_small_address_space_and_a_huge_line_is_refused(tmp_path):
    """The reader used to ask for 1 GiB at once: a 244-event log died under a 1 GB limit."""
    log = write(tmp_path / "ok.jsonl", MAP, SENT, *({**TELE, "t": 0.3 + i / 100} for i in range(240)))
    p = run_cli("replay", str(log), "--headless", limit_mb=1024)
    assert p.returncode == 0 and "duration" in p.stdout, p.stderr
    huge = tmp_path / "huge.jsonl"
    with huge.open("wb") as f:
        f.write((json.dumps(HEADER) + "\n").encode())
        f.write(b'{"t": 1, "kind": "status", "text": "' + b"x" * (70 << 20) + b'"}\n')
    p = run_cli("replay", str(huge), "--headless", limit_mb=1024)
    assert p.returncode == 2 and "line longer than 64 MiB" in p.stderr and "Traceback" not in p.stderr


def test_the_largest_valid_map_plots_in_bounded_memory(tmp_path):
    pytest.importorskip("matplotlib")
    rows = ["." * 5000] * 5000
    log = write(tmp_path / "bigmap.jsonl", {**MAP, "width": 5000, "height": 5000, "rows": rows})
    p = run_cli("plot", str(log), "-o", str(tmp_path / "o.png"), limit_mb=1536)
    assert p.returncode == 0 and "Traceback" not in p.stderr, p.stderr


# -- property: any event of any shape is read or refused in one line ------------------------
JSONISH = st.recursive(
    st.none() | st.booleans() | st.integers(-10 ** 20, 10 ** 20) | st.floats(allow_nan=False)
    | st.text(max_size=8),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=6), inner, max_size=4),
    max_leaves=12)


@st.composite
def events(draw):
    kind = draw(st.sampled_from([*SCHEMA, "header", "other"]))
    fields = SCHEMA.get(kind, {})
    event = {"t": draw(st.floats(0, 10) | JSONISH), "kind": kind}
    for name in fields:
        if draw(st.booleans()):
            event[name] = draw(JSONISH)
    return event


# `make fuzz` runs it long, on new examples each run (PATHBOT_FUZZ_EXAMPLES, PATHBOT_FUZZ_RANDOM)
@settings(max_examples=int(os.environ.get("PATHBOT_FUZZ_EXAMPLES", "300")), deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture],
          derandomize="PATHBOT_FUZZ_RANDOM" not in os.environ)  # make fuzz: new examples each run
@given(st.lists(events(), max_size=6))
def test_any_event_is_read_or_refused_in_one_line(tmp_path, evs):
    log = write(tmp_path / "prop.jsonl", MAP, *evs)
    try:
        session = read_log(log)
    except LogError as e:
        assert str(e).startswith(str(log)) and "\n" not in str(e)
        return
    summarize(Timeline(session))  # what the reader lets through, the readers of a log can use

