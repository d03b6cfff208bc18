"""Record and replay (issue 14.2) end to end: real ``dialogs serve`` and ``dialogs-kb`` processes, real HTTP.

The Moving to London dialogue of the corpus (thesis 6.2.3) is played over REST against a server run with
``--record``; ``dialogs replay`` must find no divergence on a new embedded KB and over a ``dialogs-kb``,
and must name the line of a result or reply changed in the file. Generated ids (``give_39e68b``) differ
between the recording and the replay: they must be matched one to one, not ignored.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import time
from pathlib import Path

import httpx
import pytest

from dialogs.rest.launcher import ServerProcess

ROOT = Path(__file__).resolve().parents[2]
SCENE = ROOT / "corpus" / "thesis-moving-to-london.yaml"
DIALOGS = Path(sys.executable).with_name("dialogs")
DIALOGS_KB = Path(sys.executable).with_name("dialogs-kb")
TOKEN = "a-kb-token-of-more-than-16-characters"

sys.path.insert(0, str(ROOT / "tests" / "server"))
from kbserver_helpers import start_dialogs_kb  # noqa: E402 - the KB-server suite's process helper

pytestmark = pytest.mark.slow


def say(client: httpx.Client, session: str, text: str) -> dict:
    response = client.post(f"/v1/sessions/{session}/messages", json={"text": text})
    assert response.status_code == 200, response.text
    return response.json()


def moving_to_london(url: str) -> list[dict]:
    """Tom and Jerry's dialogue with Jido (thesis 6.2.3), with Jerry's gesture posted as perception would."""
    replies = []
    with httpx.Client(base_url=url, timeout=120) as client:
        tom = client.post("/v1/sessions", json={"speaker": "tom"}).json()["session_id"]
        jerry = client.post("/v1/sessions", json={"speaker": "jerry"}).json()["session_id"]
        replies.append(say(client, tom, "Jido, can you give me the video tape"))
        replies.append(say(client, jerry, "What's in the box?"))
        assert replies[-1]["kind"] == "clarification", replies[-1]
        replies.append(say(client, jerry, "The cardboard box."))
        replies.append(say(client, jerry, "And where is the other tape?"))
        assert client.post("/v1/kb/statements", json={"add": ["jerry pointsAt cardBoardBox",
                                                               "jerry looksAt cardBoardBox"],
                                                       "models": ["jerry"]}).status_code == 200
        replies.append(say(client, jerry, "What's in this box?"))
        replies.append(say(client, jerry, "Give it to me."))
        assert replies[-1]["kind"] == "clarification", replies[-1]      # "it": Jido-E or the box?
        replies.append(say(client, jerry, "Jido-E."))
        replies.append(say(client, tom, "The toolbox is big."))
        replies.append(say(client, tom, "Is the toolbox big?"))
        replies.append(say(client, tom, "Put the video tape in the cardboard box."))
        found = client.post("/v1/kb/find", json={"patterns": ["?act rdf:type Give"], "models": ["tom", "jerry"]})
        assert found.status_code == 200
        replies.append(found.json())
    return replies


@pytest.fixture(scope="module")
def recording(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("replay") / "moving-to-london.jsonl"
    with ServerProcess(scenario=SCENE, extra=["--record", str(path)]) as server:
        replies = moving_to_london(server.url)
        assert "Traceback" not in server.output(), server.output()
    assert replies[2]["answer"] == ["videoTape2"] and "table" in replies[3]["text"], replies
    assert len(replies[-1]["results"]) == 2       # the two Give actions, with generated ids
    return path


def lines(path: Path) -> list[dict]:
    return [json.loads(text) for text in path.read_text().splitlines()]


def write(path: Path, records: list[dict]) -> Path:
    path.write_text("".join(json.dumps(r) + "\n" for r in records))
    return path


def replay(*args: str, env: dict | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([str(DIALOGS), "replay", *args], capture_output=True, text=True, timeout=300, env=env)


def replay_over_a_new_dialogs_kb(path: Path) -> subprocess.CompletedProcess:
    server = start_dialogs_kb()
    try:
        return replay(str(path), "--fast", "--kb", server.address)
    finally:
        server.stop()


def test_the_recording_holds_every_kb_request_and_turn(recording):
    records = lines(recording)
    header = records[0]
    assert header["record"] == "dialogs" and header["program"] == "dialogs serve"
    assert header["kb"]["ontology"] == "commonsense" and header["kb"]["agents"] == ["tom", "jerry"]
    turns = [r for r in records if r.get("kind") == "turn"]
    assert [t["text"] for t in turns][:3] == ["Jido, can you give me the video tape", "What's in the box?",
                                             "The cardboard box."]
    assert turns[2]["reply"]["answer"] == ["videoTape2"] and turns[2]["speaker"] == "jerry"
    assert any(s.startswith("jerry desires give_") for s in turns[6]["reply"]["added"]["jerry"])
    kb = [r for r in records if r.get("kind") == "kb"]
    assert {"t", "client", "method", "args", "kwargs", "result", "ms"} <= set(kb[0])
    inside = [r for r in kb if r["in"] == "turn 3"]          # turn 3: Tom's "give me the video tape"
    assert inside and {r["method"] for r in inside} >= {"find", "add"}
    perception = next(r for r in kb if r["method"] == "add" and "jerry pointsAt cardBoardBox" in r["args"][0])
    assert perception["in"] is None and perception["client"] == "rest" and perception["result"] is True
    times = [r["t"] for r in kb if r["in"] is None]
    assert times == sorted(times)


def test_it_replays_with_no_divergence_on_a_new_embedded_kb(recording):
    done = replay(str(recording), "--fast")
    assert done.returncode == 0, done.stdout + done.stderr
    assert "no divergence" in done.stdout
    assert re.search(r"(\d+) dialogue step\(s\)", done.stdout).group(1) == "12"     # 2 sessions, 10 turns


def test_it_replays_with_no_divergence_over_dialogs_kb(recording):
    done = replay_over_a_new_dialogs_kb(recording)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "no divergence" in done.stdout


def test_generated_ids_are_matched_one_to_one_not_ignored(recording, tmp_path):
    records = lines(recording)
    found = next(r for r in records if r.get("method") == "find" and r["in"] is None
                 and r["args"] == [["?act rdf:type Give"]])
    ids = [row["act"] for row in found["result"]]
    assert len(ids) == 2 and all(re.fullmatch(r"give_[0-9a-f]{6}", i) for i in ids), ids
    # The replay makes other ids, yet matches (above). Here the recording says the same action twice:
    found["result"] = [{"act": ids[0]}, {"act": ids[0]}]
    done = replay(str(write(tmp_path / "same-id-twice.jsonl", records)), "--fast")
    assert done.returncode == 1, done.stdout + done.stderr
    assert f":{records.index(found) + 1}: divergence: find(" in done.stdout


def test_a_changed_kb_result_is_named_by_its_line(recording, tmp_path):
    records = lines(recording)
    number, line = next((i, r) for i, r in enumerate(records, start=1)
                        if r.get("kind") == "kb" and r["in"] == "turn 4" and r["method"] == "find" and r["result"])
    line["result"] = line["result"][:-1] if len(line["result"]) > 1 else []
    done = replay(str(write(tmp_path / "changed-result.jsonl", records)), "--fast")
    assert done.returncode == 1, done.stdout + done.stderr
    assert f"changed-result.jsonl:{number}: divergence: turn 4 (jerry: \"What's in the box?\")" in done.stdout, \
        done.stdout
    assert "the recording has" in done.stdout


def test_a_changed_reply_is_named_by_the_line_of_its_turn(recording, tmp_path):
    records = lines(recording)
    number, turn = next((i, r) for i, r in enumerate(records, start=1)
                        if r.get("kind") == "turn" and r["text"] == "And where is the other tape?")
    turn["reply"]["text"] = "It is in the fridge."
    done = replay(str(write(tmp_path / "changed-reply.jsonl", records)), "--fast")
    assert done.returncode == 1, done.stdout + done.stderr
    assert f"changed-reply.jsonl:{number}: divergence:" in done.stdout
    assert "reply's text" in done.stdout and "It is in the fridge." in done.stdout


def test_until_stops_at_a_recorded_time_and_speed_keeps_the_pace(recording):
    records = lines(recording)
    turns = [r for r in records if r.get("kind") == "turn"]
    until = turns[3]["t"]                              # Jerry's answer "The cardboard box."
    done = replay(str(recording), "--fast", "--until", f"{until:.6f}")
    assert done.returncode == 0, done.stdout + done.stderr
    assert re.search(r"(\d+) dialogue step\(s\)", done.stdout).group(1) == "6"     # 2 sessions, 4 turns
    assert "up to" in done.stdout
    span = turns[3]["t"] - records[1]["t"]
    started = time.monotonic()
    paced = replay(str(recording), "--speed", "4", "--until", f"{until:.6f}")
    assert paced.returncode == 0, paced.stdout + paced.stderr
    assert time.monotonic() - started >= span / 4 * 0.9, (span, paced.stdout)


def test_bad_recordings_and_options_exit_2_with_the_line(recording, tmp_path):
    text = recording.read_text().splitlines()
    broken = tmp_path / "broken.jsonl"
    broken.write_text("\n".join(text[:5] + ["{not json"] + text[5:]) + "\n")
    done = replay(str(broken), "--fast")
    assert done.returncode == 2 and "broken.jsonl:6: not JSON" in done.stderr, done.stderr
    other = tmp_path / "other.jsonl"
    other.write_text('{"hello": 1}\n')
    done = replay(str(other))
    assert done.returncode == 2 and "other.jsonl:1: not a recording" in done.stderr, done.stderr
    assert replay(str(tmp_path / "missing.jsonl")).returncode == 2
    assert replay(str(recording), "--speed", "0").returncode == 2
    assert replay(str(recording), "--fast", "--speed", "2").returncode == 2
    help_text = replay("--help").stdout
    assert "Exit status: 0" in help_text and "1 a" in help_text and "divergence" in help_text


# ------------------------------------------------------------------ dialogs-kb --record
def test_dialogs_kb_records_every_client_and_its_recording_replays(tmp_path):
    """The KB server's own recording: the dialogue's requests as they came over the socket, tokens left out."""
    token_file = tmp_path / "token"
    token_file.write_text(TOKEN + "\n")
    path = tmp_path / "dialogs-kb.jsonl"
    kb_server = start_dialogs_kb("--record", str(path), "--token-file", str(token_file))
    try:
        env = dict(os.environ, DIALOGS_KB_TOKEN_FILE=str(token_file))
        with ServerProcess(scenario=SCENE, extra=["--kb", kb_server.address], env=env) as server:
            with httpx.Client(base_url=server.url, timeout=120) as client:
                tom = client.post("/v1/sessions", json={"speaker": "tom"}).json()["session_id"]
                assert say(client, tom, "Jido, can you give me the video tape")["kind"] == "ack"
                assert say(client, tom, "Where is Jido-E?")["answer"] == ["cardBoardBox"]
    finally:
        assert kb_server.stop() == 0
    text = path.read_text()
    assert TOKEN not in text
    records = lines(path)
    assert records[0]["program"] == "dialogs-kb" and records[0]["kb"]["commonsense"] is True
    auth = [r for r in records[1:] if r["method"] in ("auth", "hello") and r["args"]]
    assert auth and all(a == "<token>" for r in auth for a in r["args"])
    assert {r["method"] for r in records[1:]} >= {"reset", "add", "find", "about"}
    assert len({r["client"] for r in records[1:]}) >= 1 and all(r["in"] is None for r in records[1:])

    done = replay(str(path), "--fast")
    assert done.returncode == 0, done.stdout + done.stderr
    done = replay_over_a_new_dialogs_kb(path)
    assert done.returncode == 0, done.stdout + done.stderr
    # and a changed result is named there too
    number, line = next((i, r) for i, r in enumerate(records, start=1)
                        if r.get("method") == "find" and r.get("result"))
    line["result"] = []
    done = replay(str(write(tmp_path / "changed.jsonl", records)), "--fast")
    assert done.returncode == 1 and f"changed.jsonl:{number}: divergence: find(" in done.stdout, done.stdout


def test_a_record_file_that_cannot_be_written_stops_both_servers_at_once(tmp_path):
    from dialogs.rest.launcher import free_port

    nowhere = tmp_path / "no" / "such" / "folder" / "session.jsonl"
    for argv in ([str(DIALOGS), "serve", "--port", str(free_port()), "--record", str(nowhere)],
                 [str(DIALOGS_KB), "--port", "0", "--record", str(nowhere)]):
        done = subprocess.run(argv, capture_output=True, text=True, timeout=120, stdin=subprocess.DEVNULL)
        assert done.returncode == 2, done
        assert f"cannot write --record {nowhere}" in done.stderr and "Traceback" not in done.stderr, done.stderr


def test_a_session_in_a_dialogue_mode_replays_in_that_mode(tmp_path):
    """The session line carries its mode (with options); replay enters it, so the turns answer alike."""
    path = tmp_path / "spy.jsonl"
    with ServerProcess(scenario=ROOT / "dialogs" / "data" / "spy_game.yaml", extra=["--record", str(path)]) as server:
        with httpx.Client(base_url=server.url, timeout=120) as client:
            created = client.post("/v1/sessions", json={"mode": {"name": "spy-answer", "secret": "blue_bottle"}})
            assert created.status_code == 201, created.text
            session = created.json()["session_id"]
            answers = [say(client, session, q)["text"] for q in ("Is it blue?", "Is it on the table?")]
    assert answers[0].lower().startswith("yes"), answers
    opened = next(r for r in lines(path) if r.get("kind") == "session")
    assert opened["mode"] == {"name": "spy-answer", "secret": "blue_bottle"}
    done = replay(str(path), "--fast")
    assert done.returncode == 0, done.stdout + done.stderr
    assert "no divergence" in done.stdout
    records = lines(path)
    for r in records:
        if r.get("kind") == "session":
            r["mode"] = {"name": "spy-answer", "secret": "yellow_bottle"}
    changed = replay(str(write(tmp_path / "other-secret.jsonl", records)), "--fast")
    assert changed.returncode == 1 and "yellow_bottle hasColor blue" in changed.stdout, changed.stdout + changed.stderr
