"""The public knowledge-base API shared by EmbeddedKB and RemoteKB (the contract).

Method names and meanings follow the Knowledge API (thesis appendix C) as
knowledge_core / pykb spell them. Every other component codes against `KB`.

Conventions (they hold for every method):

* Statements and patterns are infix strings ``"subject predicate object"``:
  bare names live in the default namespace ``http://kb.openrobots.org#``
  (prefix ``oro:``); prefixes ``rdf: rdfs: owl: xsd: oro: cyc:`` are known;
  ``<http://full/uri>`` is accepted; literals are ``"text"``, ``"text"@fr``,
  ``"3"^^xsd:int``, bare numbers (``3``, ``0.5``) and ``true``/``false``;
  in patterns ``?name`` is a named variable and ``*`` (or ``_``) an anonymous
  one (each occurrence distinct). ``stmts`` may be one string or a list.
* Results use the same short forms (``banana_01``, ``rdf:type``,
  ``<http://x.org/y>``); literal values come back as Python values
  (``"yellow"`` -> ``'yellow'``, ``3`` -> ``3``, ``true`` -> ``True``).
  Methods that return *statements* (``about``, ``revise``) return infix
  strings in the input syntax, so they can be fed back to ``add``/``remove``.
* ``models``: ``None`` is the robot's own model ``myself`` (``"default"`` is an
  alias); ``["all"]`` (or ``"all"``) is every model; a single id string is
  accepted for one model. A model is created, with the initial ontologies,
  by ``create_model`` or by the first write (``add``, ``update``, ``revise``,
  ``addrules``, ``load``) that names it (as in knowledge_core and pykb), and
  for every new ``Agent`` of the robot's model; a read naming an unknown
  model raises :class:`KbError`, and ``remove`` skips it. ``release_model``
  lets an ended dialogue's model go. Write methods apply to every listed model;
  ``find`` returns the union of the per-model results, ``exist`` is true only
  if true in every listed model.
* ``lifespan``: seconds (``0`` = forever) or a memory profile name:
  ``short_term`` (10 s), ``episodic`` (300 s), ``long_term`` (0 = forever).
* Atomicity: a call either applies all of its statements or none. Any bad
  input (malformed statement, unknown prefix, wrong argument) raises
  :class:`KbError` with a message naming the offending statement, and leaves
  the KB unchanged.
* Results are deterministic: lists are sorted unless a ranking is documented.
"""

from __future__ import annotations

import abc
import shlex
from typing import Any, Callable, Optional, Sequence, Union

DEFAULT_NAMESPACE = "http://kb.openrobots.org#"
ROBOT_MODEL = "myself"

#: Named memory profiles (thesis 3.2.3), in seconds; 0 means "never expires".
MEMORY_PROFILES = {"short_term": 10.0, "episodic": 300.0, "long_term": 0.0}
MAX_LIFESPAN = 100 * 365 * 86400.0  # a century: longer is a mistake (0 means forever)

Statements = Union[str, Sequence[str]]
Models = Union[None, str, Sequence[str]]
Lifespan = Union[int, float, str]
Bindings = list  # list[dict[str, Any]]


class KbError(Exception):
    """Any error reported by a knowledge base (bad input, unknown model, I/O, remote failure)."""


def lifespan_seconds(lifespan: Lifespan) -> float:
    """Turn a lifespan (seconds or a memory-profile name) into seconds; 0 = forever."""
    if isinstance(lifespan, str):
        key = lifespan.strip().lower().replace("-", "_").replace(" ", "_")
        key = {"shortterm": "short_term", "longterm": "long_term"}.get(key, key)
        if key in MEMORY_PROFILES:
            return MEMORY_PROFILES[key]
        try:
            lifespan = float(key[:64])
        except ValueError:
            raise KbError(f"unknown lifespan {lifespan!r}: give seconds or one of "
                          f"{', '.join(MEMORY_PROFILES)}") from None
    if isinstance(lifespan, bool) or not isinstance(lifespan, (int, float)) or not lifespan >= 0:
        raise KbError(f"invalid lifespan {str(lifespan)[:40]!r}: expected seconds >= 0 or a profile name")
    if lifespan > MAX_LIFESPAN:
        raise KbError(f"invalid lifespan {str(lifespan)[:40]!r}: at most {MAX_LIFESPAN:.0f} s (0 means forever)")
    return float(lifespan)


def as_list(stmts: Statements, what: str = "statements") -> list:
    """Accept one string or a sequence of strings; reject anything else with KbError."""
    if isinstance(stmts, str):
        return [stmts]
    if isinstance(stmts, (list, tuple, set, frozenset)):
        out = list(stmts)
        for s in out:
            if not isinstance(s, str):
                raise KbError(f"invalid {what}: expected strings, got {s!r}")
        return out
    raise KbError(f"invalid {what}: expected a string or a list of strings, got {stmts!r}")


class KB(abc.ABC):
    """Abstract knowledge base: one robot model plus one model per known agent.

    Subclasses implement the abstract methods; the pykb sugar (``+=``, ``-=``,
    ``in``, ``[]``) and ``safe_add`` are implemented here once, on top of them.
    """

    # ------------------------------------------------------------------ service
    @abc.abstractmethod
    def hello(self) -> str:
        """Return the implementation name and version, e.g. ``"kb_client 0.1.0 (embedded)"``."""

    @abc.abstractmethod
    def methods(self) -> list:
        """Return the available methods as ``"name(arg, ...)"`` strings, sorted."""

    @abc.abstractmethod
    def close(self) -> None:
        """Stop background threads (expiry, events) and release resources; idempotent."""

    # ------------------------------------------------------ changing knowledge
    @abc.abstractmethod
    def add(self, stmts: Statements, models: Models = None, lifespan: Lifespan = 0) -> bool:
        """Assert statements (no consistency check). Returns True.

        When it returns, queries see the statements and all their consequences
        (read-your-writes); statements with a lifespan (and what was inferred
        only from them) disappear within 1 s after they expire. Re-adding an
        existing statement refreshes its lifespan (the longest one wins; 0 wins).
        """

    @abc.abstractmethod
    def remove(self, stmts: Statements, models: Models = None) -> bool:
        """Retract asserted statements; patterns (with ``?x``/``*``) retract every
        asserted statement they match. Consequences inferred only from them go
        too. Statements that are only inferred cannot be removed (silently
        skipped, as are absent ones). Returns True."""

    @abc.abstractmethod
    def update(self, stmts: Statements, models: Models = None, lifespan: Lifespan = 0) -> bool:
        """Like ``add``, but for a functional predicate (asserted or inferred
        ``owl:FunctionalProperty``) the subject's previous asserted values are
        retracted first. Returns True."""

    @abc.abstractmethod
    def revise(self, stmts: Statements, policy: dict) -> dict:
        """Alter knowledge following a policy (thesis table C.1).

        ``policy = {"method": "add"|"safe_add"|"retract"|"update"|"safe_update"|
        "revision", "models": [...] (default: robot model), "lifespan": seconds or
        profile}``. ``safe_*`` and ``revision`` add, one statement at a time,
        only those that keep each model consistent.

        Returns ``{"added": [stmt, ...], "removed": [stmt, ...],
        "rejected": [[stmt, reason], ...]}`` where statements are in input
        syntax (normalised) and ``reason`` is a sentence naming the clash.
        """

    def safe_add(self, stmts: Statements, models: Models = None, lifespan: Lifespan = 0) -> list:
        """Add only the statements that keep the model(s) consistent; return the
        rejected ones as ``[[stmt, reason], ...]`` (empty list: all added)."""
        policy = {"method": "safe_add", "models": models, "lifespan": lifespan}
        return self.revise(stmts, policy)["rejected"]

    @abc.abstractmethod
    def addrules(self, rules: Statements, models: Models = None) -> bool:
        """Add Horn rules in the SWRL-like syntax of appendix C.2.3, e.g.
        ``"looksAt(?a, ?o), pointsAt(?a, ?o) -> focusesOn(?a, ?o)"`` or
        ``"Human(?x) -> Agent(?x)"`` (atoms separated by ``,`` ``^`` or ``∧``;
        head after ``->`` or ``→``). Rules apply at once and to later facts;
        ``reset`` drops them. Returns True."""

    # ---------------------------------------------------------------- queries
    @abc.abstractmethod
    def find(self, patterns: Statements, vars: Optional[Sequence[str]] = None,
             models: Models = None, constraints: Optional[Statements] = None) -> list:
        """Solve a conjunction of patterns over asserted and inferred knowledge.

        Returns a list of ``{variable_name_without_?: value}`` dicts, duplicates
        removed, sorted by values. ``vars`` (``["?x", ...]`` or ``["x", ...]``)
        selects the variables; ``None`` means every named variable (anonymous
        ``*`` ones only when there is no named variable; they are then called
        ``var1``, ``var2``...). Patterns without any variable give ``[{}]`` if
        they all hold, else ``[]``. ``constraints`` are SPARQL FILTER
        expressions (``"?x != :banana"``, ``"?n > 3"``, ``"regex(str(?l), 'ba')"``),
        all of which must hold; default-namespace names are written ``:name``.
        """

    @abc.abstractmethod
    def exist(self, stmts: Statements, models: Models = None) -> bool:
        """True if every statement holds (asserted or inferred); with variables,
        true if the conjunction of patterns has at least one solution."""

    @abc.abstractmethod
    def check(self, stmts: Statements, models: Models = None) -> bool:
        """True if adding the statements would keep every listed model consistent
        (nothing is added)."""

    @abc.abstractmethod
    def check_consistency(self, models: Models = None) -> dict:
        """Return ``{"consistent": bool, "explanation": str}``; the explanation
        names the clashing statements in words ("" when consistent)."""

    @abc.abstractmethod
    def lookup(self, text: str, models: Models = None) -> list:
        """Find concepts whose id or ``rdfs:label`` (any language tag) equals
        ``text`` case-insensitively. Returns ``[[id, kind], ...]`` sorted by id,
        kind in ``instance|class|object_property|datatype_property``."""

    @abc.abstractmethod
    def about(self, term: str, models: Models = None) -> list:
        """Every statement (asserted and inferred) in which ``term`` is the
        subject, predicate or object, as sorted infix strings."""

    @abc.abstractmethod
    def label(self, term: str, models: Models = None) -> dict:
        """Labels of a term: ``{"default": str, "<lang>": str, ...}``; default is
        the untagged label, else the English one, else the id itself."""

    @abc.abstractmethod
    def details(self, term: str, models: Models = None) -> dict:
        """knowledge_core-style description: ``{"id", "label" (label dict),
        "type" (kind or "undecided"), "attributes": [{"name", "id", "values":
        [{"id", "label"}]}]}`` with direct super/sub-classes and instances for
        a class, direct classes for an instance."""

    # --------------------------------------------------------------- taxonomy
    @abc.abstractmethod
    def classesof(self, term: str, direct: bool = False, models: Models = None) -> list:
        """Classes of an instance (asserted and inferred); ``direct``: only the
        most specific ones. Sorted list of ids."""

    @abc.abstractmethod
    def instancesof(self, cls: str, direct: bool = False, models: Models = None) -> list:
        """Instances of a class; ``direct``: those for which it is a most specific class."""

    @abc.abstractmethod
    def subclassesof(self, cls: str, direct: bool = False, models: Models = None) -> list:
        """Strict subclasses of a class (equivalent classes excluded); ``direct``: the immediate ones."""

    @abc.abstractmethod
    def superclassesof(self, cls: str, direct: bool = False, models: Models = None) -> list:
        """Strict superclasses of a class; ``direct``: the immediate ones."""

    # --------------------------------------------------------- categorisation
    @abc.abstractmethod
    def common_ancestors(self, a: str, b: str, models: Models = None) -> list:
        """Algorithm 3.2.1: the most specific classes shared by two concepts
        (instances or classes; a class counts as its own ancestor). Sorted ids."""

    @abc.abstractmethod
    def first_different_ancestors(self, a: str, b: str, models: Models = None) -> list:
        """Algorithm 3.2.2: for each common ancestor, its direct subclasses that
        lead to ``a`` and to ``b``, as sorted ``[[class_of_a, class_of_b], ...]``
        pairs (e.g. white whale vs moon: ``[["Animal", "Satellite"],
        ["WhiteWhale", "Moon"]]``)."""

    @abc.abstractmethod
    def discriminate(self, individuals: Sequence[str], models: Models = None,
                     exclude: Sequence[str] = ()) -> list:
        """Algorithm 3.2.4: ranked discriminant properties, best first.

        Considers rdf:type (most specific classes only) and the individuals'
        direct properties (not their super-properties), skipping ``exclude``.
        Each entry: ``{"property": id, "complete": bool (values identify every
        individual), "n_individuals": int (how many have it), "n_values": int
        (distinct values, > 1), "values": {individual: [values]}}``. Ranked by
        complete first, then n_individuals, then n_values (all descending),
        then property id: deterministic, never random.
        """

    @abc.abstractmethod
    def differences(self, a: str, b: str, models: Models = None) -> list:
        """What tells two concepts apart: ``[{"property", "a": [values],
        "b": [values]}, ...]``; rdf:type entries come from the first different
        ancestors, other properties are those both have with different values."""

    @abc.abstractmethod
    def similarities(self, a: str, b: str, models: Models = None) -> list:
        """What two concepts share: ``[{"property", "values": [values]}, ...]``;
        rdf:type values are the common ancestors."""

    # ----------------------------------------------------------------- models
    @abc.abstractmethod
    def models(self) -> list:
        """Ids of the existing models, sorted, the robot's model ``myself`` first."""

    @abc.abstractmethod
    def create_model(self, model_id: str) -> bool:
        """Create a model holding the initial ontologies (no-op if it exists), e.g. for the speaker of
        a new dialogue. Returns True."""

    @abc.abstractmethod
    def remove_model(self, model_id: str) -> bool:
        """Delete a model (not the robot's); its subscriptions end. Returns True."""

    @abc.abstractmethod
    def release_model(self, model_id: str) -> bool:
        """Say the dialogue with an agent ended: its model is dropped once unused for the KB's idle
        time (60 s by default), unless the agent is in the scene (``rdf:type Agent`` in the robot's
        model) or a write or ``create_model`` names it again first. Returns True."""

    @abc.abstractmethod
    def reset(self, models: Models = None) -> bool:
        """Put models back to the initial ontologies (rules added with
        ``addrules`` are dropped). ``None``: the whole KB (every model;
        models created since start are removed). Returns True."""

    @abc.abstractmethod
    def clear(self) -> bool:
        """Empty the KB entirely, ontologies included: only an empty ``myself``
        model remains, models created later start empty, subscriptions are
        cancelled; ``reset()`` brings the initial ontologies back. Returns True."""

    # ----------------------------------------------------------------- events
    @abc.abstractmethod
    def subscribe(self, patterns: Statements, callback: Optional[Callable[[list], Any]] = None,
                  one_shot: bool = False, models: Models = None) -> str:
        """Watch a conjunction of patterns; return an event id.

        Whenever an update (add, inferred consequence, rule, load...) creates
        bindings of the pattern variables that did not hold before, ``callback(
        bindings)`` is called on the KB's event thread with the list of those new
        binding dicts (same shape as ``find``), within 50 ms. Each binding is
        delivered once; if it stops holding and holds again, it is delivered
        again. Matches existing at subscription time are not delivered.
        ``one_shot``: the first delivery ends the subscription. Without a
        callback, ``(event_id, bindings)`` tuples go to the ``events`` queue
        attribute (a ``queue.Queue``). ``models=None`` is the robot's model;
        ``["all"]`` means the models that exist when subscribing.
        """

    @abc.abstractmethod
    def unsubscribe(self, event_id: str) -> bool:
        """Cancel a subscription; True if it existed."""

    # -------------------------------------------------------------------- I/O
    @abc.abstractmethod
    def load(self, path: str, models: Models = None) -> bool:
        """Add the content of an RDF file (Turtle, RDF/XML, N-Triples, N3; by
        extension or content) as asserted statements, including SWRL rules in
        their RDF encoding. Returns True."""

    @abc.abstractmethod
    def save(self, path: str, model: Optional[str] = None) -> bool:
        """Write a model's asserted statements to a file (format by extension:
        .ttl, .owl/.rdf/.xml, .nt, .n3; Turtle otherwise). Returns True."""

    @abc.abstractmethod
    def sparql(self, query: str, model: Optional[str] = None) -> Any:
        """Run a SPARQL query over a model's asserted and inferred statements
        (prefixes rdf, rdfs, owl, xsd, oro and ``:`` predeclared). SELECT ->
        list of binding dicts (like ``find``); ASK -> bool; CONSTRUCT/DESCRIBE
        -> sorted list of statements."""

    # ------------------------------------------------------- pykb-style sugar
    def __iadd__(self, stmts: Statements) -> "KB":
        """``kb += "s p o"`` / ``kb += [...]``: ``update`` on the robot's model (as pykb)."""
        self.update(stmts)
        return self

    def __isub__(self, stmts: Statements) -> "KB":
        """``kb -= "s p o"`` / ``kb -= [...]``: ``remove`` from the robot's model."""
        self.remove(stmts)
        return self

    def __contains__(self, item: str) -> bool:
        """``"s p o" in kb`` -> ``exist``; ``"banana" in kb`` -> ``lookup`` finds it."""
        if _looks_like_statement(item):
            return self.exist([item])
        return bool(self.lookup(item))

    def __getitem__(self, query: Union[str, Sequence]) -> list:
        """``kb["* rdf:type Agent"]`` -> list of values (single pattern, one
        variable); ``kb[["?a desires ?s", "?s rdf:type Give"]]`` -> list of
        binding dicts; ``kb["banana"]`` (not a statement) -> ids from ``lookup``.
        A trailing list in a tuple selects models: ``kb["?x p o", ["human1"]]``.
        """
        models = None
        if isinstance(query, tuple):
            if len(query) > 1 and isinstance(query[-1], list):
                models, query = query[-1], query[:-1]
            query = list(query) if len(query) != 1 else query[0]
        if isinstance(query, str):
            if not _looks_like_statement(query):
                return [cid for cid, _kind in self.lookup(query, models)]
            variables = [t for t in _tokens(query) if t.startswith("?") or t in ("*", "_")]
            if len(variables) == 1:
                rows = self.find([query], None, models)
                return [next(iter(r.values())) for r in rows if r]
            return self.find([query], None, models)
        return self.find(list(query), None, models)

    def __enter__(self) -> "KB":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def _tokens(text: str) -> list:
    """Split a statement roughly as pykb does (shell-like quoting); [] on bad quoting."""
    try:
        return shlex.split(text, posix=False)
    except ValueError:
        return []


def _looks_like_statement(text: str) -> bool:
    """pykb's rule: a string of exactly three tokens is a statement, otherwise a label."""
    return isinstance(text, str) and len(_tokens(text)) == 3
