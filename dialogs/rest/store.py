"""The live sessions of a server: one Session per id, one turn at a time each, idle ones expire.

Thread-safe: FastAPI runs the routes in a thread pool, so many sessions take
turns in parallel while each session's own lock serialises its turns.
"""

from __future__ import annotations

import secrets
import threading
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Optional


class StoreFull(Exception):
    """No room for one more session (``max_sessions`` are open and none is idle long enough)."""


@dataclass
class Entry:
    """One live session, its turn lock, and when it was last used (monotonic seconds)."""

    id: str
    speaker: str
    session: Any
    lock: threading.Lock = field(default_factory=threading.Lock)
    last_used: float = field(default_factory=time.monotonic)


class SessionStore:
    """Sessions by id; ``ttl`` seconds of idleness end a session (checked on every access)."""

    def __init__(self, factory: Callable[[str], Any], ttl: float = 1800.0, max_sessions: int = 1000,
                 clock: Callable[[], float] = time.monotonic):
        self._factory = factory
        self.ttl = ttl
        self.max_sessions = max_sessions
        self._clock = clock
        self._entries: dict[str, Entry] = {}
        self._creating = 0   # sessions being made: they count against max_sessions already
        self._lock = threading.Lock()

    def __len__(self) -> int:
        with self._lock:
            self._expire()
            return len(self._entries)

    def create(self, speaker: str) -> Entry:
        """Open a session for ``speaker``; raise StoreFull when ``max_sessions`` are live."""
        with self._lock:
            self._expire()
            if len(self._entries) + self._creating >= self.max_sessions:
                raise StoreFull(f"{self.max_sessions} sessions are open; close one or wait for one to expire")
            self._creating += 1
        try:
            session = self._factory(speaker)   # outside the store lock: making a session may take a while
            entry = Entry(id=secrets.token_urlsafe(12), speaker=speaker, session=session, last_used=self._clock())
            with self._lock:
                self._entries[entry.id] = entry
        finally:
            with self._lock:
                self._creating -= 1
        return entry

    def get(self, session_id: str) -> Optional[Entry]:
        """The live session ``session_id`` (its idle clock restarted), or None."""
        with self._lock:
            self._expire()
            entry = self._entries.get(session_id)
            if entry is not None:
                entry.last_used = self._clock()
            return entry

    def delete(self, session_id: str) -> bool:
        """End a session; False if there was none."""
        with self._lock:
            return self._entries.pop(session_id, None) is not None

    def touch(self, entry: Entry) -> None:
        """Restart a session's idle clock (after a turn, which may have been long)."""
        entry.last_used = self._clock()

    def _expire(self) -> None:
        """Drop the sessions idle for more than ``ttl`` (never one that is taking a turn). Caller holds the lock."""
        if self.ttl <= 0:
            return
        deadline = self._clock() - self.ttl
        for sid in [sid for sid, e in self._entries.items() if e.last_used < deadline and not e.lock.locked()]:
            del self._entries[sid]
