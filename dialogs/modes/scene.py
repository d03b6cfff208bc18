"""What the modes look at in the KB: the objects someone perceives, what the robot cannot classify, what a
set of objects shares.

An object is unknown to the robot when its only classes say nothing of what it
is: the classes any perceived object has (``unclassifying_classes`` of
``modes.yaml``, with their super-classes) and classes the taxonomy does not
place (perception's ``Object``). What several objects share is the common
ancestors algorithm (3.2.1) folded over the set. Reads only, through the
session's gateway.
"""

from __future__ import annotations

from typing import Any, Iterable, Optional, Sequence

from dialogs.statements import Statement, is_name

THING = "owl:Thing"


def _found(s: Any, patterns: Iterable[str], agent: str, model: str) -> set:
    """Solutions for ``?x`` of perception patterns ({x}, {speaker}) in a model."""
    out: set = set()
    for p in patterns:
        out.update(s.k.find([Statement.parse(p.format(x="?x", speaker=agent))], "?x", models=[model]))
    return out


def objects(s: Any, agent: str, model: Optional[str] = None) -> list[str]:
    """The objects ``agent`` perceives (in ``model``, default the agent's): what it sees, or, when the
    model says nothing of that, every individual it holds; never a colour, a person, an action, a class,
    nor what is hidden from the agent. Sorted."""
    model = model or agent
    vocab, data = s.language.vocab, s.language.modes
    seen = _found(s, vocab.visible_patterns, agent, model)
    if not seen:
        seen = set(s.k.find([Statement("?x", "rdf:type", "?c")], "?x", models=[model]))
    excluded = _found(s, vocab.hidden_patterns, agent, model)
    for cls in data.not_objects:
        excluded.update(s.k.find([Statement("?x", "rdf:type", cls)], "?x", models=[model]))
    agents = (s.speaker, s.robot, agent)
    return sorted(x for x in seen if isinstance(x, str) and is_name(x) and ":" not in x and x not in excluded
                  and x not in agents and not is_class(s, x, model) and is_thing(s, x, model))


def is_thing(s: Any, term: str, model: str) -> bool:
    """Does the term have a class of the domain (not only owl:/rdf: ones: a property is no thing)?"""
    return any(":" not in c for c in s.k.classes_of(term, models=[model]))


def things(s: Any, perceived: Sequence[str], model: str) -> list[str]:
    """The perceived objects minus the setting: what others of them are on or in (``setting_predicates``)."""
    setting = {o for o in perceived for pred in s.language.modes.setting_predicates
               if any(x.p == pred and x.o == o and x.s in perceived for x in s.k.about(o, [model]))}
    return [o for o in perceived if o not in setting]


def is_class(s: Any, term: str, model: str) -> bool:
    """Is the term a class (declared, or in the taxonomy) rather than an individual?"""
    return any(x.p == "rdfs:subClassOf" or (x.s == term and x.p == "rdf:type" and x.o in ("owl:Class", "rdfs:Class"))
               for x in s.k.about(term, [model]) if x.s == term)


def silent_classes(s: Any) -> set:
    """Classes that say nothing of what a thing is: the unclassifying ones, their super-classes, owl:Thing,
    and those the verbaliser never names (ActiveConcept)."""
    out = {THING} | set(s.language.phrases.unspeakable_classes)
    for cls in s.language.modes.unclassifying_classes:
        out.add(cls)
        out.update(s.k.superclasses(cls))
    return out


def placed(s: Any, cls: str) -> bool:
    """Does the taxonomy place the class (a named super-class other than owl:Thing)?"""
    return any(c != THING for c in s.k.superclasses(cls))


def kinds(s: Any, ident: str, model: str) -> list[str]:
    """The classes of an individual that say what it is (placed, not silent), sorted."""
    silent = silent_classes(s)
    return sorted(c for c in s.k.classes_of(ident, models=[model])
                  if c not in silent and is_name(c) and placed(s, c))


def _ancestors(s: Any, ident: str, model: str) -> set:
    """The named classes of an individual in a model; of a class, itself and its super-classes."""
    classes = {c for c in s.k.classes_of(ident, models=[model]) if is_name(c)}
    if classes:
        return classes
    supers = set(s.k.superclasses(ident))
    return supers | {ident} if supers else set()


def unknown(s: Any, ident: str, model: str) -> bool:
    """Does the robot know nothing of what the object is?"""
    return not kinds(s, ident, model)


def shared(s: Any, ids: Sequence[str], model: str) -> list[str]:
    """The most specific classes every one of ``ids`` belongs to (common ancestors folded over the set),
    silent classes left out; sorted."""
    ids = list(ids)
    if not ids:
        return []
    if len(ids) == 1:
        return kinds(s, ids[0], model)
    # algorithm 3.2.1 over the set at once: the classes all share, then the most specific of them (the same
    # as folding common_ancestors pair by pair, as an individual's classes hold their super-classes), from
    # the classes the turn has read anyway
    common = set.intersection(*(_ancestors(s, i, model) for i in ids))
    common = {c for c in common if not any(d != c and c in s.k.superclasses(d) for d in common)}
    silent = silent_classes(s)
    return sorted(c for c in common if c not in silent)
