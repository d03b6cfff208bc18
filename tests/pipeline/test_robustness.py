"""Odd inputs: every one gets a reply in words, no exception, and the KB (every model) is left as it was."""

import re

import pytest

SCENE = ["bottle_1 rdf:type Bottle", "table_1 rdf:type Table", "bottle_1 isOn table_1"]

# nothing to understand in these: a failure (or a social reply), and no change in any model
NONSENSE = [
    "", " ", "   \n\n\t  ", "...", "!!!", "???", ",;:", "-", "_", "'", '"', "\\", "{}", "?x", "?x ?y ?z",
    "<http://x>", "what is <http://x>?", "give me ?x", "rdf:type", "owl:Thing", "give me owl:Thing",
    "the bottle is <http://x>", "🙂", "🍌🍌🍌", "give me the 🍌", "\x00", "\x07\x1b[31m", "\ufeff", "\u200b",
    "ça va ?", "Gib mir die Flasche", "Дай мне бутылку", "给我瓶子", "ボトルをください", "أعطني الزجاجة",
    "a" * 100_000, "give me the bottle " * 6000, "x" * 19_999, "%s %d {0}", "$(rm -rf /)", "'; --",
    "NaN", "null", "None", "true", "0", "-1", "1e308", "What is in?", "Is the toolbox on?", "(4)", "give me 3",
]

# a real request wrapped in junk: it may be understood, but only well-formed statements reach the KB
WRAPPED = ['give me the "bottle}', "give me the {bottle}", "give me\x00 the bottle", "\u202egive me the bottle",
           "give me the bottle> . ?x ?y ?z", "the bottle is on the table } ; DROP ALL"]

TERM = re.compile(r'[A-Za-z_][\w\-]*(:[\w\-]+)?|"[^"]*"|-?\d+(\.\d+)?|true|false')


def snapshot(kb):
    """Every statement of every model."""
    return {m: sorted(map(str, kb.find(["?s ?p ?o"], vars=["?s", "?p", "?o"], models=[m])))
            for m in sorted(kb.models())}


@pytest.fixture
def scene(kb):
    kb.add(SCENE, models=["human"])
    return kb


@pytest.mark.parametrize("text", NONSENSE, ids=lambda t: repr(t[:24]))
@pytest.mark.slow
def test_nonsense_is_refused_and_changes_nothing(session_for, scene, text):
    s = session_for()
    before = snapshot(scene)
    reply = s.handle(text)
    assert reply.kind in ("failure", "social") and reply.text
    assert "went wrong" not in reply.text, reply.text
    assert reply.added == {} and reply.removed == {}
    assert snapshot(scene) == before
    assert s.pending is None


@pytest.mark.parametrize("text", WRAPPED, ids=lambda t: repr(t[:24]))
def test_junk_around_a_request_only_adds_well_formed_statements(session_for, scene, text):
    reply = session_for().handle(text)
    assert reply.kind in ("ack", "failure") and "went wrong" not in reply.text
    for stmts in reply.added.values():
        for stmt in stmts:
            terms = stmt.split(" ")
            assert len(terms) == 3 and all(TERM.fullmatch(t) for t in terms), stmt


def test_odd_input_leaves_a_pending_question_answerable(session_for, kb):
    kb.add(["b1 rdf:type Banana", "b1 hasColor yellow", "b2 rdf:type Banana", "b2 hasColor green"],
           models=["human"])
    s = session_for()
    s.handle("the banana is good")
    for junk in ["{}", "🙂"]:
        reply = s.handle(junk)
        assert reply.kind == "clarification" and reply.added == {} and s.pending is not None
    assert "b2 hasFeature good" in [x for xs in s.handle("the green one").added.values() for x in xs]
