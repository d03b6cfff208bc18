"""The parser's data model: the structures of ``shared/spec/parse-format.md``.

Frozen dataclasses with tuples, so that a parsed sentence can be shared between
pipeline stages and copied with ``dataclasses.replace`` when a clarification
answer is merged into it. ``to_json()`` gives the spec's JSON shape exactly.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional

SENTENCE_TYPES = (
    "statement", "imperative", "yes_no_question", "w_question", "agreement",
    "disagreement", "greeting", "farewell", "gratitude", "apology",
    "exclamation", "start", "unknown",
)

TENSES = (
    "present simple", "present progressive", "present perfect", "past simple",
    "past progressive", "past perfect", "future simple", "future progressive",
    "conditional", "infinitive", "imperative",
)

QUANTIFIERS = ("one", "some", "all", "digit", "none")


@dataclass(frozen=True)
class NominalGroup:
    """A noun phrase: "my nice blue bottle", "the car of my brother", "it"."""

    det: Optional[str] = None
    noun: Optional[str] = None
    proper: bool = False
    pronoun: bool = False
    adjectives: tuple[tuple[str, tuple[str, ...]], ...] = ()
    quantifier: str = "one"
    number: Optional[int] = None
    ordinal: Optional[int] = None
    complements: tuple["NominalGroup", ...] = ()
    relatives: tuple["Sentence", ...] = ()
    conjunction: Optional[str] = None
    negative: bool = False      # a negated fragment: "not the bottle", "no, not that one" (key only when true)
    # Extra key (allowed by the spec): the group's words as typed, with its complements and relatives
    # ("lord of the robots", whose "robots" the noun of the complement lemmatises); not compared, so
    # that a group stays equal to itself rebuilt from other words.
    text: Optional[str] = field(default=None, compare=False)

    def to_json(self) -> dict[str, Any]:
        d = {
            "det": self.det,
            "noun": self.noun,
            "proper": self.proper,
            "pronoun": self.pronoun,
            "adjectives": [[adj, list(advs)] for adj, advs in self.adjectives],
            "quantifier": self.quantifier,
            "number": self.number,
            "ordinal": self.ordinal,
            "complements": [c.to_json() for c in self.complements],
            "relatives": [r.to_json() for r in self.relatives],
            "conjunction": self.conjunction,
        }
        if self.negative:
            d["negative"] = True
        if self.text is not None:
            d["text"] = self.text
        return d

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> "NominalGroup":
        return cls(
            det=d.get("det"),
            noun=d.get("noun"),
            proper=bool(d.get("proper", False)),
            pronoun=bool(d.get("pronoun", False)),
            adjectives=tuple((a, tuple(advs)) for a, advs in d.get("adjectives", [])),
            quantifier=d.get("quantifier", "one"),
            number=d.get("number"),
            ordinal=d.get("ordinal"),
            complements=tuple(cls.from_json(c) for c in d.get("complements", [])),
            relatives=tuple(Sentence.from_json(r) for r in d.get("relatives", [])),
            conjunction=d.get("conjunction"),
            negative=bool(d.get("negative", False)),
            text=d.get("text"),
        )


@dataclass(frozen=True)
class IndirectComplement:
    """Groups introduced by one preposition ("on the table"); ``prep`` is None for a bare dative ("give *me*")."""

    prep: Optional[str]
    groups: tuple[NominalGroup, ...] = ()

    def to_json(self) -> dict[str, Any]:
        return {"prep": self.prep, "groups": [g.to_json() for g in self.groups]}

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> "IndirectComplement":
        return cls(prep=d.get("prep"), groups=tuple(NominalGroup.from_json(g) for g in d.get("groups", [])))


@dataclass(frozen=True)
class VerbalGroup:
    """A verb with its complements: "give me the bottle", "want you to give ..."."""

    verb: str
    tense: str = "present simple"
    negative: bool = False
    modal: Optional[str] = None
    passive: bool = False
    direct_objects: tuple[NominalGroup, ...] = ()
    indirect: tuple[IndirectComplement, ...] = ()
    secondary: tuple["VerbalGroup", ...] = ()
    adverbs: tuple[str, ...] = ()
    subordinates: tuple["Sentence", ...] = ()
    conjunction: Optional[str] = None

    def to_json(self) -> dict[str, Any]:
        return {
            "verb": self.verb,
            "tense": self.tense,
            "negative": self.negative,
            "modal": self.modal,
            "passive": self.passive,
            "direct_objects": [g.to_json() for g in self.direct_objects],
            "indirect": [i.to_json() for i in self.indirect],
            "secondary": [v.to_json() for v in self.secondary],
            "adverbs": list(self.adverbs),
            "subordinates": [s.to_json() for s in self.subordinates],
            "conjunction": self.conjunction,
        }

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> "VerbalGroup":
        return cls(
            verb=d["verb"],
            tense=d.get("tense", "present simple"),
            negative=bool(d.get("negative", False)),
            modal=d.get("modal"),
            passive=bool(d.get("passive", False)),
            direct_objects=tuple(NominalGroup.from_json(g) for g in d.get("direct_objects", [])),
            indirect=tuple(IndirectComplement.from_json(i) for i in d.get("indirect", [])),
            secondary=tuple(cls.from_json(v) for v in d.get("secondary", [])),
            adverbs=tuple(d.get("adverbs", [])),
            subordinates=tuple(Sentence.from_json(s) for s in d.get("subordinates", [])),
            conjunction=d.get("conjunction"),
        )


@dataclass(frozen=True)
class Sentence:
    """One parsed sentence (or a subordinate/relative clause, with its ``conjunction``)."""

    text: str = ""
    type: str = "unknown"
    aim: Optional[str] = None
    vocative: Optional[NominalGroup] = None
    subject: tuple[NominalGroup, ...] = ()
    verbs: tuple[VerbalGroup, ...] = ()
    conjunction: Optional[str] = None
    # Extra key (not in spec v1, allowed by it): "nominal", "prepositional", "adjectival"
    # or "adverbial" for an elliptic input ("the green one", "on the table", "blue", "here").
    fragment: Optional[str] = None

    def to_json(self) -> dict[str, Any]:
        d: dict[str, Any] = {
            "text": self.text,
            "type": self.type,
            "aim": self.aim,
            "vocative": self.vocative.to_json() if self.vocative else None,
            "subject": [g.to_json() for g in self.subject],
            "verbs": [v.to_json() for v in self.verbs],
        }
        if self.conjunction is not None:
            d["conjunction"] = self.conjunction
        if self.fragment is not None:
            d["fragment"] = self.fragment
        return d

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> "Sentence":
        voc = d.get("vocative")
        return cls(
            text=d.get("text", ""),
            type=d.get("type", "unknown"),
            aim=d.get("aim"),
            vocative=NominalGroup.from_json(voc) if voc else None,
            subject=tuple(NominalGroup.from_json(g) for g in d.get("subject", [])),
            verbs=tuple(VerbalGroup.from_json(v) for v in d.get("verbs", [])),
            conjunction=d.get("conjunction"),
            fragment=d.get("fragment"),
        )


@dataclass(frozen=True)
class ParseResult:
    """What ``dialogs parse --json`` prints: the input, its preprocessed form, the sentences."""

    input: str
    preprocessed: str
    sentences: tuple[Sentence, ...] = ()
    # Extra key: True when the input was longer than the parser's bounds and was cut.
    truncated: bool = False

    def to_json(self) -> dict[str, Any]:
        return {
            "input": self.input,
            "preprocessed": self.preprocessed,
            "sentences": [s.to_json() for s in self.sentences],
            "truncated": self.truncated,
        }

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> "ParseResult":
        return cls(
            input=d.get("input", ""),
            preprocessed=d.get("preprocessed", ""),
            sentences=tuple(Sentence.from_json(s) for s in d.get("sentences", [])),
            truncated=bool(d.get("truncated", False)),
        )
