"""Nominal group resolution: from "the other tape" to ``videoTape1`` (algorithms 5.2.1-5.2.3).

A group becomes a description (partial statements about ``?obj``), which is
looked up in the speaker's model. Several matches are narrowed down without
asking (what the speaker sees, focuses on, just mentioned); what remains
ambiguous raises :class:`AmbiguousGroup`, and a group that cannot be grounded
raises :class:`Ungrounded` with its cause. Both stay inside this package: the
resolution stage turns them into data on the turn document. Nothing here
writes anything, to the KB or to the dialogue context.
"""

from __future__ import annotations

import itertools
import logging
from dataclasses import dataclass, field, replace
from typing import Optional

from dialogs.document import (Description, EmptyGroup, Grounding, NotFound, Place, TooFew, TooVague,
                              UnclearReference, UnknownConcept, UnknownName)
from dialogs.gateway import Gateway
from dialogs.language.vocabulary import Vocabulary
from dialogs.nlp import noun_singular
from dialogs.parser.model import NominalGroup, Sentence
from dialogs.resolution.context import RECENT_SENTENCES, DialogueContext
from dialogs.statements import (
    Statement,
    camel_case,
    is_name,
    is_word_name,
    literal,
    new_id,
)

log = logging.getLogger(__name__)

OBJ = "?obj"
SMALL = 8            # candidates few enough to read what is known about each rather than to query the scene
RECENT_AGENTS = 4    # mentions looked through for the owner of "his", "her"
AGENT = "Agent"      # what can own things (the range of belongsTo)


class Ungrounded(Exception):
    """A group could not be grounded; ``cause`` says why (as data)."""

    def __init__(self, cause):
        self.cause = cause
        super().__init__(repr(cause))


class AmbiguousGroup(Exception):
    """Several referents remain: a clarification question is needed."""

    def __init__(self, group: NominalGroup, candidates: list[str], cls: Optional[str], exclude: tuple[str, ...]):
        self.group, self.candidates, self.cls, self.exclude = group, candidates, cls, exclude
        super().__init__(f"ambiguous {group.noun!r}: {candidates}")


def _constrains_nothing(group: NominalGroup) -> bool:
    """"the" alone: no noun, adjective, complement, relative, number or ordinal to look anything up with."""
    return not (group.noun or "").strip() and not group.pronoun and not group.adjectives and \
        not group.complements and not group.relatives and group.number is None and group.ordinal is None


@dataclass(frozen=True)
class Choice:
    """What a clarification settled for a group: the remaining ids and the group as the answer completed it."""

    ids: tuple[str, ...]
    group: Optional[NominalGroup] = None


@dataclass
class _Desc:
    """A description under construction."""

    var: str
    patterns: list[Statement] = field(default_factory=list)
    constraints: list[str] = field(default_factory=list)
    cls: Optional[str] = None
    other: bool = False
    same: bool = False
    demonstrative: bool = False
    possessor: Optional[str] = None
    generic: bool = False
    excluded: list[list[Statement]] = field(default_factory=list)    # what must not hold as well
    perspective: list[Statement] = field(default_factory=list)      # "on the left": agent-dependent placements

    def frozen(self) -> Description:
        return Description(self.var, tuple(self.patterns), tuple(self.constraints), self.cls, self.generic,
                           tuple(tuple(x) for x in self.excluded))


class Resolver:
    """Grounds nominal groups from the speaker's perspective (reads only)."""

    def __init__(self, k: Gateway, context: DialogueContext, vocab: Vocabulary, *,
                 choices: Optional[dict] = None, exclude: tuple[str, ...] = (), learn: bool = False,
                 current: Optional[list] = None):
        self.k = k
        self.context = context
        self.vocab = vocab
        self.current = current if current is not None else []   # ids resolved so far in this sentence
        self.choices = choices if choices is not None else {}   # group -> Choice settled by clarification
        self.exclude = exclude                                   # features the question asks about
        self.learn = learn
        self.by: Optional[str] = None                            # how the last referent was chosen
        self.ranges: tuple = ()                                  # what the role being filled accepts
        self.among: tuple = ()                                   # candidates the context chose among
        self.named_nouns: tuple = ()                             # nouns of the sentence's own groups

    def with_exclude(self, exclude: tuple[str, ...]) -> "Resolver":
        """The same resolver, with features the discrimination may not use."""
        other = Resolver(self.k, self.context, self.vocab, choices=self.choices, exclude=tuple(exclude),
                         learn=self.learn, current=self.current)
        other.named_nouns = self.named_nouns
        return other

    # ---------------------------------------------------------- entry point
    def ground(self, group: NominalGroup, extra: tuple = (), ranges: tuple = ()) -> Grounding:
        """The referent(s) of a group; raises Ungrounded or AmbiguousGroup.

        ``extra``: patterns on ``?obj`` to try first (the context of the verb, "from the box"); ``ranges``:
        classes the role it fills accepts (a pronoun's antecedent must not be known to be outside them)."""
        self.by = None
        self.ranges = tuple(ranges)
        self.among = ()
        g = self._resolve(group, tuple(extra))
        if self.by and not g.by:
            g = replace(g, by=self.by)
        if self.among and len(g.ids) == 1 and g.by not in (None, "clarified"):
            g = replace(g, among=self.among)
        self.current.extend(i for i in g.ids if i not in self.current)
        return g

    def _ref(self, group: NominalGroup, ids, cls=None, plural=False, facts=()) -> Grounding:
        return Grounding(group=group, ids=tuple(ids), cls=cls, plural=plural, facts=tuple(facts))

    def _resolve(self, group: NominalGroup, extra: tuple = ()) -> Grounding:
        """Resolution proper: choices, pronouns and names, then description and find."""
        if group in self.choices:
            choice = self.choices[group]
            if len(choice.ids) == 1 or group.quantifier == "all":
                return Grounding(group=choice.group or group, ids=choice.ids, by="clarified",
                                 cls=self._noun_class(group, required=False))
        if _constrains_nothing(group):
            raise Ungrounded(EmptyGroup())
        place = self.place(group)
        if place is not None:
            # "move it to my left": the place individual the scene has there, else a new one
            if not place.ids:
                new = new_id("place")
                facts = (Statement(new, "rdf:type", self.vocab.place_class),
                         Statement(new, place.predicate, place.anchor))
                return Grounding(group=group, ids=(new,), place=replace(place, ids=(new,)), facts=facts)
            if len(place.ids) == 1:
                return Grounding(group=group, ids=place.ids, place=place)
            return replace(self._select(group, _Desc(OBJ), list(place.ids)), place=place)
        typed = self._typed_name(group)
        if len(typed) == 1:
            return self._ref(group, typed, self._class_of(typed[0]))
        if typed:
            return self._select(group, _Desc(OBJ), typed)
        direct = self._direct(group)
        if direct is not None:
            return direct
        named = self._instances_named_by_noun(group)
        if named:
            return self._select(group, _Desc(OBJ), named)
        desc = self._describe(group, OBJ)
        if self.learn and desc.cls is None and group.noun and not self.vocab.pronoun_class(group.noun):
            return self._create(group, desc)      # "learn that the zorglub ...": a new kind of thing
        candidates = self._find(desc)
        if extra and len(candidates) > 1:
            located = self._find(_Desc(desc.var, desc.patterns + list(extra), list(desc.constraints)))
            candidates = located or candidates
        if desc.demonstrative and not desc.cls:
            # "that thing": what the speaker focuses on
            focus = [c for c in self._focus(None) if c in candidates]
            if focus:
                self.by = "pointed at"
            candidates = focus or candidates
        if not candidates and not group.adjectives and not group.relatives and not group.complements:
            # "the table" where `table` is an individual the speaker's model does not type (table 6.3)
            candidates = self._restrict_to_choices(group, self._named(group.noun or ""))
        candidates = self._restrict_to_choices(group, candidates)
        if not candidates and desc.possessor:
            # open world: the speaker may own it without the robot knowing; drop the possessive
            desc.patterns = [p for p in desc.patterns if p.p != "belongsTo"]
            candidates = self._restrict_to_choices(group, self._find(desc))
        if not candidates and desc.perspective:
            # the same for "on the left": the robot may not know what the speaker sees on their left
            desc.patterns = [p for p in desc.patterns if p not in desc.perspective]
            candidates = self._restrict_to_choices(group, self._find(desc))
        if desc.other:
            candidates = self._other(desc, candidates, group)
        if desc.same and candidates:
            # "the same cup": the one of them spoken about last
            mentioned = self.context.last_mentioned(among=candidates)
            if mentioned is not None:
                self.by, self.among = "last mentioned", tuple(candidates)
                return self._ref(group, (mentioned,), desc.cls)
        if not candidates:
            noun = self._adjective_as_noun(group)
            if noun is not None:
                return self._resolve(noun, extra)     # "turn on the light": no light thing, but a light
            if self.learn:
                return self._create(group, desc)
            raise Ungrounded(self._not_found(group, desc))
        return self._select(group, desc, candidates)

    def _adjective_as_noun(self, group: NominalGroup) -> Optional[NominalGroup]:
        """An elliptic group whose one word the parser took for an adjective ("the light", "the orange"),
        read as a noun when the KB has something of that name or kind; None otherwise."""
        if group.noun or group.pronoun or len(group.adjectives) != 1 or group.adjectives[0][1] \
                or group.relatives or group.complements:
            return None
        word = group.adjectives[0][0]
        cls = self.k.find_class(word)
        if not self.k.find_instances_named(word) and not (cls and self.k.instances(cls)):
            return None
        return replace(group, noun=word, adjectives=())

    # ---------------------------------------------------------- pronouns and names
    def _direct(self, group: NominalGroup) -> Optional[Grounding]:
        """Pronouns and proper nouns: grounded without a description query."""
        noun = (group.noun or "").strip()
        kind = self.vocab.pronoun_class(noun) if (group.pronoun or not group.proper) else None
        if kind == "speaker":
            return self._ref(group, (self.k.speaker,))
        if kind == "robot":
            return self._ref(group, (self.k.robot,))
        if kind == "anaphoric":
            return self._anaphora(group)
        if kind == "demonstrative" and (group.pronoun or not group.adjectives):
            focus = self._focus(None)
            if len(focus) == 1 and not self._spoken_of_besides(focus[0]):
                return replace(self._ref(group, focus, self._class_of(focus[0])), by="pointed at")
            if len(focus) == 1:
                return self._anaphora(group)      # pointed at one thing, just spoke of another: asked
            if len(focus) > 1:
                return self._select(group, _Desc(OBJ, demonstrative=True), focus)
            return self._anaphora(group)
        if group.proper and noun:
            named = self._named(noun)
            if len(named) == 1:
                return self._ref(group, named, self._class_of(named[0]))
            if len(named) > 1:
                return self._select(group, _Desc(OBJ), named)
            if self.learn:
                new = noun.replace(" ", "_") if is_word_name(noun.replace(" ", "_")) else new_id("thing")
                return self._ref(group, (new,), facts=(Statement(new, "rdfs:label", literal(noun)),))
            raise Ungrounded(UnknownName(noun))
        return None

    def _typed_name(self, group: NominalGroup) -> list[str]:
        """Individuals labelled as the group was typed ("where is lord of the robots?": the parser splits the
        title into "lord" + complement "the robots"); only for groups that could be names."""
        text = (group.text or "").strip()
        if not text or group.pronoun or text == (group.noun or "").strip() or (group.det and not group.complements):
            return []
        return self._restrict_to_choices(group, self._named(text))

    def _instances_named_by_noun(self, group: NominalGroup) -> list[str]:
        """A common noun that is no class but the id or label of individuals ("go to toto")."""
        noun = (group.noun or "").strip()
        # a word tagged as a pronoun that no pronoun list knows is a name ("give marco the cup")
        if not noun or self.vocab.pronoun_class(noun) or self.k.find_class(noun):
            return []
        return self._restrict_to_choices(group, self._named(noun))

    def _named(self, noun: str) -> list[str]:
        """Individuals whose id or label is the name (also with underscores, hyphens, or run together)."""
        bare = noun.strip().rstrip(".!?,;")
        for text in dict.fromkeys([noun, bare, bare.replace(" ", "_"), bare.replace(" ", "-"), bare.replace(" ", "")]):
            ids = self.k.find_instances_named(text) if text else []
            if ids:
                return ids
        return []

    # ---------------------------------------------------------- relational places
    def place(self, group: NominalGroup, individuals: bool = True) -> Optional[Place]:
        """A group naming a place by its relation to an anchor ("my left", "your right", "the back of the box",
        "the left": the speaker's), or None; the place individuals the scene has there come with it
        (unless ``individuals`` is false: the relation alone is needed)."""
        predicate = self.vocab.relational_noun(group)
        if predicate is None or group.pronoun or group.proper:
            return None
        owner = self.vocab.possessive_determiners.get((group.det or "").lower())
        if group.complements:
            anchor = self._term(group.complements[0])          # "Tom's left", "the back of the box"
        elif owner:
            anchor = self.owner(owner) or self.k.speaker
        else:
            anchor = self.k.speaker                            # no anchor said: the speaker's perspective
        implicit = not group.complements and not owner
        if not individuals:
            return Place(predicate, anchor, implicit=implicit)
        return self.place_at(predicate, anchor, implicit)

    def place_at(self, predicate: str, anchor: str, implicit: bool = False) -> Place:
        """The place standing in ``predicate`` to ``anchor``, with the scene's place individuals there."""
        return Place(predicate, anchor, tuple(self._places_at(predicate, anchor)), implicit)

    def _places_at(self, predicate: str, anchor: str) -> list[str]:
        """Individuals standing in ``predicate`` to ``anchor`` that are places, not things (at most a few queries)."""
        at = [Statement("?p", predicate, anchor)]
        found = self.k.find(at, "?p")
        if not found:
            return []
        things: set = set()
        for cls in self.vocab.place_excluded_classes:
            things.update(self.k.find(at + [Statement("?p", "rdf:type", cls)], "?p"))
        return sorted((p for p in found if p not in things and p != anchor and is_name(str(p))), key=str)

    def _anaphora(self, group: NominalGroup) -> Grounding:
        """"it", "him", "them", "that": what the dialogue spoke about; asked about when uncertain.

        "take the tape and throw it": the topic of this sentence is certain. Otherwise the things the last
        sentence named and the one the speaker points at are the plausible antecedents that fit (a person for
        "him", a thing for "it", something the verb's role accepts): one is taken, several are asked about."""
        noun = (group.noun or group.det or "it").lower()
        if noun in self.vocab.plural_pronouns and self.context.last_plural:
            ids = self.context.last_plural
            return Grounding(group=group, ids=ids, cls=self._class_of(ids[0]), plural=True, by="last mentioned")
        fits = self._fits(personal=noun in self.vocab.personal_pronouns)
        here = next((i for i in self.current if fits(i)), None)
        if here is not None:
            return Grounding(group=group, ids=(here,), cls=self._class_of(here))
        named = [i for i in self.context.named if i in self.context.last_sentence and fits(i)]
        recent = named or [i for i in self.context.last_sentence[:1] if fits(i)]
        pointed = [f for f in self._focus(None) if fits(f)] if noun not in self.vocab.personal_pronouns else []
        plausible = list(dict.fromkeys(recent + pointed))
        if len(plausible) > 1:
            # "no, it is not on the sofa": what the sentence names itself is not what "it" stands for
            named_here = [c for c in (self.k.find_class(n) for n in self.named_nouns) if c]
            plausible = [i for i in plausible if not any(self.k.is_instance_of(i, c) for c in named_here)] \
                or plausible
        if len(plausible) > 1:
            raise AmbiguousGroup(group, plausible, None, self.exclude)
        last = plausible[0] if plausible else self.context.last_mentioned(keep=fits)
        if last is None:
            raise Ungrounded(UnclearReference(noun))
        return Grounding(group=group, ids=(last,), cls=self._class_of(last),
                         by="pointed at" if last in pointed else "last mentioned")

    def _spoken_of_besides(self, pointed: str) -> bool:
        """Did the last sentence name a thing other than the pointed one ("the hose is tangled", then "give
        me that" pointing at a sack)? Then "that" has two plausible antecedents (issue 10)."""
        fits = self._fits(personal=False)
        return any(i != pointed and fits(i) for i in self.context.named if i in self.context.last_sentence)

    def _fits(self, personal: bool):
        """A test of plausible antecedents: not the speaker or the robot; an agent for "him"/"her", a thing
        for "it"; and not known to be outside what the role being filled accepts."""
        agents = (self.k.speaker, self.k.robot)
        agent_class = self.vocab.agent_class

        def fits(i: str) -> bool:
            if i in agents or not is_name(i):
                return False
            is_agent = self.k.is_instance_of(i, agent_class) or \
                self.k.is_instance_of(i, agent_class, models=[self.k.robot])
            if is_agent != personal:
                return False
            return not self.ranges or any(not self.k.disjoint_classes(i, r) for r in self.ranges)
        return fits

    # ---------------------------------------------------------- description (algorithm 5.2.2)
    def describe(self, group: NominalGroup, var: str) -> Description:
        """Partial statements describing what the group refers to (raises Ungrounded for an unknown noun)."""
        return self._describe(group, var).frozen()

    def _describe(self, group: NominalGroup, var: str) -> _Desc:
        desc = _Desc(var)
        owned = self.vocab.possessive_pronouns.get((group.noun or "").lower()) if group.pronoun else None
        if owned:
            # "give me mine", "where is his?": the one of the kind spoken about that belongs to the owner
            who = self.owner(owned)
            if who is None:
                raise Ungrounded(UnclearReference(group.noun or ""))
            desc.patterns.append(Statement(var, "belongsTo", who))
            desc.possessor = who
        cls = self.context.last_class if owned else self._noun_class(group, required=True)
        adjectives = list(group.adjectives)
        if group.noun and adjectives:
            # "the cardboard one" for "the box": adjective + noun may name a class (CardBoardBox)
            noun = self.context.last_noun if self.vocab.pronoun_class(group.noun) == "substitute" else group.noun
            for adj, advs in reversed(adjectives):
                compound = self.k.find_class(f"{adj} {noun}") if noun else None
                if compound:
                    cls = compound
                    adjectives.remove((adj, advs))
                    break
        desc.cls = cls
        if cls:
            desc.patterns.append(Statement(var, "rdf:type", cls))
        det = (group.det or "").lower()
        owner = self.vocab.possessive_determiners.get(det)
        if owner:
            who = self.owner(owner)
            if who:
                desc.patterns.append(Statement(var, "belongsTo", who))
                desc.possessor = who
        desc.demonstrative = det in self.vocab.demonstrative_determiners
        for adj, _adverbs in adjectives:
            if self.vocab.is_other(adj):
                desc.other = True
                continue
            if self.vocab.is_same(adj):
                desc.same = True
                continue
            if adj.lower() in self.vocab.special_adjectives.get("ordinal", ()):
                continue
            pred, value = self.adjective(adj)
            desc.patterns.append(Statement(var, pred, value))
        for cmplt in group.complements:
            desc.patterns.append(Statement(var, "belongsTo", self._term(cmplt)))
        for rel in group.relatives:
            self._relative(rel, var, desc)
        desc.generic = cls is None and self.is_generic(group)
        if desc.generic or not desc.patterns:
            # an individual of some class: never a class, a property or the ontology itself
            kind = f"?{var.lstrip('?')}_class"
            desc.patterns += [Statement(var, "rdf:type", kind), Statement(kind, "rdf:type", "owl:Class")]
        return desc

    def is_generic(self, group: NominalGroup) -> bool:
        """Does the group's head say nothing of its referent ("the things", "everything", "the one" alone)?"""
        noun = (group.noun or "").strip().lower()
        kind = self.vocab.pronoun_class(noun)
        if kind == "substitute":
            return self.context.last_class is None
        return not noun or (kind == "indefinite" and noun not in self.vocab.generic_classes)

    def keep_individuals(self, desc, found: list) -> list:
        """A generic description's matches minus the ontology's values and the agents (colours are no things)."""
        if not desc.generic or not found:
            return list(found)
        excluded: set = set()
        for cls in self.vocab.generic_excluded_classes:
            excluded.update(self.k.find([Statement("?x", "rdf:type", cls)], "?x"))
        return [f for f in found if f not in excluded and is_name(str(f))]

    def _noun_class(self, group: NominalGroup, required: bool) -> Optional[str]:
        """The class the head noun names; "one" stands for the noun of the group spoken about last."""
        noun = (group.noun or "").strip()
        kind = self.vocab.pronoun_class(noun)
        if kind == "indefinite":
            return self.vocab.generic_classes.get(noun.lower())       # "someone" -> Agent, "thing" -> None
        if not noun or kind in ("interrogative", "demonstrative"):
            return None
        if kind == "substitute":
            return self.context.last_class
        cls = self.noun_class(group)
        if cls is None and required:
            if self.learn and is_word_name(noun.replace(" ", "_")):
                return None
            if self.k.find_instances_named(noun):
                return None
            raise Ungrounded(UnknownConcept(noun))
        return cls

    def noun_class(self, group: NominalGroup) -> Optional[str]:
        """The class the head noun names, also by the word as typed when the lemma names none ("my thermos",
        lemmatised "thermo"; "syringes", lemmatised "syrinx", is the regular plural of a class the KB knows)."""
        noun = (group.noun or "").strip()
        cls = self.k.find_class(noun) if noun else None
        if cls is None and noun and not group.proper:
            words = (group.text or "").split()
            typed = words[-1].strip(".,!?;:").lower() if words else ""
            if typed != noun.lower() and typed.startswith(noun.lower()) and is_word_name(typed):
                cls = self.k.find_class(typed)
            singular = noun_singular(typed) if typed != noun.lower() and " " not in noun else None
            if cls is None and singular and singular != noun.lower():
                cls = self.k.find_class(singular)
        return cls or self._typed_compound(group)

    def _typed_compound(self, group: NominalGroup) -> Optional[str]:
        """A class named by the words typed before the noun and the noun ("the first aid kit": the parser reads
        "first" as an ordinal, the KB knows FirstAidKit), the longest such name first."""
        words = (group.text or "").split()
        last = (group.noun or "").split()[-1:] if group.noun else []
        if not last or last[0] not in words or len(words) < 2:
            return None
        end = len(words) - words[::-1].index(last[0])
        start = 1 if words[0].lower() in self.vocab.articles or words[0].lower() in self.vocab.demonstrative_determiners \
            or words[0].lower() in self.vocab.possessive_determiners else 0
        for k in range(start, end - len(group.noun.split())):
            cls = self.k.find_class(" ".join(words[k:end]))
            if cls:
                return cls
        return None

    def adjective(self, adj: str) -> tuple[str, str]:
        """An adjective as (predicate, value): colours → hasColor, sizes → hasSize, ... else hasFeature."""
        key = adj.lower()
        if key in self.vocab.adjective_statements:
            return self.vocab.adjective_statements[key]          # "visible" → isVisible true
        pred, value = self.vocab.default_adjective_predicate, None
        found = sorted(self.k.lookup_any(key), key=lambda r: r[0].lower() != key)   # the id "grey" before a label
        for ident, kind in found:
            if kind != "instance":
                continue
            classes = set(self.k.classes_of(ident)) | set(self.k.classes_of(ident, models=[self.k.robot]))
            for category, predicate in self.vocab.adjective_categories.items():
                if category in classes:
                    pred, value = predicate, ident
                    break
            if value:
                break
        if value is None:
            value = key if is_name(key) else literal(adj)
        return pred, value

    def owner(self, who: str) -> Optional[str]:
        """Who a possessive word points to: the speaker, the robot, the last agent or thing spoken about
        (``who``: the owner kind of words.yaml); None when nobody was spoken about."""
        if who == "speaker":
            return self.k.speaker
        if who == "robot":
            return self.k.robot
        agents = (self.k.speaker, self.k.robot)
        if who == "agent":
            # "his plate": the last person spoken about, not the last thing
            recent = [i for i in self.current if i not in agents] + \
                list(itertools.islice(self.context.recent(exclude=agents), RECENT_AGENTS))
            return next((i for i in recent if self.k.is_instance_of(i, AGENT)), None)
        return self.context.last_mentioned(exclude=agents)


    def _term(self, group: NominalGroup) -> str:
        """A nested group as a term: its id, resolved recursively."""
        return self._resolve(group).id

    def _relative(self, rel: Sentence, var: str, desc: _Desc) -> None:
        """Relative clauses: "the tape that is on the table", "the bottle I see", "the one on the left";
        a negative one ("the cup that is not blue") says what must not hold."""
        for vg in rel.verbs:
            said = len(desc.patterns)
            self._relative_verb(rel, vg, var, desc)
            if vg.negative and len(desc.patterns) > said:
                desc.excluded.append(desc.patterns[said:])
                del desc.patterns[said:]

    def _relative_verb(self, rel: Sentence, vg, var: str, desc: _Desc) -> None:
        """The patterns one verb of a relative clause adds to the description."""
        verb = (vg.verb or "").lower()
        subject_is_antecedent = not rel.subject or all(
            self.vocab.pronoun_class(s.noun) == "interrogative"
            or (s.noun or "").lower() in self.vocab.relative_pronouns
            for s in rel.subject)
        for ic in vg.indirect:
            pred = self.vocab.place_predicate(ic.prep, ic.groups)
            if pred and verb in ("be", ""):
                for g in ic.groups:
                    place = self.place(g, individuals=False)
                    if place is not None:
                        # "the one on the left": what is there, seen from the anchor (places included:
                        # what is at a place on the left is on the left, commonsense.ttl)
                        desc.patterns.append(Statement(var, place.predicate, place.anchor))
                        desc.perspective.append(desc.patterns[-1])
                    elif (g.noun or "").lower() not in self.vocab.directions:
                        desc.patterns.append(Statement(var, pred, self._term(g)))
                    # (else "the one in the middle": no reference frame to ground it)
            elif pred and verb in self.vocab.relation_verbs:
                # "the bottle I look at"
                rel_pred = self.vocab.relation_verbs[verb]
                for s in rel.subject:
                    if not subject_is_antecedent:
                        desc.patterns.append(Statement(self._term(s), rel_pred, var))
        if verb == "be":
            for obj in vg.direct_objects:
                if obj.noun is None:
                    for adj, _ in obj.adjectives:
                        pred, value = self.adjective(adj)
                        desc.patterns.append(Statement(var, pred, value))
                elif self.k.find_class(obj.noun):
                    desc.patterns.append(Statement(var, "rdf:type", self.k.find_class(obj.noun)))
        elif verb in self.vocab.relation_verbs:
            pred = self.vocab.relation_verbs[verb]
            if subject_is_antecedent:
                for obj in vg.direct_objects:
                    desc.patterns.append(Statement(var, pred, self._term(obj)))
            else:
                for s in rel.subject:
                    desc.patterns.append(Statement(self._term(s), pred, var))

    # ---------------------------------------------------------- finding and narrowing
    def _find(self, desc: _Desc) -> list[str]:
        """Candidates of a description in the speaker's model, sorted (deterministic); those that what it
        excludes holds for are left out (one more query per negative relative), and never a situation an order
        made (``give_39e68b``, this session's or another's)."""
        found = self.k.find(desc.patterns, desc.var, constraints=desc.constraints or None)
        for excluded in desc.excluded:
            if found:
                ruled_out = set(self.k.find(desc.patterns + excluded, desc.var, constraints=desc.constraints or None))
                found = [f for f in found if f not in ruled_out]
        gone = self.k.situations(found, self.vocab.situation_class)
        return sorted((f for f in self.keep_individuals(desc, found) if f not in gone), key=str)

    def _restrict_to_choices(self, group: NominalGroup, candidates: list[str]) -> list[str]:
        """Keep the candidates a clarification already settled for this group."""
        chosen = self.choices.get(group)
        if chosen is None:
            return candidates
        return [c for c in candidates if c in chosen.ids]

    def _other(self, desc: _Desc, candidates: list[str], group: NominalGroup) -> list[str]:
        """Algorithm 5.2.3: "the other tape" is a tape different from the one just mentioned."""
        mentioned = self.context.last_mentioned(among=candidates)
        if mentioned is None:
            return candidates
        others = [c for c in candidates if c != mentioned]
        if not others:
            raise Ungrounded(NotFound(group.noun or "one", other=True))
        return others

    def _focus(self, candidates: Optional[list[str]]) -> list[str]:
        """What the speaker focuses on / points at / looks at, among the candidates."""
        for pred in self.vocab.focus_predicates:
            found = self.k.values(self.k.speaker, pred)
            gone = self.k.situations(found, self.vocab.situation_class)
            found = [f for f in found if f not in gone]
            if candidates is not None:
                found = [f for f in found if f in candidates]
            if found:
                return sorted(found)
        return []

    def _select(self, group: NominalGroup, desc: _Desc, candidates: list[str]) -> Grounding:
        """Several matches: plural groups take them all; singular ones are narrowed down or asked about."""
        cls = desc.cls
        q = group.quantifier
        if desc.generic and len(candidates) > 1:
            candidates = self._generic_candidates(group, desc, candidates)
        if q == "all" or (q == "none" and len(candidates) > 1):
            return self._ref(group, candidates, cls, plural=True)
        if q == "digit" and group.number and group.number > 1:
            narrowed = self._narrow(group, desc, candidates, keep=group.number)
            if len(narrowed) < group.number:
                raise Ungrounded(TooFew(group.noun or "thing", len(candidates)))
            return self._ref(group, narrowed[:group.number], cls, plural=True)
        if len(candidates) == 1:
            return self._ref(group, candidates, cls)
        if group.ordinal and group.ordinal <= len(candidates) and not (cls and cls == self._typed_compound(group)):
            return self._ref(group, (candidates[group.ordinal - 1],), cls)
        if desc.demonstrative:
            focus = self._focus(candidates)
            mentioned = self.context.last_mentioned(among=candidates, limit=RECENT_SENTENCES)
            self.among = tuple(candidates)
            if len(focus) == 1 or (not focus and mentioned):
                self.by = "pointed at" if focus else "last mentioned"
                return self._ref(group, (focus[0] if focus else mentioned,), cls)
            candidates = focus or candidates
        narrowed = self._narrow(group, desc, candidates)
        if len(narrowed) == 1:
            return self._ref(group, narrowed, cls)
        if q == "some" or (group.det or "").lower() in self.vocab.indefinite_determiners:
            return self._ref(group, narrowed[:1], cls)
        raise AmbiguousGroup(group, narrowed, cls, self.exclude)

    def _generic_candidates(self, group: NominalGroup, desc: _Desc, candidates: list[str]) -> list[str]:
        """A generic group keeps what the speaker can see; too many left and it asks for more (``TooVague``)."""
        cands = self._visible_among(candidates) or candidates
        indefinite = group.quantifier == "some" or (group.det or "").lower() in self.vocab.indefinite_determiners
        if len(cands) > self.vocab.generic_referent_cap:
            if not indefinite:
                raise Ungrounded(TooVague(group.noun or "thing", len(cands)))
            cands = cands[:self.vocab.generic_referent_cap]      # "something": any of them will do
        return cands

    def _perceived(self, patterns: tuple, candidates: list[str]) -> set:
        """The candidates one of the perception patterns holds for: from what is known about each of a few
        candidates, else one query per pattern (large scenes)."""
        if len(candidates) <= SMALL:
            return {c for c in candidates if is_name(c) and any(
                self.k.holds(Statement.parse(p.format(x=c, speaker=self.k.speaker)), about=c) for p in patterns)}
        seen: set = set()
        for p in patterns:
            seen.update(self.k.find([Statement.parse(p.format(x="?x", speaker=self.k.speaker))], "?x"))
        return seen & set(candidates)

    def _visible_among(self, candidates: list[str]) -> list[str]:
        """The candidates the speaker can see (fast on large scenes)."""
        seen = self._perceived(self.vocab.visible_patterns, candidates)
        return [c for c in candidates if c in seen]

    def _narrow(self, group: NominalGroup, desc: _Desc, candidates: list[str], keep: int = 1) -> list[str]:
        """Reduce ambiguity without asking: visible to the speaker, focused on, just mentioned (5.3.3)."""
        cands = list(candidates)
        if len(cands) > keep:
            self.among = tuple(cands)
        hidden = self._perceived(self.vocab.hidden_patterns, cands)
        if hidden and not set(cands) <= hidden:
            cands = [c for c in cands if c not in hidden]
            self.by = "visible"
        if len(cands) <= keep:
            return cands
        visible = self._perceived(self.vocab.visible_patterns, cands)
        if visible and len(visible) < len(cands) and len(visible) >= keep:
            cands = [c for c in cands if c in visible]
            self.by = "visible"
        if len(cands) <= keep:
            return cands
        focus = self._focus(cands)
        if focus and len(focus) >= keep:
            cands = focus
            self.by = "pointed at"
        if len(cands) <= keep or desc.demonstrative and focus:
            return cands
        if keep == 1:
            mentioned = self.context.last_mentioned(among=cands, limit=RECENT_SENTENCES)
            if mentioned and not desc.other:
                self.by = "last mentioned"
                return [mentioned]
        return cands

    # ---------------------------------------------------------- failures and learning
    def _not_found(self, group: NominalGroup, desc: _Desc) -> NotFound:
        """Why nothing matches ("I don't know any red bottle.")."""
        noun = group.noun or "thing"
        if self.vocab.pronoun_class(noun) == "substitute":
            noun = self.context.last_noun or "one"
        adjectives = tuple(a for a, _ in group.adjectives if not self.vocab.is_other(a) and not self.vocab.is_same(a))
        return NotFound(noun, adjectives, other=desc.other)

    def _create(self, group: NominalGroup, desc: _Desc) -> Grounding:
        """"Learn that ...": an unknown group becomes a new individual with its description."""
        noun = (group.noun or "thing").lower()
        cls = desc.cls
        facts: list[Statement] = []
        if cls is None and noun and self.vocab.pronoun_class(noun) is None and is_word_name(noun.replace(" ", "_")):
            cls = camel_case(noun)
            facts.append(Statement(cls, "rdf:type", "owl:Class"))
        new = new_id(noun.replace(" ", "_"))
        for p in desc.patterns:
            if p.o == "owl:Thing" or p.variables[1:]:
                continue
            facts.append(p.bind(desc.var, new))
        typed = Statement(new, "rdf:type", cls) if cls else None
        if typed and typed not in facts:
            facts.insert(0, typed)
        facts = [f for f in facts if not f.variables]
        return self._ref(group, (new,), cls, facts=facts)

    def _class_of(self, ident: str) -> Optional[str]:
        """The most specific class of an individual (for "one")."""
        classes = self.k.classes_of(ident, direct=True)
        return sorted(classes)[0] if classes else None


def merge_answer(original: NominalGroup, answer: NominalGroup, vocab: Vocabulary) -> NominalGroup:
    """Merge a clarification answer into the group it clarifies ("the banana" + "the green one")."""
    noun = original.noun
    kind = vocab.pronoun_class(answer.noun)
    proper = original.proper
    if answer.noun and kind not in ("substitute", "demonstrative", "anaphoric") and not answer.pronoun:
        noun, proper = answer.noun, answer.proper
    adjectives = tuple(dict.fromkeys(original.adjectives + answer.adjectives))
    det = answer.det if (answer.det or "").lower() in vocab.demonstrative_determiners else original.det
    if answer.pronoun and kind == "demonstrative":
        det = answer.noun.lower()
    return replace(original, noun=noun, proper=proper, det=det, adjectives=adjectives,
                   complements=original.complements + answer.complements,
                   relatives=original.relatives + answer.relatives,
                   ordinal=answer.ordinal or original.ordinal)
