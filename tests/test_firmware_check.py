"""tools/firmware_check.sh reports a firmware that does not compile against ESP-IDF."""

from __future__ import annotations

import shutil
import subprocess

import pytest
from conftest import ROOT

BUNDLE = ROOT.parent / "shared" / "esp-idf" / "esp-idf-v5.5.5-subset.tar.xz"
SCRIPT = ROOT / "tools" / "firmware_check.sh"
HAL = "components/robot_hal_esp/src/hal_esp.cpp"


def _mutant(name: str, old: str, new: str):
    if not BUNDLE.is_file():
        pytest.skip("../shared/esp-idf is not present")
    copy = ROOT / "build" / "idf-mutants" / name
    shutil.rmtree(copy, ignore_errors=True)
    shutil.copytree(ROOT / "firmware", copy, ignore=shutil.ignore_patterns("build*", "sdkconfig"))
    src = copy / HAL
    text = src.read_text()
    assert old in text, f"{old!r} is no longer in {HAL}: update this test"
    src.write_text(text.replace(old, new, 1))
    return copy


@pytest.mark.timeout(600)
def test_wrong_idf_struct_member_is_reported():
    copy = _mutant("struct-member", "uc.flags.accum_count", "uc.flags.accum_cnt")
    run = subprocess.run([str(SCRIPT), str(copy), "mutant-struct"], capture_output=True, text=True)
    assert run.returncode == 1, run.stdout + run.stderr
    assert "accum_cnt" in run.stdout
    assert "FAILED: compile errors" in run.stdout


def test_missing_bundle_is_a_plain_skip(tmp_path):
    env = {"PATH": "/usr/bin:/bin", "ESP_IDF_BUNDLE": str(tmp_path / "nothing.tar.xz")}
    run = subprocess.run([str(SCRIPT)], capture_output=True, text=True, env=env)
    assert run.returncode == 3
    assert "SKIPPED" in run.stdout
