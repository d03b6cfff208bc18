"""Parser tests: the real spaCy model, loaded once per test session."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="session")
def nlp():
    from dialogs.nlp import load_nlp

    return load_nlp()


@pytest.fixture(scope="session")
def lexicon():
    from dialogs.language import load_language

    return load_language().lexicon


@pytest.fixture(scope="session")
def parse(nlp, lexicon):
    """``dialogs.parser.parse`` with the model and the language data already loaded."""
    from dialogs.parser import parse as _parse

    return lambda text: _parse(text, lexicon)
