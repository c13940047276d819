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
