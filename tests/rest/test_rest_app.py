"""The REST app in-process (FastAPI's TestClient over the real app, scene, KB and pipeline): what is dropped is said.

Fast tests of the routes; ``test_rest_api.py`` drives a real ``dialogs serve`` process.
"""

from __future__ import annotations

import pytest
from fastapi.testclient import TestClient

from dialogs.rest.app import create_app
from dialogs.scene import open_scene


@pytest.fixture(scope="module")
def scene():
    scene = open_scene(None)     # the built-in living room: tom and jerry
    yield scene
    scene.kb.close()


@pytest.fixture(scope="module")
def client(scene):
    with TestClient(create_app(scene)) as client:
        yield client


def test_a_known_speaker_gets_no_warning(client):
    body = client.post("/v1/sessions", json={"speaker": "jerry"}).json()
    assert body["speaker"] == "jerry" and body["warning"] is None


def test_an_unknown_speaker_gets_a_warning_and_the_shared_scene(client, scene):
    assert "bob" not in scene.kb.models()
    response = client.post("/v1/sessions", json={"speaker": "bob"})
    assert response.status_code == 201
    warning = response.json()["warning"]
    assert "'bob'" in warning and "does not know" in warning
    # bob's model holds what everybody knows (the scenario's `all`), not what only Tom knows
    assert scene.kb.exist(["videoTape1 isOn table"], models=["bob"])
    assert not scene.kb.exist(["videoTape2 isIn cardBoardBox"], models=["bob"])
    # a second session of the same speaker: now known
    assert client.post("/v1/sessions", json={"speaker": "bob"}).json()["warning"] is None


def test_find_on_an_unknown_model_is_404_unless_asked_to_create_it(client, scene):
    query = {"patterns": ["?t rdf:type VideoTape"]}
    response = client.post("/v1/kb/find", json={**query, "models": ["nobody_here"]})
    assert response.status_code == 404
    assert "'nobody_here'" in response.json()["detail"] and '"create": true' in response.json()["detail"]
    assert "nobody_here" not in scene.kb.models()          # and nothing was created
    response = client.post("/v1/kb/find", json={**query, "models": ["nobody_here"], "create": True})
    assert response.status_code == 200 and response.json()["results"] == []
    assert "nobody_here" in scene.kb.models()
    # the robot's own model and known agents need no flag
    assert {r["t"] for r in client.post("/v1/kb/find", json={**query, "models": ["myself"]}).json()["results"]} \
        == {"videoTape1", "videoTape2"}
    assert client.post("/v1/kb/find", json={**query, "models": ["tom", "all"]}).status_code == 200


def test_docs_page_uses_local_assets(client):
    page = client.get("/docs").text
    assert "/docs-assets/swagger-ui-bundle.js" in page and "cdn" not in page.lower()
    assert client.get("/docs-assets/swagger-ui-bundle.js").status_code == 200
    assert client.get("/docs-assets/swagger-ui.css").status_code == 200
