"""What the live KB view draws (``dialogs.rest.kbgraph``) and how it feeds its viewers (``kbview``), in-process.

On the real embedded KB and the built-in living room; the browser and HTTP sides are in
``tests/browser/test_kb_view.py`` and ``test_kb_view_api.py``.
"""

from __future__ import annotations

import asyncio

import pytest

from dialogs.rest import kbgraph
from dialogs.rest.kbview import KbView, TooManyViewers
from dialogs.scenario import build_kb, load_scenario


@pytest.fixture(scope="module")
def kb():
    kb = build_kb(load_scenario())
    kb.add(["cup_1 rdf:type Cup", "cup_1 belongsTo tom", "cup_1 hasColor blue", "tom pointsAt toolbox",
            "videoTape1 rdf:type ActiveConcept"])
    yield kb
    kb.close()


def edges(view: dict) -> set[tuple[str, str, str]]:
    return {(e["source"], e["predicate"], e["target"]) for e in view["edges"]}


def test_nodes_are_the_individuals_of_the_scene(kb):
    snap = kbgraph.snapshot(kb)
    robot = {n["id"]: n for n in snap["models"]["myself"]["nodes"]}
    assert set(robot) == {"myself", "tom", "jerry", "table", "cardBoardBox", "toolbox", "videoTape1", "videoTape2",
                          "cup_1"}                      # not blue, big, VideoTape...: values and classes
    assert robot["videoTape1"]["label"] == "Lord of the Robots" and robot["videoTape1"]["classes"] == ["VideoTape"]
    assert robot["tom"]["kind"] == "agent" and robot["cup_1"]["kind"] == "object"
    assert robot["videoTape1"]["active"] and not robot["videoTape2"]["active"]
    assert "ActiveConcept" not in robot["videoTape1"]["classes"]
    # Jerry's model lacks the tape in the box (thesis table 6.3): the page greys it from there
    assert "videoTape2" not in {n["id"] for n in snap["models"]["jerry"]["nodes"]}
    assert list(snap["models"]) == ["myself", "jerry", "tom"]


def test_edges_are_the_relations_a_person_would_state(kb):
    robot = kbgraph.snapshot(kb)["models"]["myself"]
    drawn = edges(robot)
    assert {("videoTape1", "isOn", "table"), ("toolbox", "isOn", "table"), ("videoTape2", "isIn", "cardBoardBox"),
            ("cup_1", "belongsTo", "tom"), ("tom", "pointsAt", "toolbox")} <= drawn
    # one isNextTo between the tape and the toolbox (symmetric), none of what isOn and isIn imply
    assert len([e for e in drawn if e[1] == "isNextTo"]) == 1
    assert not [e for e in drawn if e[1] in ("isAt", "isAbove", "isBelow", "supports", "contains", "owns",
                                              "isRelatedTo")], drawn
    families = {(e["predicate"], e["family"]) for e in robot["edges"]}
    assert {("isOn", "spatial"), ("belongsTo", "ownership"), ("pointsAt", "attention")} <= families
    assert not [s for s in robot["statements"] if s.startswith("_:")]      # the inside of the rules is not shown


def test_visible_edges_keeps_the_most_specific_and_drops_inverses():
    props = kbgraph.Properties(supers={"isOn": {"isAt", "isAbove"}, "isIn": {"isAt"}}, symmetric={"isNextTo"},
                               inverse={"isAbove": {"isBelow"}, "isBelow": {"isAbove"}, "isOn": {"supports"},
                                        "supports": {"isOn"}})
    held = [("a", "isOn", "b"), ("a", "isAt", "b"), ("a", "isAbove", "b"), ("b", "isBelow", "a"),
            ("b", "supports", "a"), ("c", "isNextTo", "d"), ("d", "isNextTo", "c"), ("e", "isAt", "f")]
    assert kbgraph.visible_edges(held, props) == [("a", "isOn", "b"), ("c", "isNextTo", "d"), ("e", "isAt", "f")]


def test_the_class_tree_reaches_the_roots(kb):
    tree = kbgraph.snapshot(kb)["models"]["myself"]["classes"]
    assert tree["VideoTape"] == ["InformationBearingThing"]
    assert "Cup" in tree and tree["SpatialThing"] == []


def test_a_model_is_bounded(kb, monkeypatch):
    monkeypatch.setattr(kbgraph, "MAX_NODES", 3)
    view = kbgraph.snapshot(kb)["models"]["myself"]
    assert view["truncated"]
    assert len({n["id"] for n in view["nodes"]} - {e["source"] for e in view["edges"]}
               - {e["target"] for e in view["edges"]}) <= 3


def test_a_viewer_that_does_not_read_holds_one_snapshot(kb):
    """A slow or dead client never makes the server queue: each new snapshot replaces the one waiting."""
    view = KbView(kb, max_viewers=2)

    async def scenario():
        first = view.join()
        for i in range(1000):
            view._fan_out(f"event: snapshot\ndata: {i}\n\n")
        assert first.take() == "event: snapshot\ndata: 999\n\n" and first.take() is None
        view.join()
        with pytest.raises(TooManyViewers):
            view.join()
        view.leave(first)
        view.join()          # a place came free

    try:
        asyncio.run(scenario())
    finally:
        view.close()


def test_after_turn_restarts_the_lifespan_of_what_the_turn_marked(kb):
    view = KbView(kb)
    try:
        first = view.current()["active"]["videoTape1"]
        view.after_turn({"myself": ["videoTape1 rdf:type ActiveConcept", "tom desires give_1"]})
        again = view.current()["active"]
        assert again["videoTape1"] >= first and set(again) == {"videoTape1"}
    finally:
        view.close()
