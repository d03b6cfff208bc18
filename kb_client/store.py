"""Storage of one model's triples, behind a narrow :class:`Store` protocol.

A store holds every triple of a model, asserted or inferred (the reasoner adds
and removes the inferred ones), and remembers which were asserted and until when
(their expiry). The reasoner (``model.py``), queries and taxonomy use only the
protocol, so another store (an on-disk one, for persistence) can go behind it.
:class:`MemoryStore` is the in-memory implementation: SPO / POS / OSP
dict-of-dict-of-set indexes with per-predicate counts, so every pattern shape
is one or two dict lookups.

:class:`LayeredStore` is what an agent's model holds: a frozen base
:class:`MemoryStore` (the ontologies and their closure, shared by every model)
plus the model's own additions and removals (two small :class:`DeltaStore`), so
a model costs what it adds to the base, not a copy of it. A store becomes a
base by :meth:`derive`: from then on it is never written again.
"""

from __future__ import annotations

from types import MappingProxyType
from typing import Iterable, Iterator, Mapping, Optional, Protocol

Triple = tuple  # (s, p, o) of interned term strings

_EMPTY: frozenset = frozenset()  # the answer for a missing key: a set, like the real ones


class Store(Protocol):
    """What the reasoner and the queries need from storage (one model)."""

    #: asserted triple -> expiry timestamp (0 = never); read-only for callers
    asserted: Mapping

    def __len__(self) -> int: ...
    def __contains__(self, t: Triple) -> bool: ...
    def __iter__(self) -> Iterator[Triple]: ...

    def match(self, s: Optional[str], p: Optional[str], o: Optional[str]) -> list:
        """Every triple (asserted or inferred) matching the pattern (None = any)."""

    def exists(self, s: Optional[str], p: Optional[str], o: Optional[str]) -> bool:
        """True if at least one triple matches."""

    def objects(self, s: str, p: str) -> frozenset:
        """Values o of (s, p, o); do not mutate."""

    def subjects(self, p: str, o: str) -> frozenset:
        """Subjects s of (s, p, o); do not mutate."""

    def estimate(self, s: Optional[str], p: Optional[str], o: Optional[str]) -> int:
        """Cheap estimate of the number of matches (the join planner's statistics)."""

    def count(self, s: Optional[str], p: Optional[str], o: Optional[str]) -> int:
        """Exact number of matches."""

    def properties(self, s: str) -> Mapping:
        """predicate -> set of values, for one subject; do not mutate."""

    def predicate_values(self, p: str) -> Iterable[str]:
        """Distinct objects used with predicate p."""

    def mentions(self, term: str) -> bool:
        """True if the term occurs in some triple, in any position."""

    def add(self, s: str, p: str, o: str) -> bool:
        """Insert a triple (inferred unless also asserted); False if it was there."""

    def remove(self, s: str, p: str, o: str) -> bool:
        """Delete a triple; False if it was absent."""

    def set_asserted(self, t: Triple, expiry: float) -> None:
        """Record that t is asserted until ``expiry`` (0 = forever); t must be added too."""

    def unassert(self, t: Triple) -> bool:
        """Forget that t was asserted (it stays while the reasoner keeps it); False if it was not."""

    def copy(self) -> "Store":
        """An independent copy."""

    def derive(self) -> "Store":
        """A new store with this one's content, sharing what it can: this one is not written again."""


class MemoryStore:
    """A set of (s, p, o) triples of interned strings, indexed three ways, plus the asserted ones."""

    __slots__ = ("spo", "pos", "osp", "pcount", "size", "asserted")

    def __init__(self) -> None:
        self.spo: dict = {}
        self.pos: dict = {}
        self.osp: dict = {}
        self.pcount: dict = {}
        self.size = 0
        self.asserted: dict = {}

    def copy(self) -> "MemoryStore":
        """Independent deep copy (sets and inner dicts are copied)."""
        new = MemoryStore()
        new.spo = {s: {p: set(os) for p, os in d.items()} for s, d in self.spo.items()}
        new.pos = {p: {o: set(ss) for o, ss in d.items()} for p, d in self.pos.items()}
        new.osp = {o: {s: set(ps) for s, ps in d.items()} for o, d in self.osp.items()}
        new.pcount = dict(self.pcount)
        new.size = self.size
        new.asserted = dict(self.asserted)
        return new

    def derive(self) -> "LayeredStore":
        """A store layered over this one (which is frozen from now on: never written again)."""
        return LayeredStore(self)

    def count(self, s: Optional[str], p: Optional[str], o: Optional[str]) -> int:
        """Exact number of triples matching a pattern (no list built)."""
        if s is not None:
            d = self.spo.get(s)
            if d is None:
                return 0
            if p is not None:
                os = d.get(p)
                if not os:
                    return 0
                return len(os) if o is None else int(o in os)
            if o is not None:
                return len(self.osp.get(o, _EMPTY_MAP).get(s, ()))
            return sum(map(len, d.values()))
        if p is not None:
            if o is not None:
                return len(self.pos.get(p, _EMPTY_MAP).get(o, ()))
            return self.pcount.get(p, 0)
        if o is not None:
            return sum(map(len, self.osp.get(o, _EMPTY_MAP).values()))
        return self.size

    # ------------------------------------------------------------ asserted
    def set_asserted(self, t: Triple, expiry: float) -> None:
        """Record that t is asserted until ``expiry`` (0 = forever)."""
        self.asserted[t] = expiry

    def unassert(self, t: Triple) -> bool:
        """Forget that t was asserted; False if it was not."""
        return self.asserted.pop(t, None) is not None

    # ------------------------------------------------------------ reading
    def properties(self, s: str) -> Mapping:
        """predicate -> set of values of one subject (do not mutate)."""
        return self.spo.get(s, _EMPTY_MAP)

    def predicate_values(self, p: str) -> Iterable[str]:
        """Distinct objects used with predicate p."""
        return self.pos.get(p, _EMPTY_MAP).keys()

    def mentions(self, term: str) -> bool:
        """True if the term occurs in some triple."""
        return term in self.spo or term in self.pos or term in self.osp

    def __len__(self) -> int:
        return self.size

    def __contains__(self, t: tuple) -> bool:
        d = self.spo.get(t[0])
        if d is None:
            return False
        os = d.get(t[1])
        return os is not None and t[2] in os

    def add(self, s: str, p: str, o: str) -> bool:
        """Insert a triple; False if it was already there."""
        d = self.spo.get(s)
        if d is None:
            d = self.spo[s] = {}
        os = d.get(p)
        if os is None:
            os = d[p] = set()
        elif o in os:
            return False
        os.add(o)
        d = self.pos.get(p)
        if d is None:
            d = self.pos[p] = {}
        ss = d.get(o)
        if ss is None:
            d[o] = {s}
        else:
            ss.add(s)
        d = self.osp.get(o)
        if d is None:
            d = self.osp[o] = {}
        ps = d.get(s)
        if ps is None:
            d[s] = {p}
        else:
            ps.add(p)
        self.pcount[p] = self.pcount.get(p, 0) + 1
        self.size += 1
        return True

    def remove(self, s: str, p: str, o: str) -> bool:
        """Delete a triple; False if it was absent. Empty index entries are pruned."""
        d = self.spo.get(s)
        if d is None:
            return False
        os = d.get(p)
        if os is None or o not in os:
            return False
        os.discard(o)
        if not os:
            del d[p]
            if not d:
                del self.spo[s]
        d = self.pos[p]
        ss = d[o]
        ss.discard(s)
        if not ss:
            del d[o]
            if not d:
                del self.pos[p]
        d = self.osp[o]
        ps = d[s]
        ps.discard(p)
        if not ps:
            del d[s]
            if not d:
                del self.osp[o]
        n = self.pcount[p] - 1
        if n:
            self.pcount[p] = n
        else:
            del self.pcount[p]
        self.size -= 1
        return True

    def exists(self, s: Optional[str], p: Optional[str], o: Optional[str]) -> bool:
        """True if at least one triple matches the pattern (None = any); no list built."""
        if s is not None:
            d = self.spo.get(s)
            if not d:
                return False
            if p is not None:
                os = d.get(p)
                return bool(os) and (o is None or o in os)
            return o is None or bool(self.osp.get(o, {}).get(s))
        if p is not None:
            d = self.pos.get(p)
            return bool(d) and (o is None or bool(d.get(o)))
        if o is not None:
            return bool(self.osp.get(o))
        return self.size > 0

    def objects(self, s: str, p: str):
        """Set of o such that (s, p, o) holds (do not mutate)."""
        d = self.spo.get(s)
        if d is None:
            return _EMPTY
        return d.get(p, _EMPTY)

    def subjects(self, p: str, o: str):
        """Set of s such that (s, p, o) holds (do not mutate)."""
        d = self.pos.get(p)
        if d is None:
            return _EMPTY
        return d.get(o, _EMPTY)

    def match(self, s: Optional[str], p: Optional[str], o: Optional[str]) -> Iterator[tuple]:
        """Every triple matching the pattern (None = any); a list, safe against mutation."""
        if s is not None:
            d = self.spo.get(s)
            if d is None:
                return []
            if p is not None:
                os = d.get(p)
                if not os:
                    return []
                if o is not None:
                    return [(s, p, o)] if o in os else []
                return [(s, p, x) for x in os]
            if o is not None:
                ps = self.osp.get(o, {}).get(s)
                return [(s, x, o) for x in ps] if ps else []
            return [(s, x, y) for x, os in d.items() for y in os]
        if p is not None:
            d = self.pos.get(p)
            if d is None:
                return []
            if o is not None:
                ss = d.get(o)
                return [(x, p, o) for x in ss] if ss else []
            return [(x, p, y) for y, ss in d.items() for x in ss]
        if o is not None:
            d = self.osp.get(o)
            if d is None:
                return []
            return [(x, y, o) for x, ps in d.items() for y in ps]
        return [(x, y, z) for x, d in self.spo.items() for y, os in d.items() for z in os]

    def estimate(self, s: Optional[str], p: Optional[str], o: Optional[str]) -> int:
        """Cheap upper-bound-ish estimate of how many triples match a pattern."""
        if s is not None:
            d = self.spo.get(s)
            if d is None:
                return 0
            if p is not None:
                return len(d.get(p, ())) if o is None else 1
            if o is not None:
                return len(self.osp.get(o, {}).get(s, ()))
            return 2 * len(d)
        if p is not None:
            if o is not None:
                return len(self.pos.get(p, {}).get(o, ()))
            return self.pcount.get(p, 0)
        if o is not None:
            return 2 * len(self.osp.get(o, ()))
        return self.size

    def __iter__(self):
        return iter(self.match(None, None, None))


_EMPTY_MAP: Mapping = MappingProxyType({})


#: index leaves of a DeltaStore hold up to this many terms as a tuple (a 1-tuple is 48 bytes, a set 216)
SMALL_LEAF = 8


def _grown(leaf, x):
    """The leaf with x added (x not in it): a longer tuple, or a set past SMALL_LEAF terms."""
    if type(leaf) is tuple:
        return leaf + (x,) if len(leaf) < SMALL_LEAF else set(leaf + (x,))
    leaf.add(x)
    return leaf


def _shrunk(leaf, x):
    """The leaf without x (x in it); None once empty."""
    if type(leaf) is tuple:
        return tuple(y for y in leaf if y != x) if len(leaf) > 1 else None
    leaf.discard(x)
    return leaf if leaf else None


class DeltaStore(MemoryStore):
    """A MemoryStore for the few triples a layered model adds or removes, in less memory: its index
    leaves are tuples while small (sets past SMALL_LEAF terms; a 1-tuple is a quarter of a set),
    and it keeps no OSP index (a pattern binding the object alone scans the POS index, one entry
    per predicate of the delta). ``objects`` and ``subjects`` may return tuples (LayeredStore
    turns them into sets)."""

    __slots__ = ()

    def copy(self) -> "DeltaStore":
        """Independent copy (set leaves copied, tuples shared: they never change)."""
        new = DeltaStore()
        new.spo = {s: {p: _copied(os) for p, os in d.items()} for s, d in self.spo.items()}
        new.pos = {p: {o: _copied(ss) for o, ss in d.items()} for p, d in self.pos.items()}
        new.pcount = dict(self.pcount)
        new.size = self.size
        return new

    def add(self, s: str, p: str, o: str) -> bool:
        """Insert a triple; False if it was already there."""
        d = self.spo.get(s)
        if d is None:
            self.spo[s] = {p: (o,)}
        else:
            os = d.get(p)
            if os is None:
                d[p] = (o,)
            elif o in os:
                return False
            else:
                d[p] = _grown(os, o)
        d = self.pos.get(p)
        if d is None:
            self.pos[p] = {o: (s,)}
        else:
            ss = d.get(o)
            d[o] = (s,) if ss is None else _grown(ss, s)
        self.pcount[p] = self.pcount.get(p, 0) + 1
        self.size += 1
        return True

    def remove(self, s: str, p: str, o: str) -> bool:
        """Delete a triple; False if it was absent. Empty index entries are pruned."""
        if (s, p, o) not in self:
            return False
        for index, k1, k2, x in ((self.spo, s, p, o), (self.pos, p, o, s)):
            d = index[k1]
            leaf = _shrunk(d[k2], x)
            if leaf is None:
                del d[k2]
                if not d:
                    del index[k1]
            else:
                d[k2] = leaf
        n = self.pcount[p] - 1
        if n:
            self.pcount[p] = n
        else:
            del self.pcount[p]
        self.size -= 1
        return True

    # the patterns MemoryStore answers from its OSP index: (s, ?, o), (?, ?, o), mentions
    def _by_object(self, o: str) -> list:
        return [(x, p, o) for p, d in self.pos.items() for x in d.get(o, ())]

    def mentions(self, term: str) -> bool:
        """True if the term occurs in some triple."""
        return term in self.spo or term in self.pos or any(term in d for d in self.pos.values())

    def exists(self, s: Optional[str], p: Optional[str], o: Optional[str]) -> bool:
        """True if at least one triple matches the pattern (None = any)."""
        if p is None and o is not None:
            if s is not None:
                d = self.spo.get(s)
                return d is not None and any(o in os for os in d.values())
            return any(o in d for d in self.pos.values())
        return MemoryStore.exists(self, s, p, o)

    def match(self, s: Optional[str], p: Optional[str], o: Optional[str]) -> list:
        """Every triple matching the pattern (None = any); a list."""
        if p is None and o is not None:
            if s is not None:
                d = self.spo.get(s)
                return [(s, x, o) for x, os in d.items() if o in os] if d else []
            return self._by_object(o)
        return MemoryStore.match(self, s, p, o)

    def count(self, s: Optional[str], p: Optional[str], o: Optional[str]) -> int:
        """Exact number of triples matching a pattern."""
        if p is None and o is not None:
            return len(self.match(s, p, o))
        return MemoryStore.count(self, s, p, o)

    def estimate(self, s: Optional[str], p: Optional[str], o: Optional[str]) -> int:
        """Estimate of the number of matches (exact where MemoryStore reads its OSP index)."""
        if p is None and o is not None:
            return len(self.match(s, p, o))
        return MemoryStore.estimate(self, s, p, o)


def _copied(leaf):
    return leaf if type(leaf) is tuple else set(leaf)


def _as_set(leaf):
    """A DeltaStore leaf as the Store protocol returns values: a set (or frozenset)."""
    return frozenset(leaf) if type(leaf) is tuple else leaf


class LayeredAsserted(Mapping):
    """The asserted triples (-> expiry) of a layered store: a frozen base dict, this model's own
    entries (new ones, or new expiries of base ones) and the base ones it un-asserted."""

    __slots__ = ("base", "own", "gone")

    def __init__(self, base: Mapping, own: dict = None, gone: set = None) -> None:
        self.base = base
        self.own = own if own is not None else {}
        self.gone = gone if gone is not None else set()

    def get(self, t, default=None):
        v = self.own.get(t)
        if v is not None:
            return v
        if self.gone and t in self.gone:
            return default
        return self.base.get(t, default)

    def __getitem__(self, t):
        v = self.get(t)
        if v is None:
            raise KeyError(t)
        return v

    def __contains__(self, t) -> bool:
        return t in self.own or (t in self.base and not (self.gone and t in self.gone))

    def __iter__(self):
        own, gone = self.own, self.gone
        yield from own
        for t in self.base:
            if t not in own and t not in gone:
                yield t

    def __len__(self) -> int:
        base = self.base
        return len(self.own) + len(base) - len(self.gone) - sum(1 for t in self.own if t in base)

    def set(self, t, expiry: float) -> None:
        """Record t as asserted until ``expiry``."""
        self.own[t] = expiry
        if self.gone:
            self.gone.discard(t)

    def discard(self, t) -> bool:
        """Un-assert t; False if it was not asserted."""
        if self.own.pop(t, None) is not None:
            if t in self.base:
                self.gone.add(t)
            return True
        if t in self.base and t not in self.gone:
            self.gone.add(t)
            return True
        return False

    def copy(self) -> "LayeredAsserted":
        """Same base, own entries copied."""
        return LayeredAsserted(self.base, dict(self.own), set(self.gone))


class LayeredStore:
    """A frozen base store plus this store's own changes: ``plus`` holds the triples that are not in
    the base, ``minus`` the base triples removed here (so ``plus`` and the base are disjoint and
    ``minus`` is part of the base). Every read answers from the three; memory is what the model
    adds or removes. :meth:`flattened` turns it into one :class:`MemoryStore` (when the changes
    outgrow the base, one store is faster to read)."""

    __slots__ = ("base", "plus", "minus", "size", "asserted")

    def __init__(self, base: MemoryStore, plus: MemoryStore = None, minus: MemoryStore = None,
                 asserted: LayeredAsserted = None) -> None:
        self.base = base
        self.plus = plus if plus is not None else DeltaStore()
        self.minus = minus if minus is not None else DeltaStore()
        self.size = len(base) - self.minus.size + self.plus.size
        self.asserted = asserted if asserted is not None else LayeredAsserted(base.asserted)

    def changes(self) -> int:
        """Triples added or removed relative to the base."""
        return self.plus.size + self.minus.size

    def copy(self) -> "LayeredStore":
        """Independent copy of the changes, over the same (frozen) base."""
        return LayeredStore(self.base, self.plus.copy(), self.minus.copy(), self.asserted.copy())

    derive = copy  # the base stays shared: only the changes (small) are copied

    def flattened(self) -> MemoryStore:
        """One store holding the same triples and asserted ones."""
        new = self.base.copy()
        for t in self.minus.match(None, None, None):
            new.remove(*t)
        for t in self.plus.match(None, None, None):
            new.add(*t)
        new.asserted = dict(self.asserted.items())
        return new

    # ------------------------------------------------------------ asserted
    def set_asserted(self, t: Triple, expiry: float) -> None:
        """Record that t is asserted until ``expiry`` (0 = forever)."""
        self.asserted.set(t, expiry)

    def unassert(self, t: Triple) -> bool:
        """Forget that t was asserted; False if it was not."""
        return self.asserted.discard(t)

    # ------------------------------------------------------------ reading
    def __len__(self) -> int:
        return self.size

    def __contains__(self, t: tuple) -> bool:
        s, p, o = t
        d = self.plus.spo.get(s)
        if d is not None:
            os = d.get(p)
            if os is not None and o in os:
                return True
        d = self.base.spo.get(s)
        if d is None:
            return False
        os = d.get(p)
        if os is None or o not in os:
            return False
        return not self.minus.size or t not in self.minus

    def __iter__(self):
        return iter(self.match(None, None, None))

    def match(self, s: Optional[str], p: Optional[str], o: Optional[str]) -> list:
        """Every triple matching the pattern (None = any); a list, safe against mutation."""
        out = self.base.match(s, p, o)
        minus = self.minus
        if minus.size and out and minus.exists(s, p, o):
            out = [t for t in out if t not in minus]
        plus = self.plus
        if plus.size:
            extra = plus.match(s, p, o)
            if extra:
                out = out + extra if out else extra
        return out

    def exists(self, s: Optional[str], p: Optional[str], o: Optional[str]) -> bool:
        """True if at least one triple matches the pattern (None = any)."""
        if self.plus.size and self.plus.exists(s, p, o):
            return True
        if not self.base.exists(s, p, o):
            return False
        return not self.minus.size or self.base.count(s, p, o) > self.minus.count(s, p, o)

    def count(self, s: Optional[str], p: Optional[str], o: Optional[str]) -> int:
        """Exact number of triples matching a pattern."""
        return self.base.count(s, p, o) - self.minus.count(s, p, o) + self.plus.count(s, p, o)

    def objects(self, s: str, p: str):
        """Set of o such that (s, p, o) holds (do not mutate)."""
        return self._values(self.base.objects(s, p), "objects", s, p)

    def subjects(self, p: str, o: str):
        """Set of s such that (s, p, o) holds (do not mutate)."""
        return self._values(self.base.subjects(p, o), "subjects", p, o)

    def _values(self, b, method: str, k1: str, k2: str):
        """The base's values ``b`` less those removed here, plus those added (``method`` of the deltas)."""
        if self.minus.size and b:
            m = getattr(self.minus, method)(k1, k2)
            if m:
                b = b.difference(m)
        if not self.plus.size:
            return b
        a = getattr(self.plus, method)(k1, k2)
        if not a:
            return b
        return b.union(a) if b else _as_set(a)

    def properties(self, s: str) -> Mapping:
        """predicate -> set of values of one subject (do not mutate)."""
        b = self.base.spo.get(s)
        m = self.minus.spo.get(s) if self.minus.size else None
        a = self.plus.spo.get(s) if self.plus.size else None
        if not m and not a:
            return b if b is not None else _EMPTY_MAP
        out = {}
        for p, os in (b or _EMPTY_MAP).items():
            gone = m.get(p) if m else None
            if gone:
                os = os.difference(gone)
                if not os:
                    continue
            out[p] = os
        for p, os in (a or _EMPTY_MAP).items():
            have = out.get(p)
            out[p] = have.union(os) if have else _as_set(os)
        return out

    def predicate_values(self, p: str) -> Iterable[str]:
        """Distinct objects used with predicate p."""
        b = self.base.pos.get(p, _EMPTY_MAP)
        m = self.minus.pos.get(p) if self.minus.size else None
        a = self.plus.pos.get(p) if self.plus.size else None
        if m:
            out = {o for o, ss in b.items() if len(ss) > len(m.get(o, ()))}
            if a:
                out.update(a)
            return out
        if not a:
            return b.keys()
        return b.keys() | a.keys() if b else a.keys()

    def mentions(self, term: str) -> bool:
        """True if the term occurs in some triple."""
        if self.plus.size and self.plus.mentions(term):
            return True
        base = self.base
        if not base.mentions(term):
            return False
        minus = self.minus
        if not minus.size or not minus.mentions(term):
            return True
        return (base.count(term, None, None) > minus.count(term, None, None)
                or base.count(None, term, None) > minus.count(None, term, None)
                or base.count(None, None, term) > minus.count(None, None, term))

    def estimate(self, s: Optional[str], p: Optional[str], o: Optional[str]) -> int:
        """Cheap estimate of how many triples match a pattern (the base's and the additions')."""
        n = self.base.estimate(s, p, o)
        if self.plus.size:
            n += self.plus.estimate(s, p, o)
        return n

    # ------------------------------------------------------------ writing
    def add(self, s: str, p: str, o: str) -> bool:
        """Insert a triple; False if it was already there."""
        minus = self.minus
        if minus.size and minus.remove(s, p, o):   # a base triple removed here comes back
            self.size += 1
            return True
        d = self.base.spo.get(s)
        if d is not None:
            os = d.get(p)
            if os is not None and o in os:
                return False
        if self.plus.add(s, p, o):
            self.size += 1
            return True
        return False

    def remove(self, s: str, p: str, o: str) -> bool:
        """Delete a triple; False if it was absent."""
        if self.plus.size and self.plus.remove(s, p, o):
            self.size -= 1
            return True
        t = (s, p, o)
        if t in self.base and t not in self.minus:
            self.minus.add(s, p, o)
            self.size -= 1
            return True
        return False


class KeyIndex:
    """key -> terms (the models' id and label indexes), copy-on-write per key over a frozen base
    dict: a model's index costs the keys it changed. Read with :meth:`get` (a tuple or a set: do
    not mutate), write with :meth:`add` / :meth:`discard`; :meth:`derive` freezes this one and
    starts a new one over it."""

    __slots__ = ("base", "own")

    def __init__(self, base: Mapping = _EMPTY_MAP, own: dict = None) -> None:
        self.base = base
        self.own = own if own is not None else {}

    def get(self, key, default=_EMPTY):
        v = self.own.get(key)
        if v is not None:
            return v
        return self.base.get(key, default)

    def add(self, key, x) -> None:
        v = self.own.get(key)
        if v is None:
            b = self.base.get(key)
            if b is None:
                self.own[key] = (x,)
                return
            if x in b:
                return
            v = tuple(b) if len(b) < SMALL_LEAF else set(b)   # a copy: the base's is frozen
        elif x in v:
            return
        self.own[key] = _grown(v, x)

    def discard(self, key, x) -> None:
        v = self.own.get(key)
        if v is None:
            v = self.base.get(key)
            if not v or x not in v:
                return
            v = set(v)
        elif x not in v:
            return
        self.own[key] = _shrunk(v, x) or ()

    def __len__(self) -> int:
        return len(self.own) + sum(1 for k in self.base if k not in self.own)

    def derive(self) -> "KeyIndex":
        """A new index with this one's content; this one is not written again."""
        if not self.own:
            return KeyIndex(self.base)
        if not self.base:
            return KeyIndex(self.own)
        merged = dict(self.base)
        merged.update(self.own)
        return KeyIndex(merged)
