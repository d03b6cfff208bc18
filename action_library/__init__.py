"""The action library: verbs the robot can act upon, their synonyms and thematic roles.

Thesis table 5.1. The verbs live in ``actions.yaml`` (data, not code); users
can load their own file with ``load(path)``. ``default_library()`` is the
shipped one, loaded once.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Optional, Union

import yaml

SLOTS = ("subject", "direct_object", "indirect", "bare_indirect")
DEFAULT_FILE = Path(__file__).with_name("actions.yaml")


@dataclass(frozen=True)
class Role:
    """How one grammatical slot of a verb becomes a thematic role (one row of table 5.1)."""

    slot: str
    predicate: str
    range: Optional[str] = None
    preps: tuple[str, ...] = ()
    default: Optional[str] = None      # "speaker" or "robot" when the slot is empty
    optional: bool = False
    locates: bool = False              # the filler is where the theme is ("take it *from the box*")

    def accepts(self, slot: str, prep: Optional[str] = None) -> bool:
        """Does a complement in ``slot`` (with preposition ``prep``) fill this role?"""
        if slot != self.slot:
            return False
        return slot != "indirect" or not self.preps or (prep or "") in self.preps


@dataclass(frozen=True)
class Action:
    """A verb the robot understands: its KB concept and its roles."""

    verb: str
    concept: str
    synonyms: tuple[str, ...] = ()
    roles: tuple[Role, ...] = ()

    def role_for(self, slot: str, prep: Optional[str] = None) -> Optional[Role]:
        """The first role a complement in this slot fills, or None (it then `involves` the action)."""
        return next((r for r in self.roles if r.accepts(slot, prep)), None)


@dataclass(frozen=True)
class ActionLibrary:
    """All known actions, looked up by verb or synonym."""

    actions: tuple[Action, ...]
    fallback_predicate: str = "involves"

    def lookup(self, verb: str) -> Optional[Action]:
        """The action for a verb lemma or one of its synonyms (case-insensitive), or None."""
        v = (verb or "").lower().strip()
        for a in self.actions:
            if v == a.verb or v in a.synonyms:
                return a
        return None

    def unknown(self, verb: str) -> Action:
        """An action for a verb the library does not know: concept = capitalised lemma, subject performs it."""
        concept = "".join(w.capitalize() for w in (verb or "Action").replace("-", " ").split()) or "Action"
        return Action(verb=verb, concept=concept,
                      roles=(Role(slot="subject", predicate="performedBy", default="robot"),))


def load(source: Union[str, Path, dict]) -> ActionLibrary:
    """Load an action library from a YAML file (or an already-parsed mapping); raises ValueError when malformed."""
    data = source if isinstance(source, dict) else yaml.safe_load(Path(source).read_text(encoding="utf-8"))
    if not isinstance(data, dict) or not isinstance(data.get("actions"), dict):
        raise ValueError(f"{source}: an action library needs an 'actions' mapping")
    actions = []
    for verb, spec in data["actions"].items():
        spec = spec or {}
        roles = []
        for r in spec.get("roles", []) or []:
            if r.get("slot") not in SLOTS or not r.get("predicate"):
                raise ValueError(f"{source}: action {verb!r}: bad role {r!r} (slot one of {SLOTS}, predicate needed)")
            roles.append(Role(slot=r["slot"], predicate=r["predicate"], range=r.get("range"),
                              preps=tuple(str(p).lower() for p in r.get("preps", []) or []),
                              default=r.get("default"), optional=bool(r.get("optional", False)),
                              locates=bool(r.get("locates", False))))
        actions.append(Action(verb=str(verb).lower(), concept=spec.get("concept") or str(verb).capitalize(),
                              synonyms=tuple(str(s).lower() for s in spec.get("synonyms", []) or []),
                              roles=tuple(roles)))
    return ActionLibrary(actions=tuple(actions), fallback_predicate=data.get("fallback_predicate", "involves"))


@lru_cache(maxsize=1)
def default_library() -> ActionLibrary:
    """The action library shipped with Dialogs."""
    return load(DEFAULT_FILE)
