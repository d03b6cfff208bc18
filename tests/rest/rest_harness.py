"""Shared constants of the REST tests (imported by the fixtures and the tests)."""

from __future__ import annotations

from pathlib import Path

HERE = Path(__file__).parent
SCENARIO = HERE / "moving_to_london.yaml"
TOKEN = "s3cret-token-for-tests"
