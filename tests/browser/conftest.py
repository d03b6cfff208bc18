"""Shared fixture of the browser tests: a headless Chromium per test (tests/browser/cdp.py)."""

import pytest

from cdp import started_browser


@pytest.fixture
def browser():
    with started_browser() as b:
        yield b
