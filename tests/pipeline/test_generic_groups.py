"""Generic groups ("the things", "something", "everything") and a copula's places describing its subject.

"what colour are the things next to the toolbox?" used to mark every class and individual of the ontology as
an ActiveConcept: the parser attached the place to the verb and "the things" alone matched everything. Here
the place describes the subject (whatever the parser's attachment), generic nouns stand for individuals only
(never classes, colours or agents), the speaker's visible ones first, and too many of them get a request for
more information instead of a list.
"""

import pytest

from dialogs import forms
from dialogs.dialogue.commit import MAX_ACTIVE
from dialogs.document import TooVague, Unit
from dialogs.gateway import Gateway
from dialogs.interpretation import Interpreter, interpret
from dialogs.language import load_language
from dialogs.parser.model import IndirectComplement, NominalGroup, Sentence, VerbalGroup
from dialogs.resolution import resolve
from dialogs.resolution.context import DialogueContext
from dialogs.resolution.nominal import Resolver, Ungrounded
from dialogs.statements import Statement as S
from dialogs.verbalisation import Describer, English, verbalise

LANGUAGE = load_language()

SCENE = ["table_1 rdf:type Table", "toolbox_1 rdf:type Toolbox", "toolbox_1 isOn table_1",
         "tape_1 rdf:type VideoTape", 'tape_1 rdfs:label "Jido-E"', "tape_1 isNextTo toolbox_1",
         "tape_1 hasColor black", "cup_1 rdf:type Cup", "cup_1 isOn table_1", "cup_1 hasColor red",
         "cup_2 rdf:type Cup", "cup_2 hasColor blue", "human rdf:type Human"]


@pytest.fixture
def scene(kb):
    kb.add(SCENE, models=["human"])
    kb.add(SCENE)
    return kb


def _resolver(kb, speaker="human"):
    return Resolver(Gateway(kb, speaker), DialogueContext(), LANGUAGE.vocab)


def _describer(k):
    return Describer(k, English(LANGUAGE.phrases), substitutes=LANGUAGE.vocab.pronouns["substitute"],
                     demonstratives=LANGUAGE.vocab.demonstrative_determiners,
                     location_predicates=LANGUAGE.vocab.location_predicates)


def _run(kb, sentence, speaker="human"):
    """The stages resolve ▸ interpret ▸ verbalise on one hand-made sentence: (outcome, text)."""
    k = Gateway(kb, speaker)
    unit = resolve(Unit(sentence), k, DialogueContext(), LANGUAGE)
    unit.outcome = interpret(unit, Interpreter(k, LANGUAGE))
    verbalise(unit, _describer(k), LANGUAGE.vocab.pronoun_class)
    return unit.outcome, unit.text


def _group(noun, det="the", quantifier="one", **kw):
    return NominalGroup(det=det, noun=noun, quantifier=quantifier, **kw)


def _be(*places, objects=()):
    """A copula whose places the parser attached to the verb (the case the bug came from)."""
    return VerbalGroup(verb="be", direct_objects=tuple(objects),
                       indirect=tuple(IndirectComplement(prep, (_group(noun),)) for prep, noun in places))


def _active(reply) -> list[str]:
    return [s.split()[0] for stmts in reply.added.values() for s in stmts if s.endswith("rdf:type ActiveConcept")]


def test_verb_attached_place_goes_into_the_subject_description(scene):
    things = forms.located(_group("thing", quantifier="all"), _be(("next to", "toolbox")), LANGUAGE.vocab)
    desc = _resolver(scene).describe(things, "?x")
    assert S("?x", "isNextTo", "toolbox_1") in desc.patterns


def test_feature_question_with_verb_attached_place(scene):
    sentence = Sentence(text="what colour are the things next to the toolbox?", type="w_question", aim="color",
                        subject=(_group("thing", quantifier="all"),), verbs=(_be(("next to", "toolbox")),))
    out, _ = _run(scene, sentence)
    assert out.kind == "answer" and out.answer == ["black"]
    assert set(out.active) == {"tape_1"}


def test_identity_question_with_verb_attached_place(scene):
    sentence = Sentence(text="what is the thing next to the toolbox?", type="w_question", aim="thing",
                        subject=(_group("thing"),), verbs=(_be(("next to", "toolbox")),))
    out, text = _run(scene, sentence)
    assert out.answer == ["VideoTape"] and "Jido-E" in text


def test_polar_question_with_verb_attached_place_describes_the_subject(scene):
    """"are the cups on the table red?": the place says which cups (cup_2 is blue but not on the table)."""
    red = NominalGroup(adjectives=(("red", ()),))
    sentence = Sentence(text="are the cups on the table red?", type="yes_no_question",
                        subject=(_group("cup", quantifier="all"),), verbs=(_be(("on", "table"), objects=(red,)),))
    assert _run(scene, sentence)[0].answer == "yes"


@pytest.mark.parametrize("text,answer", [
    ("what colour are the things next to the toolbox?", ["black"]),
    ("what is the thing next to the toolbox?", ["VideoTape"]),
    ("is the cup on the table red?", "yes"),
])
def test_located_subject_questions_end_to_end(session_for, scene, text, answer):
    r = session_for().handle(text)
    assert r.kind == "answer" and r.answer == answer, r.text


def test_generic_noun_stands_for_individuals_only(scene):
    ref = _resolver(scene).ground(_group("thing", quantifier="all"))
    assert set(ref.ids) == {"table_1", "toolbox_1", "tape_1", "cup_1", "cup_2"}   # no class, colour, agent


def test_generic_noun_prefers_what_the_speaker_sees(scene):
    scene.add(["cup_1 isVisible true", "tape_1 isVisible true", "cup_2 isVisible false"], models=["human"])
    ref = _resolver(scene).ground(_group("object", quantifier="all"))
    assert set(ref.ids) == {"cup_1", "tape_1"}


def test_someone_stands_for_agents(scene):
    ref = _resolver(scene).ground(NominalGroup(noun="someone", pronoun=True, quantifier="some"))
    assert ref.ids == ("human",)


def test_it_without_antecedent_is_not_everything(scene):
    with pytest.raises(Ungrounded):
        _resolver(scene).ground(NominalGroup(noun="it", pronoun=True))


def _crowd(kb, n):
    stmts = []
    for i in range(n):
        stmts += [f"ball_{i} rdf:type Ball", f"ball_{i} isOn table_1", f"ball_{i} hasColor green"]
    kb.add(stmts, models=["human"])
    kb.add(stmts)


def test_too_many_generic_referents_ask_for_more(scene):
    _crowd(scene, LANGUAGE.vocab.generic_referent_cap + 5)
    with pytest.raises(Ungrounded) as err:
        _resolver(scene).ground(_group("thing", quantifier="all"))
    assert isinstance(err.value.cause, TooVague) and err.value.cause.count > LANGUAGE.vocab.generic_referent_cap


def test_too_many_things_reply_counts_and_marks_nothing(session_for, scene):
    _crowd(scene, 40)
    r = session_for().handle("what colour are the things?")
    assert r.kind == "failure" and "more information" in r.text and "4" in r.text
    assert not _active(r) and not any(r.added.values())


def test_something_picks_one_even_among_many(session_for, scene):
    _crowd(scene, 40)
    r = session_for().handle("what colour is something?")
    assert r.kind == "answer" and len(_active(r)) == 1


def test_active_concepts_are_capped_and_never_classes(session_for, scene):
    _crowd(scene, 30)
    r = session_for().handle("how many balls are on the table?")
    assert "30" in r.text or "thirty" in r.text
    active = _active(r)
    assert 0 < len(active) <= MAX_ACTIVE
    assert not any(scene.exist([f"{a} rdf:type owl:Class"], models=["human"]) for a in active)


def test_living_room_things_next_to_the_toolbox():
    """The reported turn, on the demo scene: only the tape next to the toolbox (and the toolbox) are active."""
    from dialogs.scenario import build_kb, load_scenario
    from dialogs.session import Session
    living = build_kb(load_scenario())
    try:
        r = Session(living, "tom").handle("what colour are the things next to the toolbox?")
        assert r.kind == "answer" and "Lord of the Robots" in r.text
        assert set(_active(r)) <= {"videoTape1", "toolbox"} and "videoTape1" in _active(r)
    finally:
        living.close()


def test_how_many_things_counts_individuals_only(session_for, scene):
    r = session_for().handle("how many things are there?")
    assert r.kind == "answer" and sorted(r.answer) == ["cup_1", "cup_2", "table_1", "tape_1", "toolbox_1"]
    assert not {"red", "black", "blue", "Cup"} & set(_active(r))


def test_long_lists_are_counted_not_listed(scene):
    _crowd(scene, 20)
    describer = _describer(Gateway(scene, "human"))
    ids = [f"ball_{i}" for i in range(20)]
    said = describer.names(ids)
    assert said.startswith("20 things, among them") and said.count("ball") <= 3
    cap = LANGUAGE.phrases.list_cap
    # up to the cap they are listed; namesakes nothing tells apart are counted ("ten balls")
    assert describer.names(ids[:cap]) == f"{describer.en.number(cap)} balls"
    scene.add(["ball_0 hasColor red"], models=["human"])
    scene.remove(["ball_0 hasColor green"], models=["human"])
    said = _describer(Gateway(scene, "human")).names(ids[:3])
    assert "the red ball" in said and "two balls" in said
