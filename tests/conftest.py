"""Shared test fixtures: where the shared MovingAI benchmark data lives."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
MOVINGAI = ROOT.parent / "shared" / "benchmarks" / "movingai"


@pytest.fixture
def movingai_dir() -> Path:
    if not MOVINGAI.is_dir():
        pytest.skip("../shared/benchmarks/movingai is not present")
    return MOVINGAI
