"""Verbalisation alone: lists, articles, plurals, naming individuals with labels, clarification questions."""

from dialogs.resolution.knowledge import Knowledge
from dialogs.verbalisation import Describer, indefinite, join, plural
from dialogs.verbalisation.clarification import ask


def test_lists_articles_plurals():
    assert join([]) == "" and join(["a"]) == "a" and join(["a", "b"]) == "a and b"
    assert join(["a", "b", "c"], "or") == "a, b or c"
    assert indefinite("apple") == "an apple" and indefinite("banana") == "a banana"
    assert plural("box") == "boxes" and plural("video tape") == "video tapes" and plural("battery") == "batteries"


def test_names_never_ids_when_a_label_exists(kb):
    kb.add(["videoTape2 rdf:type VideoTape", 'videoTape2 rdfs:label "Jido-E"', "videoTape1 rdf:type VideoTape",
            "cardBoardBox rdf:type CardBoardBox"], models=["human"])
    d = Describer(Knowledge(kb, "human"))
    assert d.name("videoTape2") == "Jido-E"
    assert d.name("videoTape1") == "the video tape"
    assert d.name("cardBoardBox") == "the cardboard box"
    assert d.name("human") == "you" and d.name("myself", "subject") == "I" and d.name("myself") == "me"
    assert d.names(["videoTape2", "videoTape1"]) == "Jido-E and the video tape"


def test_untyped_id_named_after_its_kind(kb):
    # table 6.3: `table` is never typed in the speaker's model; it must not be "the location"
    kb.add(["videoTape1 isOn table"], models=["tom"])
    assert Describer(Knowledge(kb, "tom")).name("table") == "the table"


def test_closed_question_by_feature(kb):
    kb.add(["banana_01 rdf:type Banana", "banana_01 hasColor yellow", "banana_02 rdf:type Banana",
            "banana_02 hasColor green"], models=["human"])
    k = Knowledge(kb, "human")
    q = ask(Describer(k), "banana", ["banana_01", "banana_02"], k.discriminate(["banana_01", "banana_02"]))
    assert q.text == "The yellow one or the green one?"
    assert [(o.text, o.ids) for o in q.options] == [("the yellow one", ("banana_01",)),
                                                     ("the green one", ("banana_02",))]


def test_closed_question_by_type(kb):
    kb.add(["cardBoardBox rdf:type CardBoardBox", "toolbox rdf:type Toolbox"], models=["jerry"])
    k = Knowledge(kb, "jerry")
    q = ask(Describer(k), "box", ["cardBoardBox", "toolbox"], k.discriminate(["cardBoardBox", "toolbox"]), (), "Box")
    assert q.text == "Which box, the cardboard box or the toolbox?"


def test_excluded_feature_is_never_asked(kb):
    kb.add(["b1 rdf:type Bottle", "b1 hasColor blue", "b1 isOn t1", "b2 rdf:type Bottle", "b2 hasColor red",
            "b2 isIn x1", "t1 rdf:type Table", "x1 rdf:type Box"], models=["human"])
    k = Knowledge(kb, "human")
    q = ask(Describer(k), "bottle", ["b1", "b2"], k.discriminate(["b1", "b2"], exclude=["hasColor", "hasFeature"]),
            ("hasColor", "hasFeature"))
    assert "blue" not in q.text and "red" not in q.text
    assert q.text == "The one on the table or the one in the box?"


def test_open_question_without_discriminant(kb):
    kb.add(["b1 rdf:type Bottle", "b2 rdf:type Bottle"], models=["human"])
    k = Knowledge(kb, "human")
    q = ask(Describer(k), "bottle", ["b1", "b2"], k.discriminate(["b1", "b2"]), (), "Bottle")
    assert q.text == "Which bottle? Give me more information." and q.options == ()


def test_repeating_the_speakers_words(kb):
    from dialogs.parser.model import NominalGroup
    kb.add(["b1 rdf:type Bottle", "jerry rdf:type Human", "p1 rdf:type Phone"], models=["human"])
    d = Describer(Knowledge(kb, "human"))
    assert d.group(NominalGroup(det="my", noun="bottle", adjectives=(("blue", ()),)), "b1") == "your blue bottle"
    assert d.group(NominalGroup(noun="jerry"), "jerry") == "Jerry"
    assert d.group(NominalGroup(det="this", noun="phone"), "p1") == "the phone"


def test_facts_as_clauses(kb):
    from dialogs.verbalisation.phrases import say_fact
    kb.add(["b1 rdf:type Bottle", "t1 rdf:type Table"], models=["human"])
    d = Describer(Knowledge(kb, "human"))
    assert say_fact(d, "b1 isOn t1") == "the bottle is on the table"
    assert say_fact(d, "b1 hasColor blue", negative=True) == "the bottle is not blue"
    assert say_fact(d, "myself sees b1") == "I see the bottle"
    assert say_fact(d, "b1 rdf:type Bottle") == "the bottle is a bottle"


def test_namesakes_are_told_apart(kb):
    kb.add(["b1 rdf:type Bottle", "b1 hasColor blue", "b2 rdf:type Bottle", "b2 hasColor yellow",
            "c1 rdf:type Cup"], models=["human"])
    d = Describer(Knowledge(kb, "human"))
    assert d.names(["b1", "c1", "b2"]) == "the blue bottle, the cup and the yellow bottle"
