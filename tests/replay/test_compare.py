"""``dialogs.replay.compare``: equal modulo generated ids (one to one), blank nodes and timestamps, nothing more."""

from __future__ import annotations

from dialogs.replay.compare import Ids, difference, same


def test_generated_ids_pair_one_to_one_across_a_replay():
    ids = Ids()
    assert same(["tom desires give_39e68b", "give_39e68b rdf:type Give"],
                ["tom desires give_a0c4e1", "give_a0c4e1 rdf:type Give"], ids)
    assert ids.forward == {"give_39e68b": "give_a0c4e1"}
    assert same({"act": "give_39e68b"}, {"act": "give_a0c4e1"}, ids)       # the pairing holds later on
    assert not same("give_39e68b", "give_ffffff", ids)                      # ... and nothing else may take it
    assert not same("give_123456", "give_a0c4e1", ids)                      # nor may another take its partner
    assert not same("give_39e68b", "put_a0c4e1", Ids())                     # the word must be the same
    assert not same("tom desires give_39e68b", "jerry desires give_a0c4e1", Ids())


def test_a_failed_comparison_pairs_nothing():
    ids = Ids()
    assert not same(["give_39e68b", "videoTape1"], ["give_a0c4e1", "videoTape2"], ids)
    assert ids.forward == {}


def test_sorted_results_whose_order_depends_on_the_ids_are_multisets():
    recorded = [{"act": "give_111111", "what": "videoTape1"}, {"act": "give_999999", "what": "videoTape2"}]
    replayed = [{"act": "give_0aaaaa", "what": "videoTape2"}, {"act": "give_eeeeee", "what": "videoTape1"}]
    ids = Ids()
    assert same(recorded, replayed, ids)
    assert ids.forward == {"give_111111": "give_eeeeee", "give_999999": "give_0aaaaa"}
    # without generated ids, order matters
    assert not same(["videoTape1", "videoTape2"], ["videoTape2", "videoTape1"], Ids())
    # and a multiset still needs every item
    assert not same(["give_111111", "give_222222"], ["give_333333", "give_333333"], Ids())


def test_blank_nodes_events_and_timestamps():
    assert same("toolbox rdf:type _:l0_nd9e1a063ddb34f82", "toolbox rdf:type _:l0_n77bc1f00aa", Ids())
    assert same(["evt_3", "evt_4"], ["evt_7", "evt_8"], Ids())
    assert not same(["evt_3", "evt_3"], ["evt_7", "evt_8"], Ids())
    assert same("saved at 2026-12-17T05:13:07.107+00:00", "saved at 2027-01-02T10:00:00Z", Ids())
    assert same("dialogs-kb-20261217-051307.ttl", "dialogs-kb-20270102-100000.ttl", Ids())
    assert not same("saved at 2026-12-17T05:13:07", "saved later", Ids())


def test_types_count():
    assert not same(True, 1, Ids()) and not same(1, True, Ids())
    assert same(1, 1.0, Ids()) and not same(None, [], Ids()) and not same("1", 1, Ids())
    assert not same({"a": 1}, {"a": 1, "b": 2}, Ids())


def test_the_difference_says_what_each_side_has():
    text = difference(["a", "b", "c"], ["a", "c", "d"], Ids())
    assert "the replay has ['d']" in text and "the recording has ['b']" in text
    assert "another order" in difference(["a", "b"], ["b", "a"], Ids())
    assert difference("yes", "no", Ids()) == "'no'; the recording has 'yes'"
