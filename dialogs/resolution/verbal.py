"""Verbal group resolution: a verb and its complements become an action with thematic roles (table 5.1).

The action library says which complement fills which role; each filler is
grounded by the nominal resolver and checked against the role's range under
the open-world assumption: refused only when the KB knows it cannot belong to
the range (a class of the filler is disjoint with it).
"""

from __future__ import annotations

from typing import Callable, Optional

from action_library import ActionLibrary
from action_library import Role as LibraryRole
from dialogs.document import Action, CannotAct, Filler, Grounding, MissingObject
from dialogs.gateway import Gateway
from dialogs.parser.model import NominalGroup, VerbalGroup
from dialogs.resolution.nominal import Ungrounded
from dialogs.statements import Statement

#: ground(key, group, extra patterns) -> Grounding; raises Ungrounded (or AmbiguousGroup)
Ground = Callable[[str, NominalGroup, tuple], Grounding]

#: (slot, preposition, group, key of the group in the sentence)
Complement = tuple[str, Optional[str], NominalGroup, str]


def role_of(action, slot: str, prep: Optional[str]) -> Optional[LibraryRole]:
    """The role a complement fills; a bare dative falls back on the "to" role ("give me" = "give to me")."""
    role = action.role_for(slot, prep)
    if role is None and slot == "bare_indirect":
        role = action.role_for("indirect", "to")
    return role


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
                  anaphoric: Callable[[Optional[str]], bool]) -> Action:
    """Resolve a verbal group's complements into thematic roles with ``ground`` (which keeps each on the turn
    document); raises Ungrounded for an impossible filler. ``anaphoric(noun)``: is the noun "it"-like?"""
    action = library.lookup(vg.verb) or library.unknown(vg.verb)
    found = complements(vg, key)
    missing = next((r for r in action.roles if r.slot == "direct_object" and not r.optional and not r.default), None)
    if missing and not vg.direct_objects and not any(r.accepts(s, p) and r.predicate == missing.predicate
                                                     for r in action.roles for s, p, _, _ in found):
        raise Ungrounded(MissingObject(vg.verb))
    roles = [(c, role_of(action, c[0], c[1])) for c in found]
    # where the theme is ("from the box") is grounded first: it narrows down the theme
    roles.sort(key=lambda r: not (r[1] and r[1].locates))
    near: list[str] = []
    fillers: list[Filler] = []
    for (slot, prep, group, gkey), role in roles:
        try:
            extra = [Statement("?obj", "isAt", place) for place in near] if slot == "direct_object" else []
            g = ground(gkey, group, tuple(extra))
        except Ungrounded:
            if role and role.optional and anaphoric(group.noun):
                continue                       # "stop it!": an idiomatic "it" of an optional role
            raise
        predicate = role.predicate if role else library.fallback_predicate
        if role and role.range:
            for ident in g.ids:
                clash = k.disjoint_classes(ident, role.range)
                if clash:
                    kind = sorted(k.classes_of(ident, direct=True))
                    raise Ungrounded(CannotAct(vg.verb, ident, kind[0] if kind else None, clash[0], role.range,
                                               dative=any(s == "bare_indirect" for s, _, _, _ in found)))
        if role and role.locates:
            near.extend(g.ids)
        fillers.append(Filler(predicate, g, slot, prep))
    return Action(concept=action.concept, verb=vg.verb, performer=performer, fillers=tuple(fillers),
                  negative=vg.negative)
