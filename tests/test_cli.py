"""The pathbot command line, run as a user would run it."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def run(*args: str, check: bool = True) -> subprocess.CompletedProcess:
    p = subprocess.run([sys.executable, "-m", "pathbot.cli", *args], cwd=ROOT,
                       capture_output=True, text=True, timeout=120)
    if check:
        assert p.returncode == 0, p.stderr
    return p


def test_help_is_useful():
    out = run("--help").stdout
    for sub in ("plan", "bench"):
        assert sub in out
    assert "--heuristic" in run("plan", "--help").stdout


def test_plan_default_map_ascii():
    out = run("plan", "maps/m02.json", "--ascii").stdout
    assert "cost       50.798990 cells" in out
    assert "admissible yes" in out
    assert "S" in out and "G" in out and "*" in out


def test_plan_options_change_the_result():
    base = run("plan", "maps/m02.json").stdout
    cut = run("plan", "maps/m02.json", "--no-correction").stdout
    four = run("plan", "maps/m02.json", "--no-diagonal").stdout
    greedy = run("plan", "maps/m02.json", "--heuristic", "euclidean", "-k", "10").stdout
    assert len({base.split("cost")[1][:20], cut.split("cost")[1][:20],
                four.split("cost")[1][:20], greedy.split("cost")[1][:20]}) == 4
    assert "admissible no" in greedy


def test_plan_errors_are_clear(tmp_path):
    p = run("plan", "maps/m02.json", "--start", "0,0", check=False)
    assert p.returncode == 1 and "start is on a wall" in p.stdout
    bad = tmp_path / "x.map"
    bad.write_text("nonsense\n")
    p = run("plan", str(bad), "--start", "0,0", "--goal", "1,1", check=False)
    assert p.returncode == 2 and "x.map" in p.stderr and "Traceback" not in p.stderr
    p = run("plan", "maps/m02.json", "--start", "a,b", check=False)
    assert p.returncode == 2 and "X,Y" in p.stderr


def test_bench_json_shape(movingai_dir, tmp_path):
    out = tmp_path / "r.json"
    p = run("bench", str(movingai_dir / "arena.map"), str(movingai_dir / "arena.map.scen"),
            "--limit", "25", "--json", str(out), "-a", "jps")
    assert "matched    25 of 25" in p.stdout
    assert "25/25" in p.stderr  # the progress bar
    data = json.loads(out.read_text())
    s = data["summary"]
    assert s["scenarios"] == 25 and s["matched"] == 25
    assert isinstance(s["median_ms"], float) and s["total_ms"] >= s["median_ms"]
    r = data["results"][0]
    assert set(r) >= {"index", "start", "goal", "expected", "cost", "expanded", "ms"}
    assert r["index"] == 0 and len(r["start"]) == 2


@pytest.mark.parametrize("opt", [["--no-diagonal"], ["--heuristic", "manhattan", "--no-diagonal"]])
def test_bench_runs_with_options(movingai_dir, opt):
    p = run("bench", str(movingai_dir / "arena.map"), str(movingai_dir / "arena.map.scen"),
            "--limit", "5", "-q", *opt)
    assert "scenarios  5" in p.stdout


def test_a_reader_that_stops_early_is_no_error():
    """`pathbot plan … | head` used to end with 'error: [Errno 32] Broken pipe' and exit 2."""
    p = subprocess.Popen([sys.executable, "-m", "pathbot.cli", "plan", "maps/campus256.json", "--ascii"],
                         cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    assert p.stdout.readline().startswith(b"map")
    p.stdout.close()
    err = p.stderr.read().decode()
    assert p.wait(60) == 0 and "Broken pipe" not in err and "Traceback" not in err, err


def test_send_help_says_where_it_sends_by_default():
    p = subprocess.run([sys.executable, "-m", "pathbot.cli", "send", "--help"], cwd=ROOT,
                       capture_output=True, text=True, timeout=60)
    assert "default 127.0.0.1:3333" in p.stdout


def test_the_tools_help_writes_nothing_and_no_name_is_no_default_file(tmp_path):
    """`tools/make_gif.py --help` used to render a GIF named --help, and both tools wrote over
    the docs' images when given no name; `benchmarks/gui_frames.py --help` ran the benchmark."""
    for script in ("tools/make_gif.py", "tools/screenshot.py", "benchmarks/gui_frames.py"):
        p = subprocess.run([sys.executable, str(ROOT / script), "--help"], cwd=tmp_path,
                           capture_output=True, text=True, timeout=60)
        assert p.returncode == 0 and "usage:" in p.stdout, (script, p.stderr)
    for script in ("tools/make_gif.py", "tools/screenshot.py"):
        p = subprocess.run([sys.executable, str(ROOT / script)], cwd=tmp_path, capture_output=True,
                           text=True, timeout=60)
        assert p.returncode == 2 and "required" in p.stderr, (script, p.stderr)
    assert list(tmp_path.iterdir()) == []
