"""Clarification questions from the discrimination algorithm (thesis 3.2.3-3.2.4, figure 5.6).

The best discriminant the KB offers (deterministic ranking, never random) that
can be put in words becomes a closed question — "The yellow one or the green
one?", "Which box, the toolbox or the cardboard box?", "The one on the table or
the one in the box?" — whose options are valid answers. Without a usable
discriminant, an open question: "Which bottle? Give me more information."
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Sequence

from dialogs.verbalisation.phrases import Describer, capitalise, join, location_phrase

from dialogs.verbalisation.phrases import phrases

FEATURE_PREDICATES = tuple(phrases()["features"])          # hasColor, hasSize, hasShape, hasFeature
UNSPEAKABLE_TYPES = tuple(phrases()["unspeakable_classes"])


@dataclass(frozen=True)
class Option:
    """One answer to a closed question and the candidates it selects."""

    text: str
    ids: tuple[str, ...]


@dataclass(frozen=True)
class Question:
    """A clarification question: its text, the options (empty for an open question)."""

    text: str
    options: tuple[Option, ...]
    candidates: tuple[str, ...]
    property: Optional[str] = None


def ask(describer: Describer, noun: str, candidates: Sequence[str], discriminants: Sequence[dict],
        exclude: Sequence[str] = (), cls: Optional[str] = None) -> Question:
    """Choose the first discriminant that can be said, and phrase the question.

    The KB's ranked discriminants come first; then the candidates' names and locations, which the KB
    ranks as partial discriminants only (each candidate may have its own location predicate).
    """
    synthetic = [{"property": "rdfs:label", "values": _labels(describer, candidates)},
                 {"property": "location", "values": _locations(describer, candidates)}]
    synthetic += [{"property": p, "values": _values(describer, p, candidates)}
                  for p in FEATURE_PREDICATES if p not in exclude]
    single = None
    for d in list(discriminants) + synthetic:
        prop = d.get("property")
        if not prop or prop in exclude:
            continue
        values = d.get("values") or {}
        if prop == "rdf:type" and cls and any(cls in (values.get(c) or []) for c in candidates):
            continue          # "the cup" does not tell one cup from another
        options = _options(describer, prop, candidates, values)
        if options and len(options) > 1:
            texts = [o.text for o in options]
            if prop in ("rdf:type", "rdfs:label"):
                text = f"Which {noun}, {join(texts, 'or')}?"
            else:
                text = capitalise(join(texts, "or")) + "?"
            return Question(text, tuple(options), tuple(candidates), prop)
        if options and single is None and len(options[0].ids) < len(candidates):
            single = (prop, options[0])
    if single:
        # only some candidates can be described: a yes/no question ("Do you mean the one on the table?")
        prop, opt = single
        rest = tuple(c for c in candidates if c not in opt.ids)
        return Question(f"Do you mean {opt.text}?", (Option("yes", opt.ids), Option("no", rest)),
                        tuple(candidates), prop)
    return Question(f"Which {noun}? Give me more information.", (), tuple(candidates), None)


def _values(describer: Describer, prop: str, candidates: Sequence[str]) -> dict:
    """The candidates' values for one feature predicate (for partial discriminants)."""
    out = {}
    for c in candidates:
        vals = describer.k.find([f"{c} {prop} ?v"], "?v")
        if vals:
            out[c] = sorted(vals, key=str)
    return out


def _labels(describer: Describer, candidates: Sequence[str]) -> dict:
    """Each candidate's label, when every candidate has its own."""
    out = {}
    for c in candidates:
        lab = describer.k.label(c)
        if lab:
            out[c] = [lab]
    return out if len(set(v[0] for v in out.values())) == len(candidates) else {}


def _locations(describer: Describer, candidates: Sequence[str]) -> dict:
    """Each candidate's location as (predicate, place), most specific predicate first."""
    from dialogs.resolution.vocabulary import vocabulary
    preds = vocabulary().location_predicates
    out = {}
    for c in candidates:
        for p in preds:
            places = describer.k.find([f"{c} {p} ?o"], "?o")
            if places:
                out[c] = [(p, sorted(places)[0])]
                break
    return out


def _options(describer: Describer, prop: str, candidates: Sequence[str], values: dict) -> list[Option]:
    """Group the candidates by how the value of ``prop`` lets the speaker name them."""
    by_text: dict[str, list[str]] = {}
    for c in candidates:
        vals = [v for v in values.get(c, []) if not (prop == "rdf:type" and v in UNSPEAKABLE_TYPES)]
        if not vals:
            continue
        others = [v for o in candidates if o != c for v in values.get(o, [])]
        vals = sorted(vals, key=lambda v: (v in others, str(v)))    # a value of its own first
        phrase = _phrase(describer, prop, vals[0])
        if phrase is None:
            return []
        by_text.setdefault(phrase, []).append(c)
    return [Option(t, tuple(ids)) for t, ids in by_text.items()]


def _phrase(describer: Describer, prop: str, value) -> Optional[str]:
    """How to name a candidate by one value: "the toolbox", "the yellow one", "the one on the table"."""
    if prop == "rdf:type":
        return f"the {describer.class_name(value)}"
    if prop == "rdfs:label":
        return str(value)
    if prop in FEATURE_PREDICATES:
        return f"the {describer.value(value)} one"
    if prop == "location":
        prop, value = value
    where = location_phrase(prop)
    if where:
        return f"the one {where} {describer.name(value)}"
    return None
