"""/docs (Swagger UI) in a real headless Chromium with no network but the loopback: it must list the API.

Its script and style come from the swagger-ui-bundle-v2 package, served by ``dialogs serve`` itself; with
the CDN page FastAPI serves by default, this page was blank offline (issue 13).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from cdp import OFFLINE_FLAGS, Browser, find_chromium
from dialogs.rest.launcher import ServerProcess

ARTIFACTS = Path(__file__).resolve().parents[2] / "test-artifacts"
CHROMIUM = find_chromium()

pytestmark = [pytest.mark.needs("chromium"), pytest.mark.slow]


@pytest.fixture(scope="module")
def server():
    with ServerProcess() as proc:
        yield proc


@pytest.fixture
def offline_browser():
    b = Browser(CHROMIUM, flags=tuple(OFFLINE_FLAGS))
    try:
        b.call("Network.enable")
        yield b
    finally:
        b.close()


def test_docs_list_the_operations_with_the_network_off(server, offline_browser):
    browser = offline_browser
    # The network really is off: a CDN cannot be reached from this browser.
    browser.navigate(server.url + "/healthz")
    failed = browser.evaluate("fetch('https://cdn.jsdelivr.net/npm/swagger-ui-dist@5/swagger-ui.css')"
                              ".then(() => 'reached', e => 'failed: ' + e)")
    assert failed.startswith("failed"), failed
    browser.events.clear()   # from here on, every request the page makes is recorded

    browser.navigate(server.url + "/docs")
    browser.wait_for("document.querySelectorAll('.opblock').length >= 7", timeout=60,
                     what="Swagger UI to list the operations")
    operations = browser.evaluate("[...document.querySelectorAll('.opblock')].map(o => "
                                  "o.querySelector('.opblock-summary-method').textContent + ' ' + "
                                  "o.querySelector('.opblock-summary-path').textContent.replace(/\\u200b/g, ''))")
    for expected in ("POST /v1/sessions", "POST /v1/sessions/{session_id}/messages", "GET /v1/sessions/{session_id}",
                     "DELETE /v1/sessions/{session_id}", "POST /v1/kb/statements", "POST /v1/kb/find",
                     "GET /healthz"):
        assert expected in operations, operations
    browser.screenshot(ARTIFACTS / "api-docs-offline.png")

    urls = [e["params"]["request"]["url"] for e in browser.events if e.get("method") == "Network.requestWillBeSent"]
    outside = [u for u in urls if not u.startswith((server.url, "data:"))]
    assert not outside, f"the docs page asked for outside resources: {outside}"
    assert any(u.endswith("/docs-assets/swagger-ui-bundle.js") for u in urls), urls
