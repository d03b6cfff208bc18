"""The live KB view's stream over real HTTP: bounded viewers, and KB subscriptions feeding it.

A real ``dialogs serve`` (and, for the subscriptions, a real ``dialogs-kb`` that a perception module
writes to directly, past the REST server), read with httpx as a browser's EventSource would.
"""

from __future__ import annotations

import contextlib
import json
import sys
import time
from pathlib import Path

import httpx
import pytest

import kb_client
from dialogs.rest.kbview import MAX_VIEWERS, POLL
from dialogs.rest.launcher import ServerProcess
from rest_harness import SCENARIO

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "server"))
from kbserver_helpers import start_dialogs_kb  # noqa: E402 - the KB-server suite's process helper

pytestmark = pytest.mark.slow


def snapshots(response: httpx.Response):
    """The snapshot events of a server-sent event stream, as dicts."""
    for line in response.iter_lines():
        if line.startswith("data: "):
            yield json.loads(line[len("data: "):])


def wait_for_viewers(url: str, count: int, timeout: float = 10.0) -> int:
    deadline = time.monotonic() + timeout
    while True:
        viewers = httpx.get(url + "/healthz").json()["viewers"]
        if viewers == count or time.monotonic() > deadline:
            return viewers
        time.sleep(0.1)


def test_viewers_are_bounded_and_a_closed_one_frees_its_place():
    with ServerProcess(scenario=SCENARIO) as server, httpx.Client(base_url=server.url, timeout=30) as client:
        with contextlib.ExitStack() as streams:
            for _ in range(MAX_VIEWERS):
                response = streams.enter_context(client.stream("GET", "/v1/kb/view/events"))
                assert response.status_code == 200
                assert response.headers["content-type"].startswith("text/event-stream")
            assert wait_for_viewers(server.url, MAX_VIEWERS) == MAX_VIEWERS
            refused = client.get("/v1/kb/view/events")
            assert refused.status_code == 503 and "open already" in refused.json()["detail"]
        # the clients went away (their connections closed): their places are free again
        assert wait_for_viewers(server.url, 0) == 0
        with client.stream("GET", "/v1/kb/view/events") as response:
            first = next(snapshots(response))
        assert "videoTape1" in {n["id"] for n in first["models"]["myself"]["nodes"]}
        assert "Traceback" not in server.output(), server.output()


def test_a_perception_module_writing_to_the_shared_kb_is_seen_through_subscriptions():
    """No REST route is told: the KB's events must bring the change, well before the slow poll would."""
    kb_server = start_dialogs_kb()
    try:
        with ServerProcess(scenario=SCENARIO, extra=["--kb", kb_server.address]) as server, \
                httpx.Client(base_url=server.url, timeout=30) as client, \
                client.stream("GET", "/v1/kb/view/events") as response:
            events = snapshots(response)
            first = next(events)
            assert "videoTape1" in {n["id"] for n in first["models"]["myself"]["nodes"]}
            perception = kb_client.connect(kb_server.address)
            try:
                time.sleep(0.5)    # the view subscribes when its first viewer comes: let it finish
                sent = time.monotonic()
                perception.add(["cup_9 rdf:type Cup", "cup_9 isOn table"])
                for snap in events:
                    if "cup_9" in {n["id"] for n in snap["models"]["myself"]["nodes"]}:
                        break
                waited = time.monotonic() - sent
            finally:
                perception.close()
            assert waited < POLL / 2, f"the change took {waited:.1f} s: the subscriptions did not fire"
            assert {"source": "cup_9", "predicate": "isOn", "target": "table", "family": "spatial"} \
                in snap["models"]["myself"]["edges"]
    finally:
        kb_server.stop()
