"""Shared fixtures: one real embedded KB per test module (reset before each test) and the real parser."""

import pytest

import kb_client


@pytest.fixture(scope="module")
def module_kb():
    kb = kb_client.connect("embedded")
    yield kb
    kb.close()


@pytest.fixture
def kb(module_kb):
    module_kb.reset()
    return module_kb


@pytest.fixture(scope="session")
def language():
    """The shipped language data, loaded once for the test session."""
    from dialogs.language import load_language

    return load_language()


@pytest.fixture
def session_for(kb, language):
    """``session_for("human")`` → a Session on the fresh KB."""
    from dialogs.session import Session

    def make(speaker="human", robot="myself"):
        return Session(kb, speaker, robot=robot, language=language)
    return make


@pytest.fixture
def scene_of(kb):
    """``scene_of([statements])`` → the fresh KB with them in the robot's and the speaker's models."""
    def load(stmts, speaker="human"):
        kb.add(list(stmts))
        kb.add(list(stmts), models=[speaker])
        return kb
    return load
