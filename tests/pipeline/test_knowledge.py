"""The pipeline's KB view: speaker-model queries, class lookup by label/plural/compound, recorded writes."""

from dialogs.resolution.knowledge import Knowledge


def test_queries_default_to_the_speakers_model(kb):
    kb.add(["cup_1 rdf:type Cup"], models=["tom"])
    k = Knowledge(kb, "tom")
    assert k.find(["?x rdf:type Cup"], "?x") == ["cup_1"]
    assert k.find(["?x rdf:type Cup"], "?x", models=[k.robot]) == []


def test_find_class_by_label_plural_and_compound(kb):
    kb.create_model("human")
    k = Knowledge(kb, "human")
    assert k.find_class("video tapes") == "VideoTape"
    assert k.find_class("Boxes") == "Box"
    assert k.find_class("cardboard box") == "CardBoardBox"
    assert k.find_class("zorglub") is None


def test_class_used_only_in_axioms_is_found_by_id(kb):
    kb.add(["Teacup rdfs:subClassOf Tableware"], models=["human"])
    assert Knowledge(kb, "human").find_class("teacups") == "Teacup"


def test_writes_are_recorded_per_model(kb):
    k = Knowledge(kb, "human")
    k.add(["cup_1 rdf:type Cup"], models=["human", "myself"])
    assert k.safe_add(["cup_1 hasColor red"], models=["human"]) == []
    rejected = k.safe_add(["cup_1 hasColor blue"], models=["human"])
    assert rejected and rejected[0][0] == "cup_1 hasColor blue"
    assert k.remove(["cup_1 hasColor red", "cup_1 hasColor green"], models=["human"]) == ["cup_1 hasColor red"]
    added, removed = k.drain()
    assert added == {"human": ["cup_1 rdf:type Cup", "cup_1 hasColor red"], "myself": ["cup_1 rdf:type Cup"]}
    assert removed == {"human": ["cup_1 hasColor red"]}
    assert k.drain() == ({}, {})


def test_labels_and_disjointness(kb):
    kb.add(["t1 rdf:type Table", 't2 rdfs:label "Jido-E"'], models=["human"])
    k = Knowledge(kb, "human")
    assert k.label("t2") == "Jido-E" and k.label("t1") is None
    assert "Furniture" in k.disjoint_classes("t1", "GraspableObject")
    assert k.disjoint_classes("t2", "GraspableObject") == []
