"""RemoteKB against a real knowledge_core 2.8.10 server (PyPI ``knowledgecore``), the field's KB.

Peer quirks these tests account for: models it creates on first use start without the
ontology; ``clear()`` drops the ontology too; a one-shot subscription is discarded at the next
update even when that update did not match; it only infers with the optional ``reasonable``
reasoner installed (inference assertions are skipped without it).
"""

import queue

import pytest

import kb_client
from kb_client import KbError

from kbserver_helpers import MINI, start_knowledgecore

pytest.importorskip("knowledge_core", reason="knowledgecore is a test dependency")
pytestmark = pytest.mark.timeout(120)


@pytest.fixture(scope="module")
def peer():
    proc = start_knowledgecore(MINI)
    yield proc
    proc.stop()


@pytest.fixture(scope="module")
def reasoner(peer):
    """Does the peer reason? Its READY line says so."""
    return "reasoner=True" in peer.ready_line


@pytest.fixture
def kc(peer):
    kb = kb_client.connect(peer.address, timeout=30)
    yield kb
    kb.close()


def test_identifies_the_peer(kc):
    assert "KnowledgeCore" in kc.hello()
    assert kc.peer == "knowledge_core"


def test_add_find_exist(kc):
    assert kc.add(["kc_cup1 rdf:type Bottle", "kc_cup1 isOn kc_table1", 'kc_cup1 hasName "Cuppy"',
                   "kc_cup1 hasAge 3"]) is True
    assert kc.find(["kc_cup1 isOn ?t"]) == [{"t": "kc_table1"}]
    assert kc.find(["?x isOn kc_table1"], vars=["x"]) == [{"x": "kc_cup1"}]
    assert kc.find(["kc_cup1 hasName ?n"]) == [{"n": "Cuppy"}]  # literals as Python values
    assert kc.find(["kc_cup1 hasAge ?n"]) == [{"n": 3}]
    assert kc.find(["* isOn kc_table1"]) == [{"var1": "kc_cup1"}]
    assert kc.find(["kc_cup1 isOn kc_table1"]) == [{}]
    assert kc.find(["kc_cup1 isOn kc_nowhere"]) == []
    assert kc.exist(["kc_cup1 isOn kc_table1"]) and not kc.exist(["kc_cup1 isOn kc_nowhere"])
    assert "kc_cup1 isOn kc_table1" in kc and "kc_cup1" in kc
    assert kc["?x isOn kc_table1"] == ["kc_cup1"]


def test_inference_through_its_reasoner(kc, reasoner):
    if not reasoner:
        pytest.skip("knowledge_core infers only with the optional 'reasonable' package installed")
    kc.add(["kc_b2 rdf:type Bottle", "kc_b2 isOn kc_t2"])
    assert kc.find(["?x rdf:type Container"]) and {"x": "kc_b2"} in kc.find(["?x rdf:type Container"])
    assert kc.exist(["kc_b2 isAt kc_t2"])  # subPropertyOf
    assert "Container" in kc.classesof("kc_b2")
    assert "kc_b2" in kc.instancesof("Artifact")
    assert "Bottle" in kc.subclassesof("Container") and "Container" not in kc.subclassesof("Container")
    assert "Artifact" in kc.superclassesof("Bottle")


def test_remove_update_lookup_about_label(kc):
    kc.add(["kc_r1 isOn kc_t3", "kc_r1 hasColor red"])
    kc.update(["kc_r1 hasColor blue"])  # hasColor is functional in the mini ontology
    assert kc.remove(["kc_r1 isOn kc_t3"]) is True
    assert not kc.exist(["kc_r1 isOn kc_t3"])
    assert kc.lookup("kc_r1") == [["kc_r1", "instance"]]
    assert "kc_r1 hasColor blue" in kc.about("kc_r1")
    assert kc.label("red")["default"] == "red" and kc.label("red")["fr"] == "rouge"
    assert kc.details("kc_r1")["type"] == "instance"


def test_models_start_without_the_ontology(kc, reasoner):
    kc.add(["kc_m1 rdf:type Bottle"], models=["kc_bob"])
    assert kc.find(["?x rdf:type Bottle"], models=["kc_bob"]) == [{"x": "kc_m1"}]
    assert {"x": "kc_m1"} not in kc.find(["?x rdf:type Bottle"])  # not in the robot's model
    if reasoner:  # peer quirk: the new model has no ontology, hence no Bottle -> Container
        assert kc.find(["?x rdf:type Container"], models=["kc_bob"]) == []
    assert kc.create_model("kc_carol") is True


def test_subscribe_and_events(kc):
    got = queue.Queue()
    kc.subscribe(["?x isOn kc_t4"], got.put)
    kc.add(["kc_e1 isOn kc_t4"])
    assert got.get(timeout=5) == [{"x": "kc_e1"}]
    polled = kc.subscribe(["?x hasName ?n", "?x isOn kc_t5"])
    kc.add(["kc_e2 isOn kc_t5", 'kc_e2 hasName "E2"'])
    assert kc.events.get(timeout=5) == (polled, [{"x": "kc_e2", "n": "E2"}])


def test_one_shot_subscription_dies_at_the_next_update(kc):
    got = queue.Queue()
    kc.subscribe(["?x isOn kc_t6"], got.put, one_shot=True)
    kc.add(["kc_unrelated isOn kc_elsewhere"])  # peer quirk: this kills the one-shot event
    kc.add(["kc_e3 isOn kc_t6"])
    with pytest.raises(queue.Empty):
        got.get(timeout=0.5)


def test_sparql(kc):
    kc.add(["kc_s1 isOn kc_t7"])
    assert kc.sparql("SELECT ?x WHERE { ?x :isOn :kc_t7 . }") == [{"x": "kc_s1"}]
    assert kc.sparql("ASK { :kc_s1 :isOn :kc_t7 . }") is True


@pytest.mark.parametrize("call", [
    lambda kb: kb.check(["a isOn b"]), lambda kb: kb.check_consistency(),
    lambda kb: kb.discriminate(["a", "b"]), lambda kb: kb.differences("a", "b"),
    lambda kb: kb.similarities("a", "b"), lambda kb: kb.common_ancestors("a", "b"),
    lambda kb: kb.first_different_ancestors("a", "b"),
    lambda kb: kb.addrules(["Bottle(?x) -> Container(?x)"]), lambda kb: kb.models(),
    lambda kb: kb.remove_model("x"), lambda kb: kb.reset(), lambda kb: kb.save("/tmp/x.ttl"),
    lambda kb: kb.safe_add(["a isOn b"]), lambda kb: kb.revise(["a isOn b"], {"method": "safe_update"}),
    lambda kb: kb.find(["?x isOn ?y"], constraints=["?x != :a"]),
    lambda kb: kb.classesof("a", direct=True), lambda kb: kb.instancesof("A", direct=True),
])
def test_what_knowledge_core_lacks_is_a_clear_error(kc, call):
    with pytest.raises(KbError, match="knowledge_core server at .* has no"):
        call(kc)
    assert "KnowledgeCore" in kc.hello()


def test_peer_errors_come_back_as_kberror(kc):
    with pytest.raises(KbError, match="invalid syntax"):
        kc.add(["only two"])
    assert "KnowledgeCore" in kc.hello()


def test_clear_drops_the_ontology_too():
    proc = start_knowledgecore(MINI)
    try:
        kb = kb_client.connect(proc.address, timeout=30)
        assert kb.lookup("Bottle")
        kb.add(["kc_c1 isOn kc_t8"])
        assert kb.clear() is True
        assert kb.find(["?x isOn ?y"]) == []
        assert kb.lookup("Bottle") == []  # peer quirk: the ontology went with it
        kb.close()
    finally:
        proc.stop()
