"""The REST transport end to end: a real ``dialogs serve`` subprocess, real KB, real parser, httpx over TCP."""

from __future__ import annotations

import concurrent.futures
import os
import subprocess
import sys
from pathlib import Path

import httpx
import pytest

from dialogs.rest.launcher import ServerProcess
from rest_harness import SCENARIO, TOKEN

DIALOGS = Path(sys.executable).with_name("dialogs")


pytestmark = pytest.mark.slow   # every test here talks to a real `dialogs serve` process


@pytest.fixture(scope="module")
def server():
    """An open server (no token) playing the Moving to London scene."""
    with ServerProcess(scenario=SCENARIO) as proc:
        yield proc
        assert "Traceback" not in proc.output(), proc.output()


@pytest.fixture(scope="module")
def token_server():
    """A server requiring a bearer token, given through DIALOGS_TOKEN."""
    env = dict(os.environ, DIALOGS_TOKEN=TOKEN)
    with ServerProcess(scenario=SCENARIO, env=env) as proc:
        yield proc


@pytest.fixture
def client(server):
    with httpx.Client(base_url=server.url, timeout=60) as c:
        yield c


def open_session(client: httpx.Client, speaker: str | None = None) -> str:
    response = client.post("/v1/sessions", json={"speaker": speaker} if speaker else {})
    assert response.status_code == 201, response.text
    return response.json()["session_id"]


def say(client: httpx.Client, session_id: str, text: str) -> dict:
    response = client.post(f"/v1/sessions/{session_id}/messages", json={"text": text})
    assert response.status_code == 200, response.text
    return response.json()


def statements(changes: dict) -> list[str]:
    return [s for stmts in changes.values() for s in stmts]


# ------------------------------------------------------------------ the dialogue

def test_moving_to_london_dialogue(client):
    """Thesis 6.2.3: implicit disambiguation by Tom's perspective, then Jerry's clarification by pointing."""
    tom = open_session(client, "tom")
    jerry = open_session(client, "jerry")

    # Tom cannot see the tape in the box: "the video tape" is the one on the table, no question asked.
    reply = say(client, tom, "Jido, can you give me the video tape?")
    assert reply["kind"] == "ack", reply
    assert reply["clarification"] is None
    added = statements(reply["added"])
    assert any("actsOnObject videoTape1" in s for s in added), added
    assert not any("videoTape2" in s for s in added), added

    # Jerry sees both boxes: the robot asks which one.
    reply = say(client, jerry, "What's in the box?")
    assert reply["kind"] == "clarification", reply
    question = reply["clarification"]["question"]
    assert "toolbox" in question and "cardboard box" in question, question
    assert {c["id"] for c in reply["clarification"]["candidates"]} == {"cardBoardBox", "toolbox"}
    info = client.get(f"/v1/sessions/{jerry}").json()
    assert info["pending"]["question"] == question

    # Jerry points at the cardboard box while looking at it: perception says so over HTTP.
    gesture = ["jerry pointsAt cardBoardBox", "jerry looksAt cardBoardBox"]
    response = client.post("/v1/kb/statements", json={"add": gesture, "models": ["myself", "jerry"]})
    assert response.status_code == 200, response.text
    assert response.json() == {"removed": 0, "added": 2, "updated": 0}
    found = client.post("/v1/kb/find", json={"patterns": ["jerry focusesOn ?x"], "models": ["jerry"]})
    assert found.status_code == 200 and found.json()["results"] == [{"x": "cardBoardBox"}], found.text
    found = client.post("/v1/kb/find", json={"patterns": ["?x rdf:type VideoTape"], "vars": ["?x"],
                                             "constraints": ["?x != :videoTape1"]})
    assert found.json()["results"] == [{"x": "videoTape2"}], found.text

    # "This box" answers the pending question; the robot answers with the tape's label.
    reply = say(client, jerry, "This box.")
    assert reply["kind"] == "answer", reply
    assert reply["answer"] == ["videoTape2"]
    assert "Jido-E" in reply["text"]

    # "The other tape" is the one not just talked about.
    reply = say(client, jerry, "And where is the other tape?")
    assert reply["kind"] == "answer", reply
    assert set(reply["answer"]) == {"table", "toolbox"}
    assert "table" in reply["text"] and "toolbox" in reply["text"], reply["text"]

    info = client.get(f"/v1/sessions/{jerry}").json()
    assert info["speaker"] == "jerry" and info["pending"] is None
    assert [e["utterance"] for e in info["history"]] == [
        "What's in the box?", "This box.", "And where is the other tape?"]
    assert "Jido-E" in info["history"][1]["reply"]
    assert [e["utterance"] for e in client.get(f"/v1/sessions/{tom}").json()["history"]] == [
        "Jido, can you give me the video tape?"]


def test_clarification_answered_with_a_candidate_text(client):
    """The candidate's text (what the chat page sends on a click) is a valid answer."""
    tom = open_session(client, "tom")
    reply = say(client, tom, "What is in the box?")
    assert reply["kind"] == "clarification", reply
    choice = next(c for c in reply["clarification"]["candidates"] if c["id"] == "cardBoardBox")
    response = client.post(f"/v1/sessions/{tom}/messages", json={"text": choice["text"]})
    reply = response.json()
    assert reply["kind"] == "answer" and reply["answer"] == ["videoTape2"], reply
    assert response.headers["server-timing"].startswith("handle;dur=")   # the turn's own time, for clients


# ------------------------------------------------------------------ sessions

def test_session_lifecycle(client):
    response = client.post("/v1/sessions")   # no body: the scenario's speaker
    assert response.status_code == 201 and response.json()["speaker"] == "tom", response.text
    sid = response.json()["session_id"]
    assert client.get(f"/v1/sessions/{sid}").json() == {
        "session_id": sid, "speaker": "tom", "mode": "chat", "pending": None, "history": []}
    assert client.delete(f"/v1/sessions/{sid}").status_code == 204
    for response in (client.get(f"/v1/sessions/{sid}"), client.delete(f"/v1/sessions/{sid}"),
                     client.post(f"/v1/sessions/{sid}/messages", json={"text": "hello"}),
                     client.get("/v1/sessions/no-such-session")):
        assert response.status_code == 404, response.text
        assert "no session" in response.json()["detail"]


def test_idle_sessions_expire_and_the_number_of_sessions_is_bounded():
    """--session-ttl 1: a session unused for a second is gone; --max-sessions 2: a third one waits for room."""
    import time

    with ServerProcess(scenario=SCENARIO, extra=["--session-ttl", "1", "--max-sessions", "2"]) as proc, \
            httpx.Client(base_url=proc.url, timeout=60) as c:
        first, second = open_session(c, "tom"), open_session(c, "jerry")
        full = c.post("/v1/sessions", json={})
        assert full.status_code == 503 and "2 sessions" in full.json()["detail"], full.text
        assert c.get(f"/v1/sessions/{first}").status_code == 200
        time.sleep(1.5)
        assert c.get(f"/v1/sessions/{first}").status_code == 404
        assert c.get(f"/v1/sessions/{second}").status_code == 404
        assert c.get("/healthz").json()["sessions"] == 0
        assert say(c, open_session(c), "What is on the table?")["kind"] == "answer"


def test_health_page_and_docs(client):
    health = client.get("/healthz").json()
    assert health == {"status": "ok", "sessions": health["sessions"], "viewers": health["viewers"]}
    page = client.get("/")
    assert page.status_code == 200 and "text/html" in page.headers["content-type"]
    assert 'id="messages"' in page.text and 'id="input"' in page.text
    assert client.get("/static/chat.js").status_code == 200
    assert client.get("/docs").status_code == 200
    paths = client.get("/openapi.json").json()["paths"]
    for path in ("/v1/sessions", "/v1/sessions/{session_id}/messages", "/v1/sessions/{session_id}",
                 "/v1/kb/statements", "/v1/kb/find", "/v1/kb/view", "/v1/kb/view/events", "/healthz"):
        assert path in paths


# ------------------------------------------------------------------ bad input

BIG = "x" * (64 * 1024 + 1)


@pytest.mark.parametrize("path,body,status,reason", [
    ("/v1/sessions", b'{"speaker": "tom"', 422, "JSON"),                          # malformed JSON
    ("/v1/sessions", b'{"speaker": "tom", "name": "x"}', 422, "name"),            # unknown field
    ("/v1/sessions", b'{"speaker": "a b"}', 422, "speaker"),                      # not an id
    ("/v1/sessions", b'{"speaker": "x\\"} ?y"}', 422, "speaker"),                 # quotes and braces
    ("/v1/sessions", b'[1, 2]', 422, ""),                                         # not an object
    ("/v1/sessions", b'{"speaker": "all"}', 422, "speaker"),                      # a special model
    ("/v1/sessions", b'{"speaker": "myself"}', 422, "robot"),                     # the robot itself
    ("/v1/sessions/SID/messages", b'{"txt": "hello"}', 422, "txt"),               # typo in the field
    ("/v1/sessions/SID/messages", b'{"text": 5}', 422, "text"),                   # wrong type
    ("/v1/sessions/SID/messages", b'{}', 422, "text"),                            # missing field
    ("/v1/sessions/SID/messages", b'{"text": "hi"}}', 422, "JSON"),               # trailing garbage
    ("/v1/sessions/SID/messages", b'\xff\xfe{"text": "hi"}', 422, ""),            # not UTF-8
    ("/v1/sessions/SID/messages", ('{"text": "%s"}' % BIG).encode(), 413, "64"),  # too big
    ("/v1/kb/statements", b'{}', 422, "add"),                                     # nothing to do
    ("/v1/kb/statements", b'{"add": ["a b"]}', 400, "a b"),                       # malformed statement
    ("/v1/kb/statements", b'{"add": ["a b \\"c"]}', 400, ""),                     # unbalanced quote
    ("/v1/kb/statements", b'{"add": ["x y z"], "models": ["a b"]}', 422, "models"),
    ("/v1/kb/statements", b'{"add": "x y z"}', 422, "add"),                       # not a list
    ("/v1/kb/statements", b'{"delete": ["x y z"]}', 422, "delete"),
    ("/v1/kb/find", b'{"patterns": []}', 422, "patterns"),
    ("/v1/kb/find", b'{"patterns": ["?x"]}', 400, ""),                            # malformed pattern
    ("/v1/kb/find", b'{"patterns": ["?x a b"], "vars": ["?x }"]}', 422, "vars"),
    ("/v1/kb/find", b'{"patterns": ["?x rdf:type VideoTape"], "constraints": ["?x !!! )"]}', 400, "constraint"),
])
def test_bad_input_is_refused_with_the_reason(client, path, body, status, reason):
    sid = open_session(client, "tom")
    response = client.post(path.replace("SID", sid), content=body, headers={"content-type": "application/json"})
    assert response.status_code == status, response.text
    assert reason in response.text
    # ...and nothing was lost: the session and the KB still work.
    assert say(client, sid, "What is on the table?")["kind"] == "answer"


def test_streamed_oversized_body_is_refused(client):
    """A chunked body without Content-Length cannot get past the 64 kB limit either."""
    sid = open_session(client)

    def chunks():
        yield b'{"text": "'
        for _ in range(70):
            yield b"y" * 1024
        yield b'"}'

    response = client.post(f"/v1/sessions/{sid}/messages", content=chunks(),
                           headers={"content-type": "application/json"})
    assert response.status_code == 413, response.text


@pytest.mark.parametrize("text", ["", "   ", "{}", '"\'"}{][', "}{ ?x * rdf:type", "\x00\x01\x1b[2J",
                                  "the " * 5000, "Is the box {red}?"])
def test_odd_messages_get_a_reply_not_an_error(client, text):
    sid = open_session(client)
    response = client.post(f"/v1/sessions/{sid}/messages", json={"text": text})
    assert response.status_code == 200, response.text
    assert response.json()["kind"] in ("ack", "answer", "clarification", "failure", "social")
    assert say(client, sid, "What is on the table?")["kind"] == "answer"


def test_wrong_methods_and_paths(client):
    assert client.get("/v1/sessions").status_code == 405
    assert client.put("/v1/kb/find", json={}).status_code == 405
    assert client.get("/v1/nothing").status_code == 404


# ------------------------------------------------------------------ security

def test_token_is_required_everywhere_but_healthz(token_server):
    with httpx.Client(base_url=token_server.url, timeout=60) as anonymous:
        assert anonymous.get("/healthz").status_code == 200
        for method, path, body in [("POST", "/v1/sessions", {}), ("GET", "/v1/sessions/x", None),
                                   ("DELETE", "/v1/sessions/x", None),
                                   ("POST", "/v1/sessions/x/messages", {"text": "hi"}),
                                   ("POST", "/v1/kb/statements", {"add": ["a b c"]}),
                                   ("POST", "/v1/kb/find", {"patterns": ["?x a b"]}),
                                   ("GET", "/", None), ("GET", "/docs", None), ("GET", "/openapi.json", None),
                                   ("GET", "/static/chat.js", None), ("GET", "/nothing", None)]:
            for headers in ({}, {"Authorization": "Bearer wrong"}, {"Authorization": TOKEN}):
                response = anonymous.request(method, path, json=body, headers=headers)
                assert response.status_code == 401, (method, path, headers, response.text)
                assert "Bearer" in response.json()["detail"]
        # The refused write changed nothing.
        found = anonymous.post("/v1/kb/find", json={"patterns": ["a b c"]},
                               headers={"Authorization": f"Bearer {TOKEN}"})
        assert found.json() == {"results": []}
    with httpx.Client(base_url=token_server.url, timeout=60,
                      headers={"Authorization": f"Bearer {TOKEN}"}) as authorised:
        sid = open_session(authorised, "tom")
        assert say(authorised, sid, "What is on the table?")["kind"] == "answer"


def test_browser_opens_the_page_with_the_token_in_its_address(token_server):
    """A browser cannot send a header when it opens a page: ?token= works for GETs and sets a cookie."""
    with httpx.Client(base_url=token_server.url, timeout=60) as browser:
        assert browser.get("/", params={"token": "wrong"}).status_code == 401
        page = browser.get("/", params={"token": TOKEN})
        assert page.status_code == 200 and "dialogs_token" in page.headers.get("set-cookie", "")
        assert browser.get("/static/chat.js").status_code == 200      # the cookie carries the token
        # The cookie never authorises a change: writes still need the header.
        assert browser.post("/v1/sessions", json={}).status_code == 401
        assert browser.post("/v1/sessions", params={"token": TOKEN}, json={}).status_code == 401


def test_open_server_needs_no_token(client):
    sid = open_session(client)
    assert say(client, sid, "Hello!")["kind"] in ("social", "ack")


def test_non_loopback_address_without_token_is_refused():
    result = subprocess.run([str(DIALOGS), "serve", "--host", "0.0.0.0", "--port", "1"],
                            capture_output=True, text=True, timeout=60,
                            env={k: v for k, v in os.environ.items() if k != "DIALOGS_TOKEN"})
    assert result.returncode == 2
    assert "without a token" in result.stderr and "--token" in result.stderr


# ------------------------------------------------------------------ concurrency

def test_one_turn_at_a_time_within_a_session(client):
    """Messages sent at once to one session are taken in turn: every one answered, none lost."""
    sid = open_session(client, "tom")
    texts = [f"Is the toolbox on the table? ({i})" for i in range(6)]
    with concurrent.futures.ThreadPoolExecutor(max_workers=len(texts)) as pool:
        replies = list(pool.map(lambda t: client.post(f"/v1/sessions/{sid}/messages", json={"text": t}),
                                texts, timeout=300))
    assert all(r.status_code == 200 for r in replies), [r.text for r in replies]
    history = client.get(f"/v1/sessions/{sid}").json()["history"]
    assert sorted(e["utterance"] for e in history) == sorted(texts)
    by_text = {t: r.json()["text"] for t, r in zip(texts, replies)}
    assert all(by_text[e["utterance"]] == e["reply"] for e in history)


def test_twenty_concurrent_sessions_do_not_cross_talk(client, server):
    """Twenty speakers, each with their own mug on their own shelf, talk at the same time."""
    n = 20
    colours = ["red", "green", "blue", "yellow", "white"]
    for i in range(n):
        scene = [f"mug{i} rdf:type Mug", f"mug{i} isOn shelf{i}", f"shelf{i} rdf:type Shelf"]
        response = client.post("/v1/kb/statements", json={"add": scene, "models": ["myself", f"visitor{i}"]})
        assert response.status_code == 200, response.text

    def dialogue(i: int) -> tuple[int, str, list[dict], dict]:
        with httpx.Client(base_url=server.url, timeout=120) as c:
            sid = open_session(c, f"visitor{i}")
            replies = [say(c, sid, "Where is the mug?"), say(c, sid, f"The mug is {colours[i % 5]}.")]
            return i, sid, replies, c.get(f"/v1/sessions/{sid}").json()

    with concurrent.futures.ThreadPoolExecutor(max_workers=n) as pool:
        results = list(pool.map(dialogue, range(n), timeout=600))

    assert len({sid for _, sid, _, _ in results}) == n
    for i, sid, (where, colour), info in results:
        assert where["kind"] == "answer" and where["answer"] == [f"shelf{i}"], (i, where)
        assert f"mug{i} hasColor {colours[i % 5]}" in colour["added"].get(f"visitor{i}", []), (i, colour)
        others = [s for s in statements(colour["added"]) if "mug" in s and f"mug{i} " not in s]
        assert not others, (i, others)
        assert info["speaker"] == f"visitor{i}"
        assert [e["utterance"] for e in info["history"]] == ["Where is the mug?", f"The mug is {colours[i % 5]}."]


# ------------------------------------------------------------------ remote KB

def test_serve_over_a_remote_kb_server(tmp_path):
    """--kb HOST:PORT: the scene is built in a running ``dialogs-kb`` server and the dialogue uses it."""
    import signal
    import socket
    import time

    import kb_client
    from dialogs.rest.launcher import free_port

    port = free_port()
    with open(tmp_path / "kb.log", "wb") as log:
        kb_server = subprocess.Popen([str(DIALOGS.with_name("dialogs-kb")), "--port", str(port)],
                                     stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=log,
                                     start_new_session=True)
    try:
        deadline = time.monotonic() + 60
        while True:
            with socket.socket() as sock:
                if sock.connect_ex(("127.0.0.1", port)) == 0:
                    break
            assert kb_server.poll() is None and time.monotonic() < deadline, (tmp_path / "kb.log").read_text()
            time.sleep(0.1)
        with ServerProcess(scenario=SCENARIO, extra=["--kb", f"127.0.0.1:{port}"]) as proc, \
                httpx.Client(base_url=proc.url, timeout=60) as c:
            sid = open_session(c, "jerry")
            assert say(c, sid, "What is in the box?")["kind"] == "clarification"
            reply = say(c, sid, "the cardboard box")
            assert reply["kind"] == "answer" and reply["answer"] == ["videoTape2"], reply
            assert c.post("/v1/kb/statements", json={"add": ["videoTape2 hasColor black"]}).status_code == 200
        kb = kb_client.connect(f"127.0.0.1:{port}")
        try:
            assert kb.exist(["videoTape2 isIn cardBoardBox", "videoTape2 hasColor black"])
        finally:
            kb.close()
    finally:
        os.killpg(kb_server.pid, signal.SIGTERM)
        try:
            kb_server.wait(timeout=10)
        except subprocess.TimeoutExpired:
            os.killpg(kb_server.pid, signal.SIGKILL)
            kb_server.wait(timeout=10)
