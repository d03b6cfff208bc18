"""OWL 2 RL inference (owlrl is the reference), retraction of consequences, TBox changes, rules."""

import random

import owlrl
import pytest
from rdflib import Graph, URIRef

from kb_client import KbError
from kb_client.terms import shorten_iri

NS = "http://kb.openrobots.org#"
PREFIXES = """@prefix : <http://kb.openrobots.org#> .
@prefix rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#> .
@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
@prefix owl: <http://www.w3.org/2002/07/owl#> .
"""
SCHEMA_PREDS = {"rdf:type", "rdfs:subClassOf", "rdfs:subPropertyOf", "owl:sameAs",
                "owl:equivalentClass", "owl:equivalentProperty", "rdfs:domain", "rdfs:range"}


def interesting(s, p, o):
    """Triples over named resources of our namespace (owlrl's reflexive/OWL-vocabulary noise left out)."""
    if s == o and p in ("rdfs:subClassOf", "rdfs:subPropertyOf", "owl:sameAs",
                        "owl:equivalentClass", "owl:equivalentProperty"):
        return False
    if s.startswith(("_:", "<", "\"")) or ":" in s or o.startswith(("_:", "<", "\"")) or ":" in o:
        return False
    return ":" not in p or p in SCHEMA_PREDS


def owlrl_closure(ttl):
    g = Graph().parse(data=PREFIXES + ttl, format="turtle")
    owlrl.DeductiveClosure(owlrl.OWLRL_Semantics).expand(g)
    out = set()
    for s, p, o in g:
        if isinstance(s, URIRef) and isinstance(o, URIRef) and isinstance(p, URIRef):
            t = (shorten_iri(str(s)), shorten_iri(str(p)), shorten_iri(str(o)))
            if interesting(*t):
                out.add(t)
    return out


def kb_closure(kb, model=None):
    rows = kb.find(["?s ?p ?o"], models=model)
    out = set()
    for r in rows:
        t = (r["s"], r["p"], r["o"])
        if all(isinstance(x, str) for x in t) and interesting(*t):
            out.add(t)
    return out


def load_ttl(kb, tmp_path, ttl, name="case.ttl"):
    path = tmp_path / name
    path.write_text(PREFIXES + ttl)
    kb.load(str(path))


CASES = {
    "subClassOf": (":Cat rdfs:subClassOf :Animal . :Animal rdfs:subClassOf :LivingThing . :tom a :Cat .",
                   ("tom", "rdf:type", "LivingThing")),
    "subPropertyOf": (":isOn rdfs:subPropertyOf :isAt . :isAt rdfs:subPropertyOf :isRelatedTo . :cup :isOn :table .",
                      ("cup", "isRelatedTo", "table")),
    "domain_range": (":eats rdfs:domain :Animal ; rdfs:range :Food . :Animal rdfs:subClassOf :Agent . :tom :eats :fish .",
                     ("fish", "rdf:type", "Food")),
    "inverse": (":isOn owl:inverseOf :supports . :cup :isOn :table . :table :supports :plate .",
                ("plate", "isOn", "table")),
    "symmetric": (":isNextTo a owl:SymmetricProperty . :a :isNextTo :b .", ("b", "isNextTo", "a")),
    "transitive": (":isIn a owl:TransitiveProperty . :a :isIn :b . :b :isIn :c . :c :isIn :d .",
                   ("a", "isIn", "d")),
    "equivalentClass": (":Human owl:equivalentClass :Person . :bob a :Person . :Human rdfs:subClassOf :Agent .",
                        ("bob", "rdf:type", "Agent")),
    "equivalentProperty": (":sees owl:equivalentProperty :perceives . :bob :sees :cup .",
                           ("bob", "perceives", "cup")),
    "sameAs": (":bob owl:sameAs :robert . :bob :likes :tea . :robert a :Human . :ann :knows :bob .",
               ("ann", "knows", "robert")),
    "hasValue": (""":RedThing owl:equivalentClass [ a owl:Restriction ; owl:onProperty :hasColor ; owl:hasValue :red ] .
                  :apple :hasColor :red . :cherry a :RedThing .""", ("cherry", "hasColor", "red")),
    "someValuesFrom": (""":Parent owl:equivalentClass [ a owl:Restriction ; owl:onProperty :hasChild ;
                          owl:someValuesFrom :Person ] . :ann :hasChild :tim . :tim a :Person .""",
                       ("ann", "rdf:type", "Parent")),
    "allValuesFrom": (""":Vegan rdfs:subClassOf [ a owl:Restriction ; owl:onProperty :eats ;
                         owl:allValuesFrom :Plant ] . :vera a :Vegan ; :eats :tofu .""",
                      ("tofu", "rdf:type", "Plant")),
    "intersectionOf": (""":Bottle owl:equivalentClass [ owl:intersectionOf ( :Container :Tableware ) ] .
                          :b1 a :Container , :Tableware . :b2 a :Bottle .""", ("b1", "rdf:type", "Bottle")),
    "intersection_restriction": (""":Bottle owl:equivalentClass [ owl:intersectionOf ( :Container
                          [ a owl:Restriction ; owl:onProperty :hasShape ; owl:hasValue :cylinder ] ) ] .
                          :b1 a :Container ; :hasShape :cylinder . :b2 a :Bottle .""",
                                 ("b2", "hasShape", "cylinder")),
    "unionOf": (""":Pet owl:equivalentClass [ owl:unionOf ( :Cat :Dog ) ] . :tom a :Cat . :rex a :Dog .""",
                ("rex", "rdf:type", "Pet")),
    "oneOf": (""":Color owl:equivalentClass [ owl:oneOf ( :red :blue ) ] .""", ("red", "rdf:type", "Color")),
    "propertyChain": (""":hasGrandParent owl:propertyChainAxiom ( :hasParent :hasParent ) .
                         :a :hasParent :b . :b :hasParent :c .""", ("a", "hasGrandParent", "c")),
    "schema_domain": (""":isOn rdfs:subPropertyOf :isAt . :isAt rdfs:domain :Location .
                         :Location rdfs:subClassOf :SpatialThing . :cup :isOn :t .""",
                      ("cup", "rdf:type", "SpatialThing")),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_owl_rl_rule_matches_owlrl(make_kb, tmp_path, case):
    ttl, expected = CASES[case]
    kb = make_kb(ontologies=())
    load_ttl(kb, tmp_path, ttl)
    ours, ref = kb_closure(kb), owlrl_closure(ttl)
    assert expected in ref, "the test case itself is wrong"
    assert expected in ours
    assert ours == ref, f"missing: {sorted(ref - ours)} extra: {sorted(ours - ref)}"


def test_incremental_equals_owlrl_under_random_edits(make_kb, tmp_path):
    """Random adds/removes (ABox and TBox): the incremental closure always equals owlrl's."""
    rng = random.Random(7)
    ind = ["a", "b", "c", "d", "e"]
    pool = [":isIn a owl:TransitiveProperty .", ":isNextTo a owl:SymmetricProperty .",
            ":isOn rdfs:subPropertyOf :isAt .", ":isOn owl:inverseOf :supports .",
            ":Cat rdfs:subClassOf :Animal .", ":Animal rdfs:subClassOf :Thing2 .",
            ":eats rdfs:domain :Animal .", ":isAt rdfs:range :Place ."]
    for x in ind:
        for y in ind:
            if x != y:
                pool += [f":{x} :isIn :{y} .", f":{x} :isOn :{y} .", f":{x} :isNextTo :{y} .",
                         f":{x} :eats :{y} ."]
        pool.append(f":{x} a :Cat .")
    kb = make_kb(ontologies=())
    current = set()
    for step in range(40):
        line = rng.choice(pool)
        path = tmp_path / f"s{step}.ttl"
        path.write_text(PREFIXES + line)
        g = Graph().parse(data=PREFIXES + line, format="turtle")
        stmts = [" ".join("<%s>" % t if isinstance(t, URIRef) else t.n3() for t in tr) for tr in g]
        if line in current and rng.random() < 0.6:
            kb.remove(stmts)
            current.discard(line)
        else:
            kb.add(stmts)
            current.add(line)
        if step % 8 == 7:
            assert kb_closure(kb) == owlrl_closure("\n".join(sorted(current))), f"after step {step}"


def _random_walk(make_kb, pool, seed, steps=40):
    rng = random.Random(seed)
    kb = make_kb(ontologies=())
    current = set()
    for step in range(steps):
        line = rng.choice(pool)
        g = Graph().parse(data=PREFIXES + line, format="turtle")
        stmts = [" ".join("<%s>" % t if isinstance(t, URIRef) else t.n3() for t in tr) for tr in g]
        if line in current and rng.random() < 0.6:
            kb.remove(stmts)
            current.discard(line)
        else:
            kb.add(stmts)
            current.add(line)
        if step % 8 == 7:
            assert kb_closure(kb) == owlrl_closure("\n".join(sorted(current))), f"after step {step}"


def test_incremental_class_expressions_and_equality_under_random_edits(make_kb):
    """Same check with sameAs, hasValue, someValuesFrom, allValuesFrom and intersectionOf."""
    pool = [":Red a owl:Restriction ; owl:onProperty :hasColor ; owl:hasValue :red .",
            ":RedThing owl:equivalentClass :Red .",
            ":Some a owl:Restriction ; owl:onProperty :holds ; owl:someValuesFrom :Cup .",
            ":Holder owl:equivalentClass :Some .",
            ":All a owl:Restriction ; owl:onProperty :holds ; owl:allValuesFrom :Clean .",
            ":Tidy rdfs:subClassOf :All .",
            ":L1 rdf:first :Cup ; rdf:rest :L2 . :L2 rdf:first :Clean ; rdf:rest rdf:nil .",
            ":CleanCup owl:intersectionOf :L1 .",
            ":Cup rdfs:subClassOf :Object ."]
    for x in "abcd":
        pool += [f":{x} :hasColor :red .", f":{x} a :Cup .", f":{x} a :Clean .", f":{x} a :Tidy .",
                 f":{x} a :RedThing ."]
        for y in "abcd":
            if x != y:
                pool += [f":{x} :holds :{y} .", f":{x} owl:sameAs :{y} ."]
    _random_walk(make_kb, pool, seed=11, steps=48)


def test_retraction_removes_only_unsupported_consequences(kb):
    kb.add(["Cat rdfs:subClassOf Animal", "Dog rdfs:subClassOf Animal", "tom rdf:type Cat", "tom rdf:type Dog"])
    kb.remove("tom rdf:type Cat")
    assert kb.exist(["tom rdf:type Animal"])          # still supported by Dog
    kb.remove("tom rdf:type Dog")
    assert not kb.exist(["tom rdf:type Animal"])
    kb.add(["isIn rdf:type owl:TransitiveProperty", "a isIn b", "b isIn c", "c isIn d"])
    assert kb.exist(["a isIn d"])
    kb.remove("b isIn c")
    assert kb.exist(["a isIn b", "c isIn d"]) and not kb.exist(["a isIn c"]) and not kb.exist(["a isIn d"])
    kb.add(["isNextTo rdf:type owl:SymmetricProperty", "x isNextTo y"])
    assert kb.exist(["y isNextTo x"])
    kb.remove("x isNextTo y")                          # a derivation cycle must not keep itself alive
    assert not kb.exist(["y isNextTo x"]) and not kb.exist(["x isNextTo y"])


def test_asserted_and_inferred_statement_survives(kb):
    kb.add(["cup1 rdf:type Bottle", "cup1 rdf:type Container"])
    kb.remove("cup1 rdf:type Container")               # still inferred from Bottle
    assert kb.exist(["cup1 rdf:type Container"])


def test_tbox_change_at_run_time(kb):
    kb.add(["tom rdf:type Cat", "felix rdf:type Cat"])
    assert not kb.exist(["tom rdf:type Animal"])
    kb.add("Cat rdfs:subClassOf Animal")               # "cats are animals"
    assert kb.find(["?x rdf:type Animal"]) == [{"x": "felix"}, {"x": "tom"}]
    kb.add("Animal rdfs:subClassOf SpatialThing")
    assert kb.exist(["tom rdf:type SpatialThing"])
    kb.remove("Cat rdfs:subClassOf Animal")
    assert not kb.exist(["tom rdf:type Animal"]) and not kb.exist(["tom rdf:type SpatialThing"])


def test_list_axiom_added_and_removed_at_run_time(make_kb, tmp_path):
    kb = make_kb(ontologies=())
    kb.add(["b1 rdf:type Container", "b1 rdf:type Tableware"])
    load_ttl(kb, tmp_path, ":Bottle owl:intersectionOf ( :Container :Tableware ) .")
    assert kb.exist(["b1 rdf:type Bottle"])
    kb.remove(["Bottle owl:intersectionOf ?l"])
    assert not kb.exist(["b1 rdf:type Bottle"])


def test_text_rules(kb):
    kb.addrules(["looksAt(?a, ?o), pointsAt(?a, ?o) -> focusesOn(?a, ?o)",
                 "Human(?x) ^ looksAt(?x, ?o) \u2192 isVisible(?o, true)"])
    kb.add(["bob rdf:type Human", "bob looksAt cup", "bob pointsAt cup", "bob pointsAt ball"])
    assert kb.find(["?a focusesOn ?o"]) == [{"a": "bob", "o": "cup"}]
    assert kb.exist(["cup isVisible true"])
    kb.remove("bob pointsAt cup")                       # conclusion withdrawn with its premise
    assert kb.find(["?a focusesOn ?o"]) == []
    kb.addrules("Bottle(?b), isOn(?b, ?t) -> Table(?t)", models=["alice"])
    kb.add("b1 rdf:type Bottle", models=["alice"])
    kb.add("b1 isOn t1", models=["alice"])
    assert kb.exist(["t1 rdf:type Artifact"], models=["alice"])   # rule then OWL inference
    kb.addrules("looksAt(?a, ?o), notEqual(?a, ?o) -> sees(?a, ?o)")
    kb.add(["me looksAt me", "me looksAt you"])
    assert kb.find(["me sees ?x"]) == [{"x": "you"}]


@pytest.mark.parametrize("bad", ["", "looksAt(?a, ?o)", "looksAt(?a, ?o) -> focusesOn(?a, ?z)",
                                 "a(?x) -> b(?x) -> c(?x)", "looksAt(?a ?o) -> x(?a)", "p(?a, ?b, ?c) -> q(?a)",
                                 "p(?a) -> q(*)", "p(?a) -> \"x\"(?a)", "p(?a), -> q(?a)"])
def test_bad_rules_raise(kb, bad):
    with pytest.raises(KbError):
        kb.addrules([bad])


def test_swrl_rdf_rules_from_ontology(make_kb):
    from kb_helpers import DATA, MINI
    import os
    kb = make_kb(ontologies=(MINI, os.path.join(DATA, "focus_rule.ttl")))
    kb.add(["bob looksAt cup", "bob pointsAt cup", "bob looksAt ball"])
    assert kb.find(["?a focusesOn ?o"]) == [{"a": "bob", "o": "cup"}]


def test_swrl_rdf_rules_loaded_at_run_time(kb):
    from kb_helpers import DATA
    import os
    kb.add(["bob looksAt cup", "bob pointsAt cup"])
    kb.load(os.path.join(DATA, "focus_rule.ttl"))
    assert kb.exist(["bob focusesOn cup"])
