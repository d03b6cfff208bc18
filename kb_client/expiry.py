"""Lifespans: when asserted statements expire, and the thread that retracts them.

``Expiry`` keeps a heap of ``(time, model, triple)``; every 50 ms its thread takes
the KB's lock and hands what is due to the KB's callback, which retracts the
triples whose current expiry is still that time (a re-add may have extended it).
"""

from __future__ import annotations

import heapq
import itertools
import logging
import threading
import time
from typing import Callable

log = logging.getLogger("kb_client")

TICK = 0.05  # seconds between two looks at the heap (the API promises expiry within 1 s)


class Expiry:
    """A heap of expiry times and the ``kb-expiry`` thread that acts on them."""

    def __init__(self, lock, on_due: Callable[[dict], None], on_tick: Callable[[float], None] = None):
        self._lock = lock
        self._on_due = on_due           # {model: [(triple, expiry)]} -> None, called under the lock
        self._on_tick = on_tick         # now -> None, called under the lock at every tick (may be None)
        self._heap: list = []
        self._seq = itertools.count()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._loop, name="kb-expiry", daemon=True)
        self._thread.start()

    def schedule(self, model_id: str, triples, expiry: float) -> None:
        """Queue triples of a model to expire at ``expiry`` (0: never, nothing queued)."""
        if expiry:
            for t in triples:
                heapq.heappush(self._heap, (expiry, next(self._seq), model_id, t))

    def forget(self, model_ids) -> None:
        """Drop the pending expiries of some models (they were reset or removed)."""
        ids = set(model_ids)
        self._heap = [e for e in self._heap if e[2] not in ids]
        heapq.heapify(self._heap)

    def clear(self) -> None:
        """Drop every pending expiry."""
        self._heap = []

    def due(self, now: float) -> dict:
        """Pop what is due at ``now``: ``{model: [(triple, expiry), ...]}`` (caller holds the lock)."""
        out: dict = {}
        heap = self._heap
        while heap and heap[0][0] <= now:
            exp, _, m, t = heapq.heappop(heap)
            out.setdefault(m, []).append((t, exp))
        return out

    def _loop(self) -> None:
        """Every TICK, hand what is due (and the tick) to the KB; a failure is logged, not fatal."""
        while not self._stop.wait(TICK):
            if not self._heap and self._on_tick is None:
                continue
            now = time.time()
            with self._lock:
                try:
                    if self._heap:
                        due = self.due(now)
                        if due:
                            self._on_due(due)
                    if self._on_tick is not None:
                        self._on_tick(now)
                except Exception:  # the thread must outlive a bug, which is logged with its traceback
                    log.exception("expiring statements failed")

    def stop(self) -> None:
        """End the thread."""
        self._stop.set()
        if self._thread is not threading.current_thread():
            self._thread.join(timeout=2)
