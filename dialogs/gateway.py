"""The pipeline's one door to the knowledge base.

Every KB request of a dialogue goes through ``Gateway``: it knows the models
(grounding is done in the speaker's model, thesis 5.3; the robot's model is the
KB default), counts the requests (``calls``, reported per turn by the
evaluation harness), and remembers within a turn what it already asked (class
lookups, labels, classes, the disjointness axioms), so a turn costs a handful
of requests even over a socket. Any write clears that memory. Only the commit
stage writes.
"""

from __future__ import annotations

import logging
from typing import Any, Iterable, Optional, Sequence

from dialogs.statements import Statement, camel_case, is_generated, is_name, is_negation_class, strings
from kb_client.api import KbError

log = logging.getLogger(__name__)

Models = Optional[Sequence[str]]


def _plain(literal: str) -> str:
    """The text of a literal term ("\"Jido-E\"@en" → Jido-E)."""
    from kb_client import terms
    value = terms.literal_value(literal)
    return value if isinstance(value, str) else str(value)


class KbUnavailable(RuntimeError):
    """The KB could not answer a request the turn depends on (never read as "consistent" or "nothing")."""


def singulars(noun: str) -> list[str]:
    """Plausible singular forms of a noun, most likely first ("boxes" → box, boxe)."""
    n = noun.lower()
    out = [n]
    if n.endswith("ies") and len(n) > 4:
        out.append(n[:-3] + "y")
    if n.endswith("es") and len(n) > 3:
        out.append(n[:-2])
    if n.endswith("s") and not n.endswith("ss") and len(n) > 2:
        out.append(n[:-1])
    return out


def singular(noun: str) -> str:
    """The singular of a noun for a new class name ("teacups" → "teacup"); parser lemmas are singular."""
    forms = singulars(noun)
    low = noun.lower()
    return forms[-1] if len(forms) > 1 and low.endswith("s") and not low.endswith("ss") else noun


#: single super-class requests in a turn after which the whole taxonomy is read in one
TAXONOMY_AFTER = 4


class Gateway:
    """KB access for one dialogue: the speaker's and the robot's models, counted and cached per turn."""

    def __init__(self, kb: Any, speaker: str, robot: str = "myself"):
        self.kb = kb
        self.speaker = speaker
        self.robot = robot
        self.calls = 0
        self._memo: dict[tuple, Any] = {}

    # ------------------------------------------------------------ plumbing
    def new_turn(self) -> None:
        """Forget what was read: perception may have changed the KB since the last turn."""
        self._memo.clear()

    def _call(self, method: str, *args: Any, **kwargs: Any) -> Any:
        """One KB request, counted."""
        self.calls += 1
        return getattr(self.kb, method)(*args, **kwargs)

    def _cached(self, key: tuple, compute) -> Any:
        if key not in self._memo:
            self._memo[key] = compute()
        return self._memo[key]

    @property
    def speaker_model(self) -> list[str]:
        return [self.speaker]

    def kb_models(self, models: Models) -> Optional[list[str]]:
        """Model names as the KB takes them (the robot's own model is the KB default)."""
        if not models:
            return None
        out = [m for m in models if m != self.robot]
        if len(out) != len(models):
            out.append("myself")
        return out

    def _models(self, models: Models) -> list[str]:
        return self.speaker_model if models is None else list(models)

    # ------------------------------------------------------------ queries
    def find(self, patterns: Sequence[Statement], var: str, models: Models = None,
             constraints: Optional[Sequence[str]] = None) -> list[Any]:
        """Values of one variable solving the patterns (speaker's model by default), in KB order."""
        if not patterns:
            return []
        key = ("find", tuple(patterns), var, tuple(self._models(models)), tuple(constraints or ()))
        return list(self._cached(key, lambda: self._find(patterns, var, models, constraints)))

    def _find(self, patterns, var, models, constraints) -> tuple:
        rows = self._call("find", strings(patterns), vars=[var], models=self.kb_models(self._models(models)),
                          constraints=list(constraints) if constraints else None)
        name = var.lstrip("?")
        return tuple(dict.fromkeys(r[name] for r in rows if r.get(name) is not None))

    def rows(self, patterns: Sequence[Statement], variables: Sequence[str], models: Models = None) -> list[dict]:
        """Solutions of the patterns for several variables (``["?act", "?x"]``), as dicts without the "?"."""
        if not patterns:
            return []
        key = ("rows", tuple(patterns), tuple(variables), tuple(self._models(models)))
        return list(self._cached(key, lambda: tuple(self._call(
            "find", strings(patterns), vars=list(variables), models=self.kb_models(self._models(models))))))

    def situations(self, ids: Iterable[Any], cls: str) -> set:
        """Which of these ids are situations the dialogue made (generated ids of class ``cls``, in the speaker's
        or the robot's model): asked only when one of them is a generated id."""
        generated = {i for i in ids if isinstance(i, str) and is_generated(i)}
        if not generated:
            return set()
        known = set(self.find([Statement("?s", "rdf:type", cls)], "?s")) | \
            set(self.find([Statement("?s", "rdf:type", cls)], "?s", models=[self.robot]))
        return generated & known

    def exist(self, stmts: Sequence[Statement], models: Models = None) -> bool:
        """Do the statements hold (speaker's model by default)?"""
        if not stmts:
            return True
        key = ("exist", tuple(stmts), tuple(self._models(models)))
        return self._cached(key, lambda: bool(self._call("exist", strings(stmts),
                                                          models=self.kb_models(self._models(models)))))

    def check(self, stmts: Sequence[Statement], models: Models = None) -> bool:
        """Would these statements keep the model consistent? A KB failure is never "yes"."""
        try:
            return bool(self._call("check", strings(stmts), models=self.kb_models(self._models(models))))
        except KbError as exc:
            raise KbUnavailable(f"the KB could not check {strings(stmts)[:3]}: {exc}") from exc

    def lookup(self, text: str, models: Models = None) -> list[tuple[str, str]]:
        """Ids and kinds whose id or label is ``text``; text the KB cannot look up finds nothing."""
        key = ("lookup", text, tuple(self._models(models)))

        def ask() -> list:
            try:
                return [(i, k) for i, k in self._call("lookup", text, models=self.kb_models(self._models(models)))]
            except KbError:
                log.debug("lookup refused %r", text, exc_info=True)
                return []
        return self._cached(key, ask)

    def lookup_any(self, text: str) -> list[tuple[str, str]]:
        """Lookup in the speaker's model, then in the robot's."""
        return self.lookup(text) or self.lookup(text, models=[self.robot])

    def find_class(self, noun: str) -> Optional[str]:
        """The KB class named by a noun (id or label, singular or plural, compound nouns camel-cased)."""
        key = noun.lower().strip()
        return self._cached(("class", key), lambda: self._find_class(key))

    def _find_class(self, key: str) -> Optional[str]:
        for form in singulars(key):
            # a class is found by its label ("video tape") or its id ("VideoTape")
            for text in dict.fromkeys([form, camel_case(form)]):
                if not text:
                    continue
                classes = [i for i, kind in self.lookup_any(text) if kind == "class"]
                if classes:
                    # a class of that very id before one that has it as a label: a scene's own Pillow
                    # before the ontology's Cushion labelled "pillow"
                    return min(classes, key=lambda c: c.lower() != text.lower())
        return self._class_by_id(key)

    def _class_by_id(self, noun: str) -> Optional[str]:
        """A class only used in axioms or typing ("Teacup rdfs:subClassOf Tableware"), found by its id."""
        cls = camel_case(singular(noun))
        if not is_name(cls):
            return None
        for models in (self.speaker_model, [self.robot]):
            if any((x.s == cls and x.p == "rdfs:subClassOf") or (x.o == cls and x.p == "rdf:type")
                   for x in self.about(cls, models)):
                return cls
        return None

    def find_instances_named(self, name: str) -> list[str]:
        """Individuals whose id or label is ``name`` (prefixed alignment ids such as ``cyc:Beer`` excluded)."""
        return [i for i, kind in self.lookup_any(name) if kind == "instance" and ":" not in i]

    def classes_of(self, term: str, direct: bool = False, models: Models = None) -> list[str]:
        """Classes of an individual in a model (speaker's by default); none for a term the KB refuses.

        The most specific ones (``direct``) name a thing: the classes of negative knowledge ("ComplementOfVase",
        written for "it is not a vase") are left out."""
        def ask() -> list:
            try:
                found = list(self._call("classesof", term, direct=direct, models=self.kb_models(self._models(models))))
            except KbError:
                return []
            return [c for c in found if not is_negation_class(c)] if direct else found
        return self._cached(("classes", term, direct, tuple(self._models(models))), ask)

    def superclasses(self, cls: str, direct: bool = False) -> list[str]:
        """Super-classes of a class (speaker's model). A turn that asks about many classes (the Odd One Out
        walk down the taxonomy) reads the whole taxonomy in one request after the first few."""
        def ask() -> list:
            taxonomy = self._taxonomy() if not direct else None
            if taxonomy is not None:
                return sorted(taxonomy.get(cls, ()))
            try:
                return list(self._call("superclassesof", cls, direct=direct,
                                       models=self.kb_models(self.speaker_model)))
            except KbError:
                return []
        return self._cached(("supers", cls, direct), ask)

    def _taxonomy(self) -> Optional[dict[str, set]]:
        """class -> its named super-classes, read in one request once the turn has asked about
        ``TAXONOMY_AFTER`` classes one by one; None before, and when the KB refuses the read (a result cap
        of a server): single requests then go on."""
        asked = self._memo.get(("supers asked",), 0)
        if asked < TAXONOMY_AFTER:
            self._memo[("supers asked",)] = asked + 1
            return None

        def ask() -> Optional[dict]:
            try:
                rows = self._call("find", ["?c rdfs:subClassOf ?s"], vars=["?c", "?s"],
                                  models=self.kb_models(self.speaker_model))
            except KbError:
                return None
            out: dict[str, set] = {}
            for r in rows:
                c, sup = r.get("c"), r.get("s")
                if c and sup and c != sup and not sup.startswith("_:"):    # restrictions are no named class
                    out.setdefault(c, set()).add(sup)
            return out
        return self._cached(("taxonomy",), ask)

    def direct_classes(self, term: str) -> list[str]:
        """The most specific classes of an individual (speaker's model, else the robot's)."""
        return self.classes_of(term, direct=True) or self.classes_of(term, direct=True, models=[self.robot])

    def values(self, term: str, predicate: str) -> list:
        """The values of ``term predicate ?v`` in the speaker's model (from one ``about`` request per term)."""
        if not is_name(term):
            return []
        return [x.o for x in self.about(term) if x.s == term and x.p == predicate]

    def instances(self, cls: str) -> list[str]:
        """The individuals of a class in the speaker's model (to tell namesakes apart)."""
        return self.find([Statement("?x", "rdf:type", cls)], "?x") if is_name(cls) else []

    def holds(self, stmt: Statement, about: str) -> bool:
        """Does a statement involving ``about`` hold in the speaker's model (answered from ``about``)?"""
        return stmt in self.about(about)

    def is_instance_of(self, term: str, cls: str, models: Models = None) -> bool:
        """Is ``term`` known to belong to ``cls``?"""
        return cls in self.classes_of(term, models=models)

    def label(self, term: str) -> Optional[str]:
        """The explicit label of a term (speaker's model, then robot's), or None when it has none."""
        return self._cached(("label", term), lambda: self._label(term))

    def _label(self, term: str) -> Optional[str]:
        if is_name(term):
            # the speaker's model first, from the statements already fetched about the term: an untagged
            # label, else an English one (the robot speaks English)
            labels = [x.o for x in self.about(term) if x.s == term and x.p == "rdfs:label" and x.o.startswith('"')]
            for wanted in ('"', '"@en'):
                found = next((lab for lab in labels if lab.endswith(wanted) and (wanted == '"@en' or lab[-1] == '"')),
                             None)
                if found:
                    return _plain(found)
        try:
            lab = self._call("label", term, models=None)
        except KbError:
            return None
        text = (lab or {}).get("default") or (lab or {}).get("en")
        return str(text) if text and text != term else None

    def _disjoint_pairs(self) -> frozenset:
        """Every ``owl:disjointWith`` pair of the speaker's and the robot's models, both ways (one query each)."""
        def ask() -> frozenset:
            pairs = set()
            for models in (self.speaker_model, [self.robot]):
                rows = self._call("find", ["?a owl:disjointWith ?b"], vars=["a", "b"],
                                  models=self.kb_models(models))
                for r in rows:
                    pairs.add((r["a"], r["b"]))
                    pairs.add((r["b"], r["a"]))
            return frozenset(pairs)
        return self._cached(("disjoint",), ask)

    def disjoint_classes(self, term: str, cls: str) -> list[str]:
        """Classes of ``term`` known to be disjoint with ``cls`` (or one of its super-classes)."""
        targets = set([cls] + self.superclasses(cls))
        pairs = self._disjoint_pairs()
        mine = set(self.classes_of(term)) | set(self.classes_of(term, models=[self.robot]))
        return sorted(c for c in mine if any((c, t) in pairs for t in targets))

    def classes_disjoint(self, a: str, b: str) -> bool:
        """Can nothing be both an ``a`` and a ``b`` (a disjointness axiom between their super-classes)?"""
        pairs = self._disjoint_pairs()
        uppers_a, uppers_b = [a] + self.superclasses(a), [b] + self.superclasses(b)
        return any((x, y) in pairs for x in uppers_a for y in uppers_b)

    def discriminate(self, individuals: Sequence[str], exclude: Sequence[str] = ()) -> list[dict]:
        """Ranked discriminants of the candidates in the speaker's model (algorithm 3.2.4)."""
        return list(self._call("discriminate", list(individuals), models=self.kb_models(self.speaker_model),
                               exclude=list(exclude)))

    def _listed(self, method: str, *args: Any, models: Models = None, **kwargs: Any) -> list:
        """A KB request answering a list, in a model (speaker's by default), cached; nothing for terms it refuses."""
        def ask() -> list:
            try:
                return list(self._call(method, *args, models=self.kb_models(self._models(models)), **kwargs))
            except KbError:
                return []
        return self._cached((method, args, tuple(sorted(kwargs.items())), tuple(self._models(models))), ask)

    def common_ancestors(self, a: str, b: str, models: Models = None) -> list[str]:
        """The most specific classes two concepts share (algorithm 3.2.1; speaker's model by default)."""
        return self._listed("common_ancestors", a, b, models=models)

    def about(self, term: str, models: Models = None) -> list[Statement]:
        """Every statement about a term (as subject or object) in a model, one request."""
        def ask() -> list:
            try:
                out = []
                for text in self._call("about", term, models=self.kb_models(self._models(models))):
                    try:
                        out.append(Statement.parse(text))
                    except KbError:
                        continue
                return out
            except KbError:
                return []
        return self._cached(("about", term, tuple(self._models(models))), ask)

    # ------------------------------------------------------------ writes (the commit stage only)
    def add(self, stmts: Sequence[Statement], models: Models = None, lifespan: Any = 0) -> None:
        """Assert statements as they are."""
        if stmts:
            self._memo.clear()
            self._call("add", strings(stmts), models=self.kb_models(self._models(models)), lifespan=lifespan)

    def safe_add(self, stmts: Sequence[Statement], models: Models = None) -> list[tuple[str, str]]:
        """Add what keeps the model consistent; return the rejected ``(statement, reason)`` pairs."""
        if not stmts:
            return []
        self._memo.clear()
        result = self._call("revise", strings(stmts),
                            {"method": "safe_add", "models": self.kb_models(self._models(models))})
        return [(s, r) for s, r in result.get("rejected", [])]

    def remove(self, stmts: Sequence[Statement], models: Models = None) -> list[Statement]:
        """Retract those of the statements that are asserted; return them."""
        held = [s for s in stmts if self.exist([s], models)]
        if held:
            self._memo.clear()
            self._call("remove", strings(held), models=self.kb_models(self._models(models)))
        return held

    def models(self) -> list[str]:
        """The models the KB holds."""
        return list(self._call("models"))

    def holds_any(self, stmts: Iterable[Statement], models: Models = None) -> bool:
        """Does one of the statements hold?"""
        return any(self.exist([s], models) for s in stmts)
