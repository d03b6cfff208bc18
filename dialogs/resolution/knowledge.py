"""The pipeline's window on the knowledge base.

Queries go to the speaker's model (grounding is done from the speaker's
perspective, thesis 5.3); writes are recorded per model so that the session can
report what a turn added and removed. Small helpers (class lookup, labels,
disjointness) live here so the stages read like the thesis' algorithms.
"""

from __future__ import annotations

import logging
import re
import uuid
from typing import Any, Iterable, Optional, Sequence

from kb_client.api import KbError

log = logging.getLogger(__name__)

_CAMEL = re.compile(r"[^0-9A-Za-z]+")


def camel_case(words: str) -> str:
    """"video tape" → "VideoTape" (the usual spelling of a class id)."""
    return "".join(w[:1].upper() + w[1:] for w in _CAMEL.split(words) if w)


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


def is_safe_term(text: str) -> bool:
    """Can this word be used as a bare KB name (no spaces, quotes or braces)?"""
    return bool(re.fullmatch(r"[A-Za-z_][A-Za-z0-9_\-]*", text or ""))


class Knowledge:
    """KB access for one dialogue: the speaker's and the robot's models, with a log of writes."""

    def __init__(self, kb: Any, speaker: str, robot: str = "myself"):
        self.kb = kb
        self.speaker = speaker
        self.robot = robot
        self.added: dict[str, list[str]] = {}
        self.removed: dict[str, list[str]] = {}
        self._class_cache: dict[str, Optional[str]] = {}

    # ------------------------------------------------------------ models
    @property
    def speaker_model(self) -> list[str]:
        """The speaker's model, as a models list."""
        return [self.speaker]

    def model_key(self, models: Optional[Sequence[str]]) -> list[str]:
        """Names under which writes to ``models`` are reported (the robot's model under the robot id)."""
        return [self.robot] if not models else list(models)

    def kb_models(self, models: Optional[Sequence[str]]) -> Optional[list[str]]:
        """Translate reported model names into KB model ids (the robot's own model is the KB default)."""
        if not models:
            return None
        out = [m for m in models if m != self.robot]
        if len(out) != len(models):
            out.append("myself")
        return out

    # ------------------------------------------------------------ queries
    def find(self, patterns: Sequence[str], var: str, models: Optional[Sequence[str]] = None,
             constraints: Optional[Sequence[str]] = None) -> list[Any]:
        """Values of one variable solving the patterns, in the speaker's model by default."""
        models = self.speaker_model if models is None else models
        rows = self.kb.find(list(patterns), vars=[var], models=self.kb_models(models),
                            constraints=list(constraints) if constraints else None)
        name = var.lstrip("?")
        seen, out = set(), []
        for r in rows:
            v = r.get(name)
            if v is not None and v not in seen:
                seen.add(v)
                out.append(v)
        return out

    def exist(self, stmts: Sequence[str], models: Optional[Sequence[str]] = None) -> bool:
        """Do the statements hold (speaker's model by default)?"""
        models = self.speaker_model if models is None else models
        return bool(self.kb.exist(list(stmts), models=self.kb_models(models)))

    def check(self, stmts: Sequence[str], models: Optional[Sequence[str]] = None) -> bool:
        """Would these statements keep the model consistent?"""
        models = self.speaker_model if models is None else models
        try:
            return bool(self.kb.check(list(stmts), models=self.kb_models(models)))
        except KbError:  # a statement the KB cannot check: assume consistent (open world)
            log.debug("check failed", exc_info=True)
            return True

    def lookup(self, text: str, models: Optional[Sequence[str]] = None) -> list[tuple[str, str]]:
        """Ids and kinds whose id or label is ``text``."""
        models = self.speaker_model if models is None else models
        try:
            return [(i, k) for i, k in self.kb.lookup(text, models=self.kb_models(models))]
        except KbError:
            log.debug("lookup failed for %r", text, exc_info=True)
            return []

    def lookup_any(self, text: str) -> list[tuple[str, str]]:
        """Lookup in the speaker's model, then in the robot's."""
        return self.lookup(text) or self.lookup(text, models=[self.robot])

    def find_class(self, noun: str) -> Optional[str]:
        """The KB class named by a noun (id or label, singular or plural, compound nouns camel-cased)."""
        key = noun.lower().strip()
        if key in self._class_cache:
            return self._class_cache[key]
        found = None
        for form in singulars(key):
            for text in dict.fromkeys([form, camel_case(form), form.replace(" ", "_"), form.replace(" ", "")]):
                classes = [i for i, kind in self.lookup_any(text) if kind == "class"]
                if classes:
                    found = classes[0]
                    break
            if found:
                break
        if not found:
            found = self._class_by_id(key)
        if found:
            self._class_cache[key] = found      # only hits: a class may be learnt later in the dialogue
        return found

    def _class_by_id(self, noun: str) -> Optional[str]:
        """A class only used in axioms or typing ("Teacup rdfs:subClassOf Tableware"), found by its id."""
        for form in singulars(noun):
            cls = camel_case(form)
            if not is_safe_term(cls):
                continue
            for models in (self.speaker_model, [self.robot]):
                if self.exist([f"{cls} rdfs:subClassOf ?super"], models) or self.exist([f"?x rdf:type {cls}"], models):
                    return cls
        return None

    def singular(self, noun: str) -> str:
        """The singular of a noun for a new class name ("teacups" → "teacup"); parser lemmas are singular."""
        forms = singulars(noun)
        return forms[-1] if len(forms) > 1 and noun.lower().endswith("s") and not noun.lower().endswith("ss") \
            else noun

    def find_instances_named(self, name: str) -> list[str]:
        """Individuals whose id or label is ``name``."""
        # prefixed ids (cyc:Beer...) are alignment vocabulary, not things one can talk about
        return [i for i, kind in self.lookup_any(name) if kind == "instance" and ":" not in i]

    def classes_of(self, term: str, direct: bool = False, models: Optional[Sequence[str]] = None) -> list[str]:
        """Classes of an individual in a model (speaker's by default)."""
        models = self.speaker_model if models is None else models
        try:
            return list(self.kb.classesof(term, direct=direct, models=self.kb_models(models)))
        except KbError:
            return []

    def superclasses(self, cls: str) -> list[str]:
        """Super-classes of a class."""
        try:
            return list(self.kb.superclassesof(cls, models=self.kb_models(self.speaker_model)))
        except KbError:
            return []

    def is_instance_of(self, term: str, cls: str, models: Optional[Sequence[str]] = None) -> bool:
        """Is ``term`` known to belong to ``cls``?"""
        return self.exist([f"{term} rdf:type {cls}"], models)

    def label(self, term: str) -> Optional[str]:
        """The explicit label of a term (speaker's model, then robot's), or None when it has none."""
        for models in (self.speaker_model, None):
            try:
                lab = self.kb.label(term, models=self.kb_models(models) if models else None)
            except KbError:
                continue
            text = (lab or {}).get("default") or (lab or {}).get("en")
            if text and text != term:
                return str(text)
        return None

    def disjoint_classes(self, term: str, cls: str) -> list[str]:
        """Classes of ``term`` known to be disjoint with ``cls`` (or one of its super-classes)."""
        targets = [cls] + self.superclasses(cls)
        mine = set(self.classes_of(term)) | set(self.classes_of(term, models=[self.robot]))
        clash = []
        for c in sorted(mine):
            for t in targets:
                if self._exist_any([f"{c} owl:disjointWith {t}", f"{t} owl:disjointWith {c}"]):
                    clash.append(c)
                    break
        return clash

    def classes_disjoint(self, a: str, b: str) -> bool:
        """Can nothing be both an ``a`` and a ``b`` (a disjointness axiom between their super-classes)?"""
        uppers_a, uppers_b = [a] + self.superclasses(a), [b] + self.superclasses(b)
        return any(self._exist_any([f"{x} owl:disjointWith {y}", f"{y} owl:disjointWith {x}"])
                   for x in uppers_a for y in uppers_b)

    def _exist_any(self, stmts: Iterable[str]) -> bool:
        """Does any of the statements hold in the speaker's model?"""
        for s in stmts:
            try:
                if self.kb.exist([s], models=self.kb_models(self.speaker_model)):
                    return True
            except KbError:
                continue
        return False

    def discriminate(self, individuals: Sequence[str], exclude: Sequence[str] = ()) -> list[dict]:
        """Ranked discriminants of the candidates in the speaker's model (algorithm 3.2.4)."""
        try:
            return list(self.kb.discriminate(list(individuals), models=self.kb_models(self.speaker_model),
                                             exclude=list(exclude)))
        except KbError:
            log.debug("discriminate failed", exc_info=True)
            return []

    def new_id(self, prefix: str) -> str:
        """A fresh individual id ("banana_3f2a1c")."""
        base = re.sub(r"[^0-9a-z_]", "", prefix.lower()) or "thing"
        return f"{base}_{uuid.uuid4().hex[:6]}"

    # ------------------------------------------------------------ writes
    def _record(self, log_: dict, models: Optional[Sequence[str]], stmts: Iterable[str]) -> None:
        """Remember what was written, per model, for the reply."""
        for m in self.model_key(models):
            bucket = log_.setdefault(m, [])
            for s in stmts:
                if s not in bucket:
                    bucket.append(s)

    def add(self, stmts: Sequence[str], models: Optional[Sequence[str]] = None, lifespan: Any = 0) -> None:
        """Assert statements without consistency check (desires, active concepts)."""
        if not stmts:
            return
        self.kb.add(list(stmts), models=self.kb_models(models), lifespan=lifespan)
        self._record(self.added, models, stmts)

    def safe_add(self, stmts: Sequence[str], models: Optional[Sequence[str]] = None) -> list[tuple[str, str]]:
        """Add what keeps the model consistent; return the rejected ``(statement, reason)`` pairs."""
        if not stmts:
            return []
        result = self.kb.revise(list(stmts), {"method": "safe_add", "models": self.kb_models(models)})
        rejected = [(s, r) for s, r in result.get("rejected", [])]
        refused = {s for s, _ in rejected}
        self._record(self.added, models, [s for s in stmts if s not in refused and _norm(s) not in refused])
        return rejected

    def remove(self, stmts: Sequence[str], models: Optional[Sequence[str]] = None) -> list[str]:
        """Retract asserted statements that hold; return those that were asserted."""
        before = [s for s in stmts if self._asserted(s, models)]
        if before:
            self.kb.remove(before, models=self.kb_models(models))
        gone = [s for s in before if not self._asserted(s, models)]
        self._record(self.removed, models, gone)
        return gone

    def _asserted(self, stmt: str, models: Optional[Sequence[str]]) -> bool:
        """Does the statement hold in these models?"""
        try:
            return bool(self.kb.exist([stmt], models=self.kb_models(models)))
        except KbError:
            return False

    def drain(self) -> tuple[dict, dict]:
        """What was added and removed since the last drain."""
        added, removed = self.added, self.removed
        self.added, self.removed = {}, {}
        return added, removed


def _norm(stmt: str) -> str:
    """A statement with single spaces."""
    return " ".join(stmt.split())
