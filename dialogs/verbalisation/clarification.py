"""Clarification questions from the discrimination algorithm (thesis 3.2.3-3.2.4, figure 5.6).

The best discriminant the KB offers (deterministic ranking, never random) that
can be put in words becomes a closed question — "The yellow one or the green
one?", "Which box, the toolbox or the cardboard box?", "The one on the table or
the one in the box?" — whose options are valid answers. Without a usable
discriminant, an open question: "Which bottle? Give me more information."
"""

from __future__ import annotations

from typing import Optional, Sequence

from dialogs.document import Ambiguity, Option, Question
from dialogs.verbalisation.describer import Describer
from dialogs.verbalisation.english import capitalise, join


def ask(w: Describer, noun: str, amb: Ambiguity) -> Question:
    """Choose the first discriminant that can be said, and phrase the question.

    The KB's ranked discriminants come first; then the candidates' names and locations, which the KB
    ranks as partial discriminants only (each candidate may have its own location predicate).
    """
    candidates, exclude, cls = list(amb.candidates), amb.exclude, amb.cls
    synthetic = [{"property": "rdfs:label", "values": _labels(w, candidates)},
                 {"property": "location", "values": _locations(w, candidates, w.location_predicates)}]
    synthetic += [{"property": p, "values": _values(w, p, candidates)} for p in w.en.features if p not in exclude]
    single = None
    ranked = list(amb.discriminants)
    if cls is None:
        # "give it to me" between a binder and a laptop: what they are tells them apart best
        ranked.sort(key=lambda disc: disc.get("property") != "rdf:type")
    for disc in ranked + synthetic:
        prop = disc.get("property")
        if not prop or prop in exclude:
            continue
        values = disc.get("values") or {}
        if prop == "rdf:type" and cls and any(cls in (values.get(c) or []) for c in candidates):
            continue          # "the cup" does not tell one cup from another
        options = _options(w, prop, candidates, values)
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


def _values(w: Describer, prop: str, candidates: Sequence[str]) -> dict:
    """The candidates' values for one feature predicate (for partial discriminants)."""
    out = {}
    for c in candidates:
        vals = w.k.values(c, prop)
        if vals:
            out[c] = sorted(vals, key=str)
    return out


def _labels(w: Describer, candidates: Sequence[str]) -> dict:
    """Each candidate's label, when every candidate has its own."""
    out = {}
    for c in candidates:
        lab = w.k.label(c)
        if lab:
            out[c] = [lab]
    return out if len(set(v[0] for v in out.values())) == len(candidates) else {}


def _locations(w: Describer, candidates: Sequence[str], predicates: Sequence[str]) -> dict:
    """Each candidate's location as (predicate, place), most specific predicate first."""
    out = {}
    for c in candidates:
        for p in predicates:
            places = w.k.values(c, p)
            if places:
                out[c] = [(p, sorted(places)[0])]
                break
    return out


def _options(w: Describer, prop: str, candidates: Sequence[str], values: dict) -> list[Option]:
    """Group the candidates by how the value of ``prop`` lets the speaker name them."""
    hidden = w.en.phrases.unspeakable_classes
    by_text: dict[str, list[str]] = {}
    for c in candidates:
        vals = [v for v in values.get(c, []) if not (prop == "rdf:type" and v in hidden)]
        if not vals:
            continue
        others = [v for o in candidates if o != c for v in values.get(o, [])]
        vals = sorted(vals, key=lambda v: (v in others, str(v)))    # a value of its own first
        phrase = _phrase(w, prop, vals[0])
        if phrase is None:
            return []
        by_text.setdefault(phrase, []).append(c)
    return [Option(t, tuple(ids)) for t, ids in by_text.items()]


def _phrase(w: Describer, prop: str, value) -> Optional[str]:
    """How to name a candidate by one value: "the toolbox", "the yellow one", "the one on the table"."""
    if prop == "rdf:type":
        return f"the {w.class_name(value)}"
    if prop == "rdfs:label":
        return str(value)
    if prop in w.en.features:
        return f"the {w.value(value)} one"
    if prop == "location":
        prop, value = value
    where = w.en.location(prop)
    if where:
        return f"the one {where} {w.name(value)}"
    return None


def question_noun(amb: Ambiguity, w: Describer, is_pronoun) -> str:
    """The noun to ask about ("Which box, ...?"): the group's own, else its class, else "one"."""
    noun = amb.group.noun
    if not noun or is_pronoun(noun):
        return w.class_name(amb.cls) if amb.cls else "one"
    return noun
