"""``pathbot figures`` on the thesis's maps, and the README's numbers against the commands."""

from __future__ import annotations

import re
import subprocess
import sys

import pytest
from conftest import ROOT

SEED_MAPS = ROOT.parent / "shared" / "seed" / "maps"
README = (ROOT / "README.md").read_text()


def table_rows(text: str, first_cell: str) -> list[list[str]]:
    """Rows of the Markdown tables in text whose first cell matches first_cell."""
    rows = []
    for line in text.splitlines():
        if line.startswith("|") and re.match(first_cell, line.strip("| ").split("|")[0].strip()):
            rows.append([c.strip() for c in line.strip().strip("|").split("|")])
    return rows


@pytest.mark.skipif(not SEED_MAPS.is_dir(), reason="../shared/seed/maps is not present")
def test_figures_reproduces_chapter_6_and_the_readme_shows_its_numbers(tmp_path):
    p = subprocess.run([sys.executable, "-m", "pathbot.cli", "figures", str(SEED_MAPS), "--out",
                        str(tmp_path)], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    names = sorted(f.name for f in tmp_path.glob("fig6_*.png"))
    assert names == [f"fig6_{n}.png" for n in range(17, 25)]
    assert (tmp_path / "figures.png").stat().st_size > 10000
    rows = {r[0]: r for r in table_rows(p.stdout, r"6\.\d\d")}
    assert len(rows) == 8
    cost = {k: float(r[5]) for k, r in rows.items()}
    assert cost["6.18"] < cost["6.17"] < cost["6.19"]  # the correction costs length
    for fig in ("6.17", "6.18", "6.19", "6.20", "6.24"):  # admissible settings
        assert rows[fig][7] == "yes"
    # the thesis code's Figs 6.20 and 6.23 miss the optimum pathbot finds, and the output says why
    assert rows["6.20"][3] == rows["6.23"][3] == "37.87" and rows["6.20"][6] == "37.04"
    assert "line 27" in p.stdout and "line 106" in p.stdout
    # the README's table is the one the command prints (time varies and is left out)
    readme = {r[0]: r for r in table_rows(README, r"6\.\d\d")}
    for fig, row in rows.items():
        assert readme[fig][:9] + readme[fig][10:] == row[:9] + row[10:], fig
    k_rows = table_rows(p.stdout, r"m0[56]\.json")
    assert k_rows and k_rows == table_rows(README, r"m0[56]\.json")


def test_figures_without_the_maps_is_one_clear_line(tmp_path):
    p = subprocess.run([sys.executable, "-m", "pathbot.cli", "figures", str(tmp_path)], cwd=ROOT,
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 2 and len(p.stderr.splitlines()) == 1 and "m05.json" in p.stderr


def test_the_readme_compare_table_is_what_compare_prints(tmp_path):
    p = subprocess.run([sys.executable, "-m", "pathbot.cli", "compare", "maps/m02.json", "--out",
                        str(tmp_path / "c.png")], cwd=ROOT, capture_output=True, text=True,
                       timeout=120)
    assert p.returncode == 0, p.stderr
    printed = {}
    for line in p.stdout.splitlines():
        m = re.match(r"(.+?)\s+cost ([\d.]+) .*?(\d+) expanded", line)
        if m:
            printed[m.group(1).strip()] = (m.group(2), m.group(3))
    section = README.split("pathbot compare`", 1)[1].split("###", 1)[0]
    shown = {}
    for cells in table_rows(section, r"[A-Za-z]"):
        if cells[0] == "setting":
            continue
        name = cells[0].split(" (")[0]
        shown[name] = (cells[1].split()[0].rstrip(","), cells[2].split()[0])
    assert shown == printed
