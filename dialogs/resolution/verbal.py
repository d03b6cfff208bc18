"""Verbal group resolution: a verb and its complements become an action with thematic roles (table 5.1).

The action library says which complement fills which role; each filler is
grounded by the nominal resolver and checked against the role's range under
the open-world assumption: refused only when the KB knows it cannot belong to
the range (a class of the filler is disjoint with it).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

from action_library import Action, ActionLibrary, default_library
from dialogs.parser.model import NominalGroup, VerbalGroup
from dialogs.resolution.nominal import Referent, ResolutionError, Resolver


@dataclass(frozen=True)
class Filler:
    """One thematic role of an action and what fills it."""

    predicate: str
    referent: Referent
    slot: str
    prep: Optional[str] = None


@dataclass(frozen=True)
class GroundedAction:
    """An action as the speaker asked for it: type, performer, roles."""

    action: Action
    verb: str
    performer: str
    fillers: tuple[Filler, ...]
    negative: bool = False

    def statements(self, situation: str) -> list[str]:
        """The action as statements about ``situation`` (figure 5.5)."""
        out = [f"{situation} rdf:type {self.action.concept}", f"{situation} performedBy {self.performer}"]
        for f in self.fillers:
            for i in f.referent.ids:
                out.append(f"{situation} {f.predicate} {i}")
        return list(dict.fromkeys(out))

    def facts(self) -> list[str]:
        """Statements about newly created individuals among the fillers."""
        return [s for f in self.fillers for s in f.referent.facts]


class RangeViolation(ResolutionError):
    """A role filler known to be incompatible with the role's range ("give me the table")."""

    def __init__(self, action: Action, filler: str, role_range: str, clash: str, message: str):
        self.action, self.filler, self.range, self.clash = action, filler, role_range, clash
        super().__init__(message)


def _role(action: Action, slot: str, prep: Optional[str]):
    """The role a complement fills; a bare dative falls back on the "to" role ("give me" = "give to me")."""
    role = action.role_for(slot, prep)
    if role is None and slot == "bare_indirect":
        role = action.role_for("indirect", "to")
    return role


def slot_of(prep: Optional[str]) -> str:
    """The grammatical slot of an indirect complement: a bare dative or a prepositional one."""
    return "bare_indirect" if not prep else "indirect"


def ground_action(vg: VerbalGroup, performer: str, resolver: Resolver, *,
                  library: Optional[ActionLibrary] = None, explain=None) -> GroundedAction:
    """Resolve a verbal group's complements into thematic roles; raise RangeViolation for impossible fillers.

    ``explain(action, referent, range, clash) -> str`` phrases a refusal (the verbaliser provides it).
    """
    library = library or default_library()
    action = library.lookup(vg.verb) or library.unknown(vg.verb)
    fillers: list[Filler] = []
    complements: list[tuple[str, Optional[str], NominalGroup]] = []
    complements += [("direct_object", None, g) for g in vg.direct_objects]
    for ic in vg.indirect:
        prep = (ic.prep or "").lower() or None
        complements += [(slot_of(prep), prep, g) for g in ic.groups]
    missing = next((r for r in action.roles if r.slot == "direct_object" and not r.optional and not r.default), None)
    if missing and not vg.direct_objects and not any(r.accepts(s, p) and r.predicate == missing.predicate
                                                     for r in action.roles for s, p, _ in complements):
        raise ResolutionError(f"What do you want me to {vg.verb}?")
    roles = [(slot, prep, group, _role(action, slot, prep)) for slot, prep, group in complements]
    # where the theme is ("from the box") is grounded first: it narrows down the theme
    roles.sort(key=lambda r: not (r[3] and r[3].locates))
    near: list[str] = []
    for slot, prep, group, role in roles:
        try:
            extra = [f"?obj isAt {place}" for place in near] if slot == "direct_object" else []
            referent = resolver.resolve(group, extra=extra)
        except ResolutionError:
            if role and role.optional and resolver.vocab.pronoun_class(group.noun) == "anaphoric":
                continue                       # "stop it!": an idiomatic "it" of an optional role
            raise
        predicate = role.predicate if role else library.fallback_predicate
        if role and role.range:
            for ident in referent.ids:
                clash = resolver.k.disjoint_classes(ident, role.range)
                if clash:
                    msg = explain(action, vg, ident, role.range, clash[0]) if explain else \
                        f"I can't {vg.verb} that: it is not a {role.range}."
                    raise RangeViolation(action, ident, role.range, clash[0], msg)
        if role and role.locates:
            near.extend(referent.ids)
        fillers.append(Filler(predicate, referent, slot, prep))
    return GroundedAction(action=action, verb=vg.verb, performer=performer, fillers=tuple(fillers),
                          negative=vg.negative)
