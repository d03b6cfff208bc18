"""What every interpretation step shares while processing one sentence.

A ``Turn`` bundles the KB view, the dialogue context, the describer, the
vocabulary and the action library, and offers the few operations every kind
of sentence needs: a resolver configured for this sentence, turning a copula's
complements into facts, and committing facts to the models (speaker first,
then the robot when consistent).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Optional, Sequence

from action_library import ActionLibrary
from dialogs.parser.model import IndirectComplement, NominalGroup, Sentence, VerbalGroup
from dialogs.resolution.context import DialogueContext
from dialogs.resolution.knowledge import Knowledge, is_safe_term
from dialogs.resolution.nominal import Referent, ResolutionError, Resolver, UnknownConcept
from dialogs.resolution.vocabulary import Vocabulary
from dialogs.verbalisation.phrases import Describer

@dataclass(frozen=True)
class Fact:
    """One statement built from a sentence, with the group it came from (for the reply)."""

    statement: str
    subject: str
    predicate: str
    value: str


@dataclass
class Turn:
    """Shared state and helpers for interpreting one sentence."""

    k: Knowledge
    context: DialogueContext
    describer: Describer
    vocab: Vocabulary
    library: ActionLibrary
    choices: dict = field(default_factory=dict)
    learn: bool = False
    mentions: list = field(default_factory=list)
    new_classes: list = field(default_factory=list)     # classes this sentence teaches ("cats are animals")

    def resolver(self, exclude: Sequence[str] = (), learn: Optional[bool] = None) -> Resolver:
        """A resolver for this sentence (shares its mentions and clarified choices)."""
        return Resolver(self.k, self.context, choices=self.choices, exclude=tuple(exclude),
                        learn=self.learn if learn is None else learn, vocab=self.vocab, current=self.mentions)

    def resolve(self, group: NominalGroup, exclude: Sequence[str] = (), learn: Optional[bool] = None) -> Referent:
        """Resolve a group; its ids join this sentence's mentions (for anaphora and the history)."""
        return self.resolver(exclude, learn).resolve(group)

    # ------------------------------------------------------------ copula complements
    def locations(self, vg: VerbalGroup) -> tuple[IndirectComplement, ...]:
        """The copula's location complements with their groups ("... next to the toolbox")."""
        return tuple(ic for ic in vg.indirect if ic.groups and self.vocab.preposition_predicate(ic.prep))

    def located(self, group: NominalGroup, vg: VerbalGroup) -> NominalGroup:
        """The group described by the copula's locations: in "what colour are the things next to the toolbox?"
        the parser may attach the place to the verb, but it tells which things are meant (a relative clause)."""
        places = self.locations(vg)
        if not places:
            return group
        rel = Sentence(type="statement", verbs=(VerbalGroup(verb="be", indirect=places),))
        return replace(group, relatives=group.relatives + (rel,))

    def without_locations(self, vg: VerbalGroup) -> VerbalGroup:
        """The copula once its locations have moved to the subject ("are the cups [on the table] red?")."""
        places = self.locations(vg)
        return replace(vg, indirect=tuple(ic for ic in vg.indirect if ic not in places))

    def is_generic(self, group: NominalGroup) -> bool:
        """"bananas" (bare plural), "a banana" in "a banana is a fruit": the class, not an individual."""
        return (group.quantifier == "all" and not group.det and not group.pronoun and not group.proper)

    def is_indefinite(self, group: NominalGroup) -> bool:
        """"a cup", "some cups": an indefinite group."""
        det = (group.det or "").lower()
        definite = det == "the" or det in self.vocab.demonstrative_determiners \
            or det in self.vocab.possessive_determiners
        return det in self.vocab.indefinite_determiners or (group.quantifier == "some" and not det) \
            or (group.quantifier == "digit" and not definite)      # "two cups"

    def class_of_noun(self, group: NominalGroup, create: bool = False) -> str:
        """The class a noun names; unknown nouns are created in learning mode, refused otherwise."""
        cls = self.k.find_class(group.noun or "")
        if cls:
            return cls
        noun = (group.noun or "").strip()
        if create and is_safe_term(noun.replace(" ", "_")):
            from dialogs.resolution.knowledge import camel_case
            cls = camel_case(self.k.singular(noun))
            self.new_classes.append(cls)
            return cls
        raise UnknownConcept(noun)

    def nouns_for_class_adjectives(self, vg: VerbalGroup) -> VerbalGroup:
        """"mugs are tableware": a lone "adjective" that names a class (not a feature value) is a noun."""
        from dataclasses import replace
        objects = []
        for obj in vg.direct_objects:
            if not obj.noun and len(obj.adjectives) == 1:
                adj = obj.adjectives[0][0]
                is_value = any(kind == "instance" for _, kind in self.k.lookup_any(adj))
                if not is_value and self.k.find_class(adj):
                    obj = replace(obj, noun=adj, adjectives=(), quantifier="all")
            objects.append(obj)
        return replace(vg, direct_objects=tuple(objects))

    def attribute_facts(self, subject: str, vg: VerbalGroup, exclude: Sequence[str] = (),
                        generic: bool = False) -> list[str]:
        """What "X is ..." says about X: features, classes, owner, location (thesis 5.3.1)."""
        out: list[str] = []
        resolver = self.resolver(exclude)
        for obj in vg.direct_objects:
            noun = (obj.noun or "").lower()
            if not noun:
                for adj, _ in obj.adjectives:
                    pred, value = resolver.adjective(adj)
                    out.append(f"{subject} {pred} {value}")
                continue
            if noun in self.vocab.possessive_pronouns:
                owner = self.k.speaker if self.vocab.possessive_pronouns[noun] == "speaker" else self.k.robot
                out.append(f"{subject} belongsTo {owner}")
                continue
            if obj.proper or obj.pronoun or (obj.det or "").lower() in ("the", "this", "that", "my", "your"):
                try:
                    ref = self.resolve(obj, exclude)
                except ResolutionError:
                    if obj.proper or not self.k.find_class(noun):
                        out.append(f'{subject} rdfs:label "{_escape(obj.noun)}"')
                        continue
                    raise
                if not self.k.find_class(noun) or obj.proper or obj.pronoun:
                    if ref.id != subject:
                        out.append(f"{subject} owl:sameAs {ref.id}")
                    continue
            cls = self.class_of_noun(obj, create=self.learn or generic)
            if generic:
                out.append(f"{subject} rdfs:subClassOf {cls}")
            else:
                out.append(f"{subject} rdf:type {cls}")
                for adj, _ in obj.adjectives:
                    pred, value = resolver.adjective(adj)
                    out.append(f"{subject} {pred} {value}")
        for ic in vg.indirect:
            pred = self.vocab.preposition_predicate(ic.prep)
            if not pred:
                continue
            for g in ic.groups:
                ref = self.resolve(g, exclude)
                out.extend(ref.facts)
                for i in ref.ids:
                    out.append(f"{subject} {pred} {i}")
        return out

    def predicates_in(self, vg: VerbalGroup) -> list[str]:
        """Predicates a copula asserts, so that disambiguation never asks about them."""
        preds = []
        resolver = self.resolver()
        for obj in vg.direct_objects:
            if not obj.noun:
                preds += [resolver.adjective(a)[0] for a, _ in obj.adjectives]
        for ic in vg.indirect:
            p = self.vocab.preposition_predicate(ic.prep)
            if p:
                preds.append(p)
        return preds

    # ------------------------------------------------------------ writing
    def commit(self, stmts: Sequence[str]) -> tuple[bool, Optional[str]]:
        """Add facts to the speaker's model, then to the robot's when consistent.

        Returns (accepted by the speaker's model, remark about a clash or None). A fact
        clashing with the speaker's model is refused as a whole (nothing is added).
        """
        stmts = list(dict.fromkeys(stmts))
        if not stmts:
            return True, None
        if not self.k.check(stmts, models=self.k.speaker_model):
            bad = next((s for s in stmts if not self.k.check([s], models=self.k.speaker_model)), stmts[0])
            return False, self.explain_clash(bad, self.k.speaker_model)
        rejected = self.k.safe_add(stmts, models=self.k.speaker_model)
        if rejected:
            return False, self.explain_clash(rejected[0][0], self.k.speaker_model)
        rejected = self.k.safe_add(stmts, models=[self.k.robot])
        if rejected:
            return True, self.explain_clash(rejected[0][0], [self.k.robot])
        return True, None

    def explain_clash(self, stmt: str, models) -> str:
        """Why a statement cannot hold, in words: "the banana is already yellow", "a table can't be a fruit"."""
        from dialogs.verbalisation.phrases import indefinite, location_phrase
        parts = stmt.split(" ", 2)
        if len(parts) != 3:
            return "it contradicts what I know"
        s, p, o = parts
        d = self.describer
        if p == "rdf:type":
            for c in self.k.classes_of(s, direct=True, models=models) or self.k.classes_of(s, models=models):
                if c != o and not self.k.check([f"{s} rdf:type {o}"], models=models):
                    return f"{d.name(s)} is {indefinite(d.class_name(c))}, so it can't be {indefinite(d.class_name(o))}"
            return f"{d.name(s)} can't be {indefinite(d.class_name(o))}"
        current = [v for v in self.k.find([f"{s} {p} ?v"], "?v", models=models) if v != o]
        if current:
            where = location_phrase(p)
            value = f"{where} {d.name(current[0])}" if where else d.value(current[0])
            return f"{d.name(s)} is already {value}"
        known = self.k.label(s) or self.k.classes_of(s, models=models)
        return f"that contradicts what I know about {d.name(s)}" if known else "that contradicts what I know"


def _escape(text: str) -> str:
    """Escape a string for a KB literal."""
    return text.replace("\\", "\\\\").replace('"', '\\"')
