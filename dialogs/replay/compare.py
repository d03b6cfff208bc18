"""Comparing what a replay got with what was recorded, modulo what differs between two runs by design.

Two runs of the same session make different ids: the pipeline names new
individuals ``give_39e68b`` (a word, ``_`` and 6 random hex digits), the KB numbers
its subscriptions ``evt_12``, and the RDF parser labels the blank nodes of an
ontology (``_:l0_nd9e1...``) afresh in each process. Such ids match when they have the same word before
the digits *and* the pairing stays one to one over the whole replay: once the
recording's ``give_39e68b`` met the replay's ``give_a0c4e1``, every later
``give_39e68b`` must be ``give_a0c4e1`` and nothing else may be. Timestamps
(ISO 8601, or ``20261217-051307`` as in generated file names) match any
timestamp. Lists are compared in order; when that fails and they hold generated
ids (a sorted result whose order depends on the random digits) they are compared
as multisets. Everything else must be equal, with its JSON type (``1`` is not ``true``).
"""

from __future__ import annotations

import re
from typing import Any

_TOKENS = re.compile(r"(?P<id>\b[A-Za-z_][A-Za-z0-9_]*_[0-9a-f]{6}\b)"
                     r"|(?P<evt>\bevt_[0-9]+\b)"
                     r"|(?P<bnode>_:[A-Za-z0-9_]+)"
                     r"|(?P<time>\b\d{4}-\d{2}-\d{2}[T ]\d{2}:\d{2}:\d{2}(?:\.\d+)?(?:Z|[+-]\d{2}:?\d{2})?"
                     r"|\b\d{8}-\d{6}\b)")


def pieces(text: str) -> list[tuple[str, str]]:
    """A string cut into ``(kind, text)``: kind ``""`` for plain text, else ``id``, ``evt``, ``bnode`` or ``time``."""
    out, at = [], 0
    for m in _TOKENS.finditer(text):
        if m.start() > at:
            out.append(("", text[at:m.start()]))
        out.append((m.lastgroup, m.group()))
        at = m.end()
    if at < len(text):
        out.append(("", text[at:]))
    return out


def _has_generated(value: Any) -> bool:
    if isinstance(value, str):
        return any(kind in GENERATED for kind, _ in pieces(value))
    if isinstance(value, dict):
        return any(_has_generated(v) for v in value.values()) or any(_has_generated(k) for k in value)
    if isinstance(value, list):
        return any(_has_generated(v) for v in value)
    return False


GENERATED = ("id", "evt", "bnode")


def _base(ident: str) -> str:
    """What two paired ids must share: the word before the digits, or the kind of id."""
    if ident.startswith("evt_"):
        return "evt"
    return "_:" if ident.startswith("_:") else ident[:-7]


class Ids:
    """The one-to-one pairing of the recording's generated ids with the replay's, built as the replay goes."""

    def __init__(self) -> None:
        self.forward: dict[str, str] = {}
        self.backward: dict[str, str] = {}

    def copy(self) -> "Ids":
        other = Ids()
        other.forward, other.backward = dict(self.forward), dict(self.backward)
        return other

    def adopt(self, other: "Ids") -> None:
        self.forward, self.backward = other.forward, other.backward

    def pair(self, recorded: str, replayed: str) -> bool:
        """Pair two ids (True), or say they cannot be (False: another pairing holds, or different words)."""
        if _base(recorded) != _base(replayed):
            return False
        known = self.forward.get(recorded)
        if known is not None or replayed in self.backward:
            return known == replayed and self.backward.get(replayed) == recorded
        self.forward[recorded], self.backward[replayed] = replayed, recorded
        return True

    def translate(self, value: Any) -> Any:
        """A recorded value with the generated ids the replay knows by another name renamed (for its requests)."""
        if isinstance(value, str):
            return "".join(self.forward.get(text, text) if kind in GENERATED else text
                           for kind, text in pieces(value))
        if isinstance(value, list):
            return [self.translate(v) for v in value]
        if isinstance(value, dict):
            return {self.translate(k): self.translate(v) for k, v in value.items()}
        return value


def _same_text(recorded: str, replayed: str, ids: Ids) -> bool:
    if recorded == replayed and not _TOKENS.search(recorded):
        return True
    a, b = pieces(recorded), pieces(replayed)
    if len(a) != len(b):
        return False
    for (kind_a, text_a), (kind_b, text_b) in zip(a, b):
        if kind_a != kind_b:
            return False
        if kind_a == "":
            if text_a != text_b:
                return False
        elif kind_a in GENERATED and not ids.pair(text_a, text_b):
            return False
    return True


def _same_list(recorded: list, replayed: list, ids: Ids) -> bool:
    if len(recorded) != len(replayed):
        return False
    trial = ids.copy()
    if all(same(a, b, trial) for a, b in zip(recorded, replayed)):
        ids.adopt(trial)
        return True
    if not (_has_generated(recorded) or _has_generated(replayed)):
        return False
    trial, left = ids.copy(), list(replayed)
    for a in recorded:
        for i, b in enumerate(left):
            attempt = trial.copy()
            if same(a, b, attempt):
                trial.adopt(attempt)
                del left[i]
                break
        else:
            return False
    ids.adopt(trial)
    return True


def same(recorded: Any, replayed: Any, ids: Ids) -> bool:
    """Do two JSON values match modulo generated ids and timestamps? Pairs ids in ``ids`` only when they do."""
    if isinstance(recorded, bool) or isinstance(replayed, bool):
        return type(recorded) is type(replayed) and recorded == replayed
    if isinstance(recorded, str) and isinstance(replayed, str):
        return _same_text(recorded, replayed, ids)
    if isinstance(recorded, list) and isinstance(replayed, list):
        return _same_list(recorded, replayed, ids)
    if isinstance(recorded, dict) and isinstance(replayed, dict):
        if len(recorded) != len(replayed):
            return False
        trial = ids.copy()
        keys = {}
        for key in recorded:
            match = next((k for k in replayed if k not in keys.values() and _same_text(key, k, trial)), None)
            if match is None or not same(recorded[key], replayed[match], trial):
                return False
            keys[key] = match
        ids.adopt(trial)
        return True
    if isinstance(recorded, (int, float)) and isinstance(replayed, (int, float)):
        return recorded == replayed
    return recorded is None and replayed is None


def difference(recorded: Any, replayed: Any, ids: Ids) -> str:
    """In words, how a replayed value differs from the recorded one (for lists: what each has that the other has not)."""
    if isinstance(recorded, list) and isinstance(replayed, list):
        def lacking(these: list, those: list, flip: bool) -> list:
            return [x for x in these if not any(same(y, x, ids.copy()) if flip else same(x, y, ids.copy())
                                                for y in those)]
        extra, missing = lacking(replayed, recorded, True), lacking(recorded, replayed, False)
        if extra or missing:
            parts = [f"the replay has {shown(extra)} that the recording has not"] if extra else []
            parts += [f"the recording has {shown(missing)} that the replay has not"] if missing else []
            return "; ".join(parts)
        return f"the same {len(recorded)} items in another order: {shown(replayed)}"
    return f"{shown(replayed)}; the recording has {shown(recorded)}"


def shown(value: Any, limit: int = 240) -> str:
    """A value in a message, cut to ``limit`` characters."""
    text = repr(value)
    return text if len(text) <= limit else text[:limit - 1] + "…"
