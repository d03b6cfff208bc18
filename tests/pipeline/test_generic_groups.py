"""Generic groups ("the things", "something", "everything") and a copula's places describing its subject.

"what colour are the things next to the toolbox?" used to mark every class and individual of the ontology as
an ActiveConcept: the parser attached the place to the verb and "the things" alone matched everything. Here
the place describes the subject (whatever the parser's attachment), generic nouns stand for individuals only
(never classes, colours or agents), the speaker's visible ones first, and too many of them get a request for
more information instead of a list.
"""

import pytest

from dialogs.interpretation.pipeline import MAX_ACTIVE, Pipeline
from dialogs.interpretation.questions import interpret_polar, interpret_question
from dialogs.interpretation.turn import Turn
from dialogs.parser.model import IndirectComplement, NominalGroup, Sentence, VerbalGroup
from dialogs.resolution.nominal import ResolutionError, Resolver, TooVague
from dialogs.resolution.vocabulary import vocabulary

SCENE = ["table_1 rdf:type Table", "toolbox_1 rdf:type Toolbox", "toolbox_1 isOn table_1",
         "tape_1 rdf:type VideoTape", 'tape_1 rdfs:label "Jido-E"', "tape_1 isNextTo toolbox_1",
         "tape_1 hasColor black", "cup_1 rdf:type Cup", "cup_1 isOn table_1", "cup_1 hasColor red",
         "cup_2 rdf:type Cup", "cup_2 hasColor blue", "human rdf:type Human"]


@pytest.fixture
def scene(kb):
    kb.add(SCENE, models=["human"])
    kb.add(SCENE)
    return kb


def _pipeline(kb, speaker="human"):
    return Pipeline(kb, speaker=speaker)


def _turn(p: Pipeline) -> Turn:
    return Turn(p.k, p.context, p.describer, p.vocab, p.library)


def _group(noun, det="the", quantifier="one", **kw):
    return NominalGroup(det=det, noun=noun, quantifier=quantifier, **kw)


def _be(*places, objects=()):
    """A copula whose places the parser attached to the verb (the case the bug came from)."""
    return VerbalGroup(verb="be", direct_objects=tuple(objects),
                       indirect=tuple(IndirectComplement(prep, (_group(noun),)) for prep, noun in places))


def _active(reply) -> list[str]:
    return [s.split()[0] for stmts in reply.added.values() for s in stmts if s.endswith("rdf:type ActiveConcept")]


def test_verb_attached_place_goes_into_the_subject_description(scene):
    p = _pipeline(scene)
    turn = _turn(p)
    things = turn.located(_group("thing", quantifier="all"), _be(("next to", "toolbox")))
    desc = turn.resolver().describe(things, "?x")
    assert "?x isNextTo toolbox_1" in desc.patterns


def test_feature_question_with_verb_attached_place(scene):
    p = _pipeline(scene)
    sentence = Sentence(text="what colour are the things next to the toolbox?", type="w_question", aim="color",
                        subject=(_group("thing", quantifier="all"),), verbs=(_be(("next to", "toolbox")),))
    out = interpret_question(sentence, _turn(p))
    assert out.kind == "answer" and out.answer == ["black"]
    assert set(out.active) == {"tape_1"}


def test_identity_question_with_verb_attached_place(scene):
    p = _pipeline(scene)
    sentence = Sentence(text="what is the thing next to the toolbox?", type="w_question", aim="thing",
                        subject=(_group("thing"),), verbs=(_be(("next to", "toolbox")),))
    out = interpret_question(sentence, _turn(p))
    assert out.answer == ["VideoTape"] and "Jido-E" in out.text


def test_polar_question_with_verb_attached_place_describes_the_subject(scene):
    """"are the cups on the table red?": the place says which cups (cup_2 is blue but not on the table)."""
    p = _pipeline(scene)
    red = NominalGroup(adjectives=(("red", ()),))
    sentence = Sentence(text="are the cups on the table red?", type="yes_no_question",
                        subject=(_group("cup", quantifier="all"),), verbs=(_be(("on", "table"), objects=(red,)),))
    assert interpret_polar(sentence, _turn(p)).answer == "yes"


@pytest.mark.parametrize("text,answer", [
    ("what colour are the things next to the toolbox?", ["black"]),
    ("what is the thing next to the toolbox?", ["VideoTape"]),
    ("is the cup on the table red?", "yes"),
])
def test_located_subject_questions_end_to_end(session_for, scene, text, answer):
    r = session_for().handle(text)
    assert r.kind == "answer" and r.answer == answer, r.text


def test_generic_noun_stands_for_individuals_only(scene):
    p = _pipeline(scene)
    ref = Resolver(p.k, p.context).resolve(_group("thing", quantifier="all"))
    assert set(ref.ids) == {"table_1", "toolbox_1", "tape_1", "cup_1", "cup_2"}   # no class, colour, agent


def test_generic_noun_prefers_what_the_speaker_sees(scene):
    scene.add(["cup_1 isVisible true", "tape_1 isVisible true", "cup_2 isVisible false"], models=["human"])
    p = _pipeline(scene)
    ref = Resolver(p.k, p.context).resolve(_group("object", quantifier="all"))
    assert set(ref.ids) == {"cup_1", "tape_1"}


def test_someone_stands_for_agents(scene):
    p = _pipeline(scene)
    ref = Resolver(p.k, p.context).resolve(NominalGroup(noun="someone", pronoun=True, quantifier="some"))
    assert ref.ids == ("human",)


def test_it_without_antecedent_is_not_everything(scene):
    p = _pipeline(scene)
    with pytest.raises(ResolutionError):
        Resolver(p.k, p.context).resolve(NominalGroup(noun="it", pronoun=True))


def _crowd(kb, n):
    stmts = []
    for i in range(n):
        stmts += [f"ball_{i} rdf:type Ball", f"ball_{i} isOn table_1", f"ball_{i} hasColor green"]
    kb.add(stmts, models=["human"])
    kb.add(stmts)


def test_too_many_generic_referents_ask_for_more(scene):
    _crowd(scene, vocabulary().generic_referent_cap + 5)
    p = _pipeline(scene)
    with pytest.raises(TooVague) as err:
        Resolver(p.k, p.context).resolve(_group("thing", quantifier="all"))
    assert err.value.count > vocabulary().generic_referent_cap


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
    from dialogs.verbalisation.phrases import phrases
    _crowd(scene, 20)
    p = _pipeline(scene)
    ids = [f"ball_{i}" for i in range(20)]
    said = p.describer.names(ids)
    assert said.startswith("20 things, among them") and said.count("ball") <= 3
    assert p.describer.names(ids[:phrases()["list_cap"]]).count("ball") == phrases()["list_cap"]
