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


def test_the_window_is_components_and_no_module_outgrows_its_reader():
    """No window class mixes in another's state, and the window and each command stay short."""
    import ast
    app_dir = ROOT / "src" / "pathbot" / "app"
    for path in app_dir.glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ClassDef):
                bases = [ast.unparse(b) for b in node.bases]
                assert not any("Mixin" in b for b in bases) and "Mixin" not in node.name, (path, node.name)
                if path.name == "app.py" and node.name == "App":
                    assert bases == [], f"App mixes in {bases}"
    for path in [app_dir / "app.py", *(ROOT / "src" / "pathbot" / "cli").glob("*.py")]:
        lines = len(path.read_text().splitlines())
        assert lines < 300, f"{path.relative_to(ROOT)} has {lines} lines"
