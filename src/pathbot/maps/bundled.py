"""The maps that ship with pathbot (``maps/`` in the checkout, ``pathbot.bundled_maps`` once
installed), found from any folder and any install."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

DEFAULT_MAP = "m02.json"


def bundled_map(name: str = DEFAULT_MAP) -> Path:
    """The path of a bundled map file (installed packages keep them as plain files)."""
    return Path(str(resources.files("pathbot.bundled_maps") / name))


def bundled_names() -> list[str]:
    return sorted(p.name for p in resources.files("pathbot.bundled_maps").iterdir()
                  if p.name.endswith(".json"))
