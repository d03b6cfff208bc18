"""Consistency: clashes and their explanations, check, safe_add / safe_update, functional update."""



def test_consistent_by_default(kb):
    assert kb.check_consistency() == {"consistent": True, "explanation": ""}


def test_functional_property_with_two_values(kb):
    kb.add(["bob hasColor red", "bob hasColor blue"])
    r = kb.check_consistency()
    assert r["consistent"] is False
    assert "bob hasColor red" in r["explanation"] and "bob hasColor blue" in r["explanation"]
    assert "functional" in r["explanation"]


def test_functional_literals_equal_values_do_not_clash(kb):
    kb.add(['bob hasAge 3', 'bob hasAge "3"^^xsd:int'])
    assert kb.check_consistency()["consistent"]
    kb.add("bob hasAge 4")
    assert not kb.check_consistency()["consistent"]


def test_disjoint_classes_through_inference(kb):
    kb.add(["party rdf:type Event", "party rdf:type Bottle"])
    r = kb.check_consistency()
    assert not r["consistent"]
    # the clash is between inferred types; the explanation traces them to the asserted ones
    assert "SpatialThing" in r["explanation"] and "TemporalThing" in r["explanation"]
    assert "party rdf:type Bottle" in r["explanation"] and "party rdf:type Event" in r["explanation"]
    assert "disjoint" in r["explanation"]


def test_different_from_vs_same_as(kb):
    kb.add(["bob owl:differentFrom robert"])
    assert kb.check_consistency()["consistent"]
    kb.add(["bob owl:sameAs robert"])
    r = kb.check_consistency()
    assert not r["consistent"]
    assert "bob owl:sameAs robert" in r["explanation"] and "differentFrom" in r["explanation"]


def test_models_checked_separately(kb):
    kb.add(["bob hasColor red", "bob hasColor blue"], models=["alice"])
    assert kb.check_consistency()["consistent"]
    r = kb.check_consistency(models=["alice"])
    assert not r["consistent"]
    r = kb.check_consistency(models=["all"])
    assert not r["consistent"] and "alice" in r["explanation"]


def test_check_does_not_change_anything(kb):
    kb.add("bob hasColor red")
    before = kb.about("bob")
    assert kb.check(["bob hasColor red"]) is True
    assert kb.check(["bob rdf:type Human", "bob looksAt x"]) is True
    assert kb.check(["bob hasColor blue"]) is False
    assert kb.check(["bob rdf:type Human", "bob rdf:type Event"]) is False
    assert kb.about("bob") == before
    assert "bob" not in kb.models()   # the Human tried by check created no agent model


def test_safe_add_rejects_only_clashing_statements(kb):
    kb.add(["bob hasColor red", "cup rdf:type Bottle"])
    rejected = kb.safe_add(["bob looksAt cup", "bob hasColor blue", "cup rdf:type Event", "cup isOn table"])
    assert [s for s, _ in rejected] == ["bob hasColor blue", "cup rdf:type Event"]
    assert all(reason for _, reason in rejected)
    assert "bob hasColor red" in rejected[0][1]
    assert kb.exist(["bob looksAt cup", "cup isOn table", "bob hasColor red"])
    assert not kb.exist(["bob hasColor blue"]) and not kb.exist(["cup rdf:type TemporalThing"])
    assert kb.check_consistency()["consistent"]


def test_safe_add_in_already_inconsistent_model(kb):
    kb.add(["bob hasColor red", "bob hasColor blue"])
    assert kb.safe_add(["cup isOn table"]) == []       # unrelated statements still go in
    assert kb.exist(["cup isOn table"])
    assert kb.check(["likes rdf:type owl:FunctionalProperty"]) is True   # old clashes are not new ones
    assert kb.safe_add(["likes rdf:type owl:FunctionalProperty"]) == []
    kb.add(["ann likes tea", "ann likes milk"])
    assert kb.check(["Tea owl:disjointWith Milk"]) is True
    assert kb.check(["tea rdf:type Tea", "milk rdf:type Milk", "Tea owl:disjointWith Milk"]) is True
    assert kb.check(["tea rdf:type Tea", "tea rdf:type Milk", "Tea owl:disjointWith Milk"]) is False


def test_update_and_safe_update_on_functional_predicates(kb):
    kb.add(["bob hasColor red", "bob rdf:type Human"])
    kb.update("bob hasColor blue")
    assert kb.find(["bob hasColor ?c"]) == [{"c": "blue"}]
    assert kb.check_consistency()["consistent"]
    r = kb.revise(["bob hasColor red", "bob rdf:type Event"], {"method": "safe_update"})
    assert r["added"] == ["bob hasColor red"] and r["removed"] == ["bob hasColor blue"]
    assert [s for s, _ in r["rejected"]] == ["bob rdf:type Event"]
    assert kb.find(["bob hasColor ?c"]) == [{"c": "red"}]


def test_functional_declared_at_run_time(kb):
    kb.add(["bob likes tea", "bob likes coffee"])
    assert kb.check_consistency()["consistent"]
    kb.add("likes rdf:type owl:FunctionalProperty")
    r = kb.check_consistency()
    assert not r["consistent"] and "likes" in r["explanation"]
    assert kb.safe_add(["likes rdf:type owl:FunctionalProperty"]) == []   # already there


def test_irreflexive_and_asymmetric(kb):
    kb.add(["isAbove rdf:type owl:AsymmetricProperty", "a isAbove b"])
    assert kb.check(["b isAbove a"]) is False
    kb.add(["isNear rdf:type owl:IrreflexiveProperty"])
    assert kb.check(["a isNear a"]) is False and kb.check(["a isNear b"]) is True
