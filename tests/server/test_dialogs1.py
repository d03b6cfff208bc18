"""The original Dialogs 1.0 (PyPI ``dialogs==1.0``, via pykb) against dialogs-kb, unchanged.

It runs in its own virtual environment ``.venv-dialogs1`` (its package name clashes with ours),
created once from PyPI by ``dialogs1_env.py``. Scene of the thesis' figure 5.4: in the human's
model ``banana_01`` is a yellow Banana; "The yellow banana is big" must add ``banana_01 hasSize big``.
Then a small corpus of thesis examples (``dialogs1_corpus.json``: a where-question, "what is on
the table?", discrimination "the yellow one or the green one?"), which needs the legacy model
names (``default_model``, ``<agent>_model``) mapped as oro-server does.
"""

import json
import os
import subprocess

import pytest

import kb_client

from kbserver_helpers import HERE, start_dialogs_kb
import dialogs1_env

pytestmark = pytest.mark.timeout(900)  # the first run installs the environment


@pytest.fixture(scope="session")
def dialogs1_python():
    return dialogs1_env.ensure()


@pytest.fixture
def kb_server():
    proc = start_dialogs_kb()  # default: the shipped common-sense ontology, as a robot would run it
    yield proc
    assert proc.stop() == 0


def run_dialogs1(python, port, speaker, sentence):
    done = subprocess.run([python, os.path.join(HERE, "dialogs1_driver.py"), "127.0.0.1", str(port), speaker,
                           sentence], capture_output=True, text=True, timeout=120, cwd=HERE)
    assert done.returncode == 0, done.stderr[-3000:]
    return json.loads(done.stdout.strip().splitlines()[-1])


def test_yellow_banana_is_big(dialogs1_python, kb_server):
    kb = kb_client.connect(kb_server.address)
    human_model = "human_model"  # Dialogs 1.0 names an agent's model "<agent>_model"
    kb.add(["banana_01 rdf:type Banana", "banana_01 hasColor yellow"], models=[human_model])
    try:
        result = run_dialogs1(dialogs1_python, kb_server.port, "human", "The yellow banana is big")
        assert "banana_01 hasSize big" in result["statements"]
        assert kb.exist(["banana_01 hasSize big"], models=[human_model])
        assert kb.exist(["banana_01 hasSize big"])  # Dialogs 1.0 also tells the robot's model
    finally:
        kb.close()


def test_unknown_object_gets_a_question_not_a_statement(dialogs1_python, kb_server):
    """Nothing yellow in the human's model: Dialogs 1.0 asks back, and the KB gains no hasSize."""
    kb = kb_client.connect(kb_server.address)
    try:
        result = run_dialogs1(dialogs1_python, kb_server.port, "human", "The yellow banana is big")
        assert not any("hasSize" in s for s in result["statements"])
        assert kb.find(["?x hasSize big"], models=["human_model"]) == []
    finally:
        kb.close()


def test_thesis_corpus(dialogs1_python, kb_server):
    corpus = os.path.join(HERE, "dialogs1_corpus.json")
    done = subprocess.run([dialogs1_python, os.path.join(HERE, "dialogs1_corpus.py"), "127.0.0.1",
                           str(kb_server.port), corpus], capture_output=True, text=True, timeout=300, cwd=HERE)
    assert done.returncode == 0, done.stderr[-3000:]
    results = {c["id"]: c["turns"] for c in json.loads(done.stdout.strip().splitlines()[-1])}
    with open(corpus) as f:
        cases = json.load(f)
    for case in cases:
        for turn, got in zip(case["turns"], results[case["id"]]):
            for field, wanted in turn["expect"].items():
                text = " ".join(got[field]) if isinstance(got[field], list) else got[field]
                for piece in wanted:
                    assert piece.lower() in text.lower(), (case["id"], turn["say"], field, got)
