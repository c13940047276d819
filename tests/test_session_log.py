"""The session log format: written flushed, read back, a cut last line, clear errors."""

from __future__ import annotations

import json
import os
import threading

import pytest

from pathbot.maps.loader import load_any
from pathbot.planning import plan, plan_waypoints
from pathbot.session import LogError, Recorder, map_event, plan_event, read_log
from pathbot.session.events import map_grid
from pathbot.session.summary import summarize
from pathbot.session.timeline import Timeline, distance_to_polyline


def sample_log(path, clock=None) -> None:
    """A small but complete log: the bundled map, its plan, a few commands and samples."""
    ticks = iter(i * 0.5 for i in range(1000))
    rec = Recorder(path, "test", clock=clock or (lambda: next(ticks)))
    doc = load_any("maps/m02.json")
    r = plan(doc.grid, doc.start, doc.goal, doc.options)
    cells = plan_waypoints(r)
    rec.event("map", **map_event(doc))
    rec.event("plan", **plan_event(r, cells, doc.cell_size))
    rec.command("ping", "pong", None, 0.001)
    rec.command("auth 0123abcd", "ok", None, 0.001)
    ev = plan_event(r, cells, doc.cell_size)
    rec.event("sent", metres=ev["metres"])
    for i, (x, y) in enumerate(ev["metres"]):
        rec.event("telemetry", x=x, y=y + 0.01, theta=0.0, state="driving" if i else "idle",
                  mode="auto", collisions=0, true=[x, y, 0.0])
    rec.event("telemetry", x=x, y=y, theta=0.0, state="arrived", mode="auto", collisions=0,
              true=[x, y, 0.0])
    rec.close()


def test_a_log_reads_back_event_for_event(tmp_path):
    path = tmp_path / "s.jsonl"
    sample_log(path)
    lines = path.read_text().splitlines()
    s = read_log(path)
    assert s.header["format"] == "pathbot-session" and s.header["version"] == 1
    assert len(s.events) == len(lines) - 1 and not s.truncated
    assert [e["kind"] for e in s.events][:3] == ["map", "plan", "command"]
    assert s.events[-1]["kind"] == "end"
    times = [e["t"] for e in s.events]
    assert times == sorted(times)
    assert "0123abcd" not in path.read_text()  # nothing derived from the key is kept


def test_each_event_is_on_disk_before_the_next_is_written(tmp_path):
    """Flushed as it goes: another reader sees every event at once, without a close."""
    path = tmp_path / "s.jsonl"
    rec = Recorder(path, "test")
    for n in range(5):
        rec.event("status", text=f"line {n}", error=False)
        assert len(read_log(path).events) == n + 1
    rec.close()


def test_a_log_cut_at_every_byte_of_its_last_line_replays_what_it_holds(tmp_path):
    path = tmp_path / "s.jsonl"
    sample_log(path)
    data = path.read_bytes()
    start = data.rstrip(b"\n").rfind(b"\n") + 1  # the last line begins here
    whole = read_log(path)
    cut = tmp_path / "cut.jsonl"
    for n in range(start, len(data) + 1):
        cut.write_bytes(data[:n])
        s = read_log(cut)
        complete = n >= len(data) - 1  # the whole line, with or without its newline
        assert len(s.events) == len(whole.events) - (0 if complete else 1), n
        assert s.truncated == (n > start and not complete), n
        assert summarize(Timeline(s))  # and the summary of what it holds


@pytest.mark.parametrize("bad, message", [
    (b'{"t": 1, "kind": "status"\n', "bad JSON"),
    (b'[1, 2]\n', "an event is a JSON object"),
    (b'{"t": -1, "kind": "status"}\n', "'t' must be seconds 0..1e+09"),
    (b'{"t": "soon", "kind": "status"}\n', "'t' must be seconds 0..1e+09"),
    (b'{"t": 1, "kind": 7}\n', "'kind' must be a string"),
    (b'{"t": 100, "kind": "command"}\n', "command event: 'line' missing"),
    (b'{"t": 100, "kind": "map", "width": 2, "height": 1, "cell_size": 0.1, "rows": ["..", ".."]}\n',
     "map event: 2 rows for a 2x1 map"),
    (b'{"t": 100, "kind": "map", "width": 2, "height": 1, "cell_size": 0.1, "rows": [".x"]}\n',
     "every row is 2 of"),
    (b'{"t": 100, "kind": "map", "width": 2, "height": 1, "cell_size": 0.1, "rows": [".."], '
     b'"costs": ["1 300"]}\n', "map event: costs row 1: cost '300' at column 2"),
    (b'{"t": 100, "kind": "map", "width": 2, "height": 1, "cell_size": 0.1, "rows": [".."], '
     b'"costs": [3]}\n', "map event: 'costs' must be a list of rows of text"),
    (b'{"t": 0.0, "kind": "status"}\n', "time goes back"),
    (b'\xff\xfe\n', "not UTF-8"),
])
def test_a_malformed_line_is_one_error_with_its_line_number(tmp_path, bad, message):
    path = tmp_path / "s.jsonl"
    sample_log(path)
    lines = path.read_bytes().splitlines(keepends=True)
    path.write_bytes(b"".join(lines[:4]) + bad + b"".join(lines[4:]))
    with pytest.raises(LogError) as e:
        read_log(path)
    text = str(e.value)
    assert text.startswith(f"{path}:5: ") and message in text and "\n" not in text


def test_not_a_log_newer_logs_and_empty_files_are_refused(tmp_path):
    path = tmp_path / "s.jsonl"
    for data, message in ((b"", "empty"), (b'{"t": 0, "kind": "map"}\n', "no header line"),
                          (b'{"t":0,"kind":"header","format":"pathbot-session","version":9}\n',
                           "newer pathbot")):
        path.write_bytes(data)
        with pytest.raises(LogError, match=message):
            read_log(path)
    with pytest.raises(LogError, match="file not found"):
        read_log(tmp_path / "nope.jsonl")


def test_a_fifo_or_a_folder_is_refused_at_once(tmp_path):
    fifo = tmp_path / "fifo.jsonl"
    os.mkfifo(fifo)
    result: list = []
    t = threading.Thread(target=lambda: result.append(_error(fifo)), daemon=True)
    t.start()
    t.join(10)
    assert result and "not a regular file" in result[0]  # no writer needed: it never blocks
    assert "is a directory" in _error(tmp_path) or "not a regular file" in _error(tmp_path)


def _error(path) -> str:
    try:
        read_log(path)
    except LogError as e:
        return str(e)
    return ""


def test_nan_and_infinity_are_written_as_null(tmp_path):
    path = tmp_path / "s.jsonl"
    with Recorder(path, "test") as rec:
        rec.event("telemetry", x=float("nan"), y=float("inf"), nested={"v": [float("-inf")]})
    line = json.loads(path.read_text().splitlines()[1])  # strict JSON: no NaN
    assert line["x"] is None and line["y"] is None and line["nested"] == {"v": [None]}


def test_the_summary_of_a_known_run(tmp_path):
    path = tmp_path / "s.jsonl"
    sample_log(path)
    s = dict(summarize(Timeline(read_log(path))))
    assert s["arrived"] == "yes" and s["state"] == "arrived" and s["collisions"] == "0"
    assert s["plans"] == "1" and s["commands"] == "2" and s["faults"] == "none"
    assert s["xtrack_max"] == "0.000 m"  # the true pose was on the path at every sample
    doc = load_any("maps/m02.json")
    r = plan(doc.grid, doc.start, doc.goal, doc.options)
    pts = plan_event(r, plan_waypoints(r), doc.cell_size)["metres"]
    length = sum(((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2) ** 0.5 for a, b in zip(pts, pts[1:]))
    assert s["distance"] == f"{length:.3f} m"


def test_distance_to_a_polyline():
    line = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0)]
    assert distance_to_polyline((0.5, 0.2), line) == pytest.approx(0.2)
    assert distance_to_polyline((2.0, 1.0), line) == pytest.approx(1.0)
    assert distance_to_polyline((-3.0, 4.0), line) == pytest.approx(5.0)
    assert distance_to_polyline((0.3, 0.4), [(0.0, 0.0)]) == pytest.approx(0.5)


def test_a_weighted_maps_costs_are_logged_and_read_back(tmp_path):
    doc = load_any("maps/m02.json")
    for x in range(5, 12):
        doc.grid.set_cost(x, 3, 7)
    doc.grid.set_cost(2, 20, 255)
    path = tmp_path / "s.jsonl"
    rec = Recorder(path, "test")
    rec.event("map", **map_event(doc))
    rec.close()
    event = read_log(path).events[0]
    grid = map_grid(event)
    assert grid == doc.grid and grid.weighted
    assert [grid.cost(x, 3) for x in range(4, 13)] == [1] + [7] * 7 + [1]
    assert grid.cost(2, 20) == 255
    assert "costs" not in map_event(load_any("maps/m02.json"))  # a uniform map logs none
