"""The dialogue modes' speech acts in English (Point & Learn, Odd One Out, the Spy game).

A mode (``dialogs.modes``) says things as ``Speech`` data; these functions fill
the templates of ``modes.yaml`` (``phrases.modes``) with the names the
``Describer`` gives: classes with their article ("a teapot"), objects as the
speaker can tell them apart ("the blue bottle"), features and places ("blue",
"on the table"). ``ACTS`` is joined to the replies' table (``replies.py``).
"""

from __future__ import annotations

from typing import Callable

from dialogs.document import Speech
from dialogs.verbalisation.describer import Describer
from dialogs.verbalisation.english import capitalise, indefinite, join

TYPE = "rdf:type"
LOCATION = "location"          # the Spy game's one question about where a thing is, whatever the predicate


def _p(w: Describer):
    return w.en.phrases.modes


def _a(w: Describer, cls: str) -> str:
    """A class with its article: "a teapot"."""
    return indefinite(w.class_name(cls))


def _line(s: Speech, w: Describer) -> str:
    """A fixed line of the modes' phrases (``words[0]`` names it): openings, "never mind", "Yes."."""
    return getattr(_p(w), s.words[0])


def _ask_concept(s: Speech, w: Describer) -> str:
    return _p(w).ask_concept.format(a_class=_a(w, s.values[0]))


def _learnt_kind(s: Speech, w: Describer) -> str:
    cls, kind = s.values
    return _p(w).learnt_kind.format(a_class=_a(w, cls), kind=w.class_name(kind))


def _learnt_object(s: Speech, w: Describer) -> str:
    return _p(w).learnt_object.format(thing=_p(w).odd_it, a_class=_a(w, s.values[0]))


def _described(w: Describer, ident: str) -> str:
    """What can be said of an object the robot cannot name: " white thing on the table" (or nothing)."""
    colours = [w.value(v) for p in w.en.features for v in w.k.values(ident, p)][:1]
    place = next(((p, o) for p in w.location_predicates for o in sorted(w.k.values(ident, p), key=str)), None)
    words = colours + (["thing"] if colours or place else [])
    if place:
        words.append(f"{w.en.location(place[0])} {w.name(place[1])}")
    return (" " + " ".join(words)) if words else ""


def _odd_ask_object(s: Speech, w: Describer) -> str:
    return _p(w).odd_ask_object.format(described=_described(w, s.ids[0]))


def _odd_ask_kind(s: Speech, w: Describer) -> str:
    """"Is it a kind of tableware?" (the object's own class) / "Is a computer a kind of device?"."""
    cls, kind = s.values
    it = _p(w).odd_it if s.ids else _a(w, cls)
    return _p(w).odd_ask_kind.format(it=it, kind=w.class_name(kind))


def _odd_one(s: Speech, w: Describer) -> str:
    kinds = join([w.en.plural(w.class_name(c)) for c in s.values], "or")
    return _p(w).odd_one.format(thing=w.distinguished(s.ids[0], list(s.each)), kinds=kinds)


def _odd_several(s: Speech, w: Describer) -> str:
    return _p(w).odd_several.format(things=w.names(list(s.ids)))


def option(w: Describer, prop: str, value) -> str:
    """How a value is offered: "a bottle", "blue", "on the table"."""
    if prop == TYPE:
        return _a(w, value)
    if prop == LOCATION:
        pred, place = value
        return f"{w.en.location(pred) or 'at'} {w.name(place)}"
    return w.value(value)


def _guess_ask(s: Speech, w: Describer) -> str:
    """"What kind of thing is it: a bottle or a cup?", "What colour is it?", "Where is it: on the table or
    in the box?" (``count`` 1: an open question, the values not listed)."""
    p = _p(w)
    options = join([option(w, s.predicate, v) for v in s.values], "or")
    if s.predicate == TYPE:
        return p.guess_kind_open if s.count else p.guess_kind.format(options=options)
    if s.predicate == LOCATION:
        return p.guess_place.format(options=options)
    feature = w.en.feature(s.predicate)
    return p.guess_feature_open.format(feature=feature) if s.count else \
        p.guess_feature.format(feature=feature, options=options)


def _guess_yes_no(s: Speech, w: Describer) -> str:
    return _p(w).guess_yes_no.format(value=option(w, s.predicate, s.values[0]))


def _guess_is(s: Speech, w: Describer) -> str:
    return _p(w).guess_is.format(thing=w.distinguished(s.ids[0], list(s.each) or list(s.ids)))


def _guess_found(s: Speech, w: Describer) -> str:
    return _p(w).guess_found.format(thing=w.distinguished(s.ids[0], list(s.each) or list(s.ids)))


def _guess_tie(s: Speech, w: Describer) -> str:
    return _p(w).guess_tie.format(things=w.names(list(s.ids)))


def _think_reply(s: Speech, w: Describer) -> str:
    p = _p(w)
    return {"yes": p.think_yes, "no": p.think_no}.get(s.values[0], p.think_unknown)


def _think_told(s: Speech, w: Describer) -> str:
    """"It is yellow." / "It is on the table." (about the secret object, never naming it)."""
    said = [option(w, LOCATION if isinstance(v, tuple) else s.predicate, v) for v in s.values]
    return capitalise(_p(w).think_told.format(value=join(said)))


def _think_found(s: Speech, w: Describer) -> str:
    return _p(w).think_found.format(thing=w.distinguished(s.ids[0], list(s.each) or list(s.ids)))


def _think_reveal(s: Speech, w: Describer) -> str:
    return _p(w).think_reveal.format(thing=w.distinguished(s.ids[0], list(s.each) or list(s.ids)))


def _not_understood(s: Speech, w: Describer) -> str:
    return w.en.phrases.answer_not_understood


ACTS: dict[str, Callable[[Speech, Describer], str]] = {
    "mode_line": _line, "mode_not_understood": _not_understood,
    "ask_concept": _ask_concept, "learnt_kind": _learnt_kind, "learnt_object": _learnt_object,
    "odd_ask_object": _odd_ask_object, "odd_ask_kind": _odd_ask_kind, "odd_one": _odd_one,
    "odd_several": _odd_several,
    "guess_ask": _guess_ask, "guess_yes_no": _guess_yes_no, "guess_is": _guess_is, "guess_found": _guess_found, "guess_tie": _guess_tie,
    "think_reply": _think_reply, "think_told": _think_told, "think_found": _think_found,
    "think_reveal": _think_reveal,
}
