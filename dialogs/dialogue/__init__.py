"""The dialogue: a session owning the dialogue state and running the stages on each turn document.

``Session(kb, speaker).handle(text) -> Reply`` is the whole contract; ``Reply``
and its ``ReplyKind`` are the one reply type every front end shows.
"""

from dialogs.dialogue.reply import Candidate, Clarification, Reply, ReplyKind
from dialogs.dialogue.session import Session

__all__ = ["Session", "Reply", "ReplyKind", "Clarification", "Candidate"]
