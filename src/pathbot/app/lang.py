"""The window's languages, English and Polish (the thesis's), through pygame_gui's translations
(python-i18n): widgets get keys like ``pathbot.panel.find_path``; text we draw uses :func:`tr`."""

from __future__ import annotations

import os
from pathlib import Path

import i18n

DIRECTORY = Path(__file__).parent / "translations"  # pathbot.<lang>.json, top key the language
LANGUAGES = {"en": "English", "pl": "Polski"}
NAMESPACE = "pathbot."
LOCALE_VARS = ("LC_ALL", "LC_MESSAGES", "LANG")  # the first one set decides, as in POSIX


def choose(lang: str | None = None, env: dict[str, str] | None = None) -> str:
    """``--lang`` if given, else the locale's language when we ship it, else English."""
    if lang:
        if lang not in LANGUAGES:
            raise ValueError(f"unknown language {lang!r}: choose one of {', '.join(LANGUAGES)}")
        return lang
    env = os.environ if env is None else env
    for var in LOCALE_VARS:
        value = env.get(var, "")
        if value:
            code = value.split(".")[0].split("_")[0].split("@")[0].lower()
            return code if code in LANGUAGES else "en"
    return "en"


def translation_paths() -> list[str]:
    """Our translations for a UIManager, once (each UIManager adds its paths to i18n's list)."""
    path = str(DIRECTORY)
    return [] if path in i18n.load_path else [path]


def ui(name: str) -> str:
    """A widget's text: the key pygame_gui translates when it draws the widget."""
    return NAMESPACE + name


def tr(name: str, /, **values: object) -> str:
    """The text of ``name`` in the current language, with ``%{value}`` placeholders filled."""
    return i18n.t(NAMESPACE + name, **{k: str(v) for k, v in values.items()})


def word(group: str, value: str) -> str:
    """A word the robot or the planner reports (a mode, a state), translated when we know it."""
    return i18n.t(f"{NAMESPACE}{group}.{value}", default=value)
