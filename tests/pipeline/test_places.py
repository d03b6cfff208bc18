"""Relational nouns for places (issue 10): "my left", "your right", "the left", "Tom's left", "behind the box".

A relational noun names the place standing in isLeftOf / isRightOf / isFrontOf / isBehind to an anchor (the
possessor, the noun complement, else the speaker); the scene's place individuals there are the Locations that
are no things. Real parser, real embedded KB.
"""

import pytest

from dialogs.gateway import Gateway
from dialogs.parser import parse
from dialogs.resolution.context import DialogueContext
from dialogs.resolution.nominal import Resolver
from dialogs.verbalisation import Describer, English

SCENE = ["tom rdf:type Human", 'tom rdfs:label "Tom"', "box_1 rdf:type Box", "cup_1 rdf:type Cup",
         "zone_l rdf:type Location", "zone_l isLeftOf human", "cup_1 isAt zone_l",
         "lamp_1 rdf:type Lamp", "lamp_1 isLeftOf human", "spot_b rdf:type Location", "spot_b isBehind box_1"]


@pytest.fixture
def scene(scene_of):
    return scene_of(SCENE)


def place_group(text):
    """The group of the place complement of "the pen is <text>"."""
    return parse(f"the pen is {text}").sentences[0].verbs[0].indirect[0].groups[0]


@pytest.mark.parametrize("text,predicate,anchor,places", [
    ("on my left", "isLeftOf", "human", ("zone_l",)),       # the lamp on my left is a thing, not a place
    ("on the left", "isLeftOf", "human", ("zone_l",)),      # no anchor said: the speaker's
    ("at your right", "isRightOf", "myself", ()),
    ("on Tom's left", "isLeftOf", "tom", ()),
    ("at the front", "isFrontOf", "human", ()),
])
def test_a_relational_noun_is_a_place(scene, language, text, predicate, anchor, places):
    k = Gateway(scene, "human")
    resolver = Resolver(k, DialogueContext(), language.vocab)
    calls = k.calls
    place = resolver.place(place_group(text))
    assert (place.predicate, place.anchor, place.ids) == (predicate, anchor, places)
    assert k.calls - calls <= 3 + (anchor == "tom") * 2


def test_other_groups_are_no_places(scene, language):
    resolver = Resolver(Gateway(scene, "human"), DialogueContext(), language.vocab)
    assert resolver.place(place_group("on the box")) is None
    assert resolver.place(place_group("in front of me")) is None      # a preposition, not a noun


def test_a_statement_uses_the_place_individual_else_the_relation(scene, session_for):
    s = session_for()
    assert "box_1 isAt zone_l" in s.handle("the box is on my left").added["human"]
    assert "box_1 isRightOf tom" in s.handle("the box is on Tom's right").added["human"]
    assert "lamp_1 isAt spot_b" in s.handle("the lamp is behind the box").added["human"]
    refused = s.handle("the box is on my right")            # it is on my left: one anchor, two sides
    assert refused.kind == "failure" and not refused.added


def test_questions_answer_the_things_there_not_the_place(scene, session_for):
    s = session_for()
    assert sorted(s.handle("what is on my left?").answer) == ["cup_1", "lamp_1"]
    assert s.handle("is the cup on the left?").answer == "yes"
    assert s.handle("which thing is on my left?").answer in (["cup_1", "lamp_1"], ["lamp_1", "cup_1"])


def test_a_place_individual_is_named_by_its_relation(scene, language):
    k = Gateway(scene, "human")
    w = Describer(k, English(language.phrases))
    assert w.name("zone_l") == "your left"
    assert w.name("spot_b") == "the back of the box"
    assert w.name("lamp_1") == "the lamp"


def test_nothing_there_is_said_with_the_anchor(scene, session_for):
    reply = session_for().handle("what is at your left")
    assert reply.answer == [] and "at my left" in reply.text and "a left" not in reply.text


def test_an_order_to_a_side_without_place_makes_one(scene, session_for):
    reply = session_for().handle("put the cup on your right")
    stmts = reply.added["human"]
    place = next(x.split()[2] for x in stmts if " receivedBy " in x)
    assert f"{place} isRightOf myself" in stmts and place not in reply.text
