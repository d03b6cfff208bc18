"""EmbeddedKB: the in-process knowledge base (ORO semantics, knowledge_core method names).

One :class:`~kb_client.model.Model` (the reasoner over a :class:`~kb_client.store.Store`)
per agent, all cloned from a base model holding the initial ontologies and their closure:
a model's store is layered over the base's, so it costs what it adds. A single lock serialises calls; lifespans are ``expiry.Expiry``'s
business and subscriptions ``events.Events``'s, each with its own thread.
"""

from __future__ import annotations

import functools
import gc
import inspect
import logging
import os
import threading
import time

from kb_client import consistency, sparql, taxonomy
from kb_client.api import (KB, ROBOT_MODEL, KbError, as_list, lifespan_seconds)
from kb_client.events import Events, row_key, select
from kb_client.expiry import Expiry
from kb_client.files import read_rdf, write_rdf
from kb_client.journal import Journal, triples_json, triples_of
from kb_client.model import Model, unify
from kb_client.query import Budget, TooLong, apply_filters, solve
from kb_client.protocol import valid_text
from kb_client.rules import parse_rule
from kb_client.terms import (RDF_TYPE, RDFS_LABEL, check_text, parse_pattern, parse_statement, parse_term,
                             split_literal, statement, to_value)

log = logging.getLogger("kb_client")

VERSION = "0.1.0"
AGENT_CLASS = "Agent"
QUERY_TIMEOUT = 2.0   # seconds a find, exist or SPARQL query may take
MAX_ROWS = 100_000    # solutions a find may build (before its constraints are applied)
IDLE_TIMEOUT = 60.0   # a released model unused for so long is dropped (unless its agent is in the scene)
MAX_INFERRED = 1_000_000  # statements one call may make the reasoner derive in a model (else undone)
COMMONSENSE = os.path.join(os.path.dirname(__file__), "ontologies", "commonsense.ttl")

_BASE_CACHE: dict = {}
_BASE_LOCK = threading.Lock()


def durable(method):
    """A write method whose changes are journaled (one line per call) before it returns."""
    @functools.wraps(method)
    def wrapper(self, *args, **kwargs):
        if self._journal is None:
            return method(self, *args, **kwargs)
        with self._lock:  # the call's ops and its journal line are one: no other call in between
            try:
                result = method(self, *args, **kwargs)
            finally:
                seq = self._commit()
        self._settle(seq)
        return result
    return wrapper


def build_base(paths: tuple) -> Model:
    """Base model with the initial ontologies and their closure (cached per file set)."""
    key = tuple((p, os.path.getmtime(p)) for p in paths)
    with _BASE_LOCK:
        base = _BASE_CACHE.get(key)
        if base is None:
            base = Model("__base__")
            triples = []
            for p in paths:
                triples.extend(read_rdf(p))
            base.assert_triples(triples)
            _BASE_CACHE[key] = base
        return base


class EmbeddedKB(KB):
    """In-process knowledge base; see :class:`kb_client.api.KB` for every method."""

    def __init__(self, ontologies=None, commonsense: bool = True, query_timeout: float = QUERY_TIMEOUT,
                 max_rows: int = MAX_ROWS, idle_timeout: float = IDLE_TIMEOUT, persist: str = None,
                 max_inferred: int = MAX_INFERRED) -> None:
        paths = []
        if commonsense:
            if not os.path.isfile(COMMONSENSE):
                raise KbError(f"the common-sense ontology is missing ({COMMONSENSE}); "
                              "use connect('embedded', commonsense=False)")
            paths.append(COMMONSENSE)
        if ontologies:
            for p in as_list(ontologies, "ontology paths"):
                if not os.path.isfile(p):
                    raise KbError(f"cannot load ontology '{p}': no such file")
                paths.append(os.path.abspath(p))
        self._lock = threading.RLock()
        self._initial = build_base(tuple(paths))
        self._base = self._initial          # what new models start from (empty after clear())
        self._models: dict = {}
        self._graphs = sparql.GraphCache()
        self._closed = False
        self.query_timeout, self.max_rows, self.idle_timeout = query_timeout, max_rows, idle_timeout
        self.max_inferred = max_inferred
        self._used: dict = {}               # model -> time.monotonic() of its last use
        self._released: set = set()         # models whose sessions ended (dropped once idle)
        self._next_sweep = 0.0
        self._journal = None
        self.sync_writes = True             # fsync before returning (dialogs-kb batches them: False)
        self._pending = threading.local()   # journal line of this thread's last write (for dialogs-kb)
        self._events = Events(max_rows)
        self.events = self._events.queue    # (event id, bindings) of subscriptions without a callback
        self._expiry = Expiry(self._lock, self._expire, self._sweep)
        with self._lock:
            self._init_models()
            if persist:
                self._restore(persist)

    # ------------------------------------------------------------ plumbing
    def _init_models(self) -> None:
        """Robot model plus one model per Agent of the initial ontologies."""
        self._models = {}
        self._new_model(ROBOT_MODEL)
        self._create_agent_models(self._models[ROBOT_MODEL].store.subjects(RDF_TYPE, AGENT_CLASS))

    def _new_model(self, name: str) -> Model:
        """A new model (cloned from the base), its writes journaled."""
        model = self._models[name] = self._base.clone(name)
        model.max_inferred = self.max_inferred
        if self._journal is not None:
            model.on_write = self._journal_write
            self._journal.record("c", name)
        return model

    def _create_agent_models(self, agents) -> None:
        """Create a model (cloned from the base) for each new agent."""
        for a in sorted(agents):
            if a[0] != '"' and not a.startswith("_:") and a not in self._models:
                self._new_model(a)

    def _model_ids(self, models, create: bool = False, skip_unknown: bool = False) -> list:
        """Normalise a ``models`` argument into existing model ids; an unknown one is a KbError,
        unless ``create`` (writes create the models they name) or ``skip_unknown``."""
        if models is None or models == [] or models == ():
            return [ROBOT_MODEL]
        if isinstance(models, str):
            models = [models]
        if not isinstance(models, (list, tuple, set, frozenset)):
            raise KbError(f"invalid models {models!r}: expected a model id or a list of ids")
        out = []
        for m in models:
            if m is None or m == "":
                m = ROBOT_MODEL
            if not isinstance(m, str) or len(m) > 200 or any(c.isspace() for c in m) or not valid_text(m):
                raise KbError(f"invalid model id {str(m)[:80]!r}")
            if m == "all":
                return self.models()
            if m == "default":
                m = ROBOT_MODEL
            if m not in self._models:
                if skip_unknown:
                    continue
                if not create:
                    raise KbError(f"unknown model '{m[:80]}' (models are created by a write or create_model)")
                self._new_model(m)
            if create:
                self._released.discard(m)
            self._used[m] = time.monotonic()
            if m not in out:
                out.append(m)
        return out

    def _drop_model(self, model_id: str) -> None:
        """Forget a model and everything attached to it (lock held)."""
        if self._models.pop(model_id, None) is not None and self._journal is not None:
            self._journal.record("x", model_id)
        self._used.pop(model_id, None)
        self._released.discard(model_id)
        self._graphs.forget(model_id)
        self._events.model_removed(model_id)
        self._expiry.forget([model_id])

    def _in_scene(self, agent: str) -> bool:
        """Is the agent known to the robot (asserted or inferred ``rdf:type Agent``)?"""
        return (agent, RDF_TYPE, AGENT_CLASS) in self._models[ROBOT_MODEL].store

    def _sweep(self, _now: float) -> None:
        """Expiry-thread tick (lock held): once a second, drop the released models idle for too long."""
        mono = time.monotonic()
        if mono < self._next_sweep or not self._released:
            return
        self._next_sweep = mono + 1.0
        for m in list(self._released):
            if m not in self._models:
                self._released.discard(m)
            elif not self._in_scene(m) and mono - self._used.get(m, 0.0) >= self.idle_timeout:
                log.info("dropping the model of %s: released and idle for %.0f s", m, self.idle_timeout)
                self._drop_model(m)
        self._settle(self._commit())

    def _change(self, model_id: str, fn) -> None:
        """Run a mutation on a model, then fire events and create agent models."""
        model = self._models[model_id]
        delta = None
        try:
            with model.track() as delta:
                fn(model)
        finally:
            if delta is not None and (delta.added or delta.removed):
                self._after_change(model_id, model, delta.added, delta.removed)

    def _after_change(self, model_id, model, added, removed) -> None:
        """Create models for new agents and match subscriptions against the delta."""
        if model_id == ROBOT_MODEL:
            agents = [t[0] for t in added if t[1] == RDF_TYPE and t[2] == AGENT_CLASS]
            if agents:
                self._create_agent_models(agents)
        self._events.changed(model_id, model.store, added, removed)

    def _schedule(self, model_id: str, triples, expiry: float) -> None:
        """Queue statements for expiry."""
        self._expiry.schedule(model_id, triples, expiry)

    def _expire(self, due: dict) -> None:
        """Expiry callback (lock held): retract what is due, unless a re-add extended its lifespan."""
        for m, entries in due.items():
            model = self._models.get(m)
            if model is None:
                continue
            triples = [t for t, exp in entries if model.expiry(t) == exp]
            if triples:
                self._change(m, lambda model: model.retract_triples(triples))
        self._settle(self._commit())

    @staticmethod
    def _expiry_time(lifespan) -> float:
        """Lifespan -> absolute expiry time (0 = never)."""
        secs = lifespan_seconds(lifespan)
        return time.time() + secs if secs > 0 else 0.0

    def _check_open(self) -> None:
        """Refuse calls after close()."""
        if self._closed:
            raise KbError("this knowledge base is closed")

    # ----------------------------------------------------------- persistence
    def _record(self, *op) -> None:
        """Journal a model-level op (reset, clear) when persisting."""
        if self._journal is not None:
            self._journal.record(*op)

    def _journal_write(self, op: str, model: str, payload, expiry: float) -> None:
        """Model hook: a write to journal (triples, or rule texts for 'r')."""
        if op == "r":
            self._journal.record(op, model, list(payload))
        elif op == "a":
            self._journal.record(op, model, triples_json(payload), expiry)
        else:
            self._journal.record(op, model, triples_json(payload))

    def _commit(self) -> int:
        """Write the current call's journal line (lock held); snapshot when due. Its number, or 0."""
        if self._journal is None:
            return 0
        seq = self._journal.commit()
        if self._journal.due():
            self._journal.snapshot(self._state())
        return seq

    def _settle(self, seq: int) -> None:
        """Make line ``seq`` durable now, or leave it to the server (``sync_writes = False``)."""
        if not seq:
            return
        if self.sync_writes:
            self._journal.sync(seq)
        else:
            self._pending.seq = seq

    def journal_seq(self) -> int:
        """The journal line of this thread's last write not yet made durable (0: none); then forgets it."""
        seq = getattr(self._pending, "seq", 0)
        self._pending.seq = 0
        return seq

    def sync(self, seq: int) -> None:
        """Return once journal line ``seq`` is on disk (one fsync serves every line written so far)."""
        if self._journal is not None and seq:
            self._journal.sync(seq)

    def _state(self) -> dict:
        """What a snapshot holds: each model's closure, asserted triples and rules, and whether new
        models start from the ontologies. A model still sharing the base's content is just named;
        one layered over it keeps only its changes (a dict), so an agent's model costs what it adds
        in the snapshot too."""
        models = {}
        base = self._base.store
        for name, model in self._models.items():
            rules = [r.text for r in model.user_rules]
            changes = None if model.store is base else model.changes(base)
            if model.store is base and not rules:
                models[name] = None
            elif changes is not None:
                added, removed, asserted, unasserted = changes
                models[name] = {"added": added, "removed": removed, "asserted": list(asserted),
                                "expiries": list(asserted.values()), "unasserted": unasserted, "rules": rules}
            else:
                models[name] = (list(model.store), dict(model.store.asserted), rules)
        return {"initial": self._base is self._initial, "models": models}

    def _load_state(self, state: dict) -> None:
        """Rebuild the models of a snapshot (their closure is loaded, not recomputed)."""
        self._base = self._initial if state["initial"] else Model("__empty__")
        self._models = {}
        for name, content in state["models"].items():
            model = self._new_model(name)
            if isinstance(content, dict):
                c = content
                model.load_changes(triples_of(c["added"]), triples_of(c["removed"]),
                                   dict(zip(triples_of(c["asserted"]), c["expiries"])),
                                   triples_of(c["unasserted"]), [parse_rule(r) for r in c["rules"]])
            elif content is not None:
                closure, asserted, rules = content
                expiries = list(asserted.values())
                model.load(triples_of(closure), dict(zip(triples_of(asserted), expiries)),
                           [parse_rule(r) for r in rules])

    def _restore(self, directory: str) -> None:
        """Load the snapshot and replay the journal of ``directory``, then journal from now on."""
        journal = Journal(directory)
        limit, self.max_inferred = self.max_inferred, 0  # what was acknowledged once is replayed in full
        was_enabled = gc.isenabled()
        gc.disable()  # the cyclic GC is pure overhead while building millions of small containers
        try:
            state, covers = journal.snapshot_state()
            if state is not None:
                self._load_state(state)
            replay = Replay(self)
            for ops in journal.replay(covers):
                replay.apply(ops)
            replay.flush()
        finally:
            if was_enabled:
                gc.enable()
        self._journal = journal
        self.max_inferred = limit
        for model in self._models.values():
            model.on_write = self._journal_write
            model.max_inferred = limit
            for t, exp in model.store.asserted.items():
                if exp:
                    self._expiry.schedule(model.name, [t], exp)
        journal.start(covers)
        log.info("restored %d models from %s", len(self._models), directory)

    # --------------------------------------------------------------- service
    def hello(self) -> str:
        return f"kb_client {VERSION} (embedded)"

    def methods(self) -> list:
        out = []
        for name, fn in inspect.getmembers(type(self), inspect.isfunction):
            if name.startswith("_") or not hasattr(KB, name):  # the API, not the server's helpers
                continue
            params = [p for p in inspect.signature(fn).parameters if p != "self"]
            out.append("%s(%s)" % (name, ", ".join(params)))
        return sorted(out)

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        self._expiry.stop()
        self._events.stop()
        with self._lock:
            if self._journal is not None:
                self._journal.snapshot(self._state())  # a clean stop restarts from the snapshot alone
                self._journal.close()

    # ------------------------------------------------------ changing knowledge
    @durable
    def add(self, stmts, models=None, lifespan=0) -> bool:
        triples = [parse_statement(s) for s in as_list(stmts)]
        expiry = self._expiry_time(lifespan)
        with self._lock:
            self._check_open()
            for m in self._model_ids(models, create=True):
                self._change(m, lambda model: model.assert_triples(triples, expiry))
                self._schedule(m, triples, expiry)
        return True

    def _matching_asserted(self, model, patterns) -> list:
        """Asserted triples matching any of the patterns."""
        found = []
        for pat in patterns:
            if all(t[0] != "?" for t in pat):
                if model.is_asserted(pat):
                    found.append(pat)
                continue
            q = tuple(None if t[0] == "?" else t for t in pat)
            for t in model.store.match(*q):
                if model.is_asserted(t) and unify(pat, t) is not None:
                    found.append(t)
        return list(dict.fromkeys(found))

    @durable
    def remove(self, stmts, models=None) -> bool:
        patterns = [parse_pattern(s) for s in as_list(stmts)]
        with self._lock:
            self._check_open()
            for m in self._model_ids(models, skip_unknown=True):  # nothing to remove from a missing model
                self._change(m, lambda model: model.retract_triples(self._matching_asserted(model, patterns)))
        return True

    def _functional(self, model, p: str) -> bool:
        """True if p is declared (or inferred) functional in the model."""
        return "owl:FunctionalProperty" in model.store.objects(p, RDF_TYPE)

    def _old_values(self, model, triples) -> list:
        """Asserted values that an update of functional predicates replaces."""
        old = []
        for s, p, o in triples:
            if self._functional(model, p):
                old.extend((s, p, x) for x in model.store.objects(s, p)
                           if x != o and model.is_asserted((s, p, x)))
        return old

    def update(self, stmts, models=None, lifespan=0) -> bool:
        self.revise(stmts, {"method": "update", "models": models, "lifespan": lifespan})
        return True

    @durable
    def revise(self, stmts, policy) -> dict:
        if not isinstance(policy, dict):
            raise KbError(f"invalid policy {policy!r}: expected a dict with a 'method' key")
        method = policy.get("method", "add")
        methods = ("add", "safe_add", "retract", "update", "safe_update", "revision")
        if method not in methods:
            raise KbError(f"invalid policy method {method!r}: expected one of {', '.join(methods)}")
        if method == "retract":
            patterns = [parse_pattern(s) for s in as_list(stmts)]
        else:
            triples = [parse_statement(s) for s in as_list(stmts)]
        expiry = self._expiry_time(policy.get("lifespan", 0) or 0)
        added, removed, rejected = {}, {}, {}
        with self._lock:
            self._check_open()
            for m in self._model_ids(policy.get("models"), create=True):
                model = self._models[m]
                if method == "retract":
                    def op(model):
                        gone = model.retract_triples(self._matching_asserted(model, patterns))
                        removed.update(dict.fromkeys(gone))
                elif method == "add":
                    def op(model):
                        model.assert_triples(triples, expiry)
                        added.update(dict.fromkeys(triples))
                elif method == "update":
                    def op(model):
                        old = self._old_values(model, triples)
                        model.retract_triples(old)
                        model.assert_triples(triples, expiry)
                        removed.update(dict.fromkeys(old))
                        added.update(dict.fromkeys(triples))
                else:
                    replace = method != "safe_add"
                    def op(model):
                        self._safe_add(model, triples, expiry, replace, added, removed, rejected, m)
                self._change(m, op)
                self._schedule(m, [t for t in added if model.is_asserted(t)], expiry)
        return {"added": [statement(t) for t in added],
                "removed": [statement(t) for t in removed if t not in added],
                "rejected": [[statement(t), r] for t, r in rejected.items()]}

    def _safe_add(self, model, triples, expiry, replace, added, removed, rejected, model_id) -> None:
        """Add statements one at a time, undoing those that create a clash."""
        for t in triples:
            if model.is_asserted(t) or t in model.store and not replace:
                model.assert_triples([t], expiry)
                added[t] = None
                continue
            old = self._old_values(model, [t]) if replace else []
            before = consistency.clash_keys(model) if consistency.is_tbox_check(t) else frozenset()
            with model.track() as delta:
                if old:
                    model.retract_triples(old)
                model.assert_triples([t], expiry)
            clashes = consistency.delta_clashes(model, delta.added, before)
            if clashes:
                model.retract_triples([t])
                if old:
                    model.assert_triples(old)
                reason = clashes[0].explain(model)
                if len(self._models) > 1 and model_id != ROBOT_MODEL:
                    reason = f"in model {model_id}: {reason}"
                rejected[t] = reason
            else:
                added[t] = None
                removed.update(dict.fromkeys(old))

    @durable
    def addrules(self, rules, models=None) -> bool:
        parsed = [parse_rule(r) for r in as_list(rules, "rules")]
        with self._lock:
            self._check_open()
            for m in self._model_ids(models, create=True):
                self._change(m, lambda model: model.add_rules(parsed))
        return True

    # ---------------------------------------------------------------- queries
    def find(self, patterns, vars=None, models=None, constraints=None) -> list:
        atoms = [parse_pattern(p) for p in as_list(patterns, "patterns")]
        if not atoms:
            raise KbError("find needs at least one pattern")
        selected, names = select(atoms, vars)
        filters = as_list(constraints, "constraints") if constraints else []
        allvars = select(atoms, None)[0] + tuple(v for a in atoms for v in a
                                                   if v.startswith("?__"))
        allvars = tuple(dict.fromkeys(allvars))
        budget = Budget(self.query_timeout)
        with self._lock:
            self._check_open()
            rows = set()
            try:
                for m in self._model_ids(models):
                    store = self._models[m].store
                    if filters:
                        full = list(self._rows(store, atoms, allvars, budget))
                        full = apply_filters(full, list(allvars), filters, budget)
                        idx = [allvars.index(v) for v in selected]
                        rows.update(tuple(r[i] for i in idx) for r in full)
                    else:
                        rows.update(self._rows(store, atoms, selected, budget))
            except TooLong:
                raise budget.error() from None
        return [dict(zip(names, map(to_value, r))) for r in sorted(rows, key=row_key)]

    def _rows(self, store, atoms, variables, budget) -> set:
        """Distinct value tuples of ``variables`` solving the atoms; KbError past ``max_rows``."""
        rows, limit = set(), self.max_rows
        for sol in solve(store, atoms, None, budget):
            rows.add(tuple(sol.get(v) for v in variables))
            if len(rows) > limit:
                raise KbError(f"query has more than {limit:,} results: add patterns or constraints "
                              "that bind its variables")
        return rows

    def exist(self, stmts, models=None) -> bool:
        atoms = [parse_pattern(p) for p in as_list(stmts)]
        if not atoms:
            return True
        budget = Budget(self.query_timeout)
        with self._lock:
            self._check_open()
            for m in self._model_ids(models):
                store = self._models[m].store
                if all(t[0] != "?" for a in atoms for t in a):
                    if not all(a in store for a in atoms):
                        return False
                    continue
                try:
                    if next(iter(solve(store, atoms, None, budget)), None) is None:
                        return False
                except TooLong:
                    raise budget.error() from None
        return True

    def check(self, stmts, models=None) -> bool:
        triples = [parse_statement(s) for s in as_list(stmts)]
        with self._lock:
            self._check_open()
            ok = True
            for m in self._model_ids(models):
                model = self._models[m]
                fresh = [t for t in triples if not model.is_asserted(t)]
                before = consistency.clash_keys(model) if any(map(consistency.is_tbox_check, fresh)) \
                    else frozenset()
                hook, model.on_write = model.on_write, None  # a trial: nothing to journal
                try:
                    with model.track() as delta:
                        model.assert_triples(fresh)
                    if consistency.delta_clashes(model, delta.added, before):
                        ok = False
                finally:
                    model.retract_triples(fresh)
                    model.on_write = hook
            return ok

    def check_consistency(self, models=None) -> dict:
        with self._lock:
            self._check_open()
            ids = self._model_ids(models)
            parts = []
            for m in ids:
                model = self._models[m]
                for c in consistency.all_clashes(model):
                    text = c.explain(model)
                    parts.append(f"in model {m}: {text}" if len(ids) > 1 else text)
        return {"consistent": not parts, "explanation": "; ".join(parts)}

    def _kind(self, model, t: str) -> str:
        """instance, class, object_property or datatype_property."""
        store = model.store
        ts = store.objects(t, RDF_TYPE)
        if "owl:ObjectProperty" in ts or "owl:TransitiveProperty" in ts or "owl:SymmetricProperty" in ts \
                or "owl:InverseFunctionalProperty" in ts:
            return "object_property"
        if "owl:DatatypeProperty" in ts or "owl:AnnotationProperty" in ts:
            return "datatype_property"
        if taxonomy.is_class(store, t) and not (ts - taxonomy.META_CLASSES):
            return "class"
        uses = store.predicate_values(t)
        if uses:
            return "datatype_property" if all(o[0] == '"' for o in uses) else "object_property"
        if "rdf:Property" in ts or "owl:FunctionalProperty" in ts:
            return "object_property"
        return "instance"

    def lookup(self, text, models=None) -> list:
        if not isinstance(text, str):
            raise KbError(f"invalid lookup text {text!r}")
        key = check_text(text, "lookup text").strip().lower()
        keys = {key}
        try:
            term = parse_term(text)
            if term[0] not in '"?':
                keys.add(term.lower())
        except KbError:
            pass
        if len(key) > 1 and key[0] == key[-1] and key[0] in "\"'":
            keys.add(key[1:-1].strip())
        found = {}
        with self._lock:
            self._check_open()
            for m in self._model_ids(models):
                model = self._models[m]
                store = model.store
                for k in keys:
                    for t in model.named(k):
                        if store.mentions(t):
                            found.setdefault(t, self._kind(model, t))
                    for t in model.labelled(k):
                        found.setdefault(t, self._kind(model, t))
        return [[t, k] for t, k in sorted(found.items())]

    def _term(self, term) -> str:
        """Parse one term argument."""
        if not isinstance(term, str):
            raise KbError(f"invalid term {term!r}: expected a string")
        return parse_term(term)

    def about(self, term, models=None) -> list:
        t = self._term(term)
        out = set()
        with self._lock:
            self._check_open()
            for m in self._model_ids(models):
                store = self._models[m].store
                out.update(store.match(t, None, None))
                if t[0] != '"':
                    out.update(store.match(None, t, None))
                out.update(store.match(None, None, t))
        return sorted(statement(x) for x in out)

    def label(self, term, models=None) -> dict:
        t = self._term(term)
        result = {}
        with self._lock:
            self._check_open()
            for m in self._model_ids(models):
                for lit in sorted(self._models[m].store.objects(t, RDFS_LABEL)):
                    if lit[0] != '"':
                        continue
                    lexical, lang, _ = split_literal(lit)
                    result.setdefault(lang or "default", lexical)
        if "default" not in result:
            result["default"] = result.get("en", str(to_value(t)))
        return result

    def details(self, term, models=None) -> dict:
        t = self._term(term)
        with self._lock:
            self._check_open()
            ids = self._model_ids(models)
            model = self._models[ids[0]]
            store = model.store
            exists = store.mentions(t)
            kind = self._kind(model, t) if exists else "undecided"

            def entries(ts):
                return [{"id": x, "label": self.label(x, ids)} for x in sorted(ts)]
            res = {"id": t, "label": self.label(t, ids), "type": kind, "attributes": []}
            if kind == "class":
                res["attributes"] = [
                    {"name": "Parents", "id": "superClasses", "values": entries(taxonomy.direct_superclasses(store, t))},
                    {"name": "Children", "id": "subClasses", "values": entries(taxonomy.direct_subclasses(store, t))},
                    {"name": "Instances", "id": "instances", "values": entries(taxonomy.direct_instances(store, t))}]
            elif kind == "instance":
                res["attributes"] = [
                    {"name": "Classes", "id": "classes", "values": entries(taxonomy.direct_types(store, t))}]
            same = sorted(x for x in store.objects(t, "owl:sameAs") if x != t)
            if same:
                res["sameAs"] = same
        return res

    # -------------------------------------------------------------- taxonomy
    def _union(self, models, fn) -> list:
        """Sorted union of a per-store set function over models."""
        out = set()
        with self._lock:
            self._check_open()
            for m in self._model_ids(models):
                out |= fn(self._models[m].store)
        return sorted(x for x in out if not x.startswith("_:"))  # anonymous class expressions

    def classesof(self, term, direct=False, models=None) -> list:
        t = self._term(term)
        return self._union(models, lambda s: taxonomy.direct_types(s, t) if direct else taxonomy.types(s, t))

    def instancesof(self, cls, direct=False, models=None) -> list:
        c = self._term(cls)
        return self._union(models, lambda s: taxonomy.direct_instances(s, c) if direct else taxonomy.instances(s, c))

    def subclassesof(self, cls, direct=False, models=None) -> list:
        c = self._term(cls)
        return self._union(models, lambda s: taxonomy.direct_subclasses(s, c) if direct else taxonomy.subclasses(s, c))

    def superclassesof(self, cls, direct=False, models=None) -> list:
        c = self._term(cls)
        return self._union(models, lambda s: taxonomy.direct_superclasses(s, c) if direct
                           else taxonomy.superclasses(s, c))

    def _one_store(self, models):
        """The store of a single model."""
        ids = self._model_ids(models)
        if len(ids) != 1:
            raise KbError("categorisation works on one model at a time")
        return self._models[ids[0]].store

    def common_ancestors(self, a, b, models=None) -> list:
        ta, tb = self._term(a), self._term(b)
        with self._lock:
            return sorted(taxonomy.common_ancestors(self._one_store(models), ta, tb))

    def first_different_ancestors(self, a, b, models=None) -> list:
        ta, tb = self._term(a), self._term(b)
        with self._lock:
            return taxonomy.first_different_ancestors(self._one_store(models), ta, tb)

    def discriminate(self, individuals, models=None, exclude=()) -> list:
        inds = list(dict.fromkeys(self._term(x) for x in as_list(individuals, "individuals")))
        excl = {self._term(x) for x in as_list(list(exclude) if not isinstance(exclude, str) else exclude,
                                                "excluded properties")}
        with self._lock:
            return taxonomy.discriminate(self._one_store(models), inds, excl)

    def differences(self, a, b, models=None) -> list:
        ta, tb = self._term(a), self._term(b)
        with self._lock:
            return taxonomy.differences(self._one_store(models), ta, tb)

    def similarities(self, a, b, models=None) -> list:
        ta, tb = self._term(a), self._term(b)
        with self._lock:
            return taxonomy.similarities(self._one_store(models), ta, tb)

    # ---------------------------------------------------------------- models
    def models(self) -> list:
        with self._lock:
            return [ROBOT_MODEL] + sorted(m for m in self._models if m != ROBOT_MODEL)

    @durable
    def create_model(self, model_id) -> bool:
        with self._lock:
            self._check_open()
            self._model_ids([model_id], create=True)
        return True

    @staticmethod
    def _agent_model(model_id, verb: str) -> str:
        """Check the id of an agent's model (not the robot's) given to remove/release_model."""
        if not isinstance(model_id, str) or not model_id:
            raise KbError(f"invalid model id {str(model_id)[:80]!r}")
        if model_id in (ROBOT_MODEL, "default", "all"):
            raise KbError(f"the model '{model_id}' cannot be {verb}")
        return model_id

    def release_model(self, model_id) -> bool:
        self._agent_model(model_id, "released")
        with self._lock:
            if model_id in self._models:
                self._released.add(model_id)
        return True

    @durable
    def remove_model(self, model_id) -> bool:
        self._agent_model(model_id, "removed")
        with self._lock:
            if model_id not in self._models:
                raise KbError(f"unknown model '{model_id}'")
            self._drop_model(model_id)
        return True

    @durable
    def reset(self, models=None) -> bool:
        with self._lock:
            self._check_open()
            if models is None:
                self._record("R", None)
                self._base = self._initial
                self._init_models()
                ids = list(self._models)
            else:
                ids = self._model_ids(models, create=True)
                self._record("R", ids)
                for m in ids:
                    self._new_model(m)
            self._expiry.forget(ids)
            self._events.models_reset({m: model.store for m, model in self._models.items()}, set(ids))
        return True

    @durable
    def clear(self) -> bool:
        with self._lock:
            self._check_open()
            self._record("C")
            self._base = Model("__empty__")
            self._models = {}
            self._new_model(ROBOT_MODEL)
            self._used.clear()
            self._released.clear()
            self._events.clear()
            self._expiry.clear()
        return True

    # ---------------------------------------------------------------- events
    def subscribe(self, patterns, callback=None, one_shot=False, models=None) -> str:
        atoms = tuple(parse_pattern(p) for p in as_list(patterns, "patterns"))
        if not atoms:
            raise KbError("subscribe needs at least one pattern")
        if callback is not None and not callable(callback):
            raise KbError(f"invalid callback {callback!r}: not callable")
        with self._lock:
            self._check_open()
            ids = tuple(self._model_ids(models, create=True))  # one may watch an agent yet to speak
            stores = {m: self._models[m].store for m in ids}
            budget = Budget(self.query_timeout)
            try:
                return self._events.add(atoms, ids, stores, bool(one_shot), callback, budget, self.max_rows)
            except TooLong:
                raise budget.error() from None

    def unsubscribe(self, event_id) -> bool:
        with self._lock:
            return self._events.cancel(event_id)

    # -------------------------------------------------------------------- I/O
    @durable
    def load(self, path, models=None) -> bool:
        triples = read_rdf(path)
        with self._lock:
            self._check_open()
            for m in self._model_ids(models, create=True):
                self._change(m, lambda model: model.assert_triples(triples))
        return True

    def save(self, path, model=None) -> bool:
        if not isinstance(path, str) or not path:
            raise KbError(f"invalid path {path!r}")
        with self._lock:
            self._check_open()
            m = self._model_ids(model)[0]
            triples = list(self._models[m].store.asserted)
        write_rdf(path, triples)
        return True

    def sparql(self, query, model=None) -> object:
        sparql.prepare(query)  # refuse a bad or outreaching query before any work
        with self._lock:       # the graph is a snapshot: the query runs without holding the KB
            self._check_open()
            m = self._model_ids(model, create=False)[0]
            graph = self._graphs.graph(self._models[m])
        return sparql.run(graph, query, self.query_timeout)


class Replay:
    """Applies journal lines to a KB being restored; consecutive asserts into one model go in one batch."""

    def __init__(self, kb: EmbeddedKB):
        self.kb = kb
        self.batch: list = []
        self.key = None          # (model, expiry) of the batch
        self.now = time.time()

    def flush(self) -> None:
        """Assert the pending batch."""
        if self.batch:
            model, expiry = self.key
            self.kb._models[model].assert_triples(self.batch, expiry)
            self.batch, self.key = [], None

    def apply(self, ops: list) -> None:
        """One journal line."""
        kb = self.kb
        for op in ops:
            kind = op[0]
            if kind == "a":
                _, model, triples, expiry = op
                if expiry and expiry <= self.now:
                    continue  # expired while the KB was down
                if self.key != (model, expiry):
                    self.flush()
                    self.key = (model, expiry)
                if model not in kb._models:
                    kb._new_model(model)
                self.batch.extend(triples_of(triples))
                continue
            self.flush()
            if kind == "d":
                if op[1] in kb._models:
                    kb._models[op[1]].retract_triples(triples_of(op[2]))
            elif kind == "r":
                if op[1] not in kb._models:
                    kb._new_model(op[1])
                kb._models[op[1]].add_rules([parse_rule(r) for r in op[2]])
            elif kind == "c":
                if op[1] not in kb._models:
                    kb._new_model(op[1])
            elif kind == "x":
                kb._models.pop(op[1], None)
            elif kind == "R":
                self._reset(op[1])
            elif kind == "C":
                kb._base = Model("__empty__")
                kb._models = {}
                kb._new_model(ROBOT_MODEL)

    def _reset(self, models) -> None:
        kb = self.kb
        if models is None:
            kb._base = kb._initial
            kb._init_models()
        else:
            for m in models:
                kb._new_model(m)
