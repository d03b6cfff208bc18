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


class QuotaExceeded(StoreFull):
    """One client already holds its ``per_client`` live sessions."""


@dataclass
class Entry:
    """One live session, its turn lock, and when it was last used (monotonic seconds)."""

    id: str
    speaker: str
    session: Any
    client: str = ""
    lock: threading.Lock = field(default_factory=threading.Lock)
    last_used: float = field(default_factory=time.monotonic)


class SessionStore:
    """Sessions by id; ``ttl`` seconds of idleness end a session (checked on every access)."""

    def __init__(self, factory: Callable[[str], Any], ttl: float = 1800.0, max_sessions: int = 1000,
                 clock: Callable[[], float] = time.monotonic, per_client: int = 100,
                 on_end: Optional[Callable[[Entry], None]] = None):
        self._factory = factory
        self.ttl = ttl
        self.max_sessions = max_sessions
        self.per_client = per_client        # live sessions one client (address) may hold
        self._on_end = on_end               # told when a session ends (deleted or expired)
        self._clock = clock
        self._entries: dict[str, Entry] = {}
        self._creating = 0   # sessions being made: they count against max_sessions already
        self._lock = threading.Lock()

    def __len__(self) -> int:
        with self._lock:
            gone = self._expire()
            n = len(self._entries)
        self._ended(gone)
        return n

    def create(self, speaker: str, client: str = "") -> Entry:
        """Open a session for ``speaker``; raise StoreFull when ``max_sessions`` are live, QuotaExceeded when
        ``client`` holds ``per_client`` of them."""
        with self._lock:
            gone = self._expire()
            if len(self._entries) + self._creating >= self.max_sessions:
                raise StoreFull(f"{self.max_sessions} sessions are open; close one or wait for one to expire")
            if client and sum(1 for e in self._entries.values() if e.client == client) >= self.per_client:
                raise QuotaExceeded(f"this client already has {self.per_client} open sessions; close one first")
            self._creating += 1
        self._ended(gone)
        try:
            session = self._factory(speaker)   # outside the store lock: making a session may take a while
            entry = Entry(id=secrets.token_urlsafe(12), speaker=speaker, session=session, client=client,
                          last_used=self._clock())
            with self._lock:
                self._entries[entry.id] = entry
        finally:
            with self._lock:
                self._creating -= 1
        return entry

    def get(self, session_id: str) -> Optional[Entry]:
        """The live session ``session_id`` (its idle clock restarted), or None."""
        with self._lock:
            gone = self._expire()
            entry = self._entries.get(session_id)
            if entry is not None:
                entry.last_used = self._clock()
        self._ended(gone)
        return entry

    def delete(self, session_id: str) -> bool:
        """End a session; False if there was none."""
        with self._lock:
            entry = self._entries.pop(session_id, None)
        if entry is not None:
            self._ended([entry])
        return entry is not None

    def speakers(self) -> set[str]:
        """The speakers of the live sessions."""
        with self._lock:
            return {e.speaker for e in self._entries.values()}

    def _ended(self, entries: list) -> None:
        """Tell ``on_end`` about sessions that ended (outside the store lock)."""
        for entry in entries:
            if self._on_end is not None:
                self._on_end(entry)

    def touch(self, entry: Entry) -> None:
        """Restart a session's idle clock (after a turn, which may have been long)."""
        entry.last_used = self._clock()

    def _expire(self) -> list:
        """Drop the sessions idle for more than ``ttl`` (never one that is taking a turn) and return them (the
        caller tells ``on_end`` once out of the lock). Caller holds the lock."""
        if self.ttl <= 0:
            return []
        deadline = self._clock() - self.ttl
        return [self._entries.pop(sid) for sid in
                [sid for sid, e in self._entries.items() if e.last_used < deadline and not e.lock.locked()]]
