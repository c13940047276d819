"""Undo and redo for the map editor: a snapshot of the map (cells, costs, size, markers) is
taken before every edit (one paint stroke, one marker move, Clear walls, New)."""

from __future__ import annotations

from dataclasses import dataclass

from ..maps.doc import MapDoc
from ..planning import Grid

LIMIT = 200  # snapshots kept each way


@dataclass(frozen=True)
class Snapshot:
    width: int
    height: int
    cells: bytes
    start: tuple[int, int] | None
    goal: tuple[int, int] | None
    file: tuple = ()  # where the map is saved (New drops it; its undo brings it back)
    costs: bytes | None = None

    @classmethod
    def of(cls, doc: MapDoc) -> Snapshot:
        g = doc.grid
        return cls(g.width, g.height, bytes(g.cells), doc.start, doc.goal,
                   (doc.path, doc.grid_name, doc.source, doc.original),
                   bytes(g.costs) if g.weighted else None)

    def apply(self, doc: MapDoc) -> None:
        doc.grid = Grid(self.width, self.height, bytearray(self.cells))
        doc.grid.costs = None if self.costs is None else bytearray(self.costs)
        doc.start, doc.goal = self.start, self.goal
        doc.path, doc.grid_name, doc.source, doc.original = self.file


class History:
    """Two stacks of snapshots; ``record`` before an edit, ``undo``/``redo`` after."""

    def __init__(self) -> None:
        self.undos: list[Snapshot] = []
        self.redos: list[Snapshot] = []
        self.saved: Snapshot | None = None  # the map as last saved or opened

    def mark_saved(self, doc: MapDoc) -> None:
        self.saved = Snapshot.of(doc)

    def differs_from_saved(self, doc: MapDoc) -> bool:
        """True if the map is not the one last saved or opened (so there is work to lose)."""
        return self.saved is None or Snapshot.of(doc) != self.saved

    def clear(self) -> None:
        self.undos.clear()
        self.redos.clear()

    def record(self, doc: MapDoc) -> None:
        snap = Snapshot.of(doc)
        if self.undos and self.undos[-1] == snap:
            return
        self.undos.append(snap)
        del self.undos[:-LIMIT]
        self.redos.clear()

    def undo(self, doc: MapDoc) -> bool:
        return self._swap(doc, self.undos, self.redos)

    def redo(self, doc: MapDoc) -> bool:
        return self._swap(doc, self.redos, self.undos)

    def _swap(self, doc: MapDoc, source: list[Snapshot], target: list[Snapshot]) -> bool:
        now = Snapshot.of(doc)
        while source and source[-1] == now:  # a recorded edit that changed nothing
            source.pop()
        if not source:
            return False
        target.append(now)
        source.pop().apply(doc)
        return True
