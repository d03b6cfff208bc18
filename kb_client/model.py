"""One knowledge model (the robot's or an agent's): asserted facts plus their materialised closure.

Reasoning is incremental forward chaining: a new triple only wakes the rules
whose body can match it (semi-naive), and retraction uses DRed (over-delete
what was derived from the removed facts, then re-derive what still has
another derivation), so "retracting a statement retracts what was inferred
only from it" without re-materialising the model.
"""

from __future__ import annotations

import gc
from collections import defaultdict
from contextlib import contextmanager
from dataclasses import dataclass, field

from kb_client.api import KbError
from kb_client.query import join, order_atoms, solve
from kb_client.rules import (COMPILE_PREDICATES, COMPILE_TYPES, OWL_RL_RULES, Compiled,
                             compile_tbox)
from kb_client.store import KeyIndex, LayeredStore, MemoryStore, Store
from kb_client.terms import RDF_TYPE, RDFS_LABEL, literal_value

TBOX_PREFIXES = ("rdfs:", "owl:", "rdf:")
#: Redundant steps skipped during forward chaining. The TBox closure rules make
#: them useless: subClassOf/subPropertyOf are transitively closed (scm-sco,
#: scm-spo), domains/ranges are propagated to superclasses and sub-properties
#: (scm-dom1/2, scm-rng1/2). So e.g. a type derived by cax-sco or prp-dom has all
#: its superclasses derived directly, and re-applying cax-sco to it only yields
#: duplicates. (Retraction and re-derivation never skip anything.)
SKIP_AFTER = {
    "cax-sco": frozenset({"cax-sco"}),
    "prp-dom": frozenset({"cax-sco"}),
    "prp-rng": frozenset({"cax-sco"}),
    "prp-spo1": frozenset({"prp-spo1", "prp-dom", "prp-rng"}),
}
_NO_SKIP = frozenset()
_NONE = frozenset()


def _is_tbox_pred(p: str) -> bool:
    """rdfs:/owl:/rdf: predicates other than rdf:type (TBox vocabulary)."""
    return p != RDF_TYPE and p.startswith(TBOX_PREFIXES)


def unify(atom: tuple, triple: tuple):
    """Binding making ``atom`` equal to ``triple`` or None (constants must match)."""
    b = {}
    for a, v in zip(atom, triple):
        if a[0] == "?":
            cur = b.get(a)
            if cur is None:
                b[a] = v
            elif cur != v:
                return None
        elif a != v:
            return None
    return b


def _instantiate(atom: tuple, sol: dict):
    """Head atom under a solution; None if it would not be a valid RDF triple."""
    s, p, o = (sol.get(t, t) if t[0] == "?" else t for t in atom)
    if s[0] in '"?' or p[0] in '"?_' or o[0] == "?":
        return None
    return (s, p, o)


def _neq_ok(rule, sol: dict) -> bool:
    """True if every notEqual test of the rule holds for the solution."""
    for a, b in rule.neq:
        if sol.get(a, a) == sol.get(b, b):
            return False
    return True


class TooManyInferences(Exception):
    """An edit derived more than the model's ``max_inferred`` triples (it is then undone)."""


@dataclass
class Delta:
    """What a block of edits changed in a model: triples that appeared and disappeared (net)."""
    added: list = field(default_factory=list)
    removed: list = field(default_factory=list)


class Model:
    """A store's triples (asserted, with expiry, and inferred), the rule set and lookup indexes.

    The reasoner: it reads and writes the closure through the :class:`Store` protocol only.
    A clone shares its source's store until either is written; then the writer's store is layered
    over the shared one (:meth:`Store.derive`), which is never written again, so a model costs what
    it adds. Once its changes outgrow ``flatten_at`` times the shared base, a model's store is made
    one :class:`MemoryStore` (faster to read); the store object may thus change at the start of a
    public edit (never during one).
    """

    #: changes (added + removed triples) relative to the base, as a share of the base's size, past
    #: which a layered store is flattened (None: never)
    flatten_at = 1.0

    def __init__(self, name: str, store: Store = None) -> None:
        self.name = name
        self.store = store if store is not None else MemoryStore()
        self.user_rules: tuple = ()
        self.compiled = Compiled()
        self.labels = KeyIndex()            # lower-case label -> set of subjects
        self.ids = KeyIndex()               # lower-case id / local name -> set of terms
        self.version = 0
        self._shared = False
        self._journal = None
        self._tbox_dirty = False
        self.on_write = None                # op, model name, payload, expiry -> None (the KB's journal)
        self.max_inferred = 0               # triples one edit may derive (0: no limit); past it, undone
        self._room = None                   # what the running edit may still derive
        self._index_rules()

    def __getstate__(self) -> dict:
        """Pickled (snapshots): the content, not the caches nor the journal hook."""
        state = dict(self.__dict__)
        state.update(_journal=None, on_write=None, _cands={}, _hcands={})
        return state

    # ------------------------------------------------------- copy-on-write
    def clone(self, name: str) -> "Model":
        """A new model sharing this one's content until either is written."""
        new = Model.__new__(Model)
        new.__dict__.update(self.__dict__)
        new.name = name
        new._shared = True
        self._shared = True
        new._journal = None   # the rule caches stay shared: see _add
        return new

    def _own(self) -> None:
        """Before a write: layer over shared structures (first write after a clone), or flatten a
        layered store whose changes outgrew its base."""
        if self._shared:
            self.store = self.store.derive()
            self.labels = self.labels.derive()
            self.ids = self.ids.derive()
            self._shared = False
        store = self.store
        if type(store) is LayeredStore and self.flatten_at is not None \
                and store.changes() > self.flatten_at * len(store.base):
            self.store = store.flattened()

    # --------------------------------------------------------- rule index
    def _index_rules(self) -> None:
        """(Re)build the body/head indexes of the current rule set; clears caches."""
        self.rules = OWL_RL_RULES + self.compiled.rules + self.user_rules
        self._body_pred, self._body_type, self._body_wild = defaultdict(list), defaultdict(list), []
        self._head_pred, self._head_type, self._head_wild = defaultdict(list), defaultdict(list), []
        sig_preds, sig_types = set(), set()
        for rule in self.rules:
            # variables a cache key (predicate, class) can bind: only those can make a type atom a guard
            keyable = {a[1] for a in rule.body if a[1][0] == "?"} | \
                      {a[2] for a in rule.body if a[1] == RDF_TYPE and a[2][0] == "?"}
            for i, (s, p, o) in enumerate(rule.body):
                if p[0] == "?":
                    self._body_wild.append((rule, i))
                elif p == RDF_TYPE and o[0] != "?":
                    self._body_type[o].append((rule, i))
                else:
                    self._body_pred[p].append((rule, i))
                if _is_tbox_pred(p):
                    sig_preds.add(p)
                elif p == RDF_TYPE and o[0] != "?" and (s[0] != "?" or s in keyable):
                    sig_types.add(o)   # a guard atom (see _guard_fails): its class matters
            for i, (s, p, o) in enumerate(rule.head):
                if p[0] == "?":
                    self._head_wild.append((rule, i))
                elif p == RDF_TYPE and o[0] != "?":
                    self._head_type[o].append((rule, i))
                else:
                    self._head_pred[p].append((rule, i))
        self._sig_preds = frozenset(sig_preds)
        self._sig_types = frozenset(sig_types)
        self._cands = {}
        self._hcands = {}

    def _guard_fails(self, atom: tuple, kb: dict) -> bool:
        """True if a TBox atom, under the key binding, can have no match at all."""
        s, p, o = (kb.get(t, t) if t[0] == "?" else t for t in atom)
        if p[0] == "?":
            return False
        if _is_tbox_pred(p):
            return not self.store.exists(None if s[0] == "?" else s, p, None if o[0] == "?" else o)
        if p == RDF_TYPE and s[0] != "?" and o[0] != "?":
            return (s, p, o) not in self.store
        return False

    def _candidates(self, p: str, o):
        """Rules (with a join plan) that a triple with predicate p (and class o) may fire.

        Cached per (p, o). The cache depends on the rules and on the triples the guards read (TBox
        predicates of rule bodies, guard classes): a clone shares its source's cache until it
        changes such a triple, which gives it a new cache of its own (``_add``, ``_remove``)."""
        key = (p, o)
        cands = self._cands.get(key)
        if cands is not None:
            return cands
        entries = list(self._body_pred.get(p, ()))
        if o is not None:
            entries += self._body_type.get(o, ())
        entries += self._body_wild
        cands = []
        for rule, i in entries:
            atom = rule.body[i]
            kb = {}
            if atom[1][0] == "?":
                kb[atom[1]] = p
            if o is not None and atom[2][0] == "?":
                kb[atom[2]] = o
            if any(self._guard_fails(a, kb) for j, a in enumerate(rule.body) if j != i):
                continue
            rest = [a for j, a in enumerate(rule.body) if j != i]
            bound = {t for t in atom if t[0] == "?"}
            plan = order_atoms(rest, bound)
            cands.append((rule, atom, plan))
        self._cands[key] = cands
        return cands

    def _consequences(self, t: tuple, skip: frozenset = _NO_SKIP):
        """Every (triple, rule) one rule application derives using ``t`` (duplicates possible).

        ``skip`` names rules not to apply (see SKIP_AFTER)."""
        s, p, o = t
        store = self.store
        for rule, atom, plan in self._candidates(p, o if p == RDF_TYPE else None):
            if skip and rule.name in skip:
                continue
            b = unify(atom, t)
            if b is None:
                continue
            for sol in join(store, plan, b):
                if rule.neq and not _neq_ok(rule, sol):
                    continue
                for h in rule.head:
                    d = _instantiate(h, sol)
                    if d is not None:
                        yield d, rule

    def _derivable(self, t: tuple) -> bool:
        """One-step check: does some rule derive ``t`` from the current store?"""
        s, p, o = t
        key = (p, o if p == RDF_TYPE else None)
        cands = self._hcands.get(key)
        if cands is None:
            entries = list(self._head_pred.get(p, ()))
            if p == RDF_TYPE:
                entries += self._head_type.get(o, ())
            entries += self._head_wild
            cands = []
            for rule, i in entries:
                head = rule.head[i]
                bound = {x for x in head if x[0] == "?"}
                cands.append((rule, head, order_atoms(rule.body, bound)))
            self._hcands[key] = cands
        store = self.store
        for rule, head, plan in cands:
            b = unify(head, t)
            if b is None:
                continue
            for sol in join(store, plan, b):
                if not rule.neq or _neq_ok(rule, sol):
                    return True
        return False

    # ---------------------------------------------------- primitive edits
    def _add(self, t: tuple) -> None:
        """Insert a triple and keep the journal, rule caches and lookup indexes in step."""
        s, p, o = t
        self.store.add(s, p, o)
        j = self._journal
        if j is not None and t not in j:
            j[t] = False
        if p in self._sig_preds or (p == RDF_TYPE and o in self._sig_types):
            self._cands = {}   # a new dict, not cleared: a clone may share the old one
        if p in COMPILE_PREDICATES or (p == RDF_TYPE and o in COMPILE_TYPES):
            self._tbox_dirty = True
        if p == RDFS_LABEL and o[0] == '"':
            self.labels.add(str(literal_value(o)).strip().lower(), s)
        for x in (s, p, o):
            if x[0] != '"':
                self._index_id(x)

    def _index_id(self, x: str) -> None:
        """Make a resource findable by its id (and local name), case-insensitively."""
        ids = self.ids
        k = x.lower()
        e = ids.get(k, None)
        if e is None:
            ids.add(k, x)
            if ":" in x or x[0] == "<":
                local = x.rstrip(">").replace("#", "/").rsplit("/", 1)[-1].rsplit(":", 1)[-1]
                ids.add(local.lower(), x)
        elif x not in e:
            ids.add(k, x)

    def _remove(self, t: tuple) -> None:
        """Delete a triple and keep the journal, rule caches and label index in step."""
        s, p, o = t
        if not self.store.remove(s, p, o):
            return
        j = self._journal
        if j is not None and t not in j:
            j[t] = True
        if p in self._sig_preds or (p == RDF_TYPE and o in self._sig_types):
            self._cands = {}   # a new dict, not cleared: a clone may share the old one
        if p in COMPILE_PREDICATES or (p == RDF_TYPE and o in COMPILE_TYPES):
            self._tbox_dirty = True
        if p == RDFS_LABEL and o[0] == '"':
            self.labels.discard(str(literal_value(o)).strip().lower(), s)

    # ------------------------------------------------------------ journal
    @contextmanager
    def track(self):
        """Record the triples that appear/disappear in the block; yields a Delta filled on exit.

        Blocks nest: an inner block sees only its own changes, the outer one sees all."""
        self._own()
        outer, self._journal = self._journal, {}
        delta = Delta()
        try:
            yield delta
        finally:
            inner, self._journal = self._journal, outer
            store = self.store
            delta.added = [t for t, before in inner.items() if not before and t in store]
            delta.removed = [t for t, before in inner.items() if before and t not in store]
            if outer is not None:
                for t, before in inner.items():
                    outer.setdefault(t, before)
            if delta.added or delta.removed:
                self.version += 1

    # ------------------------------------------------------------ lookup
    def named(self, key: str) -> set:
        """Terms whose id (or local name) is ``key``, lower-case; do not mutate."""
        return self.ids.get(key, _NONE)

    def labelled(self, key: str) -> set:
        """Subjects having an rdfs:label equal to ``key`` once stripped and lower-cased; do not mutate."""
        return self.labels.get(key, _NONE)

    def is_asserted(self, t: tuple) -> bool:
        """True if the triple was asserted (not only inferred)."""
        return t in self.store.asserted

    def expiry(self, t: tuple):
        """Expiry time of an asserted triple (0 = never), None if it is not asserted."""
        return self.store.asserted.get(t)

    # -------------------------------------------------------- reasoning
    def _propagate(self, seeds: list) -> None:
        """Semi-naive forward chaining from new triples until nothing new is derived."""
        store = self.store
        queue = [(t, _NO_SKIP) for t in seeds]
        big = len(queue) > 500
        room = self._room
        if big:  # the cyclic GC is pure overhead while building many small containers
            was_enabled = gc.isenabled()
            gc.disable()
        try:
            while queue:
                t, via = queue.pop()
                for d, rule in self._consequences(t, via):
                    if d not in store:
                        self._add(d)
                        queue.append((d, SKIP_AFTER.get(rule.name, _NO_SKIP)))
                        if room is not None:
                            room -= 1
                            if room < 0:
                                raise TooManyInferences()
        finally:
            if room is not None:
                self._room = room
            if big and was_enabled:
                gc.enable()

    def _dred(self, seeds) -> None:
        """Delete ``seeds`` and everything derived only from them (DRed)."""
        store = self.store
        asserted = store.asserted
        od, queue = set(), []
        for t in seeds:
            if t not in asserted and t in store and t not in od:
                od.add(t)
                queue.append(t)
        while queue:
            t = queue.pop()
            for d, _rule in self._consequences(t):
                if d not in od and d not in asserted and d in store:
                    od.add(d)
                    queue.append(d)
        for t in od:
            self._remove(t)
        back = [t for t in od if self._derivable(t)]
        for t in back:
            if t not in store:
                self._add(t)
        self._propagate(back)

    def _recompile(self) -> None:
        """Recompile list-based axioms / SWRL rules if their triples changed."""
        for _ in range(10):
            if not self._tbox_dirty:
                return
            self._tbox_dirty = False
            new = compile_tbox(self.store)
            old_rules, new_rules = set(self.compiled.rules), set(new.rules)
            self.compiled = new
            removed, added = old_rules - new_rules, new_rules - old_rules
            if not (removed or added):
                continue
            self._index_rules()
            if removed:
                seeds = set()
                for rule in removed:
                    for sol in solve(self.store, rule.body):
                        for h in rule.head:
                            d = _instantiate(h, sol)
                            if d is not None:
                                seeds.add(d)
                self._dred(seeds)
            if added:
                self._fire_rules(added)

    def _fire_rules(self, rules) -> None:
        """Evaluate new rules over the whole store and propagate their conclusions."""
        new = []
        for rule in rules:
            solutions = []
            for sol in solve(self.store, rule.body):
                solutions.append(sol)
                if self._room is not None and len(solutions) > self._room:
                    raise TooManyInferences()  # before the solutions themselves fill the memory
            for sol in solutions:
                if rule.neq and not _neq_ok(rule, sol):
                    continue
                for h in rule.head:
                    d = _instantiate(h, sol)
                    if d is not None and d not in self.store:
                        self._add(d)
                        new.append(d)
        self._propagate(new)

    # ------------------------------------------------------- public edits
    def assert_triples(self, triples, expiry: float = 0.0) -> None:
        """Assert triples (expiry: absolute time, 0 = never) and materialise consequences.

        Past ``max_inferred`` new triples the edit is undone and KbError raised."""
        self._own()
        triples = list(triples)
        previous = {t: self.store.asserted.get(t) for t in triples} if self.max_inferred else None
        self._bounded(lambda: self._assert(triples, expiry), previous)
        if self.on_write is not None:
            self.on_write("a", self.name, triples, expiry)

    def _bounded(self, edit, previous: dict) -> None:
        """Run an edit within ``max_inferred``; past it, put the model back exactly as it was."""
        if not self.max_inferred:
            edit()
            return
        rules, compiled = self.user_rules, self.compiled
        self._room = self.max_inferred
        try:
            with self.track() as delta:
                try:
                    edit()
                    return
                except TooManyInferences:
                    pass
        finally:
            self._room = None
        for t in delta.added:
            self._remove(t)
        for t in delta.removed:
            self._add(t)
        for t, expiry in previous.items():
            if expiry is None:
                self.store.unassert(t)
            else:
                self.store.set_asserted(t, expiry)
        if rules is not self.user_rules or compiled is not self.compiled:
            self.user_rules, self.compiled = rules, compiled
            self._index_rules()
        self._tbox_dirty = False
        raise KbError(f"this change would infer more than {self.max_inferred:,} statements "
                      f"in model {self.name}: not applied")

    def _assert(self, triples: list, expiry: float) -> None:
        """assert_triples without the bound."""
        store = self.store
        asserted = store.asserted
        seeds = []
        for t in triples:
            cur = asserted.get(t)
            if cur is None:
                store.set_asserted(t, expiry)
            elif cur != 0:
                store.set_asserted(t, 0 if expiry == 0 else max(cur, expiry))
            if t not in store:
                self._add(t)
                seeds.append(t)
        self._propagate(seeds)
        self._recompile()

    def retract_triples(self, triples) -> list:
        """Un-assert triples and withdraw what followed only from them; returns those un-asserted."""
        self._own()
        gone = [t for t in triples if self.store.unassert(t)]
        if gone and self.on_write is not None:
            self.on_write("d", self.name, gone, 0)
        if gone:
            self._dred(gone)
            self._recompile()
        return gone

    def add_rules(self, rules) -> None:
        """Add Horn rules to this model and apply them."""
        self._own()
        fresh = [r for r in rules if r not in self.user_rules]
        if not fresh:
            return

        def edit():
            self.user_rules = self.user_rules + tuple(fresh)
            self._index_rules()
            self._fire_rules(fresh)
        self._bounded(edit, {})
        if self.on_write is not None:
            self.on_write("r", self.name, [r.text for r in fresh], 0)

    def load(self, closure, asserted: dict, rules) -> None:
        """Replace the content by a saved closure (a snapshot): indexes rebuilt, nothing re-derived."""
        self._shared = False
        self.store = MemoryStore()
        self.labels, self.ids = KeyIndex(), KeyIndex()
        self.user_rules = tuple(rules)
        store, terms = self.store, set()
        for t in closure:
            store.add(*t)
            terms.update(t)
        for x in terms:
            if x[0] != '"':
                self._index_id(x)
        for s, _, o in store.match(None, RDFS_LABEL, None):
            if o[0] == '"':
                self.labels.add(str(literal_value(o)).strip().lower(), s)
        for t, expiry in asserted.items():
            self.store.set_asserted(t, expiry)
        self._loaded()

    def _loaded(self) -> None:
        """After a load: rules compiled from the new content, caches dropped."""
        self.compiled = compile_tbox(self.store)
        self._tbox_dirty = False
        self._index_rules()
        self.version += 1

    def changes(self, base: Store):
        """What this model changed relative to ``base``, if its store is layered over it (else None):
        (added, removed, asserted -> expiry, un-asserted), the closure's triples included, as a
        snapshot keeps them."""
        store = self.store
        if type(store) is not LayeredStore or store.base is not base:
            return None
        return (store.plus.match(None, None, None), store.minus.match(None, None, None),
                dict(store.asserted.own), list(store.asserted.gone))

    def load_changes(self, added, removed, asserted: dict, unasserted, rules) -> None:
        """Apply saved :meth:`changes` to a fresh clone of the same base (a snapshot): the closure
        is loaded, nothing re-derived."""
        self._own()
        store = self.store
        for t in removed:
            self._remove(t)
        for t in added:
            if t not in store:
                self._add(t)
        for t in unasserted:
            store.unassert(t)
        for t, expiry in asserted.items():
            store.set_asserted(t, expiry)
        self.user_rules = tuple(rules)
        self._loaded()

    def clear(self) -> None:
        """Remove everything (facts, rules) from this model."""
        self._shared = False
        self.store = MemoryStore()
        self.user_rules = ()
        self.compiled = Compiled()
        self.labels, self.ids = KeyIndex(), KeyIndex()
        self._index_rules()
        self.version += 1
