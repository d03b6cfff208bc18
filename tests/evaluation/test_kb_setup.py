"""Each case from a fresh KB: ontology (commonsense / none / file), suite kb, case kb, `all`, on the embedded
KB and on a real KB server over a socket (``--kb host:port``, reset before each case)."""

from __future__ import annotations

import contextlib
import io
import socket
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from dialogs.cli import main

ONTOLOGY = """
@prefix : <http://kb.openrobots.org#> .
@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
@prefix owl: <http://www.w3.org/2002/07/owl#> .
:Gizmo a owl:Class ; rdfs:subClassOf :Widget .
"""

SUITES = {
    "fresh.yaml": """
        suite: fresh
        kb:
          all: [shared_1 rdf:type Cup]
        cases:
          - id: adds-a-fact
            kb:
              tom: [only_tom_1 rdf:type Cup]
            turns:
              - before: {add: {human: [leak_1 rdf:type Cup]}}
                say: Hello!
                expect:
                  holds:
                    human: [leak_1 rdf:type Cup, shared_1 rdf:type Cup]
                    tom: [only_tom_1 rdf:type Cup, shared_1 rdf:type Cup]
                    myself: [shared_1 rdf:type Cup]
          - id: does-not-see-the-previous-case
            turns:
              - say: Hello!
                expect: {holds: {human: [leak_1 rdf:type Cup]}}
          - id: nor-its-models
            turns:
              - say: Hello!
                expect: {holds: {tom: [only_tom_1 rdf:type Cup]}}
          - id: before-remove-and-all
            turns:
              - before: {remove: {all: [shared_1 rdf:type Cup]}}
                say: Hello!
                expect: {holds: {human: [shared_1 rdf:type Cup]}}
    """,
    "none.yaml": """
        suite: none
        ontology: none
        cases:
          - id: no-commonsense
            turns:
              - say: Hello!
                expect: {holds: {myself: [Banana rdfs:subClassOf Fruit]}}
    """,
    "file.yaml": """
        suite: file
        ontology: gizmo.ttl
        cases:
          - id: own-ontology
            turns:
              - say: Hello!
                expect: {holds: {myself: [Gizmo rdfs:subClassOf Widget], human: [Gizmo rdfs:subClassOf Widget]}}
          - id: own-ontology-only
            turns:
              - say: Hello!
                expect: {holds: {myself: [Banana rdfs:subClassOf Fruit]}}
    """,
}

EXPECTED = {
    "fresh  adds-a-fact  pass", "fresh  does-not-see-the-previous-case  FAIL", "fresh  nor-its-models  FAIL",
    "fresh  before-remove-and-all  FAIL", "none  no-commonsense  FAIL", "file  own-ontology  pass",
    "file  own-ontology-only  FAIL",
}


@pytest.fixture(scope="module")
def corpus(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("kbsetup")
    for name, text in SUITES.items():
        (folder / name).write_text(textwrap.dedent(text))
    (folder / "gizmo.ttl").write_text(ONTOLOGY)
    return folder


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def kb_server():
    """A real KB server (dialogs-kb) on a free local port."""
    port = _free_port()
    exe = Path(sys.executable).with_name("dialogs-kb")
    cmd = [str(exe)] if exe.exists() else [sys.executable, "-m", "kb_client.server"]
    proc = subprocess.Popen(cmd + ["--port", str(port)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            with contextlib.suppress(OSError), socket.create_connection(("127.0.0.1", port), timeout=1):
                break
            time.sleep(0.2)
        else:
            pytest.fail("dialogs-kb did not start")
        yield f"127.0.0.1:{port}"
    finally:
        proc.terminate()
        proc.wait(timeout=10)


def _run(corpus: Path, *extra: str) -> tuple[int, set[str]]:
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        status = main(["eval", str(corpus), *extra])
    lines = [l for l in out.getvalue().splitlines() if "  pass  " in l or "  FAIL  " in l]   # the case lines
    return status, {l.rsplit("  ", 1)[0] if "  pass  " in l else l.split("  FAIL  ")[0] + "  FAIL" for l in lines}


def test_embedded_kb_is_fresh_for_each_case(corpus):
    status, results = _run(corpus)
    assert status == 1
    assert results == EXPECTED


def test_remote_kb_is_reset_for_each_case(corpus, kb_server):
    status, results = _run(corpus, "--kb", kb_server)
    assert status == 1
    assert results == EXPECTED


def test_built_in_living_room_follows_table_6_3():
    from dialogs.scenario import BUILTIN_SCENARIO, build_kb, load_scenario

    scenario = load_scenario(None)
    assert scenario.path == BUILTIN_SCENARIO and scenario.speaker == "tom"
    kb = build_kb(scenario)
    try:
        assert kb.exist(["videoTape2 isIn cardBoardBox", "videoTape2 isVisible true",
                         "videoTape1 isOn table", "videoTape1 isVisible true"])
        assert kb.exist(["videoTape2 isIn cardBoardBox", "videoTape2 isVisible false",
                         "videoTape1 isVisible true"], models=["tom"])
        assert kb.exist(["cardBoardBox rdf:type Box", "toolbox rdf:type Box", "videoTape1 isNextTo toolbox"],
                        models=["jerry"])
        assert not kb.exist(["videoTape2 isIn cardBoardBox"], models=["jerry"])
        assert kb.find(["?t rdfs:label \"Jido-E\""], models=["tom"]) == [{"t": "videoTape2"}]
    finally:
        kb.close()


def test_scenario_errors_name_file_and_key(tmp_path):
    from dialogs.scenario import ScenarioError, load_scenario

    cases = {"robot: [a]\n": ":1: robot: ", "kb: {tom: [a b]}\n": ":1: kb.tom[0]: ",
             "ontology: missing.owl\n": ":1: ontology: no such ontology file",
             "speeker: tom\n": ":1: speeker: unknown key (did you mean 'speaker'?)", "kb: [a b c]\n": ":1: kb: ",
             "robot: myself\nkb:\n  tom:\n    - a b c\n    - a b\n": ":5: kb.tom[1]: invalid statement"}
    for text, key in cases.items():
        path = tmp_path / "scene.yaml"
        path.write_text(text)
        with pytest.raises(ScenarioError) as err:
            load_scenario(path)
        assert str(path) + key in str(err.value)
