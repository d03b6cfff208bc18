"""Resolution stage alone: descriptions (algorithm 5.2.2), pronouns, perspective filters, ambiguity, actions."""

import pytest

from dialogs.document import CannotAct, Unit, UnknownConcept
from dialogs.gateway import Gateway, singulars
from dialogs.language import load_language
from dialogs.parser import parse
from dialogs.parser.model import NominalGroup
from dialogs.resolution import resolve
from dialogs.resolution.context import DialogueContext
from dialogs.resolution.nominal import AmbiguousGroup, Choice, Resolver, Ungrounded, merge_answer
from dialogs.statements import Statement as S
from dialogs.statements import camel_case, strings

LANGUAGE = load_language()


def group(text, where="object"):
    """The first direct object (or subject) group of a parsed sentence."""
    s = parse(text, LANGUAGE.lexicon).sentences[0]
    if where == "subject":
        return s.subject[0]
    return s.verbs[0].direct_objects[0]


def resolver(kb, speaker="human", context=None, **kw):
    kb.create_model(speaker)  # as a session does: the KB creates no model for a read
    return Resolver(Gateway(kb, speaker), context or DialogueContext(), LANGUAGE.vocab, **kw)


def resolved(kb, text, speaker="human"):
    """The unit of the resolution stage for the first sentence of ``text``."""
    kb.create_model(speaker)
    unit = Unit(parse(text, LANGUAGE.lexicon).sentences[0])
    return resolve(unit, Gateway(kb, speaker), DialogueContext(), LANGUAGE)


def test_word_helpers():
    assert camel_case("video tape") == "VideoTape"
    assert singulars("boxes")[0] == "boxes" and "box" in singulars("boxes")
    assert "battery" in singulars("batteries")


def test_description_of_figure_5_4(kb):
    kb.add(["banana_01 rdf:type Banana", "banana_01 hasColor yellow"], models=["human"])
    r = resolver(kb)
    desc = r.describe(group("The yellow banana is big", "subject"), "?obj")
    assert strings(desc.patterns) == ["?obj rdf:type Banana", "?obj hasColor yellow"]
    assert r.ground(group("The yellow banana is big", "subject")).ids == ("banana_01",)


def test_adjective_categories_come_from_the_kb(kb):
    r = resolver(kb)
    assert r.adjective("yellow") == ("hasColor", "yellow")
    assert r.adjective("big") == ("hasSize", "big")
    assert r.adjective("beautiful") == ("hasFeature", "beautiful")


def test_pronouns(kb):
    kb.add(["cup_1 rdf:type Cup"], models=["human"])
    ctx = DialogueContext()
    r = resolver(kb, context=ctx)
    assert r.ground(NominalGroup(noun="me", pronoun=True)).ids == ("human",)
    assert r.ground(NominalGroup(noun="you", pronoun=True)).ids == ("myself",)
    with pytest.raises(Ungrounded):
        r.ground(NominalGroup(noun="it", pronoun=True))
    ctx.note(["human", "cup_1"])
    assert r.ground(NominalGroup(noun="it", pronoun=True)).ids == ("cup_1",)


def test_grounding_happens_in_the_speakers_model(kb):
    kb.add(["cup_1 rdf:type Cup"], models=["tom"])
    kb.add(["cup_2 rdf:type Cup"])            # the robot's own model only
    assert resolver(kb, "tom").ground(group("give me the cup")).ids == ("cup_1",)
    with pytest.raises(Ungrounded):
        resolver(kb, "jerry").ground(group("give me the cup"))


def test_unknown_noun(kb):
    with pytest.raises(Ungrounded) as err:
        resolver(kb).ground(group("give me the zorglub"))
    assert err.value.cause == UnknownConcept("zorglub")


def test_learning_creates_an_individual(kb):
    ref = resolver(kb, learn=True).ground(group("the zorglub is big", "subject"))
    assert ref.ids[0].startswith("zorglub_")
    assert S(ref.id, "rdf:type", "Zorglub") in ref.facts


def test_visibility_filter_table_6_3(kb):
    kb.add(["videoTape1 rdf:type VideoTape", "videoTape1 isVisible true",
            "videoTape2 rdf:type VideoTape", "videoTape2 isVisible false"], models=["tom"])
    assert resolver(kb, "tom").ground(group("give me the video tape")).ids == ("videoTape1",)


def test_ambiguity_raises_with_the_candidates(kb):
    kb.add(["b1 rdf:type Banana", "b2 rdf:type Banana"], models=["human"])
    with pytest.raises(AmbiguousGroup) as err:
        resolver(kb, exclude=("hasColor",)).ground(group("give me the banana"))
    assert err.value.candidates == ["b1", "b2"] and err.value.cls == "Banana"
    assert err.value.exclude == ("hasColor",)


def test_choices_settle_a_group(kb):
    kb.add(["b1 rdf:type Banana", "b2 rdf:type Banana"], models=["human"])
    g = group("give me the banana")
    assert resolver(kb, choices={g: Choice(("b2",))}).ground(g).ids == ("b2",)


def test_other_excludes_the_last_mentioned(kb):
    kb.add(["t1 rdf:type VideoTape", "t2 rdf:type VideoTape"], models=["human"])
    ctx = DialogueContext()
    ctx.note(["t2"])
    assert resolver(kb, context=ctx).ground(group("give me the other tape")).ids == ("t1",)


def test_demonstrative_uses_focus(kb):
    kb.add(["bowl_1 rdf:type Bowl", "bowl_2 rdf:type Bowl", "human pointsAt bowl_2"], models=["human"])
    assert resolver(kb).ground(group("give me this bowl")).ids == ("bowl_2",)


def test_plural_all(kb):
    kb.add(["c1 rdf:type Cup", "c2 rdf:type Cup"], models=["human"])
    ref = resolver(kb).ground(group("give me all the cups"))
    assert set(ref.ids) == {"c1", "c2"} and ref.plural


def test_indefinite_picks_one_deterministically(kb):
    kb.add(["c1 rdf:type Cup", "c2 rdf:type Cup"], models=["human"])
    assert resolver(kb).ground(group("give me a cup")).ids == ("c1",)


def test_merge_answer_keeps_the_noun():
    original = NominalGroup(det="the", noun="banana")
    merged = merge_answer(original, NominalGroup(det="the", noun="one", pronoun=True, adjectives=(("green", ()),)), LANGUAGE.vocab)
    assert merged.noun == "banana" and merged.adjectives == (("green", ()),)
    merged = merge_answer(NominalGroup(det="the", noun="box"), NominalGroup(det="the", noun="toolbox"), LANGUAGE.vocab)
    assert merged.noun == "toolbox"
    merged = merge_answer(NominalGroup(det="the", noun="box"), NominalGroup(noun="this", pronoun=True), LANGUAGE.vocab)
    assert merged.noun == "box" and merged.det == "this"


def test_action_roles_figure_5_5(kb):
    kb.add(["banana_01 rdf:type Banana"], models=["human"])
    unit = resolved(kb, "Give me the banana.")
    assert unit.intent == "desire"
    stmts = strings(unit.actions["verbs.0"].statements("sit_a3"))
    assert stmts == ["sit_a3 rdf:type Give", "sit_a3 performedBy myself",
                     "sit_a3 actsOnObject banana_01", "sit_a3 receivedBy human"]


def test_range_check_is_open_world(kb):
    kb.add(["table_1 rdf:type Table", "gizmo_1 rdfs:label \"gizmo\""], models=["human"])
    cause = resolved(kb, "give me the table").actions["verbs.0"].cause
    assert isinstance(cause, CannotAct) and cause.clash == "Furniture"
    action = resolved(kb, "give me gizmo_1").actions["verbs.0"]
    assert action.cause is None and action.fillers[0].grounding.ids == ("gizmo_1",)


def test_vocabulary_is_data():
    v = LANGUAGE.vocab
    assert v.preposition_predicate("on") == "isOn" and v.preposition_predicate("next to") == "isNextTo"
    assert v.pronoun_class("Me") == "speaker" and v.pronoun_class("this") == "demonstrative"
    assert "yes" in v.yes_words and "no" in v.no_words      # not YAML booleans


def test_adjectives_standing_for_statements(kb):
    assert resolver(kb).adjective("visible") == ("isVisible", "true")


def test_source_narrows_the_theme(kb):
    kb.add(["t1 rdf:type VideoTape", "t1 isOn table_1", "t2 rdf:type VideoTape", "t2 isIn box_1",
            "box_1 rdf:type CardBoardBox", "table_1 rdf:type Table"], models=["human"])
    action = resolved(kb, "take the tape from the box").actions["verbs.0"]
    assert [(f.predicate, f.grounding.ids) for f in action.fillers] == [("hasSource", ("box_1",)),
                                                                       ("actsOnObject", ("t2",))]


def test_them_is_the_last_plural_group(kb, session_for):
    kb.add(["c1 rdf:type Cup", "c2 rdf:type Cup", "table_1 rdf:type Table"], models=["human"])
    s = session_for("human")
    s.handle("give me all the cups")
    reply = s.handle("put them on the table")
    added = reply.added["human"]
    assert any(x.endswith("actsOnObject c1") for x in added) and any(x.endswith("actsOnObject c2") for x in added)


def test_resolution_writes_nothing(kb):
    """Grounding only reads: the dialogue context and the KB are untouched by resolution."""
    kb.add(["c1 rdf:type Cup", "c2 rdf:type Cup"], models=["human"])
    before = sorted(kb.find(["?s ?p ?o"], vars=["s", "p", "o"], models=["human"]), key=str)
    unit = resolved(kb, "give me all the cups")
    assert unit.actions["verbs.0"].fillers[0].grounding.ids == ("c1", "c2")
    assert sorted(kb.find(["?s ?p ?o"], vars=["s", "p", "o"], models=["human"]), key=str) == before


def test_an_elliptic_adjective_is_a_noun_when_nothing_has_that_feature(scene_of, session_for):
    """'turn off the light': the parser reads 'light' as the adjective of an elliptic group ('the red'); when no
    thing is light but something is named or typed so, the group is that thing."""
    scene_of(["human rdf:type Human", "lamp_3 rdf:type Lamp", 'lamp_3 rdfs:label "light"',
              "Mandarin rdfs:subClassOf Fruit", "mandarin_1 rdf:type Mandarin", "cup_4 rdf:type Cup",
              "cup_4 hasColor green"])
    s = session_for()
    s.handle("please turn off the light")
    assert s.kb.find(["human desires ?s", "?s actsOnObject lamp_3"])
    s.handle("give me the green")
    assert s.kb.find(["human desires ?s", "?s actsOnObject cup_4"])


def test_an_elliptic_adjective_with_no_referent_either_way_is_not_found(scene_of, session_for):
    scene_of(["human rdf:type Human", "cup_4 rdf:type Cup", "cup_4 hasColor green"])
    s = session_for()
    reply = s.handle("give me the light")
    assert "light" in reply.text and not s.kb.find(["human desires ?s"]), reply.text
