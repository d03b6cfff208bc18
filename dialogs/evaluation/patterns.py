"""Statements and patterns of the corpus format, and matching them with joint variable bindings.

A statement is ``subject predicate object`` in the infix form of the Knowledge
API; a pattern may also use ``*`` (anything) and ``?name`` (a variable shared by
every pattern of one list). Terms are read with the KB's own term grammar
(``kb_client.terms``: one id rule for the pipeline, the scenario loader and
the corpus) and normalised (prefixes, full IRIs, literal types) so that what the
pipeline reports and what a corpus author writes compare equal whenever they
denote the same RDF term.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from decimal import Decimal
from typing import Iterable, Iterator, Optional, Union

from kb_client import terms
from kb_client.api import KbError

_TOKEN = re.compile(r'"(?:[^"\\]|\\.)*"(?:@[A-Za-z0-9-]+|\^\^\S+)?|<[^>]*>|\S+')
_VAR = re.compile(r"^\?[A-Za-z_][A-Za-z0-9_]*$")


class PatternError(ValueError):
    """A statement or pattern that is not three well-formed terms."""


@dataclass(frozen=True)
class Term:
    """One normalised RDF term: an IRI in short form, a literal value, ``*`` or a ``?variable``."""

    kind: str            # "iri" | "literal" | "any" | "var"
    value: Union[str, float, bool]

    def __str__(self) -> str:
        if self.kind == "literal":
            if isinstance(self.value, bool):
                return "true" if self.value else "false"
            if isinstance(self.value, float):
                return repr(int(self.value)) if self.value.is_integer() else repr(self.value)
            return '"' + str(self.value).replace("\\", "\\\\").replace('"', '\\"') + '"'
        return str(self.value)


ANY = Term("any", "*")
Triple = tuple[Term, Term, Term]


def _lenient(token: str) -> str:
    """The spellings the corpus format also accepts, as the KB's term syntax: ``kb:cup``, ``oro:cup`` and
    ``:cup`` are bare names, a full IRI may be written without angle brackets."""
    if token.startswith(("kb:", "oro:")):
        return token.split(":", 1)[1]
    if token.startswith(":") and len(token) > 1:
        return token[1:]
    if token.startswith(("http://", "https://")):
        return f"<{token}>"
    return token


def _literal(term: str) -> Term:
    """A KB literal as the value patterns compare: numbers as floats, booleans, text (language tag and
    other datatypes dropped)."""
    value = terms.to_value(term)
    if isinstance(value, bool):
        return Term("literal", value)
    if isinstance(value, (int, float, Decimal)):
        return Term("literal", float(value))
    if not isinstance(value, str):
        return Term("literal", terms.split_literal(term)[0])
    return Term("literal", value)


def parse_term(token: str, *, allow_patterns: bool = True) -> Term:
    """Read one term as written in a statement (``"Jido-E"``, ``0.3``, ``true``, ``rdf:type``, ``?x``), by the
    KB's own term grammar (``kb_client.terms``)."""
    if token == "*" or token.startswith("?"):
        if not allow_patterns:
            what = "'*'" if token == "*" else f"variable {token}"
            raise PatternError(f"{what} is only allowed in patterns, not in statements")
        if token == "*":
            return ANY
        if not _VAR.match(token):
            raise PatternError(f"bad variable name {token}")
        return Term("var", token)
    try:
        term = terms.parse_term(_lenient(token))
    except KbError as exc:
        raise PatternError(str(exc)) from None
    if terms.is_literal(term):
        return _literal(term)
    return Term("iri", term)


def parse_statement(text: str, *, allow_patterns: bool = True) -> Triple:
    """Split ``"s p o"`` into three normalised terms; raise PatternError unless there are exactly three."""
    if not isinstance(text, str):
        raise PatternError(f"expected a statement string, got {type(text).__name__} {text!r}")
    tokens = _TOKEN.findall(text.strip())
    if len(tokens) != 3:
        raise PatternError(f"{text!r} is not 'subject predicate object' (found {len(tokens)} terms)")
    s, p, o = (parse_term(t, allow_patterns=allow_patterns) for t in tokens)
    for term, role in ((s, "subject"), (p, "predicate")):
        if term.kind == "literal":
            raise PatternError(f"{text!r}: a literal cannot be the {role}")
    return s, p, o


def format_triple(triple: Triple) -> str:
    """The infix text of a normalised triple."""
    return " ".join(str(t) for t in triple)


Binding = dict[str, Term]


def _match_term(pattern: Term, term: Term, binding: Binding) -> Optional[Binding]:
    """Extend ``binding`` so that one pattern term matches one statement term, or None."""
    if pattern.kind == "any":
        return binding
    if pattern.kind == "var":
        bound = binding.get(str(pattern.value))
        if bound is None:
            return {**binding, str(pattern.value): term}
        return binding if bound == term else None
    return binding if pattern == term else None


def match_one(pattern: Triple, statement: Triple, binding: Binding) -> Optional[Binding]:
    """Extend ``binding`` so that ``pattern`` matches ``statement``, or None."""
    for p, t in zip(pattern, statement):
        next_binding = _match_term(p, t, binding)
        if next_binding is None:
            return None
        binding = next_binding
    return binding


def match_all(patterns: list[Triple], statements: Iterable[Triple], binding: Optional[Binding] = None,
              ) -> Iterator[Binding]:
    """Every joint binding under which each pattern matches some statement (backtracking search)."""
    pool = list(dict.fromkeys(statements))
    binding = binding or {}

    def search(i: int, current: Binding) -> Iterator[Binding]:
        if i == len(patterns):
            yield current
            return
        for statement in pool:
            extended = match_one(patterns[i], statement, current)
            if extended is not None:
                yield from search(i + 1, extended)

    yield from search(0, binding)


def variables(pattern: Triple) -> set[str]:
    """Names of the variables of one pattern."""
    return {str(t.value) for t in pattern if t.kind == "var"}


def first_unmatched(patterns: list[Triple], statements: Iterable[Triple]) -> Optional[int]:
    """None when the patterns match jointly; else the index of the pattern where the best attempt stopped."""
    pool = list(dict.fromkeys(statements))
    best = 0

    def search(i: int, current: Binding) -> bool:
        nonlocal best
        best = max(best, i)
        if i == len(patterns):
            return True
        return any(search(i + 1, b) for b in
                   (match_one(patterns[i], s, current) for s in pool) if b is not None)

    return None if search(0, {}) else best


def connected_groups(patterns: list[Triple]) -> list[list[Triple]]:
    """Split patterns into groups linked by shared variables (a pattern without variables is alone)."""
    groups: list[tuple[set[str], list[Triple]]] = []
    for pattern in patterns:
        names = variables(pattern)
        linked = [g for g in groups if g[0] & names]
        merged_names, merged = set(names), []
        for g in linked:
            merged_names |= g[0]
            merged.extend(g[1])
            groups.remove(g)
        groups.append((merged_names, merged + [pattern]))
    return [g[1] for g in groups]
