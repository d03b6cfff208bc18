"""SPARK's agent-dependent placements (thesis table 4.2, issue 10) in the common-sense ontology.

``isLeftOf`` / ``isRightOf`` / ``isFrontOf`` / ``isBehind`` are the names perception modules write; the
thesis' ``leftOf`` ... are read as them. What is at a place on the left of an anchor is on its left
(property chains), nothing is on both sides of one anchor, and a complement class or an ``owl:hasValue``
class is enough for a later question to be answered "no" (the negations of issue 10).
"""

from __future__ import annotations

import pytest

import kb_client


@pytest.fixture
def kb():
    kb = kb_client.connect("embedded")
    yield kb
    kb.close()


@pytest.mark.parametrize("spark,thesis", [("isLeftOf", "leftOf"), ("isRightOf", "rightOf"),
                                          ("isFrontOf", "inFrontOf"), ("isBehind", "behind")])
def test_the_thesis_names_read_as_sparks(kb, spark, thesis):
    kb.add([f"cup_1 {spark} human", f"cup_2 {thesis} human"])
    assert kb.exist([f"cup_2 {spark} human", "cup_1 hasRelativePosition human"])
    assert not kb.exist([f"cup_1 {thesis} human"])      # one name inferred: disambiguation sees it once


@pytest.mark.parametrize("pred,inverse", [("isLeftOf", "isRightOf"), ("isBehind", "isFrontOf")])
def test_inverse_pairs(kb, pred, inverse):
    kb.add([f"cup_1 {pred} box_1"])
    assert kb.exist([f"box_1 {inverse} cup_1"])


@pytest.mark.parametrize("pred", ["isLeftOf", "isRightOf", "isFrontOf", "isBehind"])
def test_what_is_at_a_place_is_where_the_place_is(kb, pred):
    kb.add(["zone_1 rdf:type Location", f"zone_1 {pred} human", "book_1 isAt zone_1", "pen_1 isOn book_1"])
    found = {r["x"] for r in kb.find([f"?x {pred} human"], ["x"])}
    assert found == {"zone_1", "book_1", "pen_1"}        # the pen on the book there is there too


@pytest.mark.parametrize("pred,other", [("isLeftOf", "isRightOf"), ("isBehind", "isFrontOf")])
def test_one_anchor_has_no_two_opposite_sides(kb, pred, other):
    kb.add([f"lamp_1 {pred} human"])
    assert not kb.check([f"lamp_1 {other} human"])
    assert kb.check([f"lamp_1 {other} sofa_1"])


def test_a_complement_class_answers_no(kb):
    kb.add(["jar_1 rdf:type Jar", "ComplementOfVase rdf:type owl:Class", "ComplementOfVase owl:complementOf Vase",
            "jar_1 rdf:type ComplementOfVase"])
    assert not kb.check(["jar_1 rdf:type Vase"])
    assert kb.check(["jar_1 rdf:type Bottle"])


def test_a_has_value_complement_answers_no_for_any_predicate(kb):
    kb.add(["ValuedHasFeatureDirty rdf:type owl:Restriction", "ValuedHasFeatureDirty owl:onProperty hasFeature",
            "ValuedHasFeatureDirty owl:hasValue dirty", "ComplementOfValuedHasFeatureDirty owl:complementOf "
            "ValuedHasFeatureDirty", "plate_1 rdf:type ComplementOfValuedHasFeatureDirty"])
    assert not kb.check(["plate_1 hasFeature dirty"])
    assert kb.check(["plate_1 hasFeature clean", "plate_2 hasFeature dirty"])
