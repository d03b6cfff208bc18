"""The action library: verbs the robot can act upon, their synonyms and thematic roles.

Thesis table 5.1. The verbs live in ``actions.yaml`` (data, not code; see
``README.md`` beside it for adding a verb); users can load their own file with
``load(path)``. ``default_library()`` is the shipped one (or ``$DIALOGS_ACTIONS``),
loaded once, validated by a schema (``dialogs.datafiles``).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Annotated, Literal, Optional, Union

from pydantic import StringConstraints, model_validator

from dialogs import datafiles
from dialogs.datafiles import Document, Schema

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


Word = Annotated[str, StringConstraints(pattern=r"^[a-z][a-z' -]*$")]        # a verb or preposition
KbName = Annotated[str, StringConstraints(pattern=r"^[A-Za-z_][A-Za-z0-9_]*(:[A-Za-z_][A-Za-z0-9_]*)?$")]


class RoleSpec(Schema):
    """One role as written in the file (see the comment at the top of ``actions.yaml``)."""

    slot: Literal["subject", "direct_object", "indirect", "bare_indirect"]
    predicate: KbName
    range: Optional[KbName] = None
    preps: list[Word] = []
    default: Optional[Literal["speaker", "robot"]] = None
    optional: bool = False
    locates: bool = False

    @model_validator(mode="after")
    def _preps_only_on_indirect(self) -> "RoleSpec":
        if self.preps and self.slot != "indirect":
            raise ValueError(f"preps only apply to the 'indirect' slot (this role's slot is {self.slot!r})")
        return self


class ActionSpec(Schema):
    """One verb as written in the file."""

    concept: Optional[KbName] = None
    synonyms: list[Word] = []
    roles: list[RoleSpec] = []


class LibrarySpec(Schema):
    """A whole action-library file."""

    fallback_predicate: KbName = "involves"
    actions: dict[Word, Optional[ActionSpec]]


def _action(verb: str, spec: Optional[ActionSpec]) -> Action:
    """The typed action of one verb of the file."""
    spec = spec or ActionSpec()
    roles = tuple(Role(slot=r.slot, predicate=r.predicate, range=r.range, preps=tuple(r.preps), default=r.default,
                       optional=r.optional, locates=r.locates) for r in spec.roles)
    return Action(verb=verb, concept=spec.concept or verb.capitalize(), synonyms=tuple(spec.synonyms), roles=roles)


def load(source: Union[str, Path, dict]) -> ActionLibrary:
    """Load an action library from a YAML file (or an already-parsed mapping).

    A malformed library raises ``DataFileError`` (a ValueError) naming the file, the line and the key:
    unknown keys, wrong types, bad slots, and a verb or synonym claimed by two actions."""
    doc = Document("(mapping)", source) if isinstance(source, dict) else datafiles.read(source)
    spec = doc.validate(LibrarySpec)
    owner: dict[str, str] = {}
    for verb, action in spec.actions.items():
        for i, word in enumerate([verb] + list(action.synonyms if action else [])):
            if word in owner and owner[word] != verb:
                path = ("actions", verb) if i == 0 else ("actions", verb, "synonyms", i - 1)
                raise doc.error(path, f"{word!r} already means the action {owner[word]!r}")
            owner[word] = verb
    return ActionLibrary(actions=tuple(_action(v, a) for v, a in spec.actions.items()),
                         fallback_predicate=spec.fallback_predicate)


def default_library() -> ActionLibrary:
    """The action library shipped with Dialogs, or the file named by ``$DIALOGS_ACTIONS`` (each loaded once)."""
    return _load_once(str(os.environ.get("DIALOGS_ACTIONS") or DEFAULT_FILE))


@lru_cache(maxsize=8)
def _load_once(path: str) -> ActionLibrary:
    return load(path)
