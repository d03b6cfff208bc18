"""Storage of one model's triples, behind a narrow :class:`Store` protocol.

A store holds every triple of a model, asserted or inferred (the reasoner adds
and removes the inferred ones), and remembers which were asserted and until when
(their expiry). The reasoner (``model.py``), queries and taxonomy use only the
protocol, so another store (an on-disk one, for persistence) can go behind it.
:class:`MemoryStore` is the in-memory implementation: SPO / POS / OSP
dict-of-dict-of-set indexes with per-predicate counts, so every pattern shape
is one or two dict lookups.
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
