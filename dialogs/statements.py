"""Statements inside the pipeline: a small value type, strings only at the KB boundary.

A ``Statement`` is three terms in the KB's short syntax (``banana_01``,
``rdf:type``, ``"Jido-E"``, ``?x``); ``str(stmt)`` is the infix form the KB API
takes. The term grammar is the KB's own (``kb_client.terms``), so the pipeline,
the scenario loader and the evaluation patterns agree on what an id is.
"""

from __future__ import annotations

import re
import uuid
from typing import Iterable, NamedTuple

from kb_client import terms

LABEL = "rdfs:label"
TYPE = "rdf:type"
MAX_NAME = 64                   # characters of an id the pipeline invents from words


class Statement(NamedTuple):
    """``subject predicate object``; any term may be a variable (``?x``) in a pattern."""

    s: str
    p: str
    o: str

    def __str__(self) -> str:
        return f"{self.s} {self.p} {self.o}"

    @classmethod
    def parse(cls, text: str) -> "Statement":
        """A statement from its infix form; raises ``kb_client.KbError`` when it is not one."""
        return cls(*terms.parse_pattern(text))

    def bind(self, var: str, value: str) -> "Statement":
        """The statement with the variable ``var`` replaced by ``value``."""
        return Statement(*(value if t == var else t for t in self))

    @property
    def variables(self) -> tuple[str, ...]:
        return tuple(t for t in self if t.startswith("?"))


def strings(stmts: Iterable[Statement]) -> list[str]:
    """Statements as the KB API's infix strings, duplicates dropped, order kept."""
    return list(dict.fromkeys(str(s) for s in stmts))


def is_name(text: str) -> bool:
    """Is ``text`` a bare KB name (an id or class one may write without quotes or prefix)?"""
    return bool(text) and len(text) <= 1000 and terms.NAME_RE.match(text) is not None


_WORDS = re.compile(r"[A-Za-z][A-Za-z'\- _]*")


def is_word_name(text: str) -> bool:
    """Words the pipeline may turn into a new id or class ("teapot", "coffee_mug"): letters only, bounded,
    never a vocabulary prefix ("rdf", "owl")."""
    return is_name(text) and len(text) <= MAX_NAME and _WORDS.fullmatch(text) is not None \
        and text.lower() not in _RESERVED


_RESERVED = frozenset(terms.PREFIXES)         # "rdf", "owl", "xsd": never a class of the speaker's


def literal(text: str) -> str:
    """A string literal term (quotes and backslashes escaped)."""
    return terms.make_literal(str(text))


def value_term(value) -> str:
    """A Python value (bool, number, str id) as a term."""
    if isinstance(value, str):
        return value
    return terms.value_to_term(value)


_NOT_WORD = re.compile(r"[^0-9A-Za-z]+")


def camel_case(words: str) -> str:
    """"video tape" → "VideoTape" (the usual spelling of a class id)."""
    return "".join(w[:1].upper() + w[1:] for w in _NOT_WORD.split(words) if w)


def new_id(prefix: str) -> str:
    """A fresh individual id ("banana_3f2a1c"), the prefix cut to a bounded word."""
    base = re.sub(r"[^0-9a-z_]", "", prefix.lower())[:MAX_NAME] or "thing"
    if base[0].isdigit() or base[0] == "_":
        base = "thing_" + base
    return f"{base}_{uuid.uuid4().hex[:6]}"


GENERATED = re.compile(r"_[0-9a-f]{6}\Z")


def is_generated(ident: str) -> bool:
    """An id the pipeline made (``give_39e68b``): never shown to a person."""
    return isinstance(ident, str) and GENERATED.search(ident) is not None


#: An agent or model id a client or a scenario may give: a KB name (``kb_client.terms``' grammar) in ASCII,
#: bounded. The REST models validate with this pattern, the scenario loader and the scene with ``is_agent_id``.
AGENT_ID_PATTERN = r"^[A-Za-z_][A-Za-z0-9_.\-]{0,63}$"
_AGENT_ID = re.compile(AGENT_ID_PATTERN)


def is_agent_id(text: object) -> bool:
    """Is ``text`` an id a speaker or a model may have?"""
    return isinstance(text, str) and _AGENT_ID.match(text) is not None and is_name(text.rstrip("."))


def kb_name(ident: object) -> str:
    """An agent id usable as a bare KB name ("tom@jabber.org/phone" → "tom_jabber.org_phone")."""
    name = re.sub(r"[^\w\-.]", "_", str(ident or "human").strip())[:MAX_NAME].strip(".") or "human"
    return name if is_name(name) else f"agent_{name}"


# ------------------------------------------------------------------ negative knowledge (issue 10)
COMPLEMENT = "ComplementOf"
VALUED = "Valued"               # "ValuedHasColorGreen": the things whose hasColor is green


def complement_of(cls: str) -> str:
    """The class of what is not a ``cls`` ("ComplementOfVase"), declared ``owl:complementOf`` it."""
    return COMPLEMENT + cls[:1].upper() + cls[1:]


def is_negation_class(cls: str) -> bool:
    """A class the pipeline declares for negative knowledge (a complement or a value class): never a name."""
    return isinstance(cls, str) and any(cls.startswith(p) and len(cls) > len(p) for p in (COMPLEMENT, VALUED))


def value_class(predicate: str, value: str) -> str:
    """The class of what has ``value`` for ``predicate`` ("ValuedHasColorGreen", an ``owl:hasValue``
    restriction)."""
    name = VALUED + camel_case(predicate) + camel_case(value)
    return name if is_name(name) else VALUED + camel_case(predicate) + uuid.uuid5(uuid.NAMESPACE_OID, value).hex[:6]


def complement_axioms(cls: str) -> list[Statement]:
    """The declaration of ``complement_of(cls)``."""
    other = complement_of(cls)
    return [Statement(other, TYPE, "owl:Class"), Statement(other, "owl:complementOf", cls)]


def value_class_axioms(predicate: str, value: str) -> list[Statement]:
    """The declaration of ``value_class(predicate, value)`` as an ``owl:hasValue`` restriction."""
    r = value_class(predicate, value)
    return [Statement(r, TYPE, "owl:Restriction"), Statement(r, "owl:onProperty", predicate),
            Statement(r, "owl:hasValue", value)]
