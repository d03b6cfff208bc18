"""Every method of the KB API on the embedded KB: shapes, read-your-writes, atomicity, sugar."""


import pytest

from kb_client import KB, KbError
import kb_client


def test_connect_and_service(kb):
    assert isinstance(kb, KB)
    assert "kb_client" in kb.hello()
    methods = kb.methods()
    for name in ("add", "find", "revise", "discriminate", "subscribe", "check_consistency"):
        assert any(m.startswith(name + "(") for m in methods)


def test_connect_errors():
    with pytest.raises(KbError):
        kb_client.connect("nonsense")
    with pytest.raises(KbError):
        kb_client.connect("embedded", ontologies=["/no/such/file.ttl"], commonsense=False)


def test_add_find_read_your_writes(kb):
    assert kb.add(["cup1 rdf:type Bottle", "cup1 isOn table1"]) is True
    assert kb.find(["?x rdf:type Container"]) == [{"x": "cup1"}]
    assert kb.find(["?x isAt ?y"]) == [{"x": "cup1", "y": "table1"}]
    assert kb.find(["?x isAt ?y"], vars=["?y"]) == [{"y": "table1"}]
    assert kb.find(["?x isAt ?y"], vars=["x"]) == [{"x": "cup1"}]


def test_find_shapes(kb):
    kb.add(["a1 isOn t", "a2 isOn t", "a3 isOn u", 'a1 hasAge 3', 'a2 hasAge 12', 'a1 hasName "Ann"'])
    # deterministic order, duplicates removed
    assert kb.find(["?x isOn *"]) == [{"x": "a1"}, {"x": "a2"}, {"x": "a3"}]
    # only anonymous variables: named var1, var2
    assert kb.find(["* isOn u"]) == [{"var1": "a3"}]
    # no variable: [{}] if true, [] otherwise
    assert kb.find(["a1 isOn t"]) == [{}]
    assert kb.find(["a1 isOn u"]) == []
    # literals as Python values
    assert kb.find(["a1 hasAge ?n"]) == [{"n": 3}]
    assert kb.find(["a1 hasName ?n"]) == [{"n": "Ann"}]
    # unknown selected variable
    with pytest.raises(KbError):
        kb.find(["?x isOn t"], vars=["?nope"])


def test_find_constraints(kb):
    kb.add(["a1 hasAge 3", "a2 hasAge 12", "a3 hasAge 40", 'a1 hasName "Ann"', 'a2 hasName "Bob"'])
    assert kb.find(["?x hasAge ?n"], ["?x"], constraints=["?n > 10"]) == [{"x": "a2"}, {"x": "a3"}]
    assert kb.find(["?x hasAge ?n"], ["?x"], constraints=["?n > 10 && ?n < 20"]) == [{"x": "a2"}]
    assert kb.find(["?x hasAge ?n"], ["?x"], constraints=["?n < 5 || ?n > 30"]) == [{"x": "a1"}, {"x": "a3"}]
    assert kb.find(["?x hasAge ?n"], ["?x"], constraints=["!(?n = 3)"]) == [{"x": "a2"}, {"x": "a3"}]
    assert kb.find(["?x hasAge ?n"], ["?x"], constraints=["?x != :a1"]) == [{"x": "a2"}, {"x": "a3"}]
    assert kb.find(["?x hasName ?n"], ["?x"], constraints=["regex(str(?n), '^b', 'i')"]) == [{"x": "a2"}]
    assert kb.find(["?x ?p ?v", "?x hasName *"], ["?v"], constraints=["isLiteral(?v)", "?p = :hasAge"]) == \
        [{"v": 3}, {"v": 12}]
    assert kb.find(["?x hasAge ?n"], ["?x"], constraints=["isURI(?x)", "?n = 40"]) == [{"x": "a3"}]
    assert kb.find(["?x hasName ?n"], ["?x"], constraints=["strstarts(lcase(?n), 'an')"]) == [{"x": "a1"}]
    assert kb.find(["?x hasName ?n"], ["?x"], constraints=["contains(?n, 'o') && strlen(?n) = 3"]) == [{"x": "a2"}]
    assert kb.find(["?x hasAge ?n"], ["?x"], constraints=["?n * 2 - 1 = 23"]) == [{"x": "a2"}]
    assert kb.find(["?x hasAge ?n"], ["?x"], constraints=["?n > 'abc'"]) == []      # type error: false
    assert kb.find(["?x hasAge ?n"], ["?x"], constraints=["regex(str(?x), 'a[12]$')"]) == [{"x": "a1"}, {"x": "a2"}]
    # a construct the native evaluator lacks (a cast) goes through rdflib's SPARQL engine
    assert kb.find(["?x hasAge ?n"], ["?x"], constraints=["xsd:integer(str(?n)) >= 12"]) == [{"x": "a2"}, {"x": "a3"}]
    for bad in ["?n > 3) } ?s ?p ?o {", "?n >", "", "(?n > 3"]:
        with pytest.raises(KbError):
            kb.find(["?x hasAge ?n"], constraints=[bad])


def test_exist_and_contains(kb):
    kb.add("cup1 rdf:type Bottle")
    assert kb.exist(["cup1 rdf:type Artifact"])
    assert kb.exist(["?x rdf:type Artifact", "?x rdf:type Tableware"])
    assert not kb.exist(["cup1 rdf:type Human"])
    assert "cup1 rdf:type Container" in kb
    assert "cup1 rdf:type Table" not in kb
    assert "bottle" in kb          # lookup by label
    assert "unknown thing" not in kb


def test_sugar(kb):
    kb += "bob rdf:type Human"
    kb += ["bob looksAt cup1", "bob hasColor red"]
    assert kb["* rdf:type Agent"] == ["bob", "myself"]
    assert kb[["?a looksAt ?o", "?a rdf:type Human"]] == [{"a": "bob", "o": "cup1"}]
    assert kb["* looksAt *"] == [{"var1": "bob", "var2": "cup1"}]
    assert kb["bouteille"] == ["Bottle"]
    kb += "bob hasColor blue"      # += is update: functional property replaced
    assert kb["bob hasColor ?c"] == ["blue"]
    kb -= ["bob looksAt cup1"]
    assert kb["?a looksAt ?o"] == []
    kb.add("alice rdf:type Human", models=["bob"])
    assert kb["?h rdf:type Human", ["bob"]] == ["alice"]


def test_remove_and_patterns(kb):
    kb.add(["cup1 isOn t1", "cup2 isOn t1", "cup3 isOn t2"])
    assert kb.remove("cup1 isOn t1") is True
    assert kb.find(["?x isAt t1"]) == [{"x": "cup2"}]
    kb.remove(["* isOn t2"])
    assert kb.find(["?x isAt *"]) == [{"x": "cup2"}]
    kb.remove("nothing isOn t1")   # absent: silently skipped
    kb.remove("cup2 isAt t1")       # only inferred: cannot be removed
    assert kb.exist(["cup2 isAt t1"])


def test_update(kb):
    kb.add(["bob hasColor red", "bob looksAt a"])
    kb.update(["bob hasColor blue", "bob looksAt b"])
    assert kb.find(["bob hasColor ?c"]) == [{"c": "blue"}]       # functional: replaced
    assert kb.find(["bob looksAt ?o"]) == [{"o": "a"}, {"o": "b"}]  # not functional: added
    kb.update("bob hasAge 4")
    kb.update("bob hasAge 5")
    assert kb.find(["bob hasAge ?n"]) == [{"n": 5}]


def test_revise_shapes(kb):
    r = kb.revise(["bob hasColor red"], {"method": "add"})
    assert r == {"added": ["bob hasColor red"], "removed": [], "rejected": []}
    r = kb.revise(["bob hasColor blue"], {"method": "update"})
    assert r["added"] == ["bob hasColor blue"] and r["removed"] == ["bob hasColor red"]
    r = kb.revise(["bob hasColor red", "bob looksAt x"], {"method": "safe_add"})
    assert r["added"] == ["bob looksAt x"]
    assert r["rejected"][0][0] == "bob hasColor red" and "functional" in r["rejected"][0][1]
    r = kb.revise(["bob hasColor red"], {"method": "safe_update"})
    assert r["added"] == ["bob hasColor red"] and r["removed"] == ["bob hasColor blue"]
    r = kb.revise(["bob looksAt *"], {"method": "retract"})
    assert r["removed"] == ["bob looksAt x"]
    r = kb.revise(["cat1 rdf:type Human"], {"method": "add", "models": ["alice"], "lifespan": "long_term"})
    assert kb.exist(["cat1 rdf:type Human"], models=["alice"]) and not kb.exist(["cat1 rdf:type Human"])
    with pytest.raises(KbError):
        kb.revise(["a b c"], {"method": "explode"})
    with pytest.raises(KbError):
        kb.revise(["a b c"], "add")


def test_atomic_bad_input(kb):
    before = kb.about("cup1")
    for bad in (["cup1 isOn t1", 'a b "c" } . <x> <y> <z>'],
                ["cup1 isOn t1", "a b"],
                ["cup1 isOn t1", 'x y "unbalanced'],
                ["cup1 isOn t1", "x {y} z"],
                ["cup1 isOn t1", "?x isOn t1"],
                ["cup1 isOn t1", "unknown:x y z"],
                ["cup1 isOn t1", "x y " + "z" * 100000 + " w"],
                ["cup1 isOn t1", 42]):
        for method in (kb.add, kb.update, kb.check, kb.safe_add):
            with pytest.raises(KbError):
                method(bad)
        with pytest.raises(KbError):
            kb.revise(bad, {"method": "safe_add"})
    with pytest.raises(KbError, match="<x> <y> <z>"):
        kb.add(['a b "c" } . <x> <y> <z>'])
    assert kb.about("cup1") == before
    assert not kb.exist(["cup1 isOn t1"])
    with pytest.raises(KbError):
        kb.add("a b c", lifespan=-1)
    with pytest.raises(KbError):
        kb.add("a b c", lifespan="forever-ish")
    with pytest.raises(KbError):
        kb.add("a b c", models=[" "])
    assert not kb.exist(["a b c"])
    with pytest.raises(KbError):
        kb.find(["?x isOn"])
    with pytest.raises(KbError):
        kb.lookup(None)


def test_lookup_finds_a_class_used_but_never_declared(kb):
    """A class known only from an rdf:type statement is still looked up (regression: it raised TypeError)."""
    kb.add(["sink_1 rdf:type Sink"])
    assert kb.lookup("Sink") == [["Sink", "class"]]
    assert kb.lookup("sink_1") == [["sink_1", "instance"]]


def test_lookup_label_about_details(kb):
    kb.add(["cup1 rdf:type Bottle", 'cup1 rdfs:label "blue cup"', 'cup1 rdfs:label "tasse bleue"@fr',
            "cup1 isOn table1"])
    assert kb.lookup("bottle") == [["Bottle", "class"]]
    assert kb.lookup("BOUTEILLE") == [["Bottle", "class"]]   # case-insensitive, any language
    assert kb.lookup("Blue Cup") == [["cup1", "instance"]]
    assert kb.lookup("tasse bleue") == [["cup1", "instance"]]
    assert kb.lookup("cup1") == [["cup1", "instance"]]
    assert kb.lookup("isOn") == [["isOn", "object_property"]]
    assert kb.lookup("isVisible") == [["isVisible", "datatype_property"]]
    assert kb.lookup("nothing like this") == []
    assert kb.label("cup1") == {"default": "blue cup", "fr": "tasse bleue"}
    assert kb.label("red") == {"default": "red", "fr": "rouge"}
    assert kb.label("table1") == {"default": "table1"}
    about = kb.about("cup1")
    assert "cup1 isOn table1" in about and "cup1 isAt table1" in about and "cup1 rdf:type Container" in about
    assert about == sorted(about)
    d = kb.details("Bottle")
    assert d["id"] == "Bottle" and d["type"] == "class"
    parents = [v["id"] for a in d["attributes"] if a["id"] == "superClasses" for v in a["values"]]
    assert parents == ["Container", "Tableware"]
    d = kb.details("cup1")
    assert d["type"] == "instance"
    assert [v["id"] for v in d["attributes"][0]["values"]] == ["Bottle"]


def test_taxonomy(kb):
    kb.add(["cup1 rdf:type Bottle", "bob rdf:type Human"])
    assert kb.classesof("cup1") == ["Artifact", "Bottle", "Container", "SpatialThing", "Tableware"]
    assert kb.classesof("cup1", direct=True) == ["Bottle"]
    assert kb.instancesof("Artifact") == ["cup1"]
    assert kb.instancesof("Artifact", direct=True) == []
    assert kb.instancesof("Agent") == ["bob", "myself"]
    assert kb.subclassesof("Artifact", direct=True) == ["Container", "Table", "Tableware"]
    assert "Bottle" in kb.subclassesof("Artifact")
    assert kb.superclassesof("Bottle") == ["Artifact", "Container", "SpatialThing", "Tableware"]
    assert kb.superclassesof("Bottle", direct=True) == ["Container", "Tableware"]


def test_models(kb):
    assert kb.models() == ["myself"]
    kb.add("cup1 isOn table1", models=["alice"])        # naming a model creates it
    assert "alice" in kb.models()
    assert kb.exist(["cup1 isAt table1"], models=["alice"])
    assert not kb.exist(["cup1 isOn table1"])
    assert kb.exist(["Bottle rdfs:subClassOf Container"], models=["alice"])  # initial ontologies
    assert kb.create_model("carol") is True and "carol" in kb.models()
    kb.add("x isOn y", models=["all"])
    assert all(kb.exist(["x isOn y"], models=[m]) for m in kb.models())
    assert kb.find(["?a isOn ?b"], models=["all"]) == [{"a": "cup1", "b": "table1"}, {"a": "x", "b": "y"}]
    assert kb.exist(["x isOn y"], models="default")
    assert kb.remove_model("carol") is True and "carol" not in kb.models()
    with pytest.raises(KbError):
        kb.remove_model("myself")
    with pytest.raises(KbError):
        kb.remove_model("nobody")


def test_perspectives_are_independent(kb):
    kb.add("cup1 isVisible true")
    kb.add("cup1 isVisible false", models=["bob"])
    assert kb.find(["cup1 isVisible ?v"]) == [{"v": True}]
    assert kb.find(["cup1 isVisible ?v"], models=["bob"]) == [{"v": False}]


def test_agent_models_created_automatically(kb):
    kb.add("bob rdf:type Agent")                # asserted Agent
    kb.add("alice rdf:type Human")              # inferred Agent (Human subClassOf Agent)
    kb.add("r2d2 rdf:type Robot", models=["bob"])  # only the robot's model creates models
    assert "bob" in kb.models() and "alice" in kb.models()
    assert "r2d2" not in kb.models()
    kb.add("Droid rdfs:subClassOf Agent")
    kb.add("c3po rdf:type Droid")               # inferred through a run-time TBox change
    assert "c3po" in kb.models()
    assert kb.exist(["Human rdfs:subClassOf Agent"], models=["alice"])


def test_reset_and_clear(kb):
    kb.add(["cup1 rdf:type Bottle", "bob rdf:type Human"])
    kb.addrules("looksAt(?a, ?o) -> focusesOn(?a, ?o)")
    assert "bob" in kb.models()
    kb.reset()
    assert kb.models() == ["myself"]
    assert not kb.exist(["cup1 rdf:type Bottle"])
    assert kb.exist(["Bottle rdfs:subClassOf Container"])
    kb.add("bob looksAt x")
    assert not kb.exist(["bob focusesOn x"])    # rules dropped
    kb.add("cup1 isOn t", models=["alice"])
    kb.add("cup1 isOn t")
    kb.reset(["alice"])
    assert not kb.exist(["cup1 isOn t"], models=["alice"]) and kb.exist(["cup1 isOn t"])
    kb.clear()
    assert kb.models() == ["myself"]
    assert not kb.exist(["Bottle rdfs:subClassOf Container"])
    assert kb.find(["?s ?p ?o"]) == []
    kb.create_model("newcomer")
    assert kb.find(["?s ?p ?o"], models=["newcomer"]) == []   # new models start empty too
    kb.reset()                                                # reset: initial ontologies again
    assert kb.exist(["Bottle rdfs:subClassOf Container"])


def test_load_save_sparql(kb, tmp_path):
    kb.add(["cup1 rdf:type Bottle", 'cup1 rdfs:label "my cup"@en', "cup1 hasAge 3"])
    for ext in ("ttl", "owl", "nt"):
        path = str(tmp_path / ("out." + ext))
        assert kb.save(path) is True
        other = kb_client.connect("embedded", commonsense=False)
        try:
            other.load(path)
            assert other.exist(["cup1 rdf:type Container", "cup1 hasAge 3"])
            assert other.lookup("my cup") == [["cup1", "instance"]]
        finally:
            other.close()
    rows = kb.sparql("SELECT ?c WHERE { :cup1 rdf:type ?c . ?c rdfs:subClassOf :Artifact } ORDER BY ?c")
    assert rows == [{"c": "Bottle"}, {"c": "Container"}, {"c": "Tableware"}]
    assert kb.sparql("ASK { :cup1 rdf:type :SpatialThing }") is True
    kb.add("cup1 isOn t")
    assert kb.sparql("ASK { :cup1 :isAt :t }") is True   # cache refreshed after a change
    with pytest.raises(KbError):
        kb.sparql("SELECT WHERE {")
    with pytest.raises(KbError):
        kb.load(str(tmp_path / "missing.ttl"))
    bad = tmp_path / "bad.ttl"
    bad.write_text("this is { not rdf")
    with pytest.raises(KbError):
        kb.load(str(bad))


def test_load_sniffs_the_format(kb, tmp_path):
    ttl = tmp_path / "scene.data"
    ttl.write_text("@prefix : <http://kb.openrobots.org#> .\n:box1 a :Container .\n")
    xml = tmp_path / "scene2.data"
    xml.write_text('<?xml version="1.0"?><rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#">'
                   '<rdf:Description rdf:about="http://kb.openrobots.org#box2">'
                   '<rdf:type rdf:resource="http://kb.openrobots.org#Bottle"/></rdf:Description></rdf:RDF>')
    kb.load(str(ttl))
    kb.load(str(xml))
    assert kb.exist(["box1 rdf:type Artifact", "box2 rdf:type Tableware"])


def test_load_into_model(kb, tmp_path):
    path = tmp_path / "scene.ttl"
    path.write_text("@prefix : <http://kb.openrobots.org#> .\n:box1 a :Container ; :isOn :table1 .\n")
    kb.load(str(path), models=["bob"])
    assert kb.exist(["box1 isAt table1"], models=["bob"]) and not kb.exist(["box1 isAt table1"])


def test_close(make_kb):
    kb = make_kb()
    kb.close()
    kb.close()  # idempotent
    with pytest.raises(KbError):
        kb.add("a b c")


def test_commonsense_missing_is_a_clear_error(monkeypatch):
    from kb_client import embedded
    monkeypatch.setattr(embedded, "COMMONSENSE", "/no/such/commonsense.ttl")
    with pytest.raises(KbError, match="common-sense ontology"):
        kb_client.connect("embedded")
