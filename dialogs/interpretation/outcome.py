"""What every interpretation step shares: the unit's groundings, the KB (reads only), the language.

``Reading`` is an interpretation's view of one sentence of the turn document
(with a key prefix for the subordinates of "learn that ..."); ``Interpreter``
bundles the gateway and the language data, and answers the few questions all
kinds of sentence ask: the statements a copula's complements make, and why a
statement would clash with a model (as data, for the verbaliser).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Optional, Sequence

from dialogs import forms
from dialogs.document import Clash, Grounding, NotAllowed, Unit, UnknownConcept
from dialogs.gateway import Gateway
from dialogs.language import Language
from dialogs.parser.model import Sentence, VerbalGroup
from dialogs.statements import Statement, complement_of, is_name, literal, value_class


@dataclass
class Reading:
    """One sentence of a unit and the prefix of its keys."""

    unit: Unit
    sentence: Sentence
    prefix: str = ""

    def g(self, key: str) -> Optional[Grounding]:
        """The grounding resolution kept for the group at ``prefix + key`` (None when it grounded none)."""
        return self.unit.groundings.get(self.prefix + key)

    def action(self, key: str):
        return self.unit.actions.get(self.prefix + key)

    def sub(self, prefix: str, sentence: Sentence) -> "Reading":
        return Reading(self.unit, sentence, self.prefix + prefix)

    @property
    def mentions(self) -> tuple[str, ...]:
        """Every id the unit's groundings denote, in reading order."""
        return tuple(dict.fromkeys(i for g in self.unit.groundings.values() for i in g.ids))


class Interpreter:
    """The KB (for reading) and the language, for interpreting one unit."""

    def __init__(self, k: Gateway, language: Language, trusted: bool = False):
        self.k = k
        self.language = language
        self.vocab = language.vocab
        self.trusted = trusted          # a speaker who may say who is who and what agents are (a scene option)

    # ------------------------------------------------------------ what a speaker may say
    def guard(self, stmts: Sequence[Statement]) -> Optional[NotAllowed]:
        """Statements that would rewrite who someone is: identity with or of an agent ("I am Tom", "Tom is
        Jerry"), or an agent typed by a class that is no kind of agent ("you are a table"). Refused unless the
        speaker is trusted."""
        if self.trusted:
            return None
        agent = self.vocab.agent_class
        for s in stmts:
            if s.p == "owl:sameAs" and (self._is_agent(s.s) or self._is_agent(s.o)):
                return NotAllowed(s, "identity")
            if s.p == "rdf:type" and self._is_agent(s.s) and s.o != agent \
                    and agent not in self.k.superclasses(s.o) and not self.k.is_instance_of(s.s, s.o):
                return NotAllowed(s, "type")
        return None

    def _is_agent(self, term: str) -> bool:
        return term in (self.k.speaker, self.k.robot) or self.k.is_instance_of(term, self.vocab.agent_class) \
            or self.k.is_instance_of(term, self.vocab.agent_class, models=[self.k.robot])

    # ------------------------------------------------------------ copula complements
    def attribute_facts(self, r: Reading, subject: str, vg: VerbalGroup, key: str, generic: bool = False,
                        telling: bool = False, objects=None, places: bool = True) -> list[Statement]:
        """What "X is ..." says about X: features, classes, owner, identity, location (thesis 5.3.1).

        ``telling``: the speaker states it (a relational place is then the scene's place individual there,
        "X isAt P", when it has one); else the facts are asked about or searched for. ``objects`` (indices)
        and ``places`` select the complements ("not red *but blue*")."""
        out: list[Statement] = []
        for i, obj in enumerate(vg.direct_objects):
            g = r.g(f"{key}.direct_objects.{i}")
            if g is None or (objects is not None and i not in objects):
                continue
            out += self.object_facts(subject, obj, g, generic)
        for _, pred, g in (self.places(r, vg, key, telling) if places else ()):
            if g.ok:
                out.extend(g.facts)
                out += [Statement(subject, pred, x) for x in g.ids]
        return out

    def places(self, r: Reading, vg: VerbalGroup, key: str, telling: bool = False):
        """(preposition, location predicate, grounding) of each group of the verb's place complements.

        A relational place ("on my left") yields its relation to its anchor (``isLeftOf`` the speaker: what is
        at a place there is there too, commonsense.ttl), or, when ``telling`` and the scene has one place
        individual there, ``isAt`` that place."""
        for j, ic in enumerate(vg.indirect):
            pred = self.vocab.place_predicate(ic.prep, ic.groups)
            if not pred:
                continue
            for n, _ in enumerate(ic.groups):
                g = r.g(f"{key}.indirect.{j}.groups.{n}")
                if g is None:
                    continue
                if g.place is None or not g.ok:
                    yield ic.prep, pred, g
                elif telling and len(g.place.ids) == 1:
                    yield ic.prep, self.vocab.location_root, replace(g, ids=g.place.ids)
                else:
                    yield ic.prep, g.place.predicate, replace(g, ids=(g.place.anchor,))

    def object_facts(self, subject: str, obj, g: Grounding, generic: bool) -> list[Statement]:
        """The statements one direct object of a copula makes about the subject."""
        if g.ids:
            return [Statement(subject, "owl:sameAs", g.id)] if g.id != subject else []
        if g.cls:
            typed = Statement(subject, "rdfs:subClassOf" if generic else "rdf:type", g.cls)
            return [typed] + ([] if generic else [Statement(subject, p, v) for p, v in g.features])
        if g.features:
            return [Statement(subject, p, v) for p, v in g.features]
        if obj.noun and g.cause is not None and not isinstance(g.cause, UnknownConcept):
            return [Statement(subject, "rdfs:label", literal(obj.noun))]    # "this is Toto": a name
        return []

    def created_classes(self, r: Reading) -> list[Statement]:
        """Classes this sentence teaches ("cats are animals"), declared before they are used."""
        return [Statement(g.cls, "rdf:type", "owl:Class") for g in r.unit.groundings.values()
                if g.by == "new class" and g.cls]

    # ------------------------------------------------------------ clashes
    def clash(self, stmt: Statement, models: Sequence[str]) -> Clash:
        """Why a statement cannot hold in a model: "the banana is already yellow", "a table can't be a fruit"."""
        s, p, o = stmt
        denied = complement_of(o) if p == "rdf:type" else complement_of(value_class(p, o)) if is_name(o) else None
        if denied and denied in self.k.classes_of(s, models=models):
            return Clash(stmt, "denied")        # "the cup is not mine", said before
        if p == "rdf:type":
            for c in self.k.classes_of(s, direct=True, models=models) or self.k.classes_of(s, models=models):
                if c != o and not self.k.check([Statement(s, "rdf:type", o)], models=models):
                    return Clash(stmt, "type", c)
            return Clash(stmt, "type")
        current = [v for v in self.k.find([Statement(s, p, "?v")], "?v", models=models) if v != o]
        if current:
            return Clash(stmt, "already", current[0])
        known = self.k.label(s) or self.k.classes_of(s, models=models)
        return Clash(stmt, "known" if known else "plain")

    def first_clash(self, stmts: Sequence[Statement], models: Sequence[str]) -> Optional[Clash]:
        """The clash of the first statement that cannot hold in the model, or None when all can together."""
        if self.k.check(list(stmts), models=models):
            return None
        bad = next((s for s in stmts if not self.k.check([s], models=models)), stmts[0])
        return self.clash(bad, models)


def copula_subjects(r: Reading, vocab) -> list[tuple[int, Grounding]]:
    """The grounded subjects of a sentence, with their position."""
    out = []
    for i, _ in enumerate(r.sentence.subject):
        g = r.g(f"subject.{i}")
        if g is not None:
            out.append((i, g))
    return out


def first_failure(r: Reading, keys: Sequence[str]):
    """The cause of the first of these groups that could not be grounded, or None."""
    for key in keys:
        g = r.g(key)
        if g is not None and g.cause is not None:
            return g.cause
    return None


def is_copula(vg: VerbalGroup) -> bool:
    return (vg.verb or "").lower() == forms.COPULA
