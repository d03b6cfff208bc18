"""What the robot answers to one input: the one closed type every front end shows.

``Reply`` is what ``Session.handle`` returns; its ``kind`` is a ``ReplyKind``
(the REST models reuse it), ``added`` / ``removed`` say what the turn changed
in the KB per model, ``answer`` is the grounded answer of a question and
``clarification`` the question the robot asks back, with its candidates.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum
from typing import Any, Optional, Union


class ReplyKind(str, Enum):
    """The kinds of reply (also their JSON values)."""

    ACK = "ack"                       # an order or a fact was understood and recorded
    ANSWER = "answer"                 # a question was answered
    CLARIFICATION = "clarification"   # the robot asks which one was meant; the next input answers
    FAILURE = "failure"               # the input could not be understood or grounded; nothing was added
    SOCIAL = "social"                 # greetings, thanks, help

    def __str__(self) -> str:
        return self.value


@dataclass(frozen=True)
class Candidate:
    """One possible referent of an ambiguous group; ``text`` is a valid answer ("the green one")."""

    id: str
    text: str

    def to_json(self) -> dict[str, Any]:
        return {"id": self.id, "text": self.text}


@dataclass(frozen=True)
class Clarification:
    """A question the robot asks back, with the candidates it hesitates between (maybe none)."""

    question: str
    candidates: tuple[Candidate, ...] = ()

    def to_json(self) -> dict[str, Any]:
        return {"question": self.question, "candidates": [c.to_json() for c in self.candidates]}


@dataclass(frozen=True)
class Reply:
    """What the robot answers to one ``handle`` call, with what it changed in the KB."""

    text: str
    kind: ReplyKind = ReplyKind.ACK
    added: dict[str, list[str]] = field(default_factory=dict)
    removed: dict[str, list[str]] = field(default_factory=dict)
    answer: Union[list[str], str, None] = None
    clarification: Optional[Clarification] = None
    closing: bool = False        # the speaker ended the dialogue ("bye"): a front end may close it

    def to_json(self) -> dict[str, Any]:
        return {
            "text": self.text,
            "kind": self.kind.value,
            "added": {m: list(s) for m, s in self.added.items()},
            "removed": {m: list(s) for m, s in self.removed.items()},
            "answer": self.answer if not isinstance(self.answer, (list, tuple)) else list(self.answer),
            "clarification": self.clarification.to_json() if self.clarification else None,
            "closing": self.closing,
        }
