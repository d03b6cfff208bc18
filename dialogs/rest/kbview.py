"""The live KB view's server side: a watcher thread that redraws the KB when it changes, and its viewers.

What makes it redraw: KB subscriptions (a perception module writing to a shared
``dialogs-kb``, the reasoner concluding something), the routes of this server
(``KbView.changed`` after ``POST /v1/kb/statements``, ``after_turn`` after a
dialogue turn: removals fire no KB event), the predicted end of an
``ActiveConcept``'s lifespan, and a slow poll. Each redraw is one
``kbgraph.snapshot``, sent to every viewer as a server-sent event when it differs
from the last one.

Bounded: a viewer holds only the latest snapshot not yet sent (a slow or dead
client never queues more than one), at most ``max_viewers`` watch at once, and
nothing is computed while nobody watches.
"""

from __future__ import annotations

import asyncio
import json
import logging
import threading
import time
from typing import Any, AsyncIterator, Iterable, Optional

from dialogs.rest import kbgraph
from kb_client.api import MEMORY_PROFILES

log = logging.getLogger(__name__)

ACTIVE_LIFESPAN = MEMORY_PROFILES["short_term"]   # what dialogs.dialogue.commit gives an ActiveConcept mark
DEBOUNCE = 0.05        # seconds: changes arriving together make one redraw
POLL = 5.0             # seconds between two redraws when nothing said the KB changed
KEEPALIVE = 15.0       # seconds between two comments on an idle stream (a dead client is noticed then)
MAX_VIEWERS = 16


class TooManyViewers(Exception):
    """``max_viewers`` streams are open already."""


class Viewer:
    """One open event stream: the latest snapshot it has not been sent yet, and a flag saying there is one."""

    def __init__(self) -> None:
        self.latest: Optional[str] = None
        self.ready = asyncio.Event()
        self.created = time.monotonic()
        self.started = False        # its stream began (a response never started never ends either)

    def offer(self, text: str) -> None:
        """Replace what waits (never queue): a client that does not read costs one snapshot at most."""
        self.latest = text
        self.ready.set()

    def take(self) -> Optional[str]:
        text, self.latest = self.latest, None
        self.ready.clear()
        return text


def _patterns() -> list[str]:
    """What the view subscribes to: new individuals and classes, labels, and each family of relations."""
    roots = [r for family in kbgraph.FAMILIES.values() for r in family]
    return ["?x rdf:type ?c", "?x rdfs:label ?l"] + [f"?s {r} ?o" for r in roots]


class KbView:
    """Watches ``kb`` (read directly, never through a recorder) and feeds the viewers of ``GET /kb``."""

    def __init__(self, kb: Any, robot_model: str = "myself", max_viewers: int = MAX_VIEWERS,
                 poll: float = POLL) -> None:
        self.kb = kb
        self.robot_model = robot_model
        self.max_viewers = max_viewers
        self.poll = poll
        self.version = 0
        self._dirty = threading.Event()
        self._lock = threading.Lock()
        self._viewers: set[Viewer] = set()
        self._loop: Optional[asyncio.AbstractEventLoop] = None
        self._marked: dict[str, float] = {}     # active concept -> wall-clock time it was (re)marked
        self._subscribed: set[str] = set()
        self._events: list[str] = []
        self._thread: Optional[threading.Thread] = None
        self._last = ""                         # the models part of the last snapshot sent
        self._latest: Optional[str] = None
        self._stop = threading.Event()

    # ------------------------------------------------------------ what changes the KB says
    def changed(self) -> None:
        """Something changed the KB (a statement was posted): redraw soon."""
        self._dirty.set()

    def after_turn(self, added: dict[str, Iterable[str]]) -> None:
        """A dialogue turn ended: its ActiveConcept marks (re)start their lifespan now; redraw."""
        now = time.time()
        with self._lock:
            for stmts in added.values():
                for stmt in stmts:
                    parts = stmt.split()
                    if len(parts) == 3 and parts[1:] == ["rdf:type", kbgraph.ACTIVE]:
                        self._marked[parts[0]] = now
        self._dirty.set()

    def _on_event(self, _bindings: Any) -> None:
        self._dirty.set()

    @property
    def viewers(self) -> int:
        return len(self._viewers)

    # ------------------------------------------------------------ snapshots
    def current(self) -> dict[str, Any]:
        """A snapshot computed now (``GET /v1/kb/view``)."""
        return self._stamp(kbgraph.snapshot(self.kb, self.robot_model))

    def _stamp(self, snap: dict[str, Any]) -> dict[str, Any]:
        """Add what the page needs to fade the active concepts: when each was marked, the lifespan, the time."""
        now = time.time()
        active = {n["id"] for n in snap["models"].get(self.robot_model, {}).get("nodes", []) if n["active"]}
        with self._lock:
            for name in active - set(self._marked):
                self._marked[name] = now          # marked before we watched, or by another client
            for name in set(self._marked) - active:
                del self._marked[name]
            marks = {name: round(self._marked[name], 3) for name in sorted(active)}
        return {**snap, "active": marks, "active_lifespan": ACTIVE_LIFESPAN, "time": round(now, 3)}

    def _next_wake(self) -> float:
        """Seconds until the next redraw is due: the poll, or just after an active concept should expire."""
        now = time.time()
        with self._lock:
            ends = [t + ACTIVE_LIFESPAN + 0.3 - now for t in self._marked.values()]
        if any(-2.0 < e <= 0 for e in ends):
            return 0.5        # due: look until the KB has retracted it (within 1 s), then stop expecting
        return min([self.poll] + [e for e in ends if e > 0])

    def _subscribe(self) -> None:
        """Watch every model not watched yet (models appear with new speakers)."""
        try:
            models = [m for m in self.kb.models()[:kbgraph.MAX_MODELS] if m not in self._subscribed]
        except Exception:
            return
        for model in models:
            try:
                for pattern in _patterns():
                    self._events.append(self.kb.subscribe([pattern], self._on_event, models=[model]))
                self._subscribed.add(model)
            except Exception as exc:   # the view still redraws on the routes' word and the poll
                log.warning("the KB view cannot subscribe to model %s: %s", model, exc)

    def _run(self) -> None:
        """The watcher thread: wait for a reason to redraw, redraw, send if different."""
        while not self._stop.is_set():
            if self._dirty.wait(self._next_wake()):
                time.sleep(DEBOUNCE)
            self._dirty.clear()
            if not self._viewers:
                continue
            try:
                self._subscribe()
                snap = self._stamp(kbgraph.snapshot(self.kb, self.robot_model))
            except Exception:
                log.exception("the KB view could not read the KB")
                continue
            body = json.dumps(snap["models"], sort_keys=True) + json.dumps(snap["active"], sort_keys=True)
            if body == self._last:
                continue
            self._last = body
            self.version += 1
            text = "event: snapshot\ndata: " + json.dumps({**snap, "version": self.version}) + "\n\n"
            self._latest = text
            loop = self._loop
            if loop is not None and not loop.is_closed():
                loop.call_soon_threadsafe(self._fan_out, text)

    def _fan_out(self, text: str) -> None:
        for viewer in list(self._viewers):
            viewer.offer(text)

    # ------------------------------------------------------------ viewers
    def join(self) -> Viewer:
        """A new viewer (on the server's event loop); TooManyViewers past ``max_viewers``."""
        stale = time.monotonic() - 10.0
        self._viewers -= {v for v in self._viewers if not v.started and v.created < stale}
        if len(self._viewers) >= self.max_viewers:
            raise TooManyViewers(f"{self.max_viewers} KB views are open already; close one")
        self._loop = asyncio.get_running_loop()
        viewer = Viewer()
        if self._viewers and self._latest:
            viewer.offer(self._latest)     # up to date: others are watching
        self._viewers.add(viewer)
        if self._thread is None:
            self._thread = threading.Thread(target=self._run, name="kb-view", daemon=True)
            self._thread.start()
        self._last = "" if len(self._viewers) == 1 else self._last   # a first viewer gets a full redraw
        self._dirty.set()
        return viewer

    def leave(self, viewer: Viewer) -> None:
        self._viewers.discard(viewer)

    async def stream(self, viewer: Viewer) -> AsyncIterator[str]:
        """The server-sent events of one viewer: each new snapshot, a comment when idle."""
        viewer.started = True
        try:
            yield "retry: 2000\n\n"
            while True:
                try:
                    await asyncio.wait_for(viewer.ready.wait(), KEEPALIVE)
                except asyncio.TimeoutError:
                    yield ": idle\n\n"
                    continue
                text = viewer.take()
                if text:
                    yield text
        finally:
            self.leave(viewer)

    def close(self) -> None:
        """Stop the watcher and cancel the subscriptions."""
        self._stop.set()
        self._dirty.set()
        for event in self._events:
            try:
                self.kb.unsubscribe(event)
            except Exception:
                pass
        self._events.clear()
