"""tools/firmware_check.sh (make firmware-check) reports a firmware that does not compile
against ESP-IDF, and says it skipped when there is no ESP-IDF tree (CI)."""

from __future__ import annotations

import os
import shutil
import subprocess

import pytest
from conftest import ROOT

IDF = os.environ.get("IDF_PATH", "")
SCRIPT = ROOT / "tools" / "firmware_check.sh"
HAL = "components/robot_hal_esp/src/hal_esp.cpp"


def _mutant(name: str, old: str, new: str):
    if not IDF or not (ROOT / IDF / "tools" / "cmake" / "idf.cmake").is_file():
        pytest.skip("no ESP-IDF tree: set IDF_PATH to run the compile check")
    copy = ROOT / "build" / "idf-mutants" / name
    shutil.rmtree(copy, ignore_errors=True)
    shutil.copytree(ROOT / "firmware", copy, ignore=shutil.ignore_patterns("build*", "sdkconfig"))
    src = copy / HAL
    text = src.read_text()
    assert old in text, f"{old!r} is no longer in {HAL}: update this test"
    src.write_text(text.replace(old, new, 1))
    return copy


@pytest.mark.timeout(900)
def test_wrong_idf_struct_member_is_reported():
    copy = _mutant("struct-member", "uc.flags.accum_count", "uc.flags.accum_cnt")
    run = subprocess.run([str(SCRIPT), str(copy), "mutant-struct"], capture_output=True, text=True)
    assert run.returncode == 1, run.stdout + run.stderr
    assert "accum_cnt" in run.stdout
    assert "FAILED: compile errors" in run.stdout


def test_no_esp_idf_is_a_plain_skip_and_a_wrong_one_an_error(tmp_path):
    env = {"PATH": "/usr/bin:/bin", "IDF_PATH": ""}
    run = subprocess.run([str(SCRIPT)], capture_output=True, text=True, env=env)
    assert run.returncode == 3
    assert run.stdout.strip() == "firmware-check: skipped (no ESP-IDF: set IDF_PATH)"
    # a path that was given but is no ESP-IDF tree used to be "skipped", exit 0
    run = subprocess.run(["make", "-s", "firmware-check", f"IDF={tmp_path / 'nothing'}"], cwd=ROOT,
                         capture_output=True, text=True)
    assert run.returncode != 0 and "is not an ESP-IDF tree" in run.stderr
    run = subprocess.run(["make", "-s", "firmware-check"], cwd=ROOT, capture_output=True, text=True,
                         env={k: v for k, v in os.environ.items() if k != "IDF_PATH"})
    assert run.returncode == 0 and "skipped (no ESP-IDF: set IDF_PATH)" in run.stdout
