"""Sessions in a dialogue mode over a real embedded KB, the real parser and the shipped language data."""

from __future__ import annotations

from pathlib import Path

import pytest

DATA = Path(__file__).resolve().parents[2] / "dialogs" / "data"       # the modes' demo scenes
BREAKFAST = DATA / "breakfast.yaml"     # Odd One Out / Point & Learn: known cup and plate, two unknown clusters
SPY = DATA / "spy_game.yaml"            # the Spy game of figure 6.9


@pytest.fixture(scope="session")
def language():
    from dialogs.language import load_language

    return load_language()


@pytest.fixture
def scene_session(language):
    """``scene_session(SCENARIO, speaker=None)`` → a Session on a fresh KB holding the scenario."""
    from dialogs.scenario import build_kb, load_scenario
    from dialogs.session import Session

    kbs = []

    def make(path: Path, speaker: str | None = None):
        scenario = load_scenario(path)
        kb = build_kb(scenario)
        kbs.append(kb)
        return Session(kb, speaker or scenario.speaker, scenario.robot, language=language)
    yield make
    for kb in kbs:
        kb.close()
