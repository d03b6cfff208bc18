"""Resolution stage alone: descriptions (algorithm 5.2.2), pronouns, perspective filters, ambiguity, actions."""

import pytest

from dialogs.parser import parse
from dialogs.parser.model import NominalGroup
from dialogs.resolution.context import DialogueContext
from dialogs.resolution.knowledge import Knowledge, camel_case, singulars
from dialogs.resolution.nominal import (Ambiguous, Choice, ResolutionError, Resolver, UnknownConcept,
                                        merge_answer)
from dialogs.resolution.verbal import RangeViolation, ground_action
from dialogs.resolution.vocabulary import vocabulary


def group(text, where="object"):
    """The first direct object (or subject) group of a parsed sentence."""
    s = parse(text).sentences[0]
    if where == "subject":
        return s.subject[0]
    return s.verbs[0].direct_objects[0]


def resolver(kb, speaker="human", context=None, **kw):
    kb.create_model(speaker)  # as a session does: the KB creates no model for a read
    return Resolver(Knowledge(kb, speaker), context or DialogueContext(), **kw)


def test_word_helpers():
    assert camel_case("video tape") == "VideoTape"
    assert singulars("boxes")[0] == "boxes" and "box" in singulars("boxes")
    assert "battery" in singulars("batteries")


def test_description_of_figure_5_4(kb):
    kb.add(["banana_01 rdf:type Banana", "banana_01 hasColor yellow"], models=["human"])
    r = resolver(kb)
    desc = r.describe(group("The yellow banana is big", "subject"), "?obj")
    assert desc.patterns == ["?obj rdf:type Banana", "?obj hasColor yellow"]
    assert r.resolve(group("The yellow banana is big", "subject")).ids == ("banana_01",)


def test_adjective_categories_come_from_the_kb(kb):
    r = resolver(kb)
    assert r.adjective("yellow") == ("hasColor", "yellow")
    assert r.adjective("big") == ("hasSize", "big")
    assert r.adjective("beautiful") == ("hasFeature", "beautiful")


def test_pronouns(kb):
    kb.add(["cup_1 rdf:type Cup"], models=["human"])
    ctx = DialogueContext()
    r = resolver(kb, context=ctx)
    assert r.resolve(NominalGroup(noun="me", pronoun=True)).ids == ("human",)
    assert r.resolve(NominalGroup(noun="you", pronoun=True)).ids == ("myself",)
    with pytest.raises(ResolutionError):
        r.resolve(NominalGroup(noun="it", pronoun=True))
    ctx.note(["human", "cup_1"])
    assert r.resolve(NominalGroup(noun="it", pronoun=True)).ids == ("cup_1",)


def test_grounding_happens_in_the_speakers_model(kb):
    kb.add(["cup_1 rdf:type Cup"], models=["tom"])
    kb.add(["cup_2 rdf:type Cup"])            # the robot's own model only
    assert resolver(kb, "tom").resolve(group("give me the cup")).ids == ("cup_1",)
    with pytest.raises(ResolutionError):
        resolver(kb, "jerry").resolve(group("give me the cup"))


def test_unknown_noun(kb):
    with pytest.raises(UnknownConcept, match="I don't know what a zorglub is"):
        resolver(kb).resolve(group("give me the zorglub"))


def test_learning_creates_an_individual(kb):
    ref = resolver(kb, learn=True).resolve(group("the zorglub is big", "subject"))
    assert ref.ids[0].startswith("zorglub_")
    assert f"{ref.id} rdf:type Zorglub" in ref.facts


def test_visibility_filter_table_6_3(kb):
    kb.add(["videoTape1 rdf:type VideoTape", "videoTape1 isVisible true",
            "videoTape2 rdf:type VideoTape", "videoTape2 isVisible false"], models=["tom"])
    assert resolver(kb, "tom").resolve(group("give me the video tape")).ids == ("videoTape1",)


def test_ambiguity_raises_with_the_candidates(kb):
    kb.add(["b1 rdf:type Banana", "b2 rdf:type Banana"], models=["human"])
    with pytest.raises(Ambiguous) as err:
        resolver(kb, exclude=("hasColor",)).resolve(group("give me the banana"))
    assert err.value.candidates == ["b1", "b2"] and err.value.cls == "Banana"
    assert err.value.exclude == ("hasColor",)


def test_choices_settle_a_group(kb):
    kb.add(["b1 rdf:type Banana", "b2 rdf:type Banana"], models=["human"])
    g = group("give me the banana")
    assert resolver(kb, choices={g: Choice(("b2",))}).resolve(g).ids == ("b2",)


def test_other_excludes_the_last_mentioned(kb):
    kb.add(["t1 rdf:type VideoTape", "t2 rdf:type VideoTape"], models=["human"])
    ctx = DialogueContext()
    ctx.note(["t2"])
    assert resolver(kb, context=ctx).resolve(group("give me the other tape")).ids == ("t1",)


def test_demonstrative_uses_focus(kb):
    kb.add(["bowl_1 rdf:type Bowl", "bowl_2 rdf:type Bowl", "human pointsAt bowl_2"], models=["human"])
    assert resolver(kb).resolve(group("give me this bowl")).ids == ("bowl_2",)


def test_plural_all(kb):
    kb.add(["c1 rdf:type Cup", "c2 rdf:type Cup"], models=["human"])
    ref = resolver(kb).resolve(group("give me all the cups"))
    assert set(ref.ids) == {"c1", "c2"} and ref.plural


def test_indefinite_picks_one_deterministically(kb):
    kb.add(["c1 rdf:type Cup", "c2 rdf:type Cup"], models=["human"])
    assert resolver(kb).resolve(group("give me a cup")).ids == ("c1",)


def test_merge_answer_keeps_the_noun():
    original = NominalGroup(det="the", noun="banana")
    merged = merge_answer(original, NominalGroup(det="the", noun="one", pronoun=True, adjectives=(("green", ()),)))
    assert merged.noun == "banana" and merged.adjectives == (("green", ()),)
    merged = merge_answer(NominalGroup(det="the", noun="box"), NominalGroup(det="the", noun="toolbox"))
    assert merged.noun == "toolbox"
    merged = merge_answer(NominalGroup(det="the", noun="box"), NominalGroup(noun="this", pronoun=True))
    assert merged.noun == "box" and merged.det == "this"


def test_action_roles_figure_5_5(kb):
    kb.add(["banana_01 rdf:type Banana"], models=["human"])
    vg = parse("Give me the banana.").sentences[0].verbs[0]
    action = ground_action(vg, "myself", resolver(kb))
    stmts = action.statements("sit_a3")
    assert stmts == ["sit_a3 rdf:type Give", "sit_a3 performedBy myself",
                     "sit_a3 actsOnObject banana_01", "sit_a3 receivedBy human"]


def test_range_check_is_open_world(kb):
    kb.add(["table_1 rdf:type Table", "gizmo_1 rdfs:label \"gizmo\""], models=["human"])
    with pytest.raises(RangeViolation) as err:
        ground_action(parse("give me the table").sentences[0].verbs[0], "myself", resolver(kb))
    assert err.value.clash == "Furniture"
    action = ground_action(parse("give me gizmo_1").sentences[0].verbs[0], "myself", resolver(kb))
    assert action.fillers[0].referent.ids == ("gizmo_1",)


def test_vocabulary_is_data():
    v = vocabulary()
    assert v.preposition_predicate("on") == "isOn" and v.preposition_predicate("next to") == "isNextTo"
    assert v.pronoun_class("Me") == "speaker" and v.pronoun_class("this") == "demonstrative"
    assert "yes" in v.yes_words and "no" in v.no_words      # not YAML booleans


def test_adjectives_standing_for_statements(kb):
    assert resolver(kb).adjective("visible") == ("isVisible", "true")


def test_source_narrows_the_theme(kb):
    kb.add(["t1 rdf:type VideoTape", "t1 isOn table_1", "t2 rdf:type VideoTape", "t2 isIn box_1",
            "box_1 rdf:type CardBoardBox", "table_1 rdf:type Table"], models=["human"])
    vg = parse("take the tape from the box").sentences[0].verbs[0]
    action = ground_action(vg, "myself", resolver(kb))
    assert [(f.predicate, f.referent.ids) for f in action.fillers] == [("hasSource", ("box_1",)),
                                                                       ("actsOnObject", ("t2",))]


def test_them_is_the_last_plural_group(kb):
    kb.add(["c1 rdf:type Cup", "c2 rdf:type Cup"], models=["human"])
    ctx = DialogueContext()
    r = resolver(kb, context=ctx)
    r.resolve(group("give me all the cups"))
    assert set(r.resolve(NominalGroup(noun="them", pronoun=True)).ids) == {"c1", "c2"}
