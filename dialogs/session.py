"""One dialogue with one speaker: text in, grounded reply out.

The session is transport-agnostic (REPL, REST, XMPP and the evaluation harness
all drive it). It keeps the dialogue history (for anaphora), the pending
clarification (the next ``handle`` answers it) and the KB handle; all the
grounding work is delegated to the pipeline stages (parser ▸ resolution ▸
interpretation ▸ verbalisation). ``handle`` never raises.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from typing import Any, Optional, Union

log = logging.getLogger(__name__)

REPLY_KINDS = ("ack", "answer", "clarification", "failure", "social")
MAX_INPUT = 20_000          # characters; longer inputs are refused, not truncated
MAX_CLARIFICATION_ROUNDS = 3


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
    kind: str = "ack"
    added: dict[str, list[str]] = field(default_factory=dict)
    removed: dict[str, list[str]] = field(default_factory=dict)
    answer: Union[list[str], str, None] = None
    clarification: Optional[Clarification] = None
    closing: bool = False        # the speaker ended the dialogue ("bye"): a front end may close it

    def to_json(self) -> dict[str, Any]:
        return {
            "text": self.text,
            "kind": self.kind,
            "added": {m: list(s) for m, s in self.added.items()},
            "removed": {m: list(s) for m, s in self.removed.items()},
            "answer": self.answer if not isinstance(self.answer, (list, tuple)) else list(self.answer),
            "clarification": self.clarification.to_json() if self.clarification else None,
            "closing": self.closing,
        }


class Session:
    """A dialogue between the robot and one speaker, over one knowledge base.

    ``speaker`` and ``robot`` are KB ids (characters a KB name cannot hold, as in a JID, become "_").
    """

    def __init__(self, kb: Any, speaker: str = "human", robot: str = "myself"):
        from dialogs.interpretation.pipeline import Pipeline  # spaCy loads only when a session is made

        self.kb = kb
        self.speaker = speaker
        self.robot = robot
        self.history: list[tuple[str, str]] = []
        self._pipeline = Pipeline(kb, speaker=speaker, robot=robot)

    @property
    def pending(self) -> Optional[Clarification]:
        """The open clarification question (the next ``handle`` is its answer), or None."""
        return self._pipeline.pending_clarification

    def handle(self, text: Any) -> Reply:
        """Process one input (one or several sentences, or the answer to a pending question)."""
        try:
            reply = self._handle(text)
        except Exception as exc:  # the contract: never raise, always say something useful
            log.exception("failed to handle %r", text)
            self._pipeline.forget_pending()
            reply = Reply(
                text=f"Sorry, something went wrong while I was processing that ({type(exc).__name__}). "
                "Could you say it differently?",
                kind="failure",
                added=self._pipeline.drain_added(),
                removed=self._pipeline.drain_removed(),
            )
        self.history.append((text if isinstance(text, str) else repr(text), reply.text))
        return reply

    def _handle(self, text: Any) -> Reply:
        """Validate the input, then let the pipeline process it."""
        if not isinstance(text, str):
            return Reply("I can only understand text.", kind="failure")
        text = text.strip()
        if not text:
            if self.pending:
                return Reply(self.pending.question, kind="clarification", clarification=self.pending)
            return Reply("I didn't get anything. Could you say it again?", kind="failure")
        if len(text) > MAX_INPUT:
            self._pipeline.forget_pending()
            return Reply(f"That is too long for me ({len(text)} characters). Could you say it in shorter sentences?",
                         kind="failure")
        return self._pipeline.handle(text)
