"""The shipped common-sense ontology and oro.owl as an extra ontology."""

import threading

import pytest

import kb_client
from kb_helpers import ORO_OWL

needs_oro = pytest.mark.needs(file=ORO_OWL)


def test_commonsense_loads_and_reasons(make_kb):
    kb = make_kb(ontologies=(), commonsense=True)
    assert kb.check_consistency()["consistent"], kb.check_consistency()["explanation"]
    assert kb.exist(["myself rdf:type Robot", "myself rdf:type Agent"])
    kb.add(["bottle1 rdf:type Bottle", "bottle1 isOn table1", "bob rdf:type Human"])
    assert kb.exist(["bottle1 rdf:type Container", "bottle1 isAt table1"])
    assert "bob" in kb.models()
    assert kb.lookup("bottle")[0][0] == "Bottle"


def test_commonsense_is_the_default(make_kb):
    kb = kb_client.connect("embedded")
    try:
        assert kb.exist(["Bottle rdfs:subClassOf ?c"])
    finally:
        kb.close()


@needs_oro
def test_oro_owl_as_extra_ontology(make_kb):
    kb = make_kb(ontologies=(ORO_OWL,))
    assert kb.check_consistency()["consistent"]
    kb.add(["b1 rdf:type Bottle", "bob rdf:type Human"])
    # class hierarchy, hasValue restriction of the Bottle definition, agent models
    assert kb.exist(["b1 rdf:type Container", "b1 rdf:type Tableware", "b1 hasShape cylinderShape"])
    assert "cyc:SpatialThing" in kb.classesof("b1")
    assert "bob" in kb.models()
    assert kb.lookup("bottle")[0] == ["Bottle", "class"]
    # its SWRL rule (standard RDF encoding) is compiled and applied
    kb.add(["box1 contains x", "box2 contains y", "x owl:differentFrom y"])
    assert kb.exist(["box1 owl:differentFrom box2"])


@needs_oro
def test_oro_owl_loaded_at_run_time(kb):
    kb.add("b1 rdf:type Bottle")
    kb.load(ORO_OWL)
    assert kb.exist(["b1 hasShape cylinderShape"])


def test_concurrent_writers_and_readers(kb):
    """Several threads adding and querying at once: nothing lost, no exception."""
    errors = []

    def worker(k):
        try:
            for i in range(50):
                kb.add([f"obj_{k}_{i} rdf:type Bottle", f"obj_{k}_{i} isOn table_{k}"])
                kb.find([f"?x isAt table_{k}", "?x rdf:type Container"])
        except Exception as err:  # pragma: no cover - reported below
            errors.append(err)

    threads = [threading.Thread(target=worker, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    assert len(kb.find(["?x isAt ?t", "?x rdf:type Container"])) == 200
