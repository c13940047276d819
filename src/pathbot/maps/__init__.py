"""Map files in and out: one loader, one error type."""

from .errors import MapError

__all__ = ["MapError"]
