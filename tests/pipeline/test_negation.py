"""Negation adds what it says and retracts what it contradicts (issue 10): real parser, real embedded KB.

"X is not a CLASS" types X with the complement class, "X is not ADJ" / "X is not on Y" put X outside the
``owl:hasValue`` class of that value (so "is X ...?" answers no whatever the category), "A doesn't VERB B"
retracts the matching actions, and negative relatives filter candidates with one more query.
"""

import pytest

from dialogs.gateway import Gateway
from dialogs.parser import parse
from dialogs.resolution.context import DialogueContext
from dialogs.resolution.nominal import Resolver
from dialogs.statements import complement_of, is_negation_class, value_class

SCENE = ["cup_1 rdf:type Cup", "cup_1 hasColor red", "cup_2 rdf:type Cup", "cup_2 hasColor blue",
         "shelf_1 rdf:type Shelf", "cup_1 isOn shelf_1", "tom rdf:type Human", 'tom rdfs:label "Tom"',
         "ann rdf:type Human", 'ann rdfs:label "Ann"']


@pytest.fixture
def scene(scene_of):
    return scene_of(SCENE)


def added(reply, model="human"):
    return set(reply.added.get(model, []))


def test_a_denied_feature_is_retracted_and_its_complement_added(scene, session_for):
    s = session_for()
    r = s.handle("the cup on the shelf is not red")
    cls = value_class("hasColor", "red")
    assert "cup_1 hasColor red" in r.removed["human"] and "cup_1 hasColor red" in r.removed["myself"]
    assert {f"{cls} owl:hasValue red", f"{cls} owl:onProperty hasColor",
            f"{complement_of(cls)} owl:complementOf {cls}", f"cup_1 rdf:type {complement_of(cls)}"} <= added(r)
    assert s.handle("is the cup on the shelf red?").answer == "no"


@pytest.mark.parametrize("adjective", ["dirty", "big", "hot"])
def test_a_denial_answers_no_in_any_category(scene, session_for, adjective):
    """hasFeature and hasSize are not functional: the complement class answers, not the other values."""
    s = session_for()
    s.handle(f"the blue cup is not {adjective}")
    assert s.handle(f"is the blue cup {adjective}?").answer == "no"
    assert s.handle("is the blue cup blue?").answer == "yes"


def test_a_denied_class_and_an_impossible_one(scene, session_for):
    s = session_for()
    r = s.handle("the red cup is not a bottle")
    assert {"ComplementOfBottle owl:complementOf Bottle", "cup_1 rdf:type ComplementOfBottle"} <= added(r)
    assert s.handle("is the red cup a bottle?").answer == "no"
    refused = s.handle("the red cup is not a tableware")      # what the ontology says cannot be denied
    assert refused.kind == "failure" and not added(refused)


def test_a_generic_denial_is_a_subclass_axiom(scene, session_for):
    s = session_for()
    r = s.handle("cups are not bottles")
    assert "Cup rdfs:subClassOf ComplementOfBottle" in added(r)
    assert s.handle("are cups bottles?").answer == "no"


def test_identity_denials(scene, session_for):
    assert "tom owl:differentFrom ann" in added(session_for().handle("Tom is not Ann"))
    assert "cup_1 owl:differentFrom cup_2" in added(session_for().handle("the red cup is not the blue cup"))


def test_a_denied_place_is_elsewhere_and_answers_no(scene, session_for):
    s = session_for()
    r = s.handle("the red cup is not on the shelf")
    assert "cup_1 isOn shelf_1" in r.removed["human"]
    others = [x.split()[2] for x in added(r) if x.startswith("cup_1 isOn ")]
    assert len(others) == 1 and f"{others[0]} owl:differentFrom shelf_1" in added(r)
    answer = s.handle("is the red cup on the shelf?")
    assert answer.answer == "no" and others[0] not in answer.text
    assert others[0] not in s.handle("where is the red cup?").text


def test_negative_knowledge_never_names_a_thing(scene, session_for):
    s = session_for()
    s.handle("the red cup is not a bottle")
    s.handle("the red cup is not dirty")
    reply = s.handle("what is the red cup?")
    assert reply.answer == ["Cup"] and "omplement" not in reply.text and "alued" not in reply.text
    assert all(not is_negation_class(c) for c in Gateway(scene, "human").classes_of("cup_1", direct=True))


def test_what_was_denied_is_refused_with_the_reason(scene, session_for):
    s = session_for()
    s.handle("the blue cup is not mine")
    r = s.handle("the blue cup is mine")
    assert r.kind == "failure" and "doesn't belong to you" in r.text


def test_a_denied_action_retracts_only_its_asserted_statements(scene, session_for):
    scene.add(["give_1 rdf:type Give", "give_1 performedBy tom", "give_1 actsOnObject cup_2",
               "give_1 receivedBy ann", "ann desires give_1"], models=["human"])
    r = session_for().handle("Tom doesn't give the blue cup to Ann")
    removed = set(r.removed["human"])
    assert {"give_1 rdf:type Give", "give_1 actsOnObject cup_2", "give_1 receivedBy ann",
            "ann desires give_1"} <= removed
    assert not any(x.endswith("rdf:type Action") or " involves " in x for x in removed)
    assert not scene.exist(["give_1 actsOnObject cup_2"], models=["human"])


def test_a_negative_relative_rules_candidates_out_with_one_query(scene):
    k = Gateway(scene, "human")
    group = parse("give me the cup that is not on the shelf").sentences[0].verbs[0].direct_objects[0]
    resolver = Resolver(k, DialogueContext(), __import__("dialogs.language", fromlist=["x"]).load_language().vocab)
    desc = resolver.describe(group, "?obj")
    assert desc.excluded and desc.excluded[0][0].p == "isOn"
    calls = k.calls
    assert resolver.ground(group).ids == ("cup_2",)
    assert k.calls - calls <= 4
