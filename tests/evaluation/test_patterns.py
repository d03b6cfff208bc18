"""Statement/pattern parsing and joint matching of the corpus format (pure functions, no KB)."""

import pytest

from dialogs.evaluation.patterns import (PatternError, connected_groups, first_unmatched, match_all, parse_statement,
                                         parse_term)


def triples(*texts):
    return [parse_statement(t) for t in texts]


def test_terms_are_normalised():
    assert parse_term("<http://kb.openrobots.org#banana>") == parse_term("banana")
    assert parse_term("<http://www.w3.org/1999/02/22-rdf-syntax-ns#type>") == parse_term("rdf:type")
    assert parse_term('"3"^^xsd:int') == parse_term("3")
    assert parse_term('"true"^^xsd:boolean') == parse_term("true")
    assert parse_term('"Jido-E"') != parse_term("Jido-E")      # a literal is not an id
    assert parse_term("3") != parse_term('"3"')


def test_statement_needs_three_terms_and_literals_keep_spaces():
    s, p, o = parse_statement('videoTape2 rdfs:label "Jido E tape"')
    assert str(o) == '"Jido E tape"'
    for bad in ["banana hasColor", "a b c d", '"lit" p o', 'a "lit" o', 'a p "unclosed', 42]:
        with pytest.raises(PatternError):
            parse_statement(bad)
    with pytest.raises(PatternError):
        parse_statement("a p *", allow_patterns=False)


def test_variables_bind_jointly_across_a_list():
    added = triples("act1 rdf:type Give", "act1 receivedBy tom", "act2 rdf:type Show", "act2 receivedBy jerry")
    assert list(match_all(triples("?a rdf:type Give", "?a receivedBy tom"), added))
    assert not list(match_all(triples("?a rdf:type Give", "?a receivedBy jerry"), added))
    # '*' is independent at each occurrence
    assert list(match_all(triples("* rdf:type Give", "* receivedBy jerry"), added))
    assert first_unmatched(triples("?a rdf:type Give", "?a receivedBy jerry"), added) == 1
    assert first_unmatched(triples("x y z"), added) == 0
    assert first_unmatched(triples("* * *"), added) is None


def test_same_variable_twice_in_one_pattern():
    added = triples("a knows a", "a knows b")
    assert [b["?x"] for b in match_all(triples("?x knows ?x"), added)] == [parse_term("a")]


def test_connected_groups_split_on_shared_variables():
    groups = connected_groups(triples("?a p x", "y q z", "?a r ?b", "?c s t", "?b u v"))
    assert sorted(len(g) for g in groups) == [1, 1, 3]
