"""pathbot: grid planning, simulation and robot firmware in one chain."""

__version__ = "0.1.0"
