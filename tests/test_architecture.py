"""docs/ARCHITECTURE.md names every module: a new file the map of the code does not show
fails here, so the document stays true."""

from __future__ import annotations

import re
from pathlib import Path

from conftest import ROOT


def modules() -> list[Path]:
    py = [p for p in (ROOT / "src" / "pathbot").rglob("*.py") if p.name not in ("__init__.py", "__main__.py")]
    fw = ROOT / "firmware"
    cpp = [*fw.glob("components/*/src/*.cpp"), *fw.glob("host/*.cpp"), *fw.glob("main/*.cpp")]
    return sorted(py + cpp)


def test_the_architecture_document_names_every_module():
    doc = (ROOT / "docs" / "ARCHITECTURE.md").read_text()
    found = modules()
    assert len(found) > 100
    # in backticks, as `odometry`, `send.py` or `robot_sim.py` (a word of prose does not count)
    named = set(re.findall(r"`([A-Za-z_][A-Za-z0-9_]*)(?:\.[A-Za-z_]\w*)*(?:\(\))?[`(\s]", doc))
    missing = [str(p.relative_to(ROOT)) for p in found if p.stem not in named]
    assert not missing, f"docs/ARCHITECTURE.md does not name: {', '.join(missing)}"
