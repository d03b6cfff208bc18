"""What a dialogue mode is: a small object the session consults for each input.

A mode keeps its own state (the game being played, the object being learnt),
reads the speaker's inputs with the pipeline's own parts (the parse, grounding
among candidates, the KB's categorisation) and answers with outcomes: data,
like any sentence's — what to say as a speech act rendered by
``dialogs/verbalisation/modes.py``, what to write in which model. The session
commits and says them as it does every outcome; a mode never writes to the KB
nor produces English itself. The hooks, called by ``dialogs.dialogue.session``:

- ``opening``: what the robot says when the mode starts (the robot-initiated dialogues);
- ``consult``: before the pipeline, for each input: outcomes to say instead, or None (the pipeline handles it);
- ``settle``: before each sentence is resolved: what some of its groups stand for (in the Spy game, "it"
  is the thing the robot thinks of);
- ``review``: after each sentence the pipeline interpreted: another outcome for it, or None;
- ``follow_up``: after the pipeline handled an input: outcomes to add to its reply (a question asked again);
- ``asking``: the robot waits for the answer to a question of the mode (the reply is then a clarification).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Optional, Sequence

from dialogs.document import Outcome, Speech, Unit
from dialogs.parser.model import Sentence

if TYPE_CHECKING:   # the session is only handed to the hooks, never imported at run time (no cycle)
    from dialogs.dialogue.session import Session

Outcomes = tuple[Outcome, ...]


def line(act: str, kind: str = "social", **speech: Any) -> Outcome:
    """An outcome that only says something: the speech act ``act`` with its fields (see ``Speech``)."""
    return Outcome(kind, Speech(act, **speech))


class Mode:
    """The plain dialogue (``chat``): every input goes through the pipeline untouched.

    Subclasses override the hooks they need; ``asked`` is the question the robot waits an answer to.
    ``reasks``: after an input the pipeline handled while a question was open, ask it again.
    """

    name = "chat"
    options: tuple[str, ...] = ()       # the option keys of ModeSpec this mode reads
    reasks = False

    def __init__(self, spec: Any = None):
        self.spec = spec
        self.asked: Optional[Outcome] = None

    @property
    def asking(self) -> bool:
        return self.asked is not None

    def ask(self, question: Outcome, *before: Outcome) -> Outcomes:
        """Say ``before``, then ask ``question`` (remembered until answered)."""
        self.asked = question
        return tuple(before) + (question,)

    def done(self, *said: Outcome) -> Outcomes:
        """Say these; no question is open any more."""
        self.asked = None
        return tuple(said)

    # ------------------------------------------------------------ hooks
    def opening(self, session: "Session") -> Outcomes:
        return ()

    def consult(self, text: str, sentences: Sequence[Sentence], session: "Session") -> Optional[Outcomes]:
        return None

    def settle(self, sentence: Sentence, session: "Session") -> dict:
        """Groups of the sentence → the ``Choice`` they stand for (as a clarification answer would settle them)."""
        return {}

    def review(self, unit: Unit, session: "Session") -> Optional[Outcome]:
        return None

    def follow_up(self, session: "Session", before: Optional[Outcome]) -> Outcomes:
        """After an input the pipeline handled while ``before`` was the open question: that question again
        (``reasks``), or it is dropped (the speaker moved on). A question asked during the input stays."""
        if before is None or self.asked is not before:
            return ()
        if self.reasks:
            return (self.asked,)
        self.asked = None
        return ()
