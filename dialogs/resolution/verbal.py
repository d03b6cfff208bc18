"""Verbal group resolution: a verb and its complements become an action with thematic roles (table 5.1).

The action library says which complement fills which role; each filler is
grounded by the nominal resolver and checked against the role's range under
the open-world assumption: refused only when the KB knows it cannot belong to
the range (a class of the filler is disjoint with it).
"""

from __future__ import annotations

from dataclasses import replace
from typing import Callable, Optional

from action_library import ActionLibrary
from action_library import Role as LibraryRole
from dialogs.document import Action, CannotAct, Filler, Grounding, MissingObject
from dialogs.gateway import Gateway
from dialogs.parser.model import NominalGroup, VerbalGroup
from dialogs.resolution.nominal import Ungrounded
from dialogs.statements import Statement

#: ground(key, group, extra patterns, ranges the role accepts) -> Grounding; raises Ungrounded (or AmbiguousGroup)
Ground = Callable[[str, NominalGroup, tuple, tuple], Grounding]

#: (slot, preposition, group, key of the group in the sentence)
Complement = tuple[str, Optional[str], NominalGroup, str]


def roles_of(action, slot: str, prep: Optional[str]) -> list[LibraryRole]:
    """The roles a complement may fill, in the library's order; a bare dative falls back on the "to" roles
    ("give me" = "give to me")."""
    roles = [r for r in action.roles if r.accepts(slot, prep)]
    if not roles and slot == "bare_indirect":
        roles = [r for r in action.roles if r.accepts("indirect", "to")]
    return roles


def role_of(action, slot: str, prep: Optional[str]) -> Optional[LibraryRole]:
    """The first role a complement may fill (None when it fills none)."""
    return next(iter(roles_of(action, slot, prep)), None)


def slot_of(prep: Optional[str]) -> str:
    """The grammatical slot of an indirect complement: a bare dative or a prepositional one."""
    return "bare_indirect" if not prep else "indirect"


def complements(vg: VerbalGroup, key: str) -> list[Complement]:
    """The complements of a verbal group with their slot, preposition and key ("verbs.0.indirect.1.groups.0")."""
    out: list[Complement] = [("direct_object", None, g, f"{key}.direct_objects.{i}")
                             for i, g in enumerate(vg.direct_objects)]
    for j, ic in enumerate(vg.indirect):
        prep = (ic.prep or "").lower() or None
        out += [(slot_of(prep), prep, g, f"{key}.indirect.{j}.groups.{i}") for i, g in enumerate(ic.groups)]
    return out


def ground_action(vg: VerbalGroup, key: str, performer: str, ground: Ground, k: Gateway, library: ActionLibrary,
                  anaphoric: Callable[[Optional[str]], bool], theme: str = "actsOnObject",
                  situation: str = "Situation") -> Action:
    """Resolve a verbal group's complements into thematic roles with ``ground`` (which keeps each on the turn
    document); raises Ungrounded for an impossible filler. ``anaphoric(noun)``: is the noun "it"-like?
    ``theme``: the role of the direct object of a verb the library does not know (thesis 5.3.2);
    ``situation``: the class every action is a kind of."""
    action = library.lookup(vg.verb)
    if action is None:
        action = library.unknown(vg.verb)
        action = replace(action, concept=_action_class(action.concept, k, situation),
                         roles=action.roles + (LibraryRole(slot="direct_object", predicate=theme, optional=True),))
    found = complements(vg, key)
    missing = next((r for r in action.roles if r.slot == "direct_object" and not r.optional and not r.default), None)
    if missing and not vg.direct_objects and not any(r.accepts(s, p) and r.predicate == missing.predicate
                                                     for r in action.roles for s, p, _, _ in found):
        raise Ungrounded(MissingObject(vg.verb))
    roles = [(c, roles_of(action, c[0], c[1])) for c in found]
    # where the theme is ("from the box") is grounded first: it narrows down the theme
    roles.sort(key=lambda r: not any(x.locates for x in r[1]))
    near: list[str] = []
    fillers: list[Filler] = []
    for (slot, prep, group, gkey), candidates in roles:
        try:
            extra = [Statement("?obj", "isAt", place) for place in near] if slot == "direct_object" else []
            g = ground(gkey, group, tuple(extra), tuple(r.range for r in candidates if r.range))
        except Ungrounded:
            if candidates and all(r.optional for r in candidates) and anaphoric(group.noun):
                continue                       # "stop it!": an idiomatic "it" of an optional role
            raise
        role = _fitting(candidates, g, k, vg.verb, any(c[0] == "bare_indirect" for c in found))
        if role is not None and role.locates:
            near.extend(g.ids)
        fillers.append(Filler(role.predicate if role else library.fallback_predicate, g, slot, prep))
    return Action(concept=action.concept, verb=vg.verb, performer=performer, fillers=tuple(fillers),
                  negative=vg.negative)


ACTION_SUFFIX = "Action"


def _action_class(concept: str, k: Gateway, situation: str) -> str:
    """The class of a verb the library does not know: its capitalised lemma ("Polish"), unless the KB has a
    class of that name that no situation can be ("to milk" and the drink Milk): then "MilkAction", so that
    the action is not refused as a drink."""
    return concept + ACTION_SUFFIX if k.classes_disjoint(concept, situation) else concept


def _fitting(candidates: list[LibraryRole], g: Grounding, k: Gateway, verb: str, dative: bool):
    """The first role whose range the filler may belong to (open world: refused only when the KB knows it
    cannot); raises Ungrounded(CannotAct) when no role fits."""
    known = next((r for r in candidates if r.range and g.ids and all(k.is_instance_of(i, r.range) for i in g.ids)),
                 None)
    if known is not None:
        return known                    # "carry the tire to the yard": the yard is a place, not a recipient
    clash = None
    for role in candidates:
        bad = next(((i, c[0]) for i in g.ids for c in [k.disjoint_classes(i, role.range)] if c),
                   None) if role.range else None
        if bad is None:
            return role
        clash = clash or (role, bad)
    if clash is None:
        return None
    role, (ident, cls) = clash
    kind = sorted(k.classes_of(ident, direct=True))
    raise Ungrounded(CannotAct(verb, ident, kind[0] if kind else None, cls, role.range, dative=dative))
