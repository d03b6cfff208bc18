"""The field's own client, pykb 2.5 from PyPI (module ``kb``), against dialogs-kb unchanged."""

import queue

import pytest

kb_module = pytest.importorskip("kb", reason="pykb is a test dependency (pip install pykb)")

from kbserver_helpers import commonsense_server  # noqa: F401 - fixtures

pytestmark = pytest.mark.timeout(120)


@pytest.fixture
def pykb(commonsense_server):
    client = kb_module.KB("127.0.0.1", commonsense_server.port)
    yield client
    client.close()


def test_pykb_builds_its_proxies_from_methods(pykb):
    assert "dialogs-kb" in pykb.hello()
    for name in ("add", "find", "lookup", "server_subscribe", "findForAgent", "discriminate", "revise"):
        assert callable(getattr(pykb, name))


def test_add_find_lookup(pykb):
    pykb.add(["pk_banana rdf:type Banana", "pk_banana hasColor yellow"])
    assert pykb.find(["?x rdf:type Fruit"], ["?x"]) == [{"x": "pk_banana"}]  # inferred
    assert pykb.find(["pk_banana hasColor ?c"]) == [{"c": "yellow"}]
    assert ["pk_banana", "instance"] in pykb.lookup("pk_banana")
    assert ["Banana", "class"] in pykb.lookup("banana")  # by label, case-insensitive


def test_sugar(pykb):
    pykb += "pk_cup rdf:type Cup"
    pykb += ["pk_cup isOn pk_table", "pk_table rdf:type Table"]
    assert "pk_cup isOn pk_table" in pykb
    assert "pk_cup isOn pk_shelf" not in pykb
    assert "pk_cup" in pykb and "no_such_thing_at_all" not in pykb
    assert pykb["* isOn pk_table"] == [{"var1": "pk_cup"}]  # as knowledge_core answers pykb
    assert pykb[["?o isOn ?t", "?t rdf:type Table"]] == [{"o": "pk_cup", "t": "pk_table"}]
    assert "pk_cup" in pykb["pk_cup"]
    pykb -= ["pk_cup isOn pk_table"]
    assert "pk_cup isOn pk_table" not in pykb


def test_subscribe_with_a_callback(pykb):
    got = queue.Queue()
    evt = pykb.subscribe(["?x rdf:type Fruit"], got.put)
    assert isinstance(evt, str)
    pykb += ["pk_apple rdf:type Apple"]
    assert got.get(timeout=5) == [{"x": "pk_apple"}]


def test_polled_events(pykb):
    evt = pykb.subscribe(["?x isOn pk_desk"])
    pykb += ["pk_pen isOn pk_desk"]
    assert pykb.events.get(timeout=5) == (evt, [{"x": "pk_pen"}])


def test_models(pykb):
    pykb.update(["pk_box rdf:type Box"], ["pk_human"])
    assert pykb.find(["?x rdf:type Box"], ["?x"], ["pk_human"]) == [{"x": "pk_box"}]
    assert pykb.find(["?x rdf:type Box"], ["?x"]) == []  # not in the robot's model
    assert pykb.exist(["pk_box rdf:type Box"], ["pk_human"])
    got = queue.Queue()
    pykb.subscribe(["?x isIn pk_box"], got.put, models=["pk_human"])
    pykb.add(["pk_ball isIn pk_box"], ["pk_human"])
    assert got.get(timeout=5) == [{"x": "pk_ball"}]
    assert "pk_human" in pykb.listAgents()


def test_errors_reach_pykb_as_kberror(pykb):
    with pytest.raises(kb_module.KbError, match="KbError"):
        pykb.add(["only two"])
    with pytest.raises(kb_module.KbError, match="WrongArguments"):
        pykb.find()
    assert "dialogs-kb" in pykb.hello()  # still connected
