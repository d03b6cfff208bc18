"""Layered agent models (issue 12, point 3): a model cloned from the base keeps only its own changes
over the base's frozen store, and answers exactly as a model holding a full copy would.

The property tests drive the same random edits (adds, retractions, retractions of base facts in the
model, TBox and list-axiom changes, rules) into a layered model and into a fully copied one, and
compare every read of the Store protocol and of the model's indexes after each edit.
"""

import os
import sys
import tracemalloc

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

import kb_client
from kb_client.model import Model
from kb_client.rules import parse_rule
from kb_client.store import LayeredStore, MemoryStore

T = "rdf:type"
TBOX = [
    ("isIn", T, "owl:TransitiveProperty"), ("isNextTo", T, "owl:SymmetricProperty"),
    ("isOn", "rdfs:subPropertyOf", "isAt"), ("isOn", "owl:inverseOf", "supports"),
    ("isAt", "rdfs:domain", "Location"), ("isAt", "rdfs:range", "Place"),
    ("Cat", "rdfs:subClassOf", "Animal"), ("Animal", "rdfs:subClassOf", "Agent"),
    ("Cup", "rdfs:subClassOf", "Container"), ("Container", "rdfs:subClassOf", "Artifact"),
    ("Red", T, "owl:Restriction"), ("Red", "owl:onProperty", "hasColor"), ("Red", "owl:hasValue", "red"),
    ("RedThing", "owl:equivalentClass", "Red"),
    ("L1", "rdf:first", "Cup"), ("L1", "rdf:rest", "L2"), ("L2", "rdf:first", "Clean"),
    ("L2", "rdf:rest", "rdf:nil"), ("CleanCup", "owl:intersectionOf", "L1"),
]
IND = ["a", "b", "c", "d"]
ABOX = [("a", T, "Cup"), ("a", "isOn", "b"), ("b", "isIn", "c"), ("c", "isIn", "d"),
        ("a", "hasColor", "red"), ("d", "isNextTo", "a"), ("a", "rdfs:label", '"the cup"'),
        ("b", "rdfs:label", '"Table"')]
FACTS = [(x, p, y) for x in IND for y in IND if x != y for p in ("isIn", "isOn", "isNextTo", "owl:sameAs")] + \
    [(x, T, c) for x in IND for c in ("Cat", "Cup", "Clean", "RedThing")] + \
    [(x, "hasColor", "red") for x in IND] + [(x, "rdfs:label", '"thing %s"' % x) for x in IND] + \
    [("Cat", "rdfs:subClassOf", "Cup"), ("isNextTo", "rdfs:subPropertyOf", "isAt"),
     ("Clean", "rdfs:subClassOf", "Place"), ("L2", "rdf:first", "Cat")]
POOL = TBOX + ABOX + FACTS   # the base's own facts first: retracting them in a model is the hard case
RULES = ["isOn(?a, ?b), isOn(?b, ?c) -> isAbove(?a, ?c)", "Cat(?x), isIn(?x, ?y) -> Place(?y)"]


def base_model() -> Model:
    base = Model("__base__")
    base.assert_triples(TBOX + ABOX)
    return base


def copied(base: Model, name: str) -> Model:
    """A model holding its own full copy of the base (as every model did before layering)."""
    model = Model(name)
    model.load(list(base.store), dict(base.store.asserted), base.user_rules)
    return model


def layered(base: Model, name: str) -> Model:
    model = base.clone(name)
    model.flatten_at = None          # stays layered whatever it holds
    return model


TERMS = sorted({x for t in POOL for x in t} | {"isAbove", "Location", "Container", "Artifact", "Agent",
                                               "nothing"})
PATTERNS = [(s, p, o) for s in (None, "a", "b", "Cup") for p in (None, T, "isIn", "isAt", "rdfs:subClassOf")
            for o in (None, "Cup", "c", "Place", "Artifact", '"the cup"')]


def assert_same(layer: Model, full: Model) -> None:
    """Every read of the two models' stores and indexes agrees."""
    ls, fs = layer.store, full.store
    assert len(ls) == len(fs)
    assert set(ls) == set(fs)
    assert dict(ls.asserted.items()) == dict(fs.asserted.items())
    assert len(ls.asserted) == len(fs.asserted)
    for t in list(fs)[:50] + [("a", T, "Nothing"), ("a", T, "Cup")]:
        assert (t in ls) == (t in fs)
        assert ls.asserted.get(t) == fs.asserted.get(t)
        assert (t in ls.asserted) == (t in fs.asserted)
    for pat in PATTERNS:
        assert sorted(ls.match(*pat)) == sorted(fs.match(*pat)), pat
        assert ls.exists(*pat) == fs.exists(*pat), pat
    for x in TERMS:
        assert ls.mentions(x) == fs.mentions(x), x
        assert {p: set(v) for p, v in ls.properties(x).items()} == \
            {p: set(v) for p, v in fs.properties(x).items()}, x
        assert set(ls.predicate_values(x)) == set(fs.predicate_values(x)), x
        for p in (T, "isIn", "isAt", "rdfs:subClassOf", "rdfs:label"):
            assert set(ls.objects(x, p)) == set(fs.objects(x, p)), (x, p)
            assert set(ls.subjects(p, x)) == set(fs.subjects(p, x)), (p, x)
        key = x.lower()
        assert set(layer.named(key)) == set(full.named(key)), x
    for label in ("the cup", "table", "thing a", "thing b"):
        assert set(layer.labelled(label)) == set(full.labelled(label)), label
    assert set(layer.compiled.rules) == set(full.compiled.rules)
    assert layer.user_rules == full.user_rules


EDITS = st.lists(st.tuples(st.sampled_from(["add", "add", "retract", "rule"]),
                           st.lists(st.sampled_from(POOL), min_size=1, max_size=4),
                           st.sampled_from(RULES)),
                 min_size=1, max_size=12)


def apply(model: Model, edit) -> None:
    kind, triples, rule = edit
    if kind == "add":
        model.assert_triples(triples)
    elif kind == "retract":
        model.retract_triples(triples)
    else:
        model.add_rules([parse_rule(rule)])


@pytest.mark.slow
@settings(max_examples=150, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(EDITS)
def test_layered_model_answers_as_a_full_copy_under_random_edits(edits):
    base = base_model()
    frozen = set(base.store)
    layer, full, other = layered(base, "layer"), copied(base, "full"), layered(base, "other")
    assert_same(layer, full)
    for edit in edits:
        apply(layer, edit)
        apply(full, edit)
        assert_same(layer, full)
    assert type(layer.store) is LayeredStore and layer.store.base is base.store
    assert set(base.store) == frozen, "a layered model wrote into the shared base"
    assert set(other.store) == frozen, "a sibling model saw another model's changes"


@pytest.mark.slow
@settings(max_examples=60, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(EDITS, EDITS)
def test_flattening_midway_changes_no_answer(before, after):
    """A layered model flattened (its changes outgrew the base) goes on answering as a full copy."""
    base = base_model()
    layer, full = base.clone("layer"), copied(base, "full")
    layer.flatten_at = None
    for edit in before:
        apply(layer, edit)
        apply(full, edit)
    layer.flatten_at = -1.0          # the next edit flattens it
    for edit in after:
        apply(layer, edit)
        apply(full, edit)
        assert type(layer.store) is MemoryStore
        assert_same(layer, full)


def test_a_clone_of_a_layered_model_is_independent():
    base = base_model()
    first = layered(base, "first")
    first.assert_triples([("a", T, "Cat")])
    second = first.clone("second")
    second.flatten_at = None
    second.retract_triples([("a", T, "Cat"), ("a", "isOn", "b")])
    first.assert_triples([("b", T, "Cat")])
    assert ("a", T, "Agent") in first.store and ("a", T, "Agent") not in second.store
    assert ("b", T, "Cat") not in second.store and ("a", "isAt", "b") in first.store
    assert ("a", "isAt", "b") not in second.store


def test_an_edit_refused_past_max_inferred_leaves_a_layered_model_as_it_was():
    base = base_model()
    layer, full = layered(base, "layer"), copied(base, "full")
    for m in (layer, full):
        m.max_inferred = 5
        m.retract_triples([("a", "isOn", "b")])
        with pytest.raises(kb_client.KbError):
            m.assert_triples([("x%d" % i, T, "Cat") for i in range(4)] + [("a", "isOn", "b")])
    assert_same(layer, full)
    assert ("a", "isOn", "b") not in layer.store.asserted


# ---------------------------------------------------------------------------- the knowledge base
def stmts(i: int, n: int = 50) -> list:
    """n statements about agent i's own objects (what a speaker says about a scene)."""
    return [s for k in range(n // 2) for s in (f"obj_{i}_{k} rdf:type Cup", f"obj_{i}_{k} isOn table_{k % 5}")]


def test_agent_models_share_the_base_and_hold_their_changes_only():
    kb = kb_client.connect("embedded")
    try:
        base = kb._base.store
        kb.add(stmts(0), models=["alice"])
        kb.remove(["myself rdf:type Robot"], models=["alice"])
        store = kb._models["alice"].store
        assert type(store) is LayeredStore and store.base is base
        assert store.changes() < len(base) / 4
        assert kb.find(["?x isAt table_1"], models=["alice"])
        assert not kb.find(["?x isAt table_1"])                       # not in the robot's model
        assert kb.exist(["obj_0_0 rdf:type Artifact"], models=["alice"])
    finally:
        kb.close()


@pytest.mark.slow
def test_an_agent_model_costs_what_it_adds():
    """100 agent models given 50 statements each: before layering each copied the base
    (about 2.4 MiB with the common-sense ontology); now well under 0.4 MiB each."""
    kb = kb_client.connect("embedded")
    try:
        kb.add(stmts(-1), models=["warm_up"])
        tracemalloc.start()
        try:
            start = tracemalloc.get_traced_memory()[0]
            for i in range(100):
                kb.add(stmts(i), models=[f"agent_{i}"])
            per_model = (tracemalloc.get_traced_memory()[0] - start) / 100
        finally:
            tracemalloc.stop()
        assert per_model < 400 * 1024, f"{per_model / 1024:.0f} KiB per agent model"
        for i in range(100):
            kb.remove_model(f"agent_{i}")
    finally:
        kb.close()


def test_layered_and_copied_kbs_answer_alike(monkeypatch):
    """The same calls on a KB whose agent models are layered and on one whose models are copies."""
    def session(kb):
        out = []
        kb.add(["alice rdf:type Human", "cup_1 rdf:type Cup", "cup_1 isOn table_1", "cup_1 hasColor red",
                "cup_2 rdf:type Cup", "cup_2 hasColor blue", 'cup_1 rdfs:label "red cup"'])
        for m in ("alice", "bob"):
            kb.add(stmts(3, 20) + ["cup_1 rdf:type Cup", "cup_2 rdf:type Cup", "cup_1 hasColor red",
                                   "cup_2 hasColor blue", 'cup_2 rdfs:label "blue mug"'], models=[m])
        kb.remove(["obj_3_1 isOn table_1", "myself rdf:type Robot"], models=["alice"])
        kb.update(["cup_1 isOn shelf_1"], models=["alice"])
        for m in ("myself", "alice", "bob"):
            out.append(kb.find(["?x rdf:type Artifact"], models=[m]))
            out.append(kb.find(["?x isAt ?y"], models=[m]))
            out.append(kb.lookup("blue mug", models=[m]))
            out.append(kb.lookup("robot", models=[m]))
            out.append(kb.classesof("cup_1", models=[m]))
            out.append(kb.about("cup_1", models=[m]))
            out.append(kb.discriminate(["cup_1", "cup_2"], models=[m]))
            out.append(kb.details("cup_1", models=[m]))
            out.append(kb.check_consistency(models=[m]))
        return out
    def run(store_class):
        kb = kb_client.connect("embedded")
        try:
            out = session(kb)
            assert type(kb._models["alice"].store) is store_class
            return out
        finally:
            kb.close()
    ours = run(LayeredStore)
    monkeypatch.setattr(Model, "flatten_at", -1.0)   # every written model gets a full store at once
    theirs = run(MemoryStore)
    assert ours == theirs


KB_POOL = ["cup_1 rdf:type Cup", "cup_1 isOn table_1", "cup_1 hasColor red", "cup_1 hasColor blue",
           "table_1 rdf:type Table", "cup_2 rdf:type Cup", "cup_2 isIn cup_1", 'cup_2 rdfs:label "blue mug"',
           "cup_2 hasColor blue", "bob rdf:type Human", "bob owl:sameAs robert", "robert hasPosture standing",
           "Cup rdfs:subClassOf Furniture", "Cup rdfs:subClassOf DrinkingVessel",   # a base fact
           "myself rdf:type Robot", "Table rdfs:label \"table\"", "Cup rdfs:label \"cup\"",       # base facts
           "isOn rdfs:subPropertyOf isAt", "cup_1 rdf:type Table"]
KB_EDITS = st.lists(st.tuples(st.sampled_from(["add", "remove", "update", "safe_add", "check"]),
                              st.lists(st.sampled_from(KB_POOL), min_size=1, max_size=3)),
                    min_size=1, max_size=8)


def kb_session(edits) -> list:
    """The answers an agent's model gives along the edits (on a fresh KB)."""
    kb = kb_client.connect("embedded")
    try:
        kb.create_model("alice")
        out = []
        for kind, stmts_ in edits:
            if kind == "add":
                kb.add(stmts_, models=["alice"])
            elif kind == "remove":
                kb.remove(stmts_, models=["alice"])
            elif kind == "update":
                kb.update(stmts_, models=["alice"])
            elif kind == "safe_add":
                out.append(kb.revise(stmts_, {"method": "safe_add", "models": ["alice"]}))
            else:
                out.append(kb.check(stmts_, models=["alice"]))
            store = kb._models["alice"].store
            out.append((set(store), dict(store.asserted.items())))
            out.append([kb.find(["?x isAt ?y"], models=["alice"]), kb.find(["?x rdf:type Artifact"], models=["alice"]),
                        kb.about("cup_1", models=["alice"]), kb.about("Cup", models=["alice"])])
            out.append(kb.lookup("cup", models=["alice"]) + kb.lookup("blue mug", models=["alice"]))
            out.append(kb.classesof("cup_1", models=["alice"]))
            out.append(kb.check_consistency(models=["alice"]))
        return out
    finally:
        kb.close()


@pytest.mark.slow
@settings(max_examples=40, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(KB_EDITS)
def test_a_layered_agent_model_answers_as_a_copied_one_through_the_kb(edits):
    """add, remove (base facts too), update of functional properties, safe_add and check on an agent's
    model over the common-sense ontology: the same answers as when the model holds a full copy."""
    ours = kb_session(edits)
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(Model, "flatten_at", -1.0)
        theirs = kb_session(edits)
    assert ours == theirs


def test_a_snapshot_keeps_an_agent_models_changes_only(tmp_path):
    path = str(tmp_path / "kb")
    kb = kb_client.connect("embedded", persist=path)
    kb.add(stmts(1), models=["alice"])
    kb.remove(["myself rdf:type Robot"], models=["alice"])
    kb.addrules(["Cup(?x) -> Thing2(?x)"], models=["alice"])
    expected = kb.find(["?s ?p ?o"], models=["alice"])
    state = kb._state()["models"]["alice"]
    assert isinstance(state, dict) and len(state["added"]) < len(kb._base.store) / 4
    kb.close()                                    # a clean stop writes a snapshot
    snapshot = os.path.getsize(os.path.join(path, "snapshot.pickle"))
    kb = kb_client.connect("embedded", persist=path)
    try:
        store = kb._models["alice"].store
        assert type(store) is LayeredStore and store.base is kb._base.store
        assert kb.find(["?s ?p ?o"], models=["alice"]) == expected
        assert not kb.exist(["myself rdf:type Robot"], models=["alice"])
        assert kb.exist(["obj_1_1 rdf:type Thing2"], models=["alice"])
        kb.add(["obj_1_99 rdf:type Cup"], models=["alice"])
        assert kb.exist(["obj_1_99 rdf:type Thing2"], models=["alice"])
    finally:
        kb.close()
    assert snapshot < 200_000, f"snapshot of {snapshot} bytes for two small models"


if __name__ == "__main__":
    sys.exit(pytest.main([__file__, "-q"]))
