"""The map the window edits, as a component: loaded, saved, replaced by Open, its undo
history, and whether it holds edits not yet saved."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from ..maps import MapError
from ..maps.doc import MapDoc
from ..maps.loader import load_any, save_any
from ..planning import Grid, PlanOptions
from .history import History
from .lang import tr


class Document:
    """The map document. ``say`` is the status line; ``on_opened()`` is called when Open
    has put another map in place of this one (the window shows it)."""

    def __init__(self, path: str | None, say: Callable[..., None],
                 on_opened: Callable[[], None]) -> None:
        self.say, self.on_opened = say, on_opened
        self.history = History()
        self.dirty = False  # edited since the last save (or open)
        self.load_error: MapError | None = None
        self.doc = self._load(path)

    def _load(self, path: str | None) -> MapDoc:
        """The map at ``path``; a file that cannot be read gives a blank map (never saved over
        it) and ``load_error``, which the status line keeps until the user acts."""
        if path:
            try:
                return load_any(path)
            except MapError as e:
                self.load_error = e
                self.say("load_failed", error=True, why=e)
        return MapDoc(grid=Grid(35, 35), start=(1, 1), goal=(33, 33))

    def unsaved(self) -> bool:
        return self.dirty

    def edit(self) -> None:
        """Before an edit (a stroke, a marker, New): one undo step."""
        self.history.record(self.doc)

    def save(self, options: PlanOptions, path: Path | None = None) -> bool:
        """Save the map where it came from, or to ``path`` (Save as), with the panel's planner
        ``options``; False on failure, with the reason in the status line (the edits stay)."""
        target = path or self.doc.path
        if target is None:
            self.say("no_file", error=True)
            return False
        self.doc.options = options
        try:
            save_any(self.doc, target)
        except (OSError, MapError) as e:
            self.say("save_failed", error=True, why=e)
            return False
        self.doc.path = Path(target)
        self.dirty = False
        self.history.mark_saved(self.doc)
        self.say("saved", path=target)
        return True

    def open(self, path: str) -> None:
        """Open ``path`` in place of this map (not over unsaved edits)."""
        if self.unsaved():
            self.say("open_unsaved", error=True)
            return
        try:
            doc = load_any(path)
        except MapError as e:
            self.say("open_failed", error=True, why=e)
            return
        self.doc = doc
        self.history.clear()
        self.dirty = False
        self.load_error = None
        self.on_opened()
        if doc.start is None or doc.goal is None:  # a MovingAI map: say what to do
            self.say("no_markers", path=Path(path).name)
        else:
            self.say("opened", path=path)

    def undo(self) -> bool:
        """One edit back; False if there is none."""
        return self._moved(self.history.undo(self.doc))

    def redo(self) -> bool:
        return self._moved(self.history.redo(self.doc))

    def _moved(self, moved: bool) -> bool:
        """After undo or redo: unsaved only if the map differs from the one last saved."""
        if moved:
            self.dirty = self.history.differs_from_saved(self.doc)
        return moved

    def title(self) -> str:
        """The window's title: the map's file name, with a mark while edits are unsaved."""
        name = self.doc.path.name if self.doc.path else tr("title.new_map")
        return tr("title.window", name=name, mark=" *" if self.unsaved() else "")
