"""The live KB view (``GET /kb``, issue 14.1) in a real headless Chromium against a real ``dialogs serve``.

The scene is the corpus' Moving to London (Jerry does not know the tape in the box). A statement posted
as perception would must appear in the graph within a second; a dialogue turn must light its active
concept up, which fades and goes when its lifespan (10 s) ends; Jerry's model greys what he does not
know; the statement filter filters; and the view works behind the REST token as the chat page does.
Screenshots go to ``test-artifacts/``.
"""

from __future__ import annotations

import json
import time
from pathlib import Path

import httpx
import pytest

from cdp import Browser
from dialogs.rest.launcher import ServerProcess

ROOT = Path(__file__).resolve().parents[2]
SCENE = ROOT / "corpus" / "thesis-moving-to-london.yaml"
ARTIFACTS = ROOT / "test-artifacts"
TOKEN = "kb-view-token-for-tests"

pytestmark = [pytest.mark.needs("chromium"), pytest.mark.slow]


@pytest.fixture(scope="module")
def server():
    with ServerProcess(scenario=SCENE) as proc:
        yield proc
        assert "Traceback" not in proc.output(), proc.output()


def node_ids(browser: Browser, selector: str = "node") -> list[str]:
    return browser.evaluate(f"kbView.cy.elements({json.dumps(selector)}).map(e => e.id())")


def open_view(browser: Browser, url: str) -> None:
    browser.navigate(url)
    browser.wait_for("window.kbView && kbView.version > 0 && kbView.cy.nodes().length > 0", timeout=60,
                     what="the first snapshot")


#: In the page: post statements as a perception module would, and resolve with the milliseconds until the
#: node is in the graph, or reject when it is not there 1 s after the post was sent.
POST_AND_WAIT = """(async () => {
  const t0 = performance.now();
  const response = await fetch("v1/kb/statements", {method: "POST", headers: {"Content-Type": "application/json"},
    body: JSON.stringify({add: ["cup_1 rdf:type Cup", "cup_1 isOn table", "cup_1 rdfs:label \\"blue cup\\""],
                          models: ["all"]})});
  if (!response.ok) throw new Error("POST failed: " + response.status);
  return await new Promise((resolve, reject) => {
    const check = () => {
      const spent = performance.now() - t0;
      if (kbView.cy.getElementById("cup_1").nonempty()) resolve(spent);
      else if (spent > 1000) reject(new Error("cup_1 not in the graph 1 s after the post"));
      else setTimeout(check, 10);
    };
    check();
  });
})()"""


def test_the_view_follows_perception_and_dialogue_and_each_perspective(server, browser):
    open_view(browser, server.url + "/kb")
    scene = {"myself", "tom", "jerry", "table", "cardBoardBox", "toolbox", "videoTape1", "videoTape2"}
    assert set(node_ids(browser)) == scene            # the individuals, not the ontology's colours and classes
    edges = set(node_ids(browser, "edge"))
    assert {"videoTape1|isOn|table", "toolbox|isOn|table", "videoTape2|isIn|cardBoardBox"} <= edges, edges
    assert not {e for e in edges if "|isAt|" in e or "|supports|" in e}, edges   # implied, not drawn
    assert browser.evaluate("kbView.cy.getElementById('tom').hasClass('agent')")
    tree = browser.evaluate("[...document.querySelectorAll('#classes [data-class]')].map(e => e.dataset.class)")
    assert {"VideoTape", "Box", "Agent"} <= set(tree), tree

    # A perception module posts a cup on the table: it is drawn within a second, in the table and the tree too.
    spent = browser.evaluate(POST_AND_WAIT)
    assert spent < 1000, spent
    assert "cup_1|isOn|table" in node_ids(browser, "edge")
    browser.wait_for("[...document.querySelectorAll('#statements td')].some(td => td.textContent === "
                     "'cup_1 isOn table')", timeout=5, what="the statement in the table")
    assert "Cup" in browser.evaluate("[...document.querySelectorAll('#classes [data-class]')].map(e => "
                                     "e.dataset.class)")
    browser.screenshot(ARTIFACTS / "kb-view.png")

    # Tom asks for the video tape: the tape he can see lights up as an active concept.
    with httpx.Client(base_url=server.url, timeout=60) as client:
        session = client.post("/v1/sessions", json={"speaker": "tom"}).json()["session_id"]
        reply = client.post(f"/v1/sessions/{session}/messages", json={"text": "Give me the video tape"}).json()
    assert reply["kind"] == "ack", reply
    spoken = time.monotonic()
    browser.wait_for("kbView.cy.getElementById('videoTape1').hasClass('active')", timeout=5,
                     what="videoTape1 highlighted")
    assert not browser.evaluate("kbView.cy.getElementById('videoTape2').hasClass('active')")
    heat = browser.evaluate("kbView.cy.getElementById('videoTape1').data('heat')")
    assert heat > 0.6, heat
    assert "videoTape1" in browser.evaluate("[...document.querySelectorAll('#active li')].map(li => li.dataset.id)")
    browser.screenshot(ARTIFACTS / "kb-view-active.png")

    # From Jerry's side: the tape in the box is greyed (he does not know it), the one on the table is not.
    browser.evaluate("kbView.select('jerry')")
    browser.wait_for("kbView.cy.getElementById('videoTape2').hasClass('unknown')", timeout=5, what="greyed tape")
    assert browser.evaluate("kbView.cy.getElementById('videoTape2|isIn|cardBoardBox').hasClass('unknown')")
    assert not browser.evaluate("kbView.cy.getElementById('videoTape1').hasClass('unknown')")
    assert not browser.evaluate("kbView.cy.getElementById('cup_1').hasClass('unknown')")    # posted to all models
    assert browser.evaluate("document.getElementById('model').value") == "jerry"
    browser.screenshot(ARTIFACTS / "kb-view-jerry.png")

    # The statement filter: every row left holds every word.
    browser.type_text("#filter", "videoTape2 isIn")
    browser.wait_for("document.querySelectorAll('#statements tr').length > 0 && [...document.querySelectorAll("
                     "'#statements td')].every(td => td.textContent.includes('videoTape2') && "
                     "td.textContent.includes('isIn'))", timeout=5, what="the filtered table")
    rows = browser.evaluate("[...document.querySelectorAll('#statements tr')].map(tr => [tr.textContent, "
                            "tr.className])")
    assert ["videoTape2 isIn cardBoardBox", "unknown"] in rows, rows

    # The highlight fades, then goes when the 10 s lifespan ends (the KB retracts the mark within 1 s).
    later = browser.evaluate("kbView.cy.getElementById('videoTape1').data('heat')")
    assert later < heat, (heat, later)
    browser.wait_for("!kbView.cy.getElementById('videoTape1').hasClass('active')", timeout=20,
                     what="the active concept to go")
    assert time.monotonic() - spoken > 8, "the highlight went before the lifespan ended"
    assert browser.evaluate("document.querySelectorAll('#active li').length") == 0


def test_the_chat_page_links_the_view_from_the_speakers_perspective(server, browser):
    browser.navigate(server.url + "/?speaker=jerry")
    browser.wait_for("document.getElementById('kb-link').getAttribute('href').includes('model=jerry')",
                     what="the link to the KB view")
    browser.click("#kb-link")   # it opens a new tab; the link itself is what matters here
    href = browser.evaluate("document.getElementById('kb-link').href")
    open_view(browser, href)
    assert browser.evaluate("document.getElementById('model').value") == "jerry"


@pytest.fixture(scope="module")
def token_server():
    with ServerProcess(scenario=SCENE, token=TOKEN) as proc:
        yield proc


def test_the_view_works_behind_the_token_as_the_chat_page_does(token_server, browser):
    with httpx.Client(base_url=token_server.url, timeout=30) as client:
        for path in ("/kb", "/v1/kb/view", "/v1/kb/view/events", "/static/vendor/cytoscape/cytoscape.min.js"):
            assert client.get(path).status_code == 401, path
    open_view(browser, f"{token_server.url}/kb?token={TOKEN}")
    assert "videoTape1" in node_ids(browser)
    # the page's own requests (the event stream, the post of a perception module) carry the token
    assert browser.evaluate(f"""fetch("v1/kb/statements", {{method: "POST", headers: {{"Content-Type":
        "application/json", "Authorization": "Bearer {TOKEN}"}}, body: JSON.stringify({{add: ["bowl_1 rdf:type Bowl"]}})
        }}).then(r => r.status)""") == 200
    browser.wait_for("kbView.cy.getElementById('bowl_1').nonempty()", timeout=5, what="the new node behind the token")
    browser.screenshot(ARTIFACTS / "kb-view-token.png")
