"""Statement syntax (appendix C.2): terms, literals, variables, and rejection of malformed input."""

import pytest

from kb_client import KbError
from kb_client.terms import literal_value, parse_pattern, parse_statement, statement, to_value


@pytest.mark.parametrize("text,expected", [
    ("banana_01 hasColor yellow", ("banana_01", "hasColor", "yellow")),
    ("oro:banana rdf:type oro:Fruit", ("banana", "rdf:type", "Fruit")),
    ("<http://kb.openrobots.org#a> <http://www.w3.org/1999/02/22-rdf-syntax-ns#type> <http://x.org/C>",
     ("a", "rdf:type", "<http://x.org/C>")),
    ('bob hasName "Bob"', ("bob", "hasName", '"Bob"')),
    ('cup rdfs:label "tasse"@fr', ("cup", "rdfs:label", '"tasse"@fr')),
    ('bob hasAge "3"^^xsd:int', ("bob", "hasAge", '"3"^^xsd:int')),
    ("bob hasAge 42", ("bob", "hasAge", '"42"^^xsd:integer')),
    ("cup isVisible true", ("cup", "isVisible", '"true"^^xsd:boolean')),
    ("cup hasSize 0.5", ("cup", "hasSize", '"0.5"^^xsd:decimal')),
    ("cyc:Table rdfs:subClassOf owl:Thing", ("cyc:Table", "rdfs:subClassOf", "owl:Thing")),
])
def test_parse_statement(text, expected):
    assert parse_statement(text) == expected


def test_escapes_round_trip():
    t = parse_statement(r'bob says "he said \"hi\"\n"')
    assert literal_value(t[2]) == 'he said "hi"\n'
    assert parse_statement(statement(t)) == t


def test_python_values():
    assert to_value('"42"^^xsd:integer') == 42
    assert to_value('"0.5"^^xsd:double') == 0.5
    assert to_value('"true"^^xsd:boolean') is True
    assert to_value('"rouge"@fr') == "rouge"
    assert to_value("banana") == "banana"


def test_variables_and_wildcards():
    s, p, o = parse_pattern("?x rdf:type *")
    assert s == "?x" and o.startswith("?__")
    a = parse_pattern("* isOn *")
    b = parse_pattern("* isOn *")
    assert len({a[0], a[2], b[0], b[2]}) == 4  # every * is a fresh variable


@pytest.mark.parametrize("bad", [
    "", "   ", "a b", "a b c d", 'a b "c', 'a "b c" d e', 'a b "c" } . <x> <y> <z>',
    "a b {c}", "a{ b c", "a b c .", "foo:a b c", '"lit" p o', 'a "p" o', "a b <c d>",
    "a b c\"", "?x p o extra", "a b <>", "a\tb\tc\td",
])
def test_malformed_statements_raise(bad):
    with pytest.raises(KbError) as err:
        parse_statement(bad)
    assert str(err.value)


def test_error_names_the_statement():
    with pytest.raises(KbError, match=r"a b \"c\" \} \. <x> <y> <z>"):
        parse_statement('a b "c" } . <x> <y> <z>')


def test_variables_rejected_in_statements():
    with pytest.raises(KbError, match="variables"):
        parse_statement("?x rdf:type Human")


def test_huge_input_is_rejected_quickly():
    with pytest.raises(KbError):
        parse_statement("a " * 50000)
