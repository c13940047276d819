"""The robot link: a client for docs/PROTOCOL.md and a worker that runs it off the GUI loop."""

from .client import AuthFailed, LinkError, LinkLost, LinkRefused, LinkTimeout, RobotClient, RobotError
from .hold import HeldDrive
from .worker import LinkEvent, LinkWorker

__all__ = ["AuthFailed", "HeldDrive", "LinkError", "LinkEvent", "LinkLost", "LinkRefused", "LinkTimeout",
           "LinkWorker", "RobotClient", "RobotError"]
