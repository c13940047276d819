"""The simulated robot: a P-controlled disc that drives waypoints (no pygame here)."""

from .disc import DiscRobot

__all__ = ["DiscRobot"]
