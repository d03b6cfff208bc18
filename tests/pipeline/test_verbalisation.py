"""Verbalisation alone, without a KB: lists, articles, plurals, naming individuals, clarification questions.

The describer reads terms through the narrow ``Lexical`` protocol; here a table stands in for the KB
(``Table`` below), then two tests check the real KB gateway gives the same words.
"""

from dataclasses import dataclass, field

from dialogs.document import Ambiguity, NotFound, Outcome, Speech, TooFew
from dialogs.gateway import Gateway
from dialogs.language import load_language
from dialogs.parser.model import NominalGroup
from dialogs.statements import Statement as S
from dialogs.verbalisation import Describer, English, indefinite, join
from dialogs.verbalisation.clarification import ask
from dialogs.verbalisation.replies import failure, say

LANGUAGE = load_language()
EN = English(LANGUAGE.phrases)


@dataclass
class Table:
    """A Lexical from dicts: labels, direct classes, class labels, values."""

    speaker: str = "human"
    robot: str = "myself"
    labels: dict = field(default_factory=dict)
    classes: dict = field(default_factory=dict)
    supers: dict = field(default_factory=dict)
    facts: dict = field(default_factory=dict)          # (term, predicate) -> values

    def label(self, term):
        return self.labels.get(term)

    def direct_classes(self, term):
        return self.classes.get(term, [])

    def superclasses(self, cls):
        return self.supers.get(cls, [])

    def find_class(self, noun):
        name = "".join(w.capitalize() for w in noun.split())
        known = {c for cs in self.classes.values() for c in cs}
        return name if name in known else None

    def values(self, term, predicate):
        return self.facts.get((term, predicate), [])

    def instances(self, cls):
        return sorted(t for t, cs in self.classes.items() if cls in cs)


def describer(table):
    v = LANGUAGE.vocab
    return Describer(table, EN, substitutes=v.pronouns["substitute"] | v.pronouns["indefinite"],
                     demonstratives=v.demonstrative_determiners, location_predicates=v.location_predicates)


def test_lists_articles_plurals():
    assert join([]) == "" and join(["a"]) == "a" and join(["a", "b"]) == "a and b"
    assert join(["a", "b", "c"], "or") == "a, b or c"
    assert indefinite("apple") == "an apple" and indefinite("banana") == "a banana"
    assert EN.plural("box") == "boxes" and EN.plural("video tape") == "video tapes"
    assert EN.plural("battery") == "batteries"


def test_names_never_ids_when_a_label_exists():
    d = describer(Table(labels={"videoTape2": "Jido-E", "CardBoardBox": "cardboard box"},
                        classes={"videoTape2": ["VideoTape"], "videoTape1": ["VideoTape"],
                                 "cardBoardBox": ["CardBoardBox"]}))
    assert d.name("videoTape2") == "Jido-E"
    assert d.name("videoTape1") == "the video tape"
    assert d.name("cardBoardBox") == "the cardboard box"
    assert d.name("human") == "you" and d.name("myself", "subject") == "I" and d.name("myself") == "me"
    assert d.names(["videoTape2", "videoTape1"]) == "Jido-E and the video tape"


def test_generated_ids_are_never_said():
    d = describer(Table())
    assert "give_" not in d.name("give_39e68b") and "39e68b" not in d.name("give_39e68b")


def test_closed_question_by_feature():
    t = Table(classes={"banana_01": ["Banana"], "banana_02": ["Banana"]},
              facts={("banana_01", "hasColor"): ["yellow"], ("banana_02", "hasColor"): ["green"]})
    q = ask(describer(t), "banana", Ambiguity("verbs.0.direct_objects.0", NominalGroup(noun="banana"),
                                              ("banana_01", "banana_02"), "Banana"))
    assert q.text == "The yellow one or the green one?"
    assert [(o.text, o.ids) for o in q.options] == [("the yellow one", ("banana_01",)),
                                                     ("the green one", ("banana_02",))]


def test_closed_question_by_type():
    t = Table(labels={"CardBoardBox": "cardboard box"},
              classes={"cardBoardBox": ["CardBoardBox"], "toolbox": ["Toolbox"]})
    discriminants = ({"property": "rdf:type", "values": {"cardBoardBox": ["CardBoardBox"], "toolbox": ["Toolbox"]}},)
    q = ask(describer(t), "box", Ambiguity("k", NominalGroup(noun="box"), ("cardBoardBox", "toolbox"), "Box",
                                           discriminants=discriminants))
    assert q.text == "Which box, the cardboard box or the toolbox?"


def test_excluded_feature_is_never_asked():
    t = Table(classes={"b1": ["Bottle"], "b2": ["Bottle"], "t1": ["Table"], "x1": ["Box"]},
              facts={("b1", "hasColor"): ["blue"], ("b2", "hasColor"): ["red"],
                     ("b1", "isOn"): ["t1"], ("b2", "isIn"): ["x1"]})
    q = ask(describer(t), "bottle", Ambiguity("k", NominalGroup(noun="bottle"), ("b1", "b2"), "Bottle",
                                              exclude=("hasColor", "hasFeature")))
    assert "blue" not in q.text and "red" not in q.text
    assert q.text == "The one on the table or the one in the box?"


def test_open_question_without_discriminant():
    t = Table(classes={"b1": ["Bottle"], "b2": ["Bottle"]})
    q = ask(describer(t), "bottle", Ambiguity("k", NominalGroup(noun="bottle"), ("b1", "b2"), "Bottle"))
    assert q.text == "Which bottle? Give me more information." and q.options == ()


def test_repeating_the_speakers_words():
    d = describer(Table(classes={"b1": ["Bottle"], "jerry": ["Human"], "p1": ["Phone"]}))
    assert d.group(NominalGroup(det="my", noun="bottle", adjectives=(("blue", ()),)), "b1") == "your blue bottle"
    assert d.group(NominalGroup(noun="jerry"), "jerry") == "Jerry"
    assert d.group(NominalGroup(det="this", noun="phone"), "p1") == "the phone"


def test_facts_as_clauses():
    d = describer(Table(classes={"b1": ["Bottle"], "t1": ["Table"]}))
    assert d.fact(S("b1", "isOn", "t1")) == "the bottle is on the table"
    assert d.fact(S("b1", "hasColor", "blue"), negative=True) == "the bottle is not blue"
    assert d.fact(S("myself", "sees", "b1")) == "I see the bottle"
    assert d.fact(S("b1", "rdf:type", "Bottle")) == "the bottle is a bottle"


def test_namesakes_are_told_apart():
    d = describer(Table(classes={"b1": ["Bottle"], "b2": ["Bottle"], "c1": ["Cup"]},
                        facts={("b1", "hasColor"): ["blue"], ("b2", "hasColor"): ["yellow"]}))
    assert d.names(["b1", "c1", "b2"]) == "the blue bottle, the cup and the yellow bottle"


def test_outcomes_as_english():
    d = describer(Table(classes={"b1": ["Bottle"], "t1": ["Table"]}))
    where = Outcome("answer", Speech("where", ids=("b1",), group=NominalGroup(det="the", noun="bottle"),
                                     each=(("b1", (("isOn", "t1"),)),)))
    assert say(where, d) == "The bottle is on the table."
    assert say(Outcome("answer", Speech("polar", values=("unknown",))), d) == "I don't know."
    assert failure(NotFound("bottle", ("red",)), d) == "I don't know any red bottle."
    assert failure(TooFew("cup", 1), d) == "I only know one cup."


def test_the_kb_gateway_gives_the_same_words(kb):
    kb.add(["videoTape2 rdf:type VideoTape", 'videoTape2 rdfs:label "Jido-E"', "videoTape1 rdf:type VideoTape",
            "cardBoardBox rdf:type CardBoardBox"], models=["human"])
    d = describer(Gateway(kb, "human"))
    assert d.name("videoTape2") == "Jido-E" and d.name("videoTape1") == "the video tape"
    assert d.name("cardBoardBox") == "the cardboard box"


def test_untyped_id_named_after_its_kind(kb):
    # table 6.3: `table` is never typed in the speaker's model; it must not be "the location"
    kb.add(["videoTape1 isOn table"], models=["tom"])
    assert describer(Gateway(kb, "tom")).name("table") == "the table"
