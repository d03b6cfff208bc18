"""w-questions whose asked slot is the object of a stranded preposition, and question shapes that ask nothing."""

import pytest

SCENE = ["toolbox_1 rdf:type Toolbox", "table_1 rdf:type Table", "toolbox_1 isOn table_1",
         "tape_1 rdf:type VideoTape", 'tape_1 rdfs:label "Jido-E"', "tape_1 isIn box_1",
         "box_1 rdf:type CardBoardBox", 'box_1 rdfs:label "cardboard box"', "tape_1 isNextTo toolbox_1",
         "bottle_1 rdf:type Bottle", "bottle_1 isNextTo toolbox_1"]


@pytest.fixture
def scene(kb):
    kb.add(SCENE, models=["human"])
    return kb


@pytest.mark.parametrize("text,answer,reply", [
    ("What is the toolbox on?", ["table_1"], "The toolbox is on the table."),
    ("what's the toolbox on", ["table_1"], "The toolbox is on the table."),
    ("What is the video tape in?", ["box_1"], "The video tape is in the cardboard box."),
    ("What is Jido-E in?", ["box_1"], "Jido-E is in the cardboard box."),
    ("Which box is the tape in?", ["box_1"], "The tape is in the cardboard box."),
    ("What is the bottle next to?", ["toolbox_1"], "The bottle is next to the toolbox."),
    ("What is the tape in and on?", ["box_1"], "The tape is in the cardboard box."),
])
def test_stranded_preposition_is_the_asked_slot(session_for, scene, text, answer, reply):
    r = session_for().handle(text)
    assert r.kind == "answer" and sorted(r.answer) == answer and r.text == reply


def test_stranded_preposition_unknown_place(session_for, scene):
    r = session_for().handle("What is the toolbox under?")
    assert r.kind == "answer" and r.answer == [] and r.text == "I don't know what the toolbox is under."


def test_stranded_preposition_with_described_answer_filters_it(session_for, scene):
    r = session_for().handle("Which tape is the bottle next to?")
    assert r.answer == [] and "which tape the bottle is next to" in r.text


def test_stranded_preposition_answers_from_the_robots_model(session_for, kb):
    kb.add(["toolbox_1 rdf:type Toolbox", "table_1 rdf:type Table", "toolbox_1 isOn table_1"])
    kb.add(["toolbox_1 rdf:type Toolbox"], models=["jerry"])
    r = session_for("jerry").handle("What is the toolbox on?")
    assert r.answer == ["table_1"]


def test_stranded_preposition_after_anaphora(session_for, scene):
    s = session_for()
    s.handle("where is the toolbox?")
    assert s.handle("what is it on?").answer == ["table_1"]


def test_the_object_form_still_works(session_for, scene):
    r = session_for().handle("What is next to the toolbox?")
    assert sorted(r.answer) == ["bottle_1", "tape_1"]


@pytest.mark.parametrize("text", ["What is in?", "what is on", "What are next to?", "Is the toolbox on?",
                                  "what is the toolbox on on?", "What is what on?", "what is in in in?",
                                  "How many are on?", "Which is on?", "What is the toolbox?"])
def test_no_question_shape_reaches_the_kb_empty(session_for, scene, text):
    """Whatever is (not) asked, a reply in words and no KB error."""
    r = session_for().handle(text)
    assert "went wrong" not in r.text, r.text
    assert r.kind in ("answer", "failure")
    assert not [x for xs in r.added.values() for x in xs if "ActiveConcept" not in x]


def test_where_are_several_things_says_each(session_for, scene):
    r = session_for().handle("where are the things next to the toolbox?")
    assert r.text == "The bottle is next to the toolbox and Jido-E is in the cardboard box and next to the toolbox."
    assert sorted(r.answer) == ["box_1", "toolbox_1"]


def test_where_with_coordinated_subjects(session_for, scene):
    r = session_for().handle("where are the bottle and the toolbox?")
    assert set(r.answer) >= {"toolbox_1", "table_1"} and r.text.startswith("The bottle is next to the toolbox and")


def test_what_is_an_unlabelled_id(session_for, kb):
    kb.add(["OBJ002 rdf:type Computer"], models=["human"])
    assert session_for().handle("What kind of object is OBJ002?").text == "OBJ002 is a computer."
