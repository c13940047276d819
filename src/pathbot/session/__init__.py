"""Session logs: record what happened (maps, plans, commands, telemetry), read it back,
replay it, summarise it (docs/SESSION_LOG.md). Standard library only."""

from .events import map_event, plan_event, telemetry_event
from .reader import LogError, Session, read_log
from .recorder import Recorder

__all__ = ["LogError", "Recorder", "Session", "map_event", "plan_event", "read_log",
           "telemetry_event"]
