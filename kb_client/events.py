"""Subscriptions: patterns watched per model, matched on each update's delta, delivered on a thread.

``Events`` owns the subscriptions and the delivery thread; the knowledge base calls
:meth:`Events.changed` with what an update added and removed, under its own lock,
and callbacks run later on the ``kb-events`` thread, so a slow callback never
holds the KB.
"""

from __future__ import annotations

import itertools
import logging
import queue
import threading
from dataclasses import dataclass, field
from typing import Callable, Optional

from kb_client.api import KbError, as_list
from kb_client.model import unify
from kb_client.query import solve
from kb_client.terms import literal_value, to_value

log = logging.getLogger("kb_client")


@dataclass(eq=False)
class Subscription:
    """A registered event: patterns, selected variables, and what was already delivered."""
    id: str
    atoms: tuple
    variables: tuple          # internal ?names, selected
    names: tuple              # public names
    models: tuple
    one_shot: bool
    callback: Optional[Callable]
    seen: dict = field(default_factory=dict)    # model -> set of value tuples
    active: bool = True

    def current(self, store, budget=None, limit: int = 0) -> set:
        """Value tuples of the selected variables that hold now in a store (at most ``limit``)."""
        out = set()
        for sol in solve(store, self.atoms, None, budget):
            out.add(tuple(sol[v] for v in self.variables))
            if limit and len(out) > limit:
                raise KbError(f"the patterns match more than {limit:,} bindings already: "
                              "too broad to watch (bind more variables)")
        return out


def select(atoms, vars_) -> tuple:
    """Selected variables (internal ?names) and their public names."""
    order = []
    for a in atoms:
        for t in a:
            if t[0] == "?" and t not in order:
                order.append(t)
    if vars_:
        chosen = []
        for v in as_list(vars_, "variables"):
            name = v if v.startswith("?") else "?" + v
            if name not in order:
                raise KbError(f"variable {v} does not appear in the patterns")
            chosen.append(name)
        return tuple(chosen), tuple(c[1:] for c in chosen)
    named = [v for v in order if not v.startswith("?__")]
    if named:
        return tuple(named), tuple(v[1:] for v in named)
    anon = [v for v in order if v.startswith("?__")]
    return tuple(anon), tuple("var%d" % (i + 1) for i in range(len(anon)))


def _term_key(t: str):
    """Sort key of a term: resources by id, then literals by value (numbers numerically)."""
    if t[0] != '"':
        return (0, 0, 0, t)
    v = literal_value(t)
    if isinstance(v, (int, float)):
        return (1, 0, v, t)
    return (1, 1, 0, str(v))


def row_key(row):
    """Sort key of a result row (deterministic order of find results and events)."""
    return tuple(_term_key(t) for t in row)


class Events:
    """The subscriptions of one knowledge base and the thread that delivers their events."""

    def __init__(self, limit: int = 0) -> None:
        self.limit = limit        # bindings a subscription may accumulate (0: no limit)
        self.subs: dict = {}
        self.queue: queue.Queue = queue.Queue()      # (event id, bindings) without a callback
        self._counter = itertools.count(1)
        self._deliveries: queue.Queue = queue.Queue()
        self._thread = threading.Thread(target=self._loop, name="kb-events", daemon=True)
        self._thread.start()

    def add(self, atoms: tuple, models: tuple, stores: dict, one_shot: bool, callback,
            budget=None, limit: int = 0) -> str:
        """Register a subscription; ``stores`` (model -> store) give what already holds."""
        variables, names = select(atoms, None)
        sub = Subscription("evt_%d" % next(self._counter), atoms, variables, names, models,
                           bool(one_shot), callback)
        for m in models:
            sub.seen[m] = sub.current(stores[m], budget, limit)
        self.subs[sub.id] = sub
        return sub.id

    def cancel(self, event_id) -> bool:
        """Cancel a subscription; True if it existed."""
        sub = self.subs.pop(event_id, None) if isinstance(event_id, str) else None
        if sub is not None:
            sub.active = False
        return sub is not None

    def clear(self) -> None:
        """Cancel every subscription."""
        for sub in self.subs.values():
            sub.active = False
        self.subs.clear()

    def model_removed(self, model_id: str) -> None:
        """A model is gone: subscriptions on it alone end."""
        for sub in list(self.subs.values()):
            if model_id in sub.models:
                sub.models = tuple(m for m in sub.models if m != model_id)
                if not sub.models:
                    self.cancel(sub.id)

    def models_reset(self, stores: dict, reset_ids) -> None:
        """Models were put back to their initial state: what holds now counts as delivered."""
        for sub in self.subs.values():
            sub.models = tuple(m for m in sub.models if m in stores)
            for m in sub.models:
                if m in reset_ids:
                    sub.seen[m] = sub.current(stores[m])

    def changed(self, model_id: str, store, added: list, removed: list) -> None:
        """Match every subscription on the model against an update's delta."""
        for sub in list(self.subs.values()):
            if sub.active and model_id in sub.models:
                self._match(sub, model_id, store, added, removed)

    def _match(self, sub, model_id, store, added, removed) -> None:
        """Find bindings made new by an update (and forget those that stopped holding)."""
        seen = sub.seen.setdefault(model_id, set())
        if removed and seen:
            if any(unify(a, t) is not None for t in removed for a in sub.atoms):
                still = set()
                for row in seen:
                    b = dict(zip(sub.variables, row))
                    if next(iter(solve(store, sub.atoms, b)), None) is not None:
                        still.add(row)
                seen.intersection_update(still)
        if not added:
            return
        new = []
        for i, atom in enumerate(sub.atoms):
            rest = sub.atoms[:i] + sub.atoms[i + 1:]
            for t in added:
                b = unify(atom, t)
                if b is None:
                    continue
                for sol in solve(store, rest, b):
                    row = tuple(sol[v] for v in sub.variables)
                    if row not in seen:
                        seen.add(row)
                        new.append(row)
        if self.limit and len(seen) > self.limit:  # each write would cost it more and more
            log.warning("subscription %s now matches more than %d bindings: cancelled", sub.id, self.limit)
            self.cancel(sub.id)
            return
        if new:
            bindings = [dict(zip(sub.names, map(to_value, r))) for r in sorted(new, key=row_key)]
            self._deliveries.put((sub, bindings))
            if sub.one_shot:
                self.cancel(sub.id)

    def _loop(self) -> None:
        """Deliver events to callbacks (or the events queue), one at a time."""
        while True:
            item = self._deliveries.get()
            if item is None:
                return
            sub, bindings = item
            try:
                if sub.callback is not None:
                    sub.callback(bindings)
                else:
                    self.queue.put((sub.id, bindings))
            except Exception:  # a faulty callback must not kill event delivery
                log.exception("event callback for %s failed", sub.id)

    def stop(self) -> None:
        """End the delivery thread (pending deliveries are made first)."""
        self._deliveries.put(None)
        if self._thread is not threading.current_thread():
            self._thread.join(timeout=2)
