"""Possession and ownership (issue 10): "this is my X", "X is Tom's / his / mine", "my X" in any role.

The owner of "my" / "your" is the speaker / the robot, of "his" / "her" the last person spoken about (never a
thing), of "Tom's" the named agent; "this" / "that" is what the speaker focuses on or points at. Real parser,
real embedded KB.
"""

import pytest

from dialogs.gateway import Gateway
from dialogs.resolution.context import DialogueContext
from dialogs.resolution.nominal import Resolver

SCENE = ["tom rdf:type Human", 'tom rdfs:label "Tom"', "pen_1 rdf:type Pen", "pen_2 rdf:type Pen",
         "book_1 rdf:type Book", "human pointsAt pen_2"]


@pytest.fixture
def scene(scene_of):
    return scene_of(SCENE)


def added(reply):
    return set(reply.added.get("human", []))


@pytest.mark.parametrize("text,owner", [("this is my pen", "human"), ("that is your pen", "myself"),
                                        ("this is Tom's pen", "tom"), ("that pen is mine", "human"),
                                        ("the pen I point at is Tom's", "tom")])
def test_this_is_somebodys(scene, session_for, text, owner):
    assert f"pen_2 belongsTo {owner}" in added(session_for().handle(text))


def test_his_is_the_last_person_not_the_last_thing(scene, language):
    context = DialogueContext()
    context.note(["tom"])
    context.note(["book_1"])
    resolver = Resolver(Gateway(scene, "human"), context, language.vocab)
    assert resolver.owner("agent") == "tom"
    assert resolver.owner("anaphoric") == "book_1"           # "its" is whatever was spoken about
    empty = Resolver(Gateway(scene, "human"), DialogueContext(), language.vocab)
    assert empty.owner("agent") is None


def test_an_owner_nobody_spoke_about_is_no_name(scene, session_for):
    reply = session_for().handle("the book is his")
    assert reply.kind == "failure" and not added(reply)


def test_possessives_resolve_in_every_role(scene, session_for):
    scene.add(["pen_1 belongsTo tom", "pen_2 belongsTo human", "pen_1 hasColor red"], models=["human"])
    s = session_for()
    assert "?" not in s.handle("give me Tom's pen").text
    assert s.handle("is my pen red?").answer == "unknown"
    assert s.handle("is Tom's pen red?").answer == "yes"
    assert s.handle("is that pen Tom's?").answer == "unknown"
    assert "pen_2 hasFeature dirty" in added(s.handle("my pen is dirty"))
