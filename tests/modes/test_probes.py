"""The Spy game's choice of question (dialogs/modes/probes.py), on hand-made discriminants: no KB."""

from __future__ import annotations

import math

from dialogs.modes import probes

FEATURES = {"hasColor", "hasSize"}
LOCATIONS = {"isOn", "isIn"}


def table_of(discriminants, cands):
    return probes.descriptors(discriminants, cands, lambda p: p == probes.TYPE or p in FEATURES,
                              lambda p: p in LOCATIONS)


def member_of(values: dict, classes: dict | None = None):
    """Membership from literal values (and, for classes, a hand-made taxonomy)."""
    def member(c, prop, v):
        if prop == probes.TYPE and classes is not None:
            return v in classes.get(c, ())
        return v in values.get((c, prop), ())
    return member


def test_figure_6_9_asks_the_type_then_the_colour():
    """blue bottle, yellow bottle, cup: type (complete for 3) and colour (the cup's unknown) score the same;
    the KB's ranking puts the type first, as the thesis' robot did."""
    cands = ["blue_bottle", "yellow_bottle", "cup"]
    discs = [{"property": "rdf:type", "values": {"blue_bottle": ["Bottle"], "yellow_bottle": ["Bottle"], "cup": ["Cup"]}},
             {"property": "hasColor", "values": {"blue_bottle": ["blue"], "yellow_bottle": ["yellow"]}}]
    values = {("blue_bottle", "hasColor"): ["blue"], ("yellow_bottle", "hasColor"): ["yellow"]}
    classes = {"blue_bottle": ["Bottle"], "yellow_bottle": ["Bottle"], "cup": ["Cup"]}
    first = probes.best(cands, probes.probes(table_of(discs, cands), cands, 4, member_of(values, classes)))
    assert (first.prop, first.values, first.polar) == ("rdf:type", ("Bottle", "Cup"), False)
    assert first.left("Bottle") == {"blue_bottle", "yellow_bottle"} and first.left("Cup") == {"cup"}

    left = ["blue_bottle", "yellow_bottle"]
    colour = probes.best(left, probes.probes(table_of(discs, left), left, 4, member_of(values, classes)))
    assert (colour.prop, colour.values, colour.cost) == ("hasColor", ("blue", "yellow"), 0.0)


def test_an_unknown_value_keeps_the_candidate_whatever_the_answer():
    cands = ["a", "b", "c"]
    discs = [{"property": "hasColor", "values": {"a": ["red"], "b": ["green"]}}]
    q = probes.best(cands, probes.probes(table_of(discs, cands), cands, 4, member_of({("a", "hasColor"): ["red"],
                                                                                      ("b", "hasColor"): ["green"]})))
    assert q.unknown == {"c"}
    assert q.left("red") == {"a", "c"} and q.left("green") == {"b", "c"} and q.left(probes.OTHER) == {"c"}


def test_too_many_values_make_an_open_question_and_it_is_still_the_best():
    cands = [f"x{i}" for i in range(8)]
    colours = ["red", "green", "blue", "yellow", "white", "black", "pink", "grey"]
    discs = [{"property": "hasColor", "values": {c: [v] for c, v in zip(cands, colours)}}]
    values = {(c, "hasColor"): [v] for c, v in zip(cands, colours)}
    q = probes.best(cands, probes.probes(table_of(discs, cands), cands, 4, member_of(values)))
    assert q.open and not q.polar and q.cost == 0.0 and len(q.values) == 8


def test_the_alternative_question_beats_a_yes_no_one_on_the_same_values():
    """"Big, small or tiny?" leaves at most two candidates; "Is it big?" leaves two or two: worse on average."""
    cands = ["a", "b", "c", "d"]
    discs = [{"property": "hasSize", "values": {"a": ["big"], "b": ["big"], "c": ["small"], "d": ["tiny"]}}]
    values = {("a", "hasSize"): ["big"], ("b", "hasSize"): ["big"], ("c", "hasSize"): ["small"],
              ("d", "hasSize"): ["tiny"]}
    options = probes.probes(table_of(discs, cands), cands, 4, member_of(values))
    alternative = next(p for p in options if not p.polar)
    polar_big = next(p for p in options if p.polar and p.values == ("big",))
    assert alternative.cost < polar_big.cost          # "big, small or tiny?" beats "is it big?"
    assert probes.best(cands, options) is alternative


def test_locations_are_one_question_whatever_the_predicate():
    cands = ["a", "b"]
    discs = [{"property": "isOn", "values": {"a": ["table"]}}, {"property": "isIn", "values": {"b": ["box"]}}]
    values = {}
    table = table_of(discs, cands)
    assert [p for p, _ in table] == [probes.LOCATION]

    def member(c, prop, v):
        return (c, v) in {("a", ("isOn", "table")), ("b", ("isIn", "box"))}
    q = probes.best(cands, probes.probes(table, cands, 4, member))
    assert q.prop == probes.LOCATION and set(q.values) == {("isOn", "table"), ("isIn", "box")} and not values


def test_nothing_tells_the_candidates_apart():
    cands = ["a", "b"]
    discs = [{"property": "hasColor", "values": {"a": ["red"], "b": ["red"]}}]
    assert probes.best(cands, probes.probes(table_of(discs, cands), cands, 4,
                                            member_of({("a", "hasColor"): ["red"], ("b", "hasColor"): ["red"]}))) is None
    assert probes.best(cands, []) is None


def test_cost_is_the_expected_log2_of_what_is_left():
    cands = ["a", "b", "c", "d"]
    discs = [{"property": "hasColor", "values": {"a": ["red"], "b": ["red"], "c": ["blue"], "d": ["blue"]}}]
    values = {(c, "hasColor"): [v] for c, v in zip(cands, ["red", "red", "blue", "blue"])}
    q = probes.best(cands, probes.probes(table_of(discs, cands), cands, 4, member_of(values)))
    assert math.isclose(q.cost, 1.0)
