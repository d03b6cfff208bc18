"""Session contract and integration: real parser, real embedded KB, thesis examples, failures, bad input."""

import dataclasses
import json

import pytest

from dialogs.session import Candidate, Clarification, Reply, Session


def statements(reply):
    return [s for ss in reply.added.values() for s in ss]


# ------------------------------------------------------------------ contract
def test_reply_is_frozen_and_serialisable(session_for, kb):
    kb.add(["banana_01 rdf:type Banana"], models=["human"])
    reply = session_for().handle("Give me the banana.")
    assert isinstance(reply, Reply) and reply.kind == "ack"
    with pytest.raises(dataclasses.FrozenInstanceError):
        reply.text = "x"
    data = json.loads(json.dumps(reply.to_json()))
    assert set(data) == {"text", "kind", "added", "removed", "answer", "clarification", "closing"}
    assert "human desires" in " ".join(data["added"]["human"])


def test_history_and_pending(session_for, kb):
    kb.add(["b1 rdf:type Banana", "b1 hasColor yellow", "b2 rdf:type Banana", "b2 hasColor green"],
           models=["human"])
    s = session_for()
    r = s.handle("The banana is good.")
    assert r.kind == "clarification" and s.pending is not None
    assert isinstance(r.clarification, Clarification)
    assert r.clarification.question == "The yellow one or the green one?"
    assert r.clarification.candidates == (Candidate("b1", "the yellow one"), Candidate("b2", "the green one"))
    # every candidate text is a valid answer
    r = s.handle(r.clarification.candidates[1].text)
    assert s.pending is None and "b2 hasFeature good" in statements(r)
    assert s.history == [("The banana is good.", "The yellow one or the green one?"),
                         ("the green one", r.text)]


@pytest.mark.parametrize("text", ["", "   ", "?!?", "}{ \" ' <x> . ; DROP", "a" * 30000, "ça va? 你好 🙂",
                                  "give me the \"bottle\" {now}", "\x00\x07\n\t"])
def test_handle_never_raises_and_changes_nothing(session_for, kb, text):
    session = session_for()  # creates the speaker's model
    before = kb.about("human", models=["human"])
    reply = session.handle(text)
    assert isinstance(reply, Reply) and reply.text
    assert reply.kind in ("failure", "social", "answer", "ack")
    assert kb.about("human", models=["human"]) == before


def test_non_text_input(session_for):
    assert session_for().handle(None).kind == "failure"


def test_kb_errors_become_failures(kb):
    class BrokenKB:
        def __getattr__(self, name):
            raise RuntimeError("KB down")
    reply = Session(BrokenKB(), "human").handle("give me the bottle")
    assert reply.kind == "failure" and "Sorry" in reply.text


def test_speaker_model_created_on_first_use(session_for, kb):
    session_for("newcomer")
    assert "newcomer" in kb.models()


# ------------------------------------------------------------------ thesis examples
def test_figure_5_4(session_for, kb):
    kb.add(["banana_01 rdf:type Banana", "banana_01 hasColor yellow"], models=["human"])
    reply = session_for().handle("The yellow banana is big!")
    assert reply.added["human"] == ["banana_01 hasSize big"]
    assert kb.exist(["banana_01 hasSize big"], models=["human"])


def test_figure_5_5(session_for, kb):
    kb.add(["banana_01 rdf:type Banana", "banana_01 hasColor yellow"], models=["human"])
    reply = session_for().handle("Give me the banana.")
    assert reply.text == "Alright, I'll give you the banana."
    rows = kb.find(["human desires ?s", "?s rdf:type Give", "?s performedBy myself", "?s actsOnObject banana_01",
                    "?s receivedBy human"], models=["human"])
    assert len(rows) == 1


def test_figure_5_6_merges_the_answer(session_for, kb):
    kb.add(["banana_01 rdf:type Banana", "banana_01 hasColor yellow", "banana_02 rdf:type Banana",
            "banana_02 hasColor green"], models=["human"])
    s = session_for()
    assert s.handle("The banana is good.").text == "The yellow one or the green one?"
    reply = s.handle("The green one.")
    assert "banana_02 hasFeature good" in statements(reply)
    assert not kb.exist(["banana_01 hasFeature good"], models=["human"])


MOVING_TO_LONDON = {
    None: ["videoTape1 rdf:type VideoTape", "videoTape1 isOn table", "videoTape1 isVisible true",
           "videoTape2 rdf:type VideoTape", "videoTape2 isIn cardBoardBox", "videoTape2 isVisible true"],
    "tom": ["videoTape1 rdf:type VideoTape", "videoTape1 isOn table", "videoTape1 isVisible true",
            "videoTape2 rdf:type VideoTape", "videoTape2 isIn cardBoardBox", "videoTape2 isVisible false"],
}


def load_london(kb):
    for model, stmts in MOVING_TO_LONDON.items():
        kb.add(stmts, models=[model] if model else None)
    kb.add(["cardBoardBox rdf:type CardBoardBox", "toolbox rdf:type Toolbox", "videoTape1 isNextTo toolbox",
            'videoTape2 rdfs:label "Jido-E"'], models=["jerry"])
    kb.add(MOVING_TO_LONDON["tom"][:2] + MOVING_TO_LONDON["tom"][3:5], models=["jerry"])


def test_moving_to_london_implicit_disambiguation(session_for, kb):
    load_london(kb)
    reply = session_for("tom").handle("Jido, can you give me the video tape")
    assert any("actsOnObject videoTape1" in s for s in statements(reply))
    assert not any("videoTape2" in s for s in statements(reply))


def test_moving_to_london_explicit_disambiguation_with_pointing(session_for, kb):
    """Jerry answers "This box" while pointing: the pointing happens between question and answer."""
    load_london(kb)
    jerry = session_for("jerry")
    reply = jerry.handle("What's in the box?")
    assert reply.clarification.question == "Which box, the cardboard box or the toolbox?"
    kb.add(["jerry pointsAt cardBoardBox", "jerry looksAt cardBoardBox"], models=["jerry"])
    reply = jerry.handle("This box")
    assert reply.kind == "answer" and reply.answer == ["videoTape2"]
    assert reply.text == "Jido-E is in the cardboard box."
    reply = jerry.handle("And where is the other tape?")
    assert reply.text == "The other tape is on the table and next to the toolbox."
    assert set(reply.answer) == {"table", "toolbox"}


def test_aperitif_give_me_the_juice(session_for, kb):
    kb.add(["oj rdf:type OrangeJuice", 'oj rdfs:label "orange juice"', "aj rdf:type AppleJuice",
            'aj rdfs:label "apple juice"'], models=["human"])
    s = session_for()
    reply = s.handle("Give me the juice")
    assert reply.kind == "clarification" and "orange juice" in reply.text and "apple juice" in reply.text
    reply = s.handle("the apple juice")
    assert any("actsOnObject aj" in x for x in statements(reply))


def test_roboscopie_look_at_this_phone(session_for, kb):
    kb.add(["RED_PHONE rdf:type Phone", "phone_2 rdf:type Phone", "human focusesOn RED_PHONE"], models=["human"])
    reply = session_for().handle("look at this phone")
    assert kb.find(["human desires ?a", "?a rdf:type Look", "?a receivedBy RED_PHONE"], models=["human"])
    assert reply.kind == "ack"


# ------------------------------------------------------------------ behaviour details
def test_active_concepts_are_short_term(session_for, kb):
    kb.add(["banana_01 rdf:type Banana"], models=["human"])
    session_for().handle("where is the banana?")
    assert kb.exist(["banana_01 rdf:type ActiveConcept"])


def test_failure_adds_nothing(session_for, kb):
    for text in ["give me the zorglub", "give me the table", "it is big"]:
        kb.add(["table_1 rdf:type Table"], models=["human"])
        reply = session_for().handle(text)
        assert reply.kind == "failure" and reply.added == {}, (text, reply)


def test_inconsistent_fact_reply_says_what_clashes(session_for, kb):
    kb.add(["cup_1 rdf:type Cup", "cup_1 hasColor red"], models=["human"])
    reply = session_for().handle("the cup is blue")
    assert reply.kind == "failure" and "the cup is already red" in reply.text
    assert not kb.exist(["cup_1 hasColor blue"], models=["human"])


def test_robot_disagrees_but_speaker_model_keeps_the_belief(session_for, kb):
    kb.add(["cup_1 rdf:type Cup"], models=["human"])
    kb.add(["cup_1 rdf:type Cup", "cup_1 hasColor red"])
    reply = session_for().handle("the cup is blue")
    assert reply.kind == "ack" and "already red" in reply.text
    assert kb.exist(["cup_1 hasColor blue"], models=["human"]) and not kb.exist(["cup_1 hasColor blue"])


def test_clarification_gives_up(session_for, kb):
    kb.add(["b1 rdf:type Banana", "b1 hasColor yellow", "b2 rdf:type Banana", "b2 hasColor green"],
           models=["human"])
    s = session_for()
    s.handle("give me the banana")
    for answer in ["the purple one", "the pink one"]:
        assert s.handle(answer).kind == "clarification"
    reply = s.handle("the black one")
    assert reply.kind == "failure" and s.pending is None and reply.added == {}


def test_yes_no_clarification(session_for, kb):
    kb.add(["b1 rdf:type Bottle", "b1 isOn t1", "t1 rdf:type Table", "b2 rdf:type Bottle"], models=["human"])
    s = session_for()
    reply = s.handle("give me the bottle")
    assert reply.clarification.question == "Do you mean the one on the table?"
    assert {c.text for c in reply.clarification.candidates} == {"yes", "no"}
    reply = s.handle("nope")
    assert any("actsOnObject b2" in x for x in statements(reply))


@pytest.mark.parametrize("text,reply", [("thanks jido", "You're welcome."), ("thank you jido", "You're welcome."),
                                        ("hello", "Hello!"), ("bye jido", "Goodbye!"), ("hey robot", "Hello!")])
def test_social_turns_with_a_vocative(session_for, text, reply):
    r = session_for().handle(text)
    assert r.kind == "social" and r.text.startswith(reply) and r.added == {}


def test_can_i_have(session_for, kb):
    kb.add(["wine_1 rdf:type Wine"], models=["human"])
    session_for().handle("Can I have the wine?")
    assert kb.find(["human desires ?a", "?a rdf:type Give", "?a actsOnObject wine_1", "?a receivedBy human"],
                   models=["human"])


def test_polar_answers_say_why(session_for, kb):
    kb.add(["cup_1 rdf:type Cup", "cup_1 hasColor red", "t1 rdf:type Table", "cup_1 isOn t1"], models=["human"])
    s = session_for()
    assert s.handle("is the cup on the table?").text == "Yes, the cup is on the table."
    assert s.handle("is the cup blue?").text == "No, the cup is red."
    assert s.handle("is the cup next to the table?").text == "I don't know."


def test_what_do_you_see_uses_visibility(session_for, kb):
    kb.add(["cup_1 rdf:type Cup", "cup_1 isVisible true"])
    kb.add(["cup_1 rdf:type Cup"], models=["human"])
    reply = session_for().handle("what do you see?")
    assert reply.answer == ["cup_1"] and reply.text == "I see the cup."


def test_statements_go_to_both_models_when_consistent(session_for, kb):
    kb.add(["cup_1 rdf:type Cup", "t1 rdf:type Table"], models=["human"])
    reply = session_for().handle("the cup is on the table")
    assert reply.added["human"] == ["cup_1 isOn t1"] and reply.added["myself"][0] == "cup_1 isOn t1"
    assert kb.exist(["cup_1 isOn t1"]) and kb.exist(["cup_1 isOn t1"], models=["human"])


def test_speaker_ids_from_chat_transports(session_for, kb):
    s = session_for("tom@jabber.example/phone")
    kb.add(["banana_01 rdf:type Banana"], models=["tom_jabber.example_phone"])
    reply = s.handle("give me the banana")
    assert reply.kind == "ack" and "tom_jabber.example_phone" in reply.added


@pytest.mark.parametrize("answer,chosen", [("not the toolbox", "box_1"), ("no, not the cardboard box", "box_2"),
                                           ("not the cardboard one", "box_2")])
def test_negated_clarification_answer_keeps_the_others(session_for, kb, answer, chosen):
    kb.add(["box_1 rdf:type CardBoardBox", 'box_1 rdfs:label "cardboard box"', "box_2 rdf:type Toolbox",
            'box_2 rdfs:label "toolbox"'], models=["human"])
    s = session_for()
    assert s.handle("give me the box").kind == "clarification"
    reply = s.handle(answer)
    assert s.pending is None and any(f"actsOnObject {chosen}" in x for x in statements(reply))


def test_negated_location_answer(session_for, kb):
    kb.add(["b1 rdf:type Banana", "b1 hasColor yellow", "b1 isOn t1", "t1 rdf:type Table",
            "b2 rdf:type Banana", "b2 hasColor green"], models=["human"])
    s = session_for()
    s.handle("the banana is good")
    assert "b2 hasFeature good" in statements(s.handle("not on the table"))


def test_negated_answer_excluding_everything_asks_again(session_for, kb):
    kb.add(["b1 rdf:type Banana", "b1 hasColor yellow", "b2 rdf:type Banana", "b2 hasColor green"],
           models=["human"])
    s = session_for()
    s.handle("the banana is good")
    reply = s.handle("not the banana")
    assert reply.kind == "clarification" and s.pending is not None and reply.added == {}


# ------------------------------------------------------------------ names typed in lower case
@pytest.mark.parametrize("text", ["where is lord of the robots?", "Where is lord of the robots?"])
def test_lower_case_title_is_found_by_its_label(session_for, kb, text):
    kb.add(["tape_1 rdf:type VideoTape", 'tape_1 rdfs:label "Lord of the Robots"', "table_1 rdf:type Table",
            "tape_1 isOn table_1", "robot_1 rdf:type Robot"], models=["human"])
    r = session_for().handle(text)
    assert r.kind == "answer" and "table_1" in (r.answer or []), r.text


def test_lower_case_title_in_an_order(session_for, kb):
    kb.add(["tape_1 rdf:type VideoTape", 'tape_1 rdfs:label "Lord of the Robots"', "tape_2 rdf:type VideoTape",
            "robot_1 rdf:type Robot"], models=["human"])
    r = session_for().handle("give me lord of the robots")
    assert r.kind == "ack", r.text
    added = statements(r)
    assert any(s.endswith("actsOnObject tape_1") for s in added) and not any("tape_2" in s for s in added)


def test_a_group_that_is_no_name_still_resolves_as_before(session_for, kb):
    kb.add(["cup_1 rdf:type Cup", "cup_1 hasColor red", "table_1 rdf:type Table", "cup_1 isOn table_1"],
           models=["human"])
    r = session_for().handle("where is the red cup?")
    assert r.kind == "answer" and "table_1" in (r.answer or []), r.text


# ------------------------------------------------------------------ a group that constrains nothing
def test_an_article_alone_gets_asked_what_it_means(session_for, kb):
    kb.add(["cup_1 rdf:type Cup", "cup_2 rdf:type Cup", "tape_1 rdf:type VideoTape"], models=["human"])
    s = session_for()
    r = s.handle("give me the")
    assert r.kind == "failure" and r.text == "Give you what?", r.text
    assert r.clarification is None and s.pending is None and not statements(r)


def test_a_truncated_input_says_so(session_for, kb):
    kb.add(["cup_1 rdf:type Cup"], models=["human"])
    reply = session_for().handle("give me the cup " + "and the cup " * 40)
    assert "only read its beginning" in reply.text
