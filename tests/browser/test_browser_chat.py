"""The web chat page in a real headless Chromium against a real ``dialogs serve``: figure 5.6's bananas."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from cdp import Browser
from dialogs.rest.launcher import ServerProcess

HERE = Path(__file__).parent
ARTIFACTS = HERE.parent.parent / "test-artifacts"

# Debian's chromium (a system package): under CI=true its absence fails the tests.
pytestmark = [pytest.mark.needs("chromium"), pytest.mark.slow]


@pytest.fixture(scope="module")
def server():
    with ServerProcess(scenario=HERE / "bananas.yaml") as proc:
        yield proc
        assert "Traceback" not in proc.output(), proc.output()


def texts(browser: Browser, selector: str) -> list[str]:
    return browser.evaluate(f"[...document.querySelectorAll({json.dumps(selector)})].map(e => e.textContent)")


def test_clarification_by_clicking_a_candidate(server, browser):
    browser.navigate(server.url + "/")
    browser.wait_for("document.getElementById('status').textContent.includes('session')",
                     what="the page to open a session")

    browser.type_text("#input", "The banana is good.")
    browser.press_enter()

    # The robot hesitates between the two bananas and shows them as choices.
    browser.wait_for("!document.getElementById('clarification').hidden", what="the clarification")
    question = browser.evaluate("document.getElementById('question').textContent")
    assert "yellow" in question and "green" in question, question
    candidates = browser.evaluate("[...document.querySelectorAll('#candidates button')]"
                                  ".map(b => ({id: b.dataset.id, text: b.textContent}))")
    assert {c["id"] for c in candidates} == {"banana_01", "banana_02"}, candidates
    green = next(c for c in candidates if c["id"] == "banana_02")
    assert "green" in green["text"]
    assert texts(browser, "#messages li.clarification") == [question]
    browser.screenshot(ARTIFACTS / "browser-clarification.png")

    # Click the green one: its text is sent as the answer, and the robot acknowledges.
    browser.click('#candidates button[data-id="banana_02"]')
    browser.wait_for("document.querySelectorAll('#messages li.ack').length > 0", what="the acknowledgement")
    assert texts(browser, "#messages li.user") == ["The banana is good.", green["text"]]
    assert browser.evaluate("document.getElementById('clarification').hidden") is True
    changes = texts(browser, "#added li")
    assert any("banana_02 hasFeature good" in c for c in changes), changes
    assert not any("banana_01" in c for c in changes), changes
    browser.screenshot(ARTIFACTS / "browser-chat.png")
