"""The dialogue modes over REST, scripted: a real ``dialogs serve``, real KB and parser, httpx over TCP.

One scene (``modes_scene.yaml``); each test opens its own session in a mode, and perception changes the
scene through ``POST /v1/kb/statements`` as a perception module would.
"""

from __future__ import annotations

from pathlib import Path

import httpx
import pytest

from dialogs.rest.launcher import ServerProcess

SCENE = Path(__file__).parent / "modes_scene.yaml"

pytestmark = pytest.mark.slow   # every test here talks to a real `dialogs serve` process


@pytest.fixture(scope="module")
def client():
    with ServerProcess(scenario=SCENE) as proc:
        with httpx.Client(base_url=proc.url, timeout=60) as c:
            yield c
        assert "Traceback" not in proc.output(), proc.output()


def open_mode(client, mode, speaker="tom") -> tuple[str, dict]:
    response = client.post("/v1/sessions", json={"speaker": speaker, "mode": mode})
    assert response.status_code == 201, response.text
    body = response.json()
    assert body["mode"] == (mode if isinstance(mode, str) else mode["name"])
    return body["session_id"], body["opening"]


def say(client, sid: str, text: str) -> dict:
    response = client.post(f"/v1/sessions/{sid}/messages", json={"text": text})
    assert response.status_code == 200, response.text
    return response.json()


def perceive(client, add: list[str], models=None) -> None:
    response = client.post("/v1/kb/statements", json={"add": add, "models": models})
    assert response.status_code == 200, response.text


def added(reply: dict) -> list[str]:
    return [s for stmts in reply["added"].values() for s in stmts]


def test_point_and_learn(client):
    sid, opening = open_mode(client, "point-and-learn")
    assert opening["text"] == "Show me something and tell me what it is." and opening["kind"] == "social"
    perceive(client, ["obj_12 rdf:type Object", "obj_12 isOn table"], ["all"])
    perceive(client, ["tom pointsAt obj_12"], ["tom"])
    reply = say(client, sid, "this is a samovar")
    assert reply["kind"] == "clarification" and reply["clarification"]["question"] == "What is a samovar?"
    info = client.get(f"/v1/sessions/{sid}").json()
    assert info["mode"] == "point-and-learn" and info["pending"]["question"] == "What is a samovar?"
    reply = say(client, sid, "a kind of container")
    assert reply["kind"] == "ack" and "Samovar rdfs:subClassOf Container" in reply["added"]["myself"]
    found = client.post("/v1/kb/find", json={"patterns": ["obj_12 rdf:type ?c"], "models": ["myself"]}).json()
    assert {"c": "Container"} in found["results"] and {"c": "Samovar"} in found["results"]
    reply = say(client, sid, "give me the samovar")
    assert any(s.endswith("actsOnObject obj_12") for s in added(reply)), reply
    assert client.get(f"/v1/sessions/{sid}").json()["pending"] is None


def test_odd_one_out_with_an_object_coming_into_view(client):
    sid, opening = open_mode(client, "odd-one-out", speaker="eve")
    assert opening["kind"] == "clarification" and opening["text"] == "What is this white thing on the table?"
    # a perception module sees a new cluster while the robot waits for the answer
    perceive(client, ["OBJ009 rdf:type Object", "OBJ009 hasColor black", "OBJ009 isOn table"], ["all"])
    perceive(client, ["OBJ009 isVisible true"], ["myself"])
    reply = say(client, sid, "a mug")
    assert reply["text"] == "Alright, it is a mug. What is this black thing on the table?"
    assert reply["kind"] == "clarification" and "OBJ001 rdf:type Mug" in reply["added"]["myself"]
    reply = say(client, sid, "a laptop")
    assert reply["text"].endswith("The odd one out is the laptop: the others are tableware."), reply
    assert reply["kind"] == "ack" and client.get(f"/v1/sessions/{sid}").json()["pending"] is None


def test_spy_game_the_robot_guesses(client):
    sid, opening = open_mode(client, "spy-guess")
    assert opening["text"] == "Think of something you can see, and give me a hint."
    reply = say(client, sid, "it is a bottle")
    assert reply["kind"] == "clarification" and reply["text"] == "What colour is it: blue or yellow?"
    reply = say(client, sid, "yellow")
    assert reply == {**reply, "kind": "answer", "answer": ["yellow_bottle"], "text": "The object is the yellow bottle!"}


def test_spy_game_the_robot_thinks(client):
    sid, _ = open_mode(client, {"name": "spy-answer", "secret": "cup_1"})
    assert say(client, sid, "is it a bottle?")["text"] == "No."
    reply = say(client, sid, "is it on the table?")
    assert (reply["text"], reply["answer"]) == ("Yes.", "yes")
    assert not any("cup_1" in s for s in added(reply))           # nothing shows what it thinks of
    reply = say(client, sid, "is it the cup?")
    assert reply["text"].startswith("Yes, you found it: it is the cup!") and reply["answer"] == "yes"


@pytest.mark.parametrize("body, detail", [
    ({"mode": "spy"}, "Input should be 'chat', 'point-and-learn'"),
    ({"mode": {"name": "spy-guess", "secret": "cup_1"}}, "the mode 'spy-guess' takes no option 'secret'"),
    ({"mode": {"name": "spy-answer", "colour": "red"}}, "colour"),
])
def test_bad_modes_are_refused(client, body, detail):
    response = client.post("/v1/sessions", json=body)
    assert response.status_code == 422 and detail in response.text, response.text


def test_the_plain_dialogue_and_the_api_documentation(client):
    response = client.post("/v1/sessions", json={"speaker": "tom"})
    assert response.json()["mode"] == "chat" and response.json()["opening"] is None
    schema = client.get("/openapi.json").json()["components"]["schemas"]
    assert "spy-answer" in str(schema["SessionCreate"]) and "opening" in schema["SessionCreated"]["properties"]
