"""What the dialogue has talked about so far: the anaphora history.

Each processed sentence leaves the ids it mentioned (the topic first); "it"
is the most recent topic, "the other tape" excludes the tape mentioned last,
"the green one" borrows the noun of the last group (thesis 5.2, algorithm 5.2.3).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterator, Optional

HISTORY_LENGTH = 20      # sentences remembered for anaphora
RECENT_SENTENCES = 3     # "just mentioned" = in the last few sentences


@dataclass
class DialogueContext:
    """Mentions per sentence (most recent last) and the class of the last group spoken about."""

    mentions: list[tuple[str, ...]] = field(default_factory=list)
    named: tuple[str, ...] = ()             # what the speaker named in the last sentence (its groups)
    last_class: Optional[str] = None
    last_noun: Optional[str] = None
    last_plural: tuple[str, ...] = ()       # the last group that denoted several things ("them")

    def note(self, ids: list[str], cls: Optional[str] = None, noun: Optional[str] = None,
             named: tuple[str, ...] = ()) -> None:
        """Record the ids a sentence mentioned (topic first) and the ones its groups named."""
        ids = tuple(dict.fromkeys(i for i in ids if i))
        if ids:
            self.mentions.append(ids)
            del self.mentions[:-HISTORY_LENGTH]
            self.named = tuple(dict.fromkeys(i for i in named if i))
        if cls:
            self.last_class = cls
            self.last_noun = noun

    def recent(self, limit: Optional[int] = None, exclude: tuple[str, ...] = ()) -> Iterator[str]:
        """Mentioned ids, most recent sentence first (topic first within a sentence)."""
        sentences = self.mentions[::-1] if limit is None else self.mentions[::-1][:limit]
        seen = set(exclude)
        for ids in sentences:
            for i in ids:
                if i not in seen:
                    seen.add(i)
                    yield i

    def last_mentioned(self, among: Optional[list[str]] = None, exclude: tuple[str, ...] = (),
                       limit: Optional[int] = None, keep=None) -> Optional[str]:
        """The most recent mention (optionally restricted to ``among``, or to those ``keep(id)`` accepts)."""
        for i in self.recent(limit=limit, exclude=exclude):
            if (among is None or i in among) and (keep is None or keep(i)):
                return i
        return None

    @property
    def last_sentence(self) -> tuple[str, ...]:
        """The ids the last sentence mentioned, topic first."""
        return self.mentions[-1] if self.mentions else ()
