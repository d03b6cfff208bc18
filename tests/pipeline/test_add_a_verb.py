"""action_library/README.md's "Adding a verb, end to end", followed in a temporary copy of the library.

The YAML and the ontology statements are taken from the README itself, so the documentation is tested.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from action_library import DEFAULT_FILE, load

README = Path(DEFAULT_FILE).with_name("README.md")


def readme_blocks(language: str) -> list[str]:
    """The README's fenced code blocks of one language, in order."""
    return re.findall(rf"```{language}\n(.*?)```", README.read_text(encoding="utf-8"), re.S)


@pytest.fixture
def library_copy(tmp_path, monkeypatch):
    """actions.yaml + the README's new verb, in a temporary file that every front end loads."""
    verb = readme_blocks("yaml")[0]
    path = tmp_path / "actions.yaml"
    path.write_text(DEFAULT_FILE.read_text(encoding="utf-8") + verb, encoding="utf-8")
    monkeypatch.setenv("DIALOGS_ACTIONS", str(path))
    return path


def test_the_readme_verb_loads_and_is_found_by_its_synonym(library_copy):
    lib = load(library_copy)
    assert lib.lookup("juggle").concept == "Juggle" and lib.lookup("keep up").concept == "Juggle"
    assert lib.lookup("juggle").role_for("direct_object").predicate == "actsOnObject"


def test_the_readme_verb_end_to_end(library_copy, tmp_path):
    from dialogs.scenario import build_kb, load_scenario
    from dialogs.session import Session

    statements = re.search(r"As scenario statements: `([^`]+)` and `([^`]+)`", README.read_text()).groups()
    scene = tmp_path / "scene.yaml"
    scene.write_text("speaker: tom\nkb:\n  all:\n" + "".join(f"    - '{s}'\n" for s in statements)
                     + "    - ball_1 rdf:type Ball\n    - ball_1 isVisible true\n    - tom rdf:type Human\n")
    kb = build_kb(load_scenario(scene))
    try:
        reply = Session(kb, speaker="tom").handle("juggle the ball")
        assert reply.kind == "ack", reply.text
        (act,) = [r["act"] for r in kb.find(["?act rdf:type Juggle", "?act actsOnObject ball_1",
                                             "?act performedBy myself", "tom desires ?act"], models=["tom"])]
        # the ontology step: the robot's executive sees it as a purposeful action
        assert kb.exist([f"{act} rdf:type PurposefulAction"], models=["myself"])
    finally:
        kb.close()


def test_the_readme_corpus_case_passes(library_copy, tmp_path):
    from dialogs.evaluation.corpus import load_suite
    from dialogs.evaluation.runner import Harness

    statements = re.search(r"As scenario statements: `([^`]+)` and `([^`]+)`", README.read_text()).groups()
    corpus = tmp_path / "juggle.yaml"
    corpus.write_text("suite: juggle\nkb:\n  all:\n" + "".join(f"    - '{s}'\n" for s in statements)
                      + "cases:\n" + readme_blocks("yaml")[1])
    suite = load_suite(corpus)
    harness = Harness("embedded")
    try:
        result = harness.run_case(suite, suite.cases[0])
    finally:
        harness.close()
    assert result.id == "juggle-the-ball" and result.passed, result.failures
