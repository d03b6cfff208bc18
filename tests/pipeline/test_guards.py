"""What a speaker may write into the robot's models (issue 12): bounded creations, identities and agent types
refused unless the speaker is trusted, junk words never classes, every commit kept consistent; and a bounded
fuzz of ``Session.handle`` with random text."""

import string

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

SCENE = ["table_1 rdf:type Table", "tape_1 rdf:type VideoTape", "tape_1 isOn table_1", "tom rdf:type Human",
         'tom rdfs:label "Tom"', "jerry rdf:type Human", 'jerry rdfs:label "Jerry"', "human rdf:type Human"]


@pytest.fixture
def scene(kb):
    kb.add(SCENE, models=["human"])
    kb.add(SCENE)
    return kb


def added(reply):
    return [s for stmts in reply.added.values() for s in stmts if not s.endswith("ActiveConcept")]


def test_a_huge_count_is_refused_quickly_and_adds_nothing(session_for, scene):
    reply = session_for().handle("there are 100000 cups on the table")
    assert reply.kind == "failure" and "100000" in reply.text and not added(reply)
    assert len(scene.find(["?c rdf:type Cup"], vars=["c"])) == 0


def test_a_count_within_the_cap_is_created(session_for, scene):
    reply = session_for().handle("there are three cups on the table")
    assert reply.kind == "ack" and len(scene.find(["?c rdf:type Cup"], vars=["c"], models=["human"])) == 3


@pytest.mark.parametrize("text", ["I am Tom", "Tom is Jerry", "you are a table", "I am the tape"])
def test_identity_and_agent_types_are_refused(session_for, scene, text):
    reply = session_for().handle(text)
    assert reply.kind == "failure" and not added(reply), reply.text
    assert not scene.exist(["human owl:sameAs tom"]) and not scene.exist(["tom owl:sameAs jerry"])
    assert not scene.exist(["myself rdf:type Table"])


def test_a_trusted_speaker_may_say_who_is_who(scene, language):
    from dialogs.session import Session
    reply = Session(scene, "human", language=language, trusted=True).handle("I am Tom")
    assert reply.kind == "ack" and "human owl:sameAs tom" in added(reply)


def test_agents_may_be_typed_by_kinds_of_agents(session_for, scene):
    assert session_for().handle("you are a robot").kind == "ack"


def test_junk_words_and_prefixes_never_become_classes(session_for, scene):
    session_for().handle("rdfs are tools")
    session_for().handle("learn that a x_1_2 is a tool")
    assert not scene.exist(["Rdf rdf:type owl:Class"]) and not scene.exist(["Rdfs rdf:type owl:Class"])
    assert not scene.exist(["X12 rdf:type owl:Class"], models=["human"])


def test_an_order_that_would_break_the_robots_model_is_refused(session_for, scene):
    session_for().handle("table the tape")
    assert scene.check_consistency()["consistent"]


WORDS = ["the", "a", "tape", "table", "give", "me", "is", "not", "red", "it", "on", "what", "where", "Tom",
         "put", "there", "are", "cups", "no", "other", "one", "learn", "that", "you", "I", "?", ",", "."]


@settings(max_examples=120, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(st.lists(st.one_of(st.sampled_from(WORDS), st.text(string.printable + "éü😀\u200b", max_size=8)),
                max_size=12).map(" ".join))
def test_random_text_never_raises_nor_breaks_the_robots_model(session_for, scene, text):
    from dialogs.statements import Statement
    reply = session_for().handle(text)
    assert reply.kind in ("ack", "answer", "clarification", "failure", "social")
    for stmts in reply.added.values():
        for s in stmts:
            Statement.parse(s)                 # every statement added is a well-formed statement
    assert scene.check_consistency()["consistent"], (text, reply.added)
