"""Parser tests: the real spaCy model, loaded once per test session."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="session")
def nlp():
    from dialogs.nlp import load_nlp

    return load_nlp()


@pytest.fixture(scope="session")
def parse(nlp):
    """``dialogs.parser.parse`` with the model already loaded."""
    from dialogs.parser import parse as _parse

    return _parse
