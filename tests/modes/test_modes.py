"""The dialogue modes in a real session: real embedded KB, real parser, the shipped language data."""

from __future__ import annotations

import pytest

from dialogs.modes import ModeError, ModeSpec, enter, make_mode, mode_spec
from tests.modes.conftest import BREAKFAST, SPY


def statements(reply) -> list[str]:
    return [s for stmts in reply.added.values() for s in stmts]


# ------------------------------------------------------------------ the mode spec
def test_mode_specs_are_checked():
    assert mode_spec(None) == ModeSpec() and make_mode("chat") is None
    assert mode_spec({"name": "spy-answer", "secret": "cup", "seed": 3}) == ModeSpec("spy-answer", "cup", 3)
    assert mode_spec({"name": "odd-one-out", "expected": ["Tableware", "Food"]}).expected == ("Tableware", "Food")
    with pytest.raises(ModeError, match="no mode 'spy'"):
        mode_spec("spy")
    with pytest.raises(ModeError, match="takes no option 'secret'"):
        mode_spec({"name": "spy-guess", "secret": "cup"})
    with pytest.raises(ModeError, match="unknown mode option 'colour'"):
        mode_spec({"name": "spy-guess", "colour": "red"})
    with pytest.raises(ModeError, match="a name or a mapping"):
        mode_spec(42)


# ------------------------------------------------------------------ Point & Learn
def pointing_at(scene_session, obj: str, mode: str = "point-and-learn"):
    """A session of the breakfast scene in ``mode`` (None: the plain dialogue), the speaker pointing at ``obj``."""
    session = scene_session(BREAKFAST)
    if mode:
        enter(session, mode)
    session.kb.add([f"human pointsAt {obj}"], models=["human"])              # perception: the gesture
    return session


def test_point_and_learn_asks_what_an_unknown_class_is_and_learns_class_and_instance(scene_session):
    session = scene_session(BREAKFAST)
    opening = enter(session, "point-and-learn")
    assert session.mode_name == "point-and-learn" and opening.text == "Show me something and tell me what it is."
    session.kb.add(["human pointsAt OBJ001"], models=["human"])              # perception: the gesture

    reply = session.handle("this is a samovar")
    assert str(reply.kind) == "clarification" and reply.text == "What is a samovar?"
    assert session.pending is not None and session.pending.question == "What is a samovar?"
    assert "OBJ001 rdf:type Samovar" in reply.added["myself"] and "OBJ001 rdf:type Samovar" in reply.added["human"]

    reply = session.handle("a kind of container")
    assert str(reply.kind) == "ack" and session.pending is None
    assert reply.text == "Alright, now I know: a samovar is a kind of container."
    assert session.kb.exist(["OBJ001 rdf:type Container"], models=["myself"])
    assert session.kb.exist(["OBJ001 rdf:type Container"], models=["human"])

    reply = session.handle("give me the samovar")
    assert any(s.endswith("actsOnObject OBJ001") for s in statements(reply)), reply


def test_without_the_mode_the_unknown_class_is_only_refused(scene_session):
    """What the mode adds: the plain dialogue says it does not know and learns nothing."""
    session = pointing_at(scene_session, "OBJ001", mode=None)
    reply = session.handle("this is a samovar")
    assert str(reply.kind) == "failure" and reply.text == "I don't know what a samovar is." and not reply.added
    assert session.pending is None


def test_point_and_learn_asks_again_an_answer_it_cannot_read(scene_session):
    session = pointing_at(scene_session, "OBJ001")
    session.handle("this is a samovar")
    reply = session.handle("hmm")
    assert reply.text == "Sorry, I didn't understand. What is a samovar?" and str(reply.kind) == "clarification"
    assert session.pending.question == "What is a samovar?"
    reply = session.handle("a tool")
    assert "Samovar rdfs:subClassOf Tool" in reply.added["myself"]


def test_point_and_learn_asks_what_an_unknown_object_is(scene_session):
    session = pointing_at(scene_session, "OBJ002")
    reply = session.handle("what is this?")
    assert reply.text == "I don't know. What is it?" and str(reply.kind) == "clarification"
    reply = session.handle("my laptop")
    assert reply.text == "Alright, it is a laptop." and "OBJ002 rdf:type Laptop" in reply.added["myself"]


def test_a_new_class_is_named_after_the_noun_not_its_adjectives(scene_session):
    session = pointing_at(scene_session, "OBJ002")
    session.handle("what is this?")
    reply = session.handle("a black samovar")
    assert reply.text == "What is a samovar?" and "OBJ002 rdf:type Samovar" in reply.added["myself"]


# ------------------------------------------------------------------ Odd One Out
def test_odd_one_out_learns_each_unknown_object_then_tells_the_odd_one(scene_session):
    session = scene_session(BREAKFAST)
    opening = enter(session, "odd-one-out")
    assert opening.text == "What is this white thing on the table?" and str(opening.kind) == "clarification"
    assert not opening.added                                  # asking writes nothing
    said = [session.handle(t) for t in ("a teacup", "yes", "no", "yes")]
    assert [r.text for r in said[:3]] == ["Is it a kind of tableware?", "Is it a kind of cup?",
                                           "Is it a kind of drinking vessel?"]
    assert said[3].text == ("Alright, now I know: a teacup is a kind of drinking vessel. "
                            "What is this black thing on the table?")
    assert session.kb.exist(["OBJ001 rdf:type Tableware"], models=["myself"])
    last = session.handle("my laptop")
    assert last.text == ("Alright, it is a laptop. That was the last object I did not know. "
                         "The odd one out is the laptop: the others are tableware.")
    assert str(last.kind) == "ack" and session.pending is None and not session.mode.asking


def test_odd_one_out_only_asks_about_kinds_of_the_objects_it_knows(scene_session):
    """Every yes/no question is about a class above the cup or the plate (the known objects)."""
    session = scene_session(BREAKFAST)
    enter(session, "odd-one-out")
    allowed = set(session.kb.classesof("cup_1")) | set(session.kb.classesof("plate_1"))
    reply = session.handle("a samovar")
    kinds = []
    while reply.text.startswith("Is it a kind of"):
        kinds.append(reply.text[len("Is it a kind of "):-1])
        reply = session.handle("no")
    labels = {session.describer.class_name(c) for c in allowed}
    assert kinds and set(kinds) <= labels, (kinds, labels)
    assert reply.text.startswith("Alright, now I know: a samovar is a kind of object.")


def test_odd_one_out_with_expected_classes(scene_session):
    session = scene_session(BREAKFAST)
    enter(session, {"name": "odd-one-out", "expected": ["Tableware", "Food"]})
    session.handle("a mug")
    reply = session.handle("a banana")
    assert reply.text.endswith("That was the last object I did not know. None of them is odd.")
    session2 = scene_session(BREAKFAST)
    enter(session2, {"name": "odd-one-out", "expected": ["Tableware", "Food"]})
    session2.handle("a mug")
    assert session2.handle("a laptop").text.endswith("These objects are odd: the laptop.")


# ------------------------------------------------------------------ the Spy game
def test_spy_guess_figure_6_9(scene_session):
    session = scene_session(SPY)
    assert enter(session, "spy-guess").text == "Think of something you can see, and give me a hint."
    assert session.handle("It is a tableware.").text == "What kind of thing is it: a bottle or a cup?"
    assert session.handle("Bottle.").text == "What colour is it: blue or yellow?"
    reply = session.handle("Blue.")
    assert reply.text == "The object is the blue bottle!" and reply.answer == ["blue_bottle"]
    assert session.mode.games == [(3, 2, True)] and not reply.added


def test_spy_guess_never_offers_what_the_speaker_cannot_see(scene_session):
    session = scene_session(SPY)
    enter(session, "spy-guess")
    question = session.handle("it is a bottle").text
    assert question == "What colour is it: blue or yellow?"          # the orange bottle is hidden from them


def test_spy_guess_ignores_what_was_just_spoken_about(scene_session):
    """A question of the speaker's in the middle: answered, the game's question asked again, and "bottle"
    stays ambiguous between the two bottles (the dialogue's memory does not pick one)."""
    session = scene_session(SPY)
    enter(session, "spy-guess")
    session.handle("It is a tableware.")
    reply = session.handle("what is on the table?")
    assert reply.text.endswith("What kind of thing is it: a bottle or a cup?") and reply.answer
    assert session.handle("bottle").text == "What colour is it: blue or yellow?"


def test_spy_answer_says_yes_or_no_and_never_what_it_is(scene_session):
    session = scene_session(SPY)
    enter(session, {"name": "spy-answer", "secret": "yellow_bottle"})
    for question, answer in (("Is it red?", "No."), ("Is it yellow?", "Yes."), ("Is it a bottle?", "Yes."),
                             ("Is it a cup?", "No."), ("Is it a tableware?", "Yes."),
                             ("Is it next to the cup?", "I don't know."),
                             ("Is it on the table?", "Yes."), ("What colour is it?", "It is yellow."),
                             ("Where is it?", "It is on the table."),
                             ("What is it?", "That's what you have to find out!")):
        reply = session.handle(question)
        assert reply.text == answer, question
        assert not any("yellow_bottle" in s for s in statements(reply)), (question, reply.added)
    reply = session.handle("is it the yellow bottle?")
    assert reply.text == "Yes, you found it: it is the yellow bottle! I'm thinking of something else now."
    assert session.mode.secret != "yellow_bottle" and session.mode.secret in ("blue_bottle", "cup_with_handle")


def test_spy_answer_thinks_of_a_visible_thing_at_random_with_a_seed(scene_session):
    secrets = set()
    for seed in range(6):
        session = scene_session(SPY)
        enter(session, {"name": "spy-answer", "seed": seed})
        secrets.add(session.mode.secret)
    assert secrets <= {"blue_bottle", "yellow_bottle", "cup_with_handle"} and len(secrets) > 1


# ------------------------------------------------------------------ the session's contract
def test_a_broken_mode_never_breaks_the_session(scene_session):
    class Broken:
        name, asked = "broken", None

        def opening(self, s):
            return ()

        def consult(self, text, sentences, s):
            raise RuntimeError("bug in a mode")

    session = scene_session(SPY)
    assert session.start_mode(Broken()) is None
    reply = session.handle("is the cup on the table?")
    assert str(reply.kind) == "failure" and "something went wrong" in reply.text
    assert session.start_mode(None) is None and session.mode_name == "chat"
    assert session.handle("is the cup on the table?").answer == "yes"


def test_shared_classes_are_the_common_ancestors_folded_over_the_set(scene_session):
    """scene.shared computes algorithm 3.2.1 over a whole set from the classes it reads; it must say what
    folding the KB's common_ancestors pair by pair says."""
    from dialogs.modes.scene import shared, silent_classes

    s = scene_session(SPY)
    model = s.robot
    things = sorted({r["x"] for r in s.kb.find(["?x rdf:type GraspableObject"], vars=["?x"], models=[model])})
    assert len(things) >= 3
    silent = silent_classes(s)
    for ids in (things[:2], things[:3], things):
        s.k.new_turn()
        common = set(s.kb.common_ancestors(ids[0], ids[1], models=[model]))
        for other in ids[2:]:
            common = {c for a in common for c in s.kb.common_ancestors(a, other, models=[model])}
            common = {c for c in common if not any(d != c and c in s.kb.superclassesof(d, models=[model])
                                                   for d in common)}
        assert shared(s, ids, model) == sorted(c for c in common if c not in silent), ids
