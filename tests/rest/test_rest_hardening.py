"""The REST boundary under careless or hostile clients (issue 12): bad text and numbers are 422s, one client
cannot take every session slot, refused inputs are not kept, and an ended session lets its model go."""

from __future__ import annotations

import time

import pytest
from fastapi.testclient import TestClient

import kb_client
from dialogs.rest.app import create_app
from dialogs.scenario import build_kb, load_scenario
from dialogs.scene import Scene


@pytest.fixture(scope="module")
def scene():
    scenario = load_scenario(None)
    kb = kb_client.connect("embedded", idle_timeout=0.2)       # released models go after 0.2 s idle
    build_kb(scenario, kb=kb)
    yield Scene(kb=kb, robot=scenario.robot, speaker=scenario.speaker, scenario=scenario,
                shared=tuple(scenario.kb.get("all", ())))
    kb.close()


def _post(client, path, raw: str):
    return client.post(path, content=raw, headers={"content-type": "application/json"})


def test_lone_surrogates_and_non_finite_numbers_are_422_and_nothing_is_kept(scene):
    with TestClient(create_app(scene)) as client:
        sid = client.post("/v1/sessions", json={}).json()["session_id"]
        for raw in ('{"text": "hi \\ud800 there"}', '{"text": NaN}', '{"text": Infinity}'):
            response = _post(client, f"/v1/sessions/{sid}/messages", raw)
            assert response.status_code == 422, (raw, response.text)
        response = _post(client, "/v1/kb/statements", '{"add": ["a b c"], "models": [-Infinity]}')
        assert response.status_code == 422
        state = client.get(f"/v1/sessions/{sid}")
        assert state.status_code == 200 and state.json()["history"] == []


def test_refused_inputs_are_not_kept_in_the_history(scene):
    session = scene.new_session("tom")
    session.handle("   ")
    session.handle("x" * 30_000)
    session.handle("hello")
    assert [u for u, _ in session.history] == ["hello"]


def test_one_client_cannot_take_every_session(scene):
    with TestClient(create_app(scene, per_client=3, max_sessions=10)) as client:
        ids = [client.post("/v1/sessions", json={}).json()["session_id"] for _ in range(3)]
        response = client.post("/v1/sessions", json={})
        assert response.status_code == 429 and "3 open sessions" in response.json()["detail"]
        client.delete(f"/v1/sessions/{ids[0]}")
        assert client.post("/v1/sessions", json={}).status_code == 201


def test_an_ended_session_lets_its_model_go(scene):
    with TestClient(create_app(scene)) as client:
        sid = client.post("/v1/sessions", json={"speaker": "passer_by"}).json()["session_id"]
        client.post(f"/v1/sessions/{sid}/messages", json={"text": "hello"})
        assert "passer_by" in scene.kb.models()
        assert client.delete(f"/v1/sessions/{sid}").status_code == 204
        deadline = time.monotonic() + 10
        while "passer_by" in scene.kb.models() and time.monotonic() < deadline:
            time.sleep(0.2)
        assert "passer_by" not in scene.kb.models()
        # the scene's own agents keep their models
        sid = client.post("/v1/sessions", json={"speaker": "tom"}).json()["session_id"]
        client.delete(f"/v1/sessions/{sid}")
        time.sleep(1.5)
        assert "tom" in scene.kb.models()
