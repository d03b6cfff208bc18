"""Categorisation (thesis 3.2.3): common / first different ancestors, discrimination, differences."""

import pytest


@pytest.fixture
def whale_kb(make_kb):
    """Thesis figure 3.2: a white whale and the moon."""
    kb = make_kb(ontologies=())
    kb.add(["Animal rdfs:subClassOf SpatialThing2", "Satellite rdfs:subClassOf SpatialThing2",
            "WhiteWhale rdfs:subClassOf Animal", "WhiteWhale rdfs:subClassOf WhiteObject",
            "Moon rdfs:subClassOf Satellite", "Moon rdfs:subClassOf WhiteObject",
            "a rdf:type WhiteWhale", "b rdf:type Moon"])
    return kb


def test_common_ancestors(whale_kb):
    assert whale_kb.common_ancestors("WhiteWhale", "Moon") == ["SpatialThing2", "WhiteObject"]
    assert whale_kb.common_ancestors("a", "b") == ["SpatialThing2", "WhiteObject"]


def test_first_different_ancestors(whale_kb):
    assert whale_kb.first_different_ancestors("a", "b") == [["Animal", "Satellite"], ["WhiteWhale", "Moon"]]


def test_differences_and_similarities(whale_kb):
    whale_kb.add(["a hasColor white", "b hasColor white", "a livesIn sea", "b livesIn sky"])
    diffs = whale_kb.differences("a", "b")
    assert {"property": "rdf:type", "a": ["Animal", "WhiteWhale"], "b": ["Moon", "Satellite"]} in diffs
    assert {"property": "livesIn", "a": ["sea"], "b": ["sky"]} in diffs
    assert all(d["property"] != "hasColor" for d in diffs)
    sims = whale_kb.similarities("a", "b")
    assert {"property": "rdf:type", "values": ["SpatialThing2", "WhiteObject"]} in sims
    assert {"property": "hasColor", "values": ["white"]} in sims


@pytest.fixture
def fig33(make_kb):
    """Thesis figure 3.3: plant1 (a Plant) and animal1-3 (Animals) with colours and diets."""
    kb = make_kb(ontologies=())
    kb.add(["Plant rdfs:subClassOf LivingThing", "Animal rdfs:subClassOf LivingThing",
            "plant1 rdf:type Plant", "animal1 rdf:type Animal", "animal2 rdf:type Animal",
            "animal3 rdf:type Animal",
            "animal1 hasColor white", "animal2 hasColor black", "animal3 hasColor white",
            "animal1 eats grass", "animal2 eats meat", "animal3 eats meat"])
    return kb


def test_discriminate_type_is_best_partial_discriminant(fig33):
    ranked = fig33.discriminate(["plant1", "animal1", "animal2", "animal3"])
    best = ranked[0]
    assert best["property"] == "rdf:type"
    assert best["n_individuals"] == 4 and best["n_values"] == 2 and best["complete"] is False
    assert best["values"] == {"plant1": ["Plant"], "animal1": ["Animal"], "animal2": ["Animal"],
                              "animal3": ["Animal"]}  # direct types only, not LivingThing


def test_discriminate_among_animals_color_and_eats_tie(fig33):
    ranked = fig33.discriminate(["animal1", "animal2", "animal3"])
    props = [(e["property"], e["n_individuals"], e["n_values"], e["complete"]) for e in ranked]
    assert props == [("eats", 3, 2, False), ("hasColor", 3, 2, False)]   # a tie, broken by name
    again = fig33.discriminate(["animal3", "animal1", "animal2"])      # deterministic, order-free
    assert [e["property"] for e in again] == ["eats", "hasColor"]
    only = fig33.discriminate(["animal1", "animal2", "animal3"], exclude=["hasColor"])
    assert [e["property"] for e in only] == ["eats"]


def test_discriminate_complete(fig33):
    ranked = fig33.discriminate(["animal1", "animal2"])
    assert ranked[0]["complete"] is True
    assert {e["property"] for e in ranked} == {"eats", "hasColor"}
    assert ranked[0]["values"]["animal1"] in (["grass"], ["white"])


def test_discriminate_ignores_super_properties(kb):
    kb.add(["cup1 isOn table1", "cup2 isOn table2", "cup1 rdf:type Bottle", "cup2 rdf:type Bottle"])
    ranked = kb.discriminate(["cup1", "cup2"])
    assert [e["property"] for e in ranked] == ["isOn"]   # not isAt, its super-property
    assert ranked[0]["complete"] and ranked[0]["values"] == {"cup1": ["table1"], "cup2": ["table2"]}


def test_discriminate_nothing_to_tell_apart(kb):
    kb.add(["cup1 rdf:type Bottle", "cup2 rdf:type Bottle"])
    assert kb.discriminate(["cup1", "cup2"]) == []
