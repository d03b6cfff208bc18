"""What interpreting one sentence produced, before the session turns it into a Reply."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Union


@dataclass(frozen=True)
class Outcome:
    """The result of one sentence: what to say, its kind, the grounded answer, what it talked about."""

    kind: str                                   # ack | answer | failure | social
    text: str
    answer: Union[list, str, None] = None
    mentions: tuple[str, ...] = ()              # ids spoken about, topic first (for anaphora)
    topic_class: Optional[str] = None           # class of the topic ("the green one" → its noun)
    topic_noun: Optional[str] = None
    active: tuple[str, ...] = ()                # ids to mark as ActiveConcept
    closing: bool = False                       # a farewell: the dialogue ends here


def failure(text: str) -> Outcome:
    """An outcome saying the sentence could not be understood or grounded."""
    return Outcome(kind="failure", text=text)
