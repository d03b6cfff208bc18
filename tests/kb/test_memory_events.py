"""Memory profiles (lifespans) and events (subscriptions)."""

import time

import pytest

from kb_helpers import Collector, wait_for
from kb_client import KbError, MEMORY_PROFILES
from kb_client.api import lifespan_seconds


def test_profiles():
    assert MEMORY_PROFILES == {"short_term": 10.0, "episodic": 300.0, "long_term": 0.0}
    assert lifespan_seconds("short_term") == 10 and lifespan_seconds("episodic") == 300
    assert lifespan_seconds("long_term") == 0 and lifespan_seconds(2.5) == 2.5
    with pytest.raises(KbError):
        lifespan_seconds("eternity")


def test_statement_and_consequences_expire(kb):
    kb.add(["cup1 rdf:type Bottle", "bob rdf:type Human"])
    kb.add(["bob rdf:type ActiveConcept", "cup1 isOn table1"], lifespan=0.3)
    kb.add("cup2 isOn table1", lifespan="short_term")
    assert kb.exist(["cup1 isAt table1", "bob rdf:type ActiveConcept"])
    assert wait_for(lambda: not kb.exist(["cup1 isOn table1"]), timeout=3)
    assert not kb.exist(["cup1 isAt table1"])           # consequence gone too
    assert not kb.exist(["bob rdf:type ActiveConcept"])
    assert kb.exist(["cup1 rdf:type Bottle", "cup2 isAt table1"])   # permanent / 10 s ones stay


def test_readding_permanently_cancels_expiry(kb):
    kb.add("cup1 isOn table1", lifespan=0.2)
    kb.add("cup1 isOn table1")
    time.sleep(0.6)
    assert kb.exist(["cup1 isOn table1"])


def test_lifespan_in_agent_model_and_revise(kb):
    kb.revise(["cup1 isOn table1"], {"method": "add", "models": ["bob"], "lifespan": 0.2})
    assert kb.exist(["cup1 isOn table1"], models=["bob"])
    assert wait_for(lambda: not kb.exist(["cup1 isAt table1"], models=["bob"]), timeout=3)


def test_event_on_asserted_and_inferred_match(kb):
    got = Collector()
    eid = kb.subscribe(["?x rdf:type Container", "?x isAt table1"], got)
    assert isinstance(eid, str)
    kb.add("cup1 rdf:type Bottle")
    assert got.empty_after(0.1)                         # only half of the pattern holds
    kb.add("cup1 isOn table1")                         # Container and isAt are both inferred
    assert got.get() == [{"x": "cup1"}]
    kb.add(["cup1 isOn table1", "cup1 rdf:type Container"])   # no new binding: no event
    assert got.empty_after(0.2)
    kb.add(["cup2 rdf:type Bottle", "cup2 isOn table1", "cup3 rdf:type Bottle", "cup3 isOn table1"])
    assert got.get() == [{"x": "cup2"}, {"x": "cup3"}]  # one delivery per update, each binding once


def test_binding_delivered_again_after_it_stopped_holding(kb):
    got = Collector()
    kb.subscribe(["?h isVisible true"], got)
    kb.add("bob isVisible true")
    assert got.get() == [{"h": "bob"}]
    kb.remove("bob isVisible true")
    kb.add("bob isVisible true")
    assert got.get() == [{"h": "bob"}]


def test_existing_matches_are_not_delivered(kb):
    kb.add("cup1 isOn table1")
    got = Collector()
    kb.subscribe(["?x isOn table1"], got)
    assert got.empty_after(0.2)
    kb.add("cup2 isOn table1")
    assert got.get() == [{"x": "cup2"}]


def test_one_shot_and_unsubscribe(kb):
    once, many = Collector(), Collector()
    kb.subscribe(["?x rdf:type Human"], once, one_shot=True)
    eid = kb.subscribe(["?x rdf:type Human"], many)
    kb.add("bob rdf:type Human")
    assert once.get() == [{"x": "bob"}] and many.get() == [{"x": "bob"}]
    kb.add("alice rdf:type Human")
    assert many.get() == [{"x": "alice"}]
    assert once.empty_after(0.2)
    assert kb.unsubscribe(eid) is True
    assert kb.unsubscribe(eid) is False
    kb.add("carol rdf:type Human")
    assert many.empty_after(0.2)


def test_events_by_model_and_by_rule(kb):
    got, mine = Collector(), Collector()
    kb.subscribe(["?a focusesOn ?o"], got, models=["bob"])
    kb.subscribe(["?a focusesOn ?o"], mine)
    kb.addrules("looksAt(?a, ?o), pointsAt(?a, ?o) -> focusesOn(?a, ?o)", models=["bob"])
    kb.add(["bob looksAt cup", "bob pointsAt cup"], models=["bob"])
    assert got.get() == [{"a": "bob", "o": "cup"}]
    assert mine.empty_after(0.2)


def test_events_without_callback_go_to_the_queue(kb):
    eid = kb.subscribe(["?x isOn table1"])
    kb.add("cup1 isOn table1")
    assert kb.events.get(timeout=2) == (eid, [{"x": "cup1"}])


def test_anonymous_variables_in_events(kb):
    got = Collector()
    kb.subscribe(["* isOn table1"], got)
    kb.add("cup1 isOn table1")
    assert got.get() == [{"var1": "cup1"}]


def test_expiry_fires_removal_then_new_event(kb):
    got = Collector()
    kb.subscribe(["?x rdf:type ActiveConcept"], got)
    kb.add("bob rdf:type ActiveConcept", lifespan=0.2)
    assert got.get() == [{"x": "bob"}]
    assert wait_for(lambda: not kb.exist(["bob rdf:type ActiveConcept"]), timeout=3)
    kb.add("bob rdf:type ActiveConcept")
    assert got.get() == [{"x": "bob"}]


def test_faulty_callback_does_not_break_delivery(kb):
    def boom(bindings):
        raise RuntimeError("faulty client code")
    got = Collector()
    kb.subscribe(["?x isOn t"], boom)
    kb.subscribe(["?x isOn t"], got)
    kb.add("a isOn t")
    assert got.get() == [{"x": "a"}]


def test_bad_subscriptions(kb):
    with pytest.raises(KbError):
        kb.subscribe(["?x isOn"])
    with pytest.raises(KbError):
        kb.subscribe(["?x isOn t"], callback="not callable")
