"""The action library: table 5.1 as data, synonyms, roles by slot and preposition, user libraries."""

import pytest

from action_library import default_library, load


def test_table_5_1_verbs_and_synonyms():
    lib = default_library()
    for verb, concept in [("get", "Get"), ("take", "Get"), ("pick", "Get"), ("put", "Put"), ("place", "Put"),
                          ("give", "Give"), ("move", "Move"), ("show", "Show"), ("hide", "Hide"),
                          ("look", "Look"), ("bring", "Bring"), ("stop", "Stop"), ("follow", "Follow")]:
        assert lib.lookup(verb).concept == concept, verb
    assert lib.lookup("GIVE").concept == "Give"
    assert lib.lookup("dance") is None


def test_roles_by_slot_and_preposition():
    give = default_library().lookup("give")
    assert give.role_for("subject").predicate == "performedBy"
    assert give.role_for("direct_object").predicate == "actsOnObject"
    assert give.role_for("bare_indirect").predicate == "receivedBy"
    assert give.role_for("indirect", "to").predicate == "receivedBy"
    assert give.role_for("indirect", "under") is None
    put = default_library().lookup("put")
    # YAML would read a bare `on` as a boolean: the preposition must stay a word
    assert put.role_for("indirect", "on").predicate == "receivedBy"
    assert put.role_for("indirect", "next to").range == "SpatialThing"


def test_unknown_verb_is_still_an_action():
    a = default_library().unknown("kick")
    assert a.concept == "Kick" and a.role_for("subject").predicate == "performedBy"
    assert default_library().fallback_predicate == "involves"


def test_user_library(tmp_path):
    f = tmp_path / "mine.yaml"
    f.write_text("actions:\n  juggle:\n    concept: Juggle\n    synonyms: [toss]\n    roles:\n"
                 "      - {slot: direct_object, predicate: actsOnObject, range: GraspableObject}\n")
    lib = load(f)
    assert lib.lookup("toss").concept == "Juggle"
    assert lib.lookup("give") is None


@pytest.mark.parametrize("text", ["actions: 3\n", "- a\n",
                                  "actions:\n  x:\n    roles: [{slot: nowhere, predicate: p}]\n"])
def test_malformed_library(tmp_path, text):
    f = tmp_path / "bad.yaml"
    f.write_text(text)
    with pytest.raises(ValueError):
        load(f)


def test_every_shipped_role_is_well_formed():
    for a in default_library().actions:
        assert a.concept[0].isupper()
        assert all(isinstance(p, str) for r in a.roles for p in r.preps)
        assert any(r.slot == "subject" for r in a.roles), a.verb


def test_locating_roles():
    get = default_library().lookup("take")
    assert get.role_for("indirect", "from").locates
    assert not get.role_for("direct_object").locates


def test_an_unknown_verb_named_like_a_thing_is_an_action_of_its_own(scene_of, session_for):
    """'water the fern': the ontology's Water is a drink, which no action can be; the order is not refused as
    one, its class is WaterAction, and the robot says it back as the verb."""
    scene_of(["Fern rdfs:subClassOf Plant", "fern_1 rdf:type Fern", "human rdf:type Human"])
    s = session_for()
    reply = s.handle("please water the fern")
    assert "water the fern" in reply.text.lower(), reply.text
    assert s.kb.find(["?s rdf:type WaterAction", "?s actsOnObject fern_1"])
    assert "water the fern" in s.handle("what did I ask you?").text.lower()


def test_an_unknown_verb_is_said_back_as_itself(scene_of, session_for):
    """Asked what was ordered, the robot names a verb of its own by its class, never as 'active concept'."""
    scene_of(["Fern rdfs:subClassOf Plant", "fern_1 rdf:type Fern", "human rdf:type Human"])
    s = session_for()
    s.handle("prune the fern")
    reply = s.handle("what did I ask you?").text.lower()
    assert "prune the fern" in reply and "active" not in reply, reply
