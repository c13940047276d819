"""Monte Carlo localization on a known grid map (numpy): scans and odometry in, estimates out.

``field`` the likelihood field, ``scan`` the robot's scans, ``motion`` the odometry motion
model, ``mcl`` the particle filter. No pygame and no sockets: ``link.localizer`` feeds it."""

from .field import LikelihoodField
from .mcl import Estimate, MclParams, MonteCarlo
from .scan import Scan, ScanError, parse_scan

__all__ = ["Estimate", "LikelihoodField", "MclParams", "MonteCarlo", "Scan", "ScanError", "parse_scan"]
