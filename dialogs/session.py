"""The session contract, where front ends have always imported it: ``from dialogs.session import Session, Reply``.

The session and the stage runner live in ``dialogs.dialogue``.
"""

from dialogs.dialogue.reply import Candidate, Clarification, Reply, ReplyKind
from dialogs.dialogue.session import MAX_INPUT, Session

REPLY_KINDS = tuple(k.value for k in ReplyKind)

__all__ = ["Session", "Reply", "ReplyKind", "Clarification", "Candidate", "MAX_INPUT", "REPLY_KINDS"]
