"""The embedded KB loads the common-sense ontology by default and reasons through it.

These tests need a working ``kb_client.connect("embedded")``: a KB that cannot load
the ontology or apply its rules fails them.
"""

from __future__ import annotations

import pytest

SCENE = [
    # thesis table 6.3, robot's model, and the rest of the living room
    "videoTape1 rdf:type VideoTape", "videoTape1 isOn table", "videoTape1 isVisible true",
    "videoTape2 rdf:type VideoTape", "videoTape2 isIn cardBoardBox", "videoTape2 isVisible true",
    "table rdf:type Table", "cardBoardBox rdf:type CardBoardBox", "toolbox rdf:type Toolbox",
    "videoTape1 isNextTo toolbox", "jerry rdf:type Human",
    "bottle1 rdf:type Container", "bottle1 rdf:type Tableware", "bottle1 hasShape cylinderShape",
    "banana_01 rdf:type Banana", "banana_01 hasColor yellow",
]


@pytest.fixture(scope="module")
def kb():
    import kb_client
    kb = kb_client.connect("embedded")
    kb.add(SCENE)
    yield kb
    kb.close()


def test_ontology_is_loaded_by_default(kb):
    assert kb.exist("myself rdf:type Robot")
    assert ["VideoTape", "class"] in kb.lookup("video tape")
    assert ["TrashBin", "class"] in kb.lookup("trash bin")
    assert kb.label("blue").get("fr") == "bleu"


@pytest.mark.parametrize("stmt", [
    "videoTape1 rdf:type GraspableObject",
    "videoTape1 rdf:type Artifact",
    "videoTape1 isAt table",
    "videoTape1 isAbove table",
    "table isBelow videoTape1",
    "toolbox isNextTo videoTape1",
    "cardBoardBox contains videoTape2",
    "bottle1 rdf:type Bottle",
    "jerry rdf:type Agent",
    "myself rdf:type Agent",
])
def test_inferences_through_the_ontology(kb, stmt):
    assert kb.exist(stmt), stmt


def test_boxes_of_the_moving_to_london_scene(kb):
    assert {b["obj"] for b in kb.find("?obj rdf:type Box")} == {"cardBoardBox", "toolbox"}


def test_two_colours_and_graspable_table_are_refused(kb):
    assert kb.check("banana_01 hasColor yellow")
    assert not kb.check("banana_01 hasColor green")
    assert not kb.check("table rdf:type GraspableObject")
    assert kb.check("videoTape1 rdf:type GraspableObject")


@pytest.fixture(scope="module")
def rules(kb):
    """The KB with the ontology's rules (a regression of rule inference fails these tests)."""
    return kb


def test_focuses_on_rule_is_read_from_the_ontology(rules):
    rules.add(["jerry pointsAt cardBoardBox", "jerry looksAt cardBoardBox"])
    assert rules.exist("jerry focusesOn cardBoardBox")
    assert not rules.exist("jerry focusesOn toolbox")


def test_field_of_view_rule_is_read_from_the_ontology(rules):
    rules.add("myself sees toolbox")
    assert rules.exist("toolbox isInFieldOfView true")


ORO_OWL = __import__("pathlib").Path(__file__).resolve().parents[3] / "shared" / "ontologies" / "oro.owl"


@pytest.fixture()
def kb_with_oro(kb):
    """A KB loaded with our ontology and the public oro.owl (interoperability)."""
    import kb_client
    both = kb_client.connect("embedded", ontologies=[str(ORO_OWL)])
    both.add(SCENE)
    both.add(["tom rdf:type Human", "tom looksAt myself", "myself sees tom",
              "tom hasInRightHand videoTape1", "tom hasPosture standing", "mug1 rdf:type Mug",
              "floor1 rdf:type Floor", "wall1 rdf:type Wall", "cardBoardBox isOn floor1",
              "sit rdf:type Give", "sit performedBy myself", "sit actsOnObject banana_01",
              "sit receivedBy tom", "tom desires sit", "tom rdf:type ActiveConcept"])
    yield both
    both.close()


@pytest.mark.needs(file=ORO_OWL)
def test_oro_owl_and_ours_keep_the_scene_consistent(kb_with_oro):
    result = kb_with_oro.check_consistency()
    assert result["consistent"], result["explanation"]
    assert kb_with_oro.exist("videoTape1 isAt table")


@pytest.mark.needs(file=ORO_OWL)
def test_a_box_holding_two_things_with_oro_owl(kb_with_oro):
    """oro.owl's rule contains(?a1, ?b), contains(?a2, ?c), differentFrom(?b, ?c) ->
    differentFrom(?a1, ?a2) must not make a box with two things (our contains is the
    inverse of isIn) different from itself: OWL has no unique-name assumption."""
    kb_with_oro.add(["book1 rdf:type Book", "book1 isIn cardBoardBox"])
    result = kb_with_oro.check_consistency()
    assert result["consistent"], result["explanation"]


@pytest.mark.parametrize("said,other", [("isLeftOf", "leftOf"), ("isRightOf", "rightOf"),
                                        ("isFrontOf", "inFrontOf"), ("isBehind", "behind")])
def test_relative_position_names_imply_the_agent_dependent_relations(kb, said, other):
    """Issue 10 grounds places with the agent-dependent relations isLeftOf...; the other spellings of the
    thesis are their subproperties, so a perception module writing either is read by the same questions."""
    kb.add([f"lamp_9 {said} laptop_9"])
    assert kb.exist("lamp_9 hasRelativePosition laptop_9")
    assert not kb.exist(f"lamp_9 {other} laptop_9")
    kb.remove([f"lamp_9 {said} laptop_9"])
    kb.add([f"globe_9 {other} desk_9"])
    assert kb.exist(f"globe_9 {said} desk_9")
    kb.remove([f"globe_9 {other} desk_9"])
