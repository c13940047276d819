"""Docs that tell the truth: what they say about the code is checked against the code."""

from __future__ import annotations

import ast
import re

from conftest import ROOT


def test_make_bench_runs_every_benchmark():
    """The README says `make bench` runs every benchmark: run_all.py names each script."""
    tree = ast.parse((ROOT / "benchmarks" / "run_all.py").read_text())
    named = {n.value for n in ast.walk(tree) if isinstance(n, ast.Constant) and isinstance(n.value, str)}
    scripts = {p.stem for p in (ROOT / "benchmarks").glob("*.py") if p.stem != "run_all"}
    assert scripts <= named, f"run_all.py does not run: {sorted(scripts - named)}"


def test_the_readmes_robots_example_has_the_firmwares_versions():
    core = ROOT / "firmware" / "components" / "robot_core"
    version = (core / "include" / "robot_core" / "version.hpp").read_text()
    fw = re.search(r'kFirmwareVersion = "([^"]+)"', version).group(1)
    proto = re.search(r'kProtocolVersion = "([^"]+)"', version).group(1)
    example = re.search(r"\$ pathbot robots\n(.*)\n", (ROOT / "README.md").read_text()).group(1)
    assert f"fw {fw} proto {proto}" in example, example


def test_map_formats_convert_examples_run_as_written(tmp_path):
    """MAP_FORMAT.md's two thesis convert commands, from one thesis project folder."""
    import shutil
    import subprocess
    import sys

    import pytest
    seed = ROOT.parent / "shared" / "seed" / "maps"
    if not seed.is_dir():
        pytest.skip("../shared/seed/maps is not present")
    shutil.copytree(seed, tmp_path / "maps")
    doc = " ".join((ROOT / "docs" / "MAP_FORMAT.md").read_text().split())
    commands = re.findall(r"`pathbot (convert [^`]+)`", doc[doc.index("Both of these run from"):])[:2]
    out = tmp_path / "out.json"
    for cmd in commands:
        args = cmd.replace("/tmp/m05.json", str(out)).split()
        p = subprocess.run([sys.executable, "-m", "pathbot.cli", *args], cwd=tmp_path,
                           capture_output=True, text=True, timeout=60)
        assert p.returncode == 0, (cmd, p.stderr)
    assert out.exists() and (tmp_path / "maps" / "data" / "m07.map").exists()
