"""Installed without the checkout (not editable), run from another folder: the bundled maps
travel as package data and the commands find the default map."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest
from conftest import ROOT


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    site = tmp_path_factory.mktemp("site")
    p = subprocess.run([sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--target",
                        str(site), str(ROOT)], capture_output=True, text=True, timeout=600)
    if p.returncode != 0 and "No matching distribution" in p.stderr:
        pytest.skip("setuptools could not be fetched for the build: " + p.stderr[-200:])
    assert p.returncode == 0, p.stderr
    return site


def run(site, cwd, *args):
    env = dict(os.environ, PYTHONPATH=str(site), SDL_VIDEODRIVER="dummy", SDL_AUDIODRIVER="dummy")
    return subprocess.run([sys.executable, "-m", "pathbot.cli", *args], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=120)


def test_the_installed_package_finds_its_maps_from_any_folder(installed, tmp_path):
    env = dict(os.environ, PYTHONPATH=str(installed))
    where = subprocess.run([sys.executable, "-c", "import pathbot, pathbot.maps.bundled as b;"
                            "print(pathbot.__file__); print(b.bundled_map())"], cwd=tmp_path,
                           env=env, capture_output=True, text=True, timeout=60)
    pkg, default = where.stdout.split()
    assert pkg.startswith(str(installed)) and default.startswith(str(installed)), where.stdout
    p = run(installed, tmp_path, "sim", "--headless", "--frames", "3", "--plan")
    assert p.returncode == 0, p.stderr
    p = run(installed, tmp_path, "sim", "--headless", "--frames", "3", "--plan", "--lang", "pl")
    assert p.returncode == 0 and "status: znaleziono ścieżkę" in p.stdout, p.stderr  # translations ship
    p = run(installed, tmp_path, "plan")
    assert p.returncode == 0 and "m02.json" in p.stdout and "cost" in p.stdout, p.stderr
    # a map named on the command line still means that file
    p = run(installed, tmp_path, "plan", "maps/m02.json")
    assert p.returncode == 2 and "maps/m02.json: file not found" in p.stderr
    assert not list(tmp_path.iterdir())  # nothing was written where it ran
