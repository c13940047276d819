"""Planning off the frame loop, in a process of its own (a thread would share the frame
loop's interpreter lock and slow every frame while A* runs): the newest request only, stale
results dropped.

The process keeps its own copy of the grid and brings it up to date with each request
(``planning.incremental.apply_cells``), so JPS's index and the robot's inflated grid are
updated around a stroke instead of rebuilt. It also composes the map image's palette
indices, so the frame that shows a plan only swaps an image. No pygame in here."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from dataclasses import dataclass
from multiprocessing.connection import Connection
from pathlib import Path

from ..planning import Grid, PlanOptions, PlanResult, inflated_cells, plan, plan_body, plan_waypoints
from ..planning.incremental import apply_cells
from . import colors as C
from .layers import CellList, compose_index


@dataclass
class PlanJob:
    """What to plan, and how the map view will show it."""

    cells: bytes
    width: int
    height: int
    start: tuple[int, int]
    goal: tuple[int, int]
    options: PlanOptions
    shortcut: bool
    show_path: bool
    show_explored: bool
    preview: bool = False  # a marker being dragged: no diagnosis, a quiet status
    generation: int = 0
    costs: bytes | None = None  # the cost layer (padded like cells), None when uniform
    goals: tuple = ()  # more goals beside ``goal``: the nearest is planned to


@dataclass
class PlanDone:
    """A finished job: the result, its waypoints and inflated cells, the view's indices, and
    how long the process took (seconds)."""

    job: PlanJob
    result: PlanResult
    waypoints: list[tuple[int, int]]
    inflated: CellList
    index: bytearray
    seconds: float


class Planner:
    """The planning itself, with the grid it keeps between jobs (in the worker process)."""

    def __init__(self) -> None:
        self.grid: Grid | None = None

    def _grid_for(self, job: PlanJob) -> Grid:
        g = self.grid
        if g is None or (g.width, g.height) != (job.width, job.height):
            g = self.grid = Grid(job.width, job.height, bytearray(job.cells))
        else:
            apply_cells(g, job.cells)
        if (g.costs is None) != (job.costs is None) or (g.costs is not None and g.costs != job.costs):
            g.costs = None if job.costs is None else bytearray(job.costs)
        return g

    def run(self, job: PlanJob) -> PlanDone:
        t0 = time.perf_counter()
        grid = self._grid_for(job)
        opts = job.options
        if opts.body:
            result = plan_body(grid, job.start, job.goal, opts, opts.inflation,
                               diagnose=not job.preview, goals=job.goals)
        else:
            result = plan(grid, job.start, job.goal, opts, goals=job.goals)
        waypoints = plan_waypoints(result, job.shortcut) if result.found else []
        work = result.grid
        w = grid.width
        inflated = CellList([] if opts.inflation <= 0 or work is None else
                            inflated_cells(grid, work), w)
        result.explored = CellList(result.explored, w)
        layers = [(inflated, C.I_INFLATED)]
        if job.show_explored:
            layers.append((result.explored, C.I_EXPLORED))
        if job.show_path:
            layers.append((result.path, C.I_PATH))
        index = compose_index(grid, C.I_WALL, layers)
        result.grid = None  # stays here: the next job changes it
        return PlanDone(job, result, waypoints, inflated, index, time.perf_counter() - t0)


def serve(conn) -> None:
    """The worker process: a job in, its PlanDone (or the error's text) out, until None."""
    planner = Planner()
    while True:
        try:
            job = conn.recv()
        except EOFError:
            return
        if job is None:
            return
        try:
            conn.send(planner.run(job))
        except Exception as e:  # a bug must not end the process; the window says it
            conn.send(f"{type(e).__name__}: {e}")


def _start_process() -> tuple[Connection, subprocess.Popen]:
    """``python -c serve_fd(N)`` with one end of a socket pair: a fresh interpreter that
    imports only the planner (not the program's ``__main__``, as multiprocessing's spawn
    would)."""
    import socket
    mine, theirs = socket.socketpair()
    src = str(Path(__file__).resolve().parents[2])  # the folder that holds pathbot/
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(
        p for p in (src, os.environ.get("PYTHONPATH", "")) if p)}
    fd = theirs.fileno()
    proc = subprocess.Popen([sys.executable, "-c",
                             f"from pathbot.app.plan_worker import serve_fd; serve_fd({fd})"],
                            pass_fds=(fd,), env=env, stdin=subprocess.DEVNULL)
    theirs.close()
    return Connection(mine.detach()), proc


def serve_fd(fd: int) -> None:
    """The worker process's entry point: serve on the inherited socket ``fd``."""
    serve(Connection(fd))


class PlanWorker:
    """``submit`` returns at once; ``take`` gives the newest result once, or None. One job
    is in the process at a time; a newer request replaces one still waiting."""

    def __init__(self) -> None:
        self.generation = 0
        self.error: str | None = None
        self.restarts = 0  # the planning process died and was started again this often
        self._job: PlanJob | None = None  # the job in the process
        self._inflight: int | None = None
        self._next: PlanJob | None = None
        self._done: PlanDone | None = None
        self._local: Planner | None = None
        try:
            self._conn, self._proc = _start_process()
        except OSError as e:  # no processes here: plan in this one
            print(f"pathbot: planning in the window's own process ({e})")
            self._proc, self._local = None, Planner()

    @property
    def pending(self) -> bool:
        """A request whose result has not been taken yet."""
        self._receive(0)
        return self._inflight is not None or self._next is not None or (
            self._done is not None and self._done.job.generation == self.generation)

    def submit(self, job: PlanJob) -> int:
        """Plan ``job`` next; its generation."""
        self.generation += 1
        job.generation = self.generation
        if self._local is not None:
            self._done = self._local.run(job)
        elif self._inflight is None:
            self._send(job)
        else:
            self._next = job
        return self.generation

    def take(self) -> PlanDone | None:
        """The newest result, once (an older request's is dropped)."""
        self._receive(0)
        done, self._done = self._done, None
        if done is None or done.job.generation != self.generation:
            return None
        return done

    def wait(self, timeout: float) -> PlanDone | None:
        """Wait for the newest request's result (start-up, Send path, scripts)."""
        end = time.monotonic() + timeout
        while True:
            self._receive(max(0.0, end - time.monotonic()))
            if self._done is not None and self._done.job.generation == self.generation:
                return self.take()
            if time.monotonic() >= end or (self._inflight is None and self._next is None):
                return None

    def close(self) -> None:
        if self._proc is None:
            return
        try:
            self._conn.send(None)
        except OSError:
            pass
        try:
            self._proc.wait(2)
        except subprocess.TimeoutExpired:
            self._proc.kill()
            self._proc.wait(2)
        self._conn.close()
        self._proc = None

    # -- the pipe -----------------------------------------------------------------------
    def _send(self, job: PlanJob) -> None:
        self._inflight, self._job = job.generation, job
        try:
            self._conn.send(job)
        except OSError:  # the process is gone (killed, crashed): a new one takes the job
            self._restart(job)

    def _restart(self, job: PlanJob) -> None:
        """The planning process ended: start another and give it ``job`` (or plan it in
        this process if no process can start); ``restarts`` counts it for the window."""
        self.restarts += 1
        self._inflight = None
        try:
            self._conn.close()
            self._proc.kill()
            self._proc.wait(2)
        except (OSError, subprocess.TimeoutExpired):
            pass
        try:
            self._conn, self._proc = _start_process()
            self._inflight = job.generation
            self._conn.send(job)
        except OSError:
            self._proc, self._local = None, Planner()
            self._done = self._local.run(job)

    def _receive(self, timeout: float) -> None:
        """Take what the process finished (waiting up to ``timeout``); send the next job."""
        if self._proc is None or self._inflight is None:
            return
        try:
            if not self._conn.poll(timeout):
                return
            got = self._conn.recv()
        except (EOFError, OSError):
            self.error = "the planning process ended"
            self._restart(self._next or self._job)  # the newest request goes to the new one
            self._next = None
            return
        self._inflight = None
        if isinstance(got, str):
            self.error = got
            print(f"pathbot: planning failed: {got}")
        elif got.job.generation == self.generation:
            self._done = got
        if self._next is not None:
            job, self._next = self._next, None
            self._send(job)
