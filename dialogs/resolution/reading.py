"""Reading a sentence for grounding: which of its groups stand for what, and how to ground each.

For each kind of sentence (its intent and form, ``dialogs.forms``) the groups
that interpretation will use are grounded in reading order and kept on the
unit under their place in the sentence ("subject.0",
"verbs.0.direct_objects.1"): referents (``ground``), descriptions of what is
asked about (``describe``), classes of generic groups (``classify``) and the
features of adjective-only groups (``features``). Verbs of actions become
``Action``s with their role fillers. A group that cannot be grounded is kept
with its cause; an ambiguous one stops the reading (``AmbiguousGroup``).
"""

from __future__ import annotations

from dataclasses import replace
from typing import Optional

from action_library import ActionLibrary
from dialogs import forms
from dialogs.document import Action, EmptyGroup, Grounding, UnclearReference, Unit, UnknownConcept
from dialogs.gateway import singular
from dialogs.language.vocabulary import Vocabulary
from dialogs.parser.model import IndirectComplement, NominalGroup, Sentence, VerbalGroup
from dialogs.resolution.nominal import AmbiguousGroup, Resolver, Ungrounded
from dialogs.resolution.verbal import ground_action
from dialogs.statements import camel_case, is_word_name

ME = NominalGroup(noun="me", pronoun=True)
OWNER = "belongsTo"          # "my cup", "the cup is mine" (thesis 5.3.1)


def nouns_of(sentence: Sentence, vocab: Vocabulary) -> tuple[str, ...]:
    """The nouns the sentence names itself ("it is not on *the sofa*": "it" is not the sofa)."""
    groups = list(sentence.subject)
    for vg in sentence.verbs:
        groups += list(vg.direct_objects) + [g for ic in vg.indirect for g in ic.groups]
    return tuple(g.noun for g in groups if g.noun and not g.pronoun and not vocab.pronoun_class(g.noun))


def prepositional_verb(vg: VerbalGroup, library: ActionLibrary) -> VerbalGroup:
    """"look for the keys": a verb and preposition the action library knows together ("look for" = find)
    take the preposition's group as their object."""
    if vg.direct_objects or library.lookup(vg.verb or "") is None and not vg.indirect:
        return vg
    for ic in vg.indirect:
        joined = f"{vg.verb} {ic.prep}" if ic.prep else None
        if joined and ic.groups and library.lookup(joined) is not None:
            return replace(vg, verb=joined, direct_objects=ic.groups,
                           indirect=tuple(x for x in vg.indirect if x is not ic))
    return vg


def to_speaker(verb: str, objects) -> VerbalGroup:
    """"<verb> me <objects>": an order whose recipient is the speaker."""
    return VerbalGroup(verb=verb, tense="imperative", direct_objects=tuple(objects),
                       indirect=(IndirectComplement(prep=None, groups=(ME,)),))


class Reader:
    """Grounds the groups of one unit that its interpretation needs (reads only)."""

    def __init__(self, unit: Unit, resolver: Resolver, vocab: Vocabulary, library: ActionLibrary,
                 resuming: bool = False):
        self.unit = unit
        self.r = resolver
        self.vocab = vocab
        self.library = library
        self.resuming = resuming        # a clarification answered: keep what was grounded before

    # ------------------------------------------------------------ grounding one group
    def keep(self, key: str, grounding: Grounding) -> Grounding:
        self.unit.groundings[key] = grounding
        return grounding

    def ground(self, key: str, group: NominalGroup, exclude: tuple = (), extra: tuple = ()) -> Grounding:
        """The referent of a group, kept at ``key`` (its cause when it has none)."""
        try:
            return self.referent(key, group, extra, exclude=exclude)
        except Ungrounded as e:
            return self.keep(key, Grounding(group=group, cause=e.cause))

    def referent(self, key: str, group: NominalGroup, extra: tuple = (), ranges: tuple = (),
                 exclude: tuple = ()) -> Grounding:
        """The referent of a group, kept at ``key``; raises Ungrounded, or AmbiguousGroup naming the key.

        After a clarification, the groups grounded before the ambiguous one are kept as they were."""
        kept = self.unit.groundings.get(key)
        if self.resuming and kept is not None and kept.ok and kept.group == group and kept.ids:
            self.r.current.extend(i for i in kept.ids if i not in self.r.current)
            return kept
        resolver = self.r.with_exclude(exclude) if exclude else self.r
        try:
            return self.keep(key, resolver.ground(group, extra=extra, ranges=ranges))
        except AmbiguousGroup as amb:
            amb.key = key
            raise

    def describe(self, key: str, group: NominalGroup, var: str = "?x") -> Grounding:
        """A description of what the group says ("which *box*", "a cup on the table")."""
        try:
            desc = self.r.describe(group, var)
        except Ungrounded as e:
            return self.keep(key, Grounding(group=group, cause=e.cause))
        return self.keep(key, Grounding(group=group, cls=desc.cls, description=desc))

    def classify(self, key: str, group: NominalGroup, create: bool = False) -> Grounding:
        """The class a noun names; an unknown noun becomes a new class when ``create``."""
        features = tuple(self.r.adjective(a) for a, _ in group.adjectives
                         if not self.vocab.is_other(a) and a.lower() not in self.vocab.special_adjectives["ordinal"])
        cls = self.r.noun_class(group)
        if cls:
            return self.keep(key, Grounding(group=group, cls=cls, features=features))
        noun = (group.noun or "").strip()
        if create and is_word_name(noun.replace(" ", "_")):
            return self.keep(key, Grounding(group=group, cls=camel_case(singular(noun)), by="new class",
                                            features=features))
        return self.keep(key, Grounding(group=group, cause=UnknownConcept(noun)))

    def features(self, key: str, group: NominalGroup) -> Grounding:
        """An adjective-only group ("blue", "big and heavy") as (predicate, value) pairs; a possessive without a
        noun ("Sofia's") says the owner."""
        g = self.keep(key, Grounding(group=group, features=tuple(self.r.adjective(a) for a, _ in group.adjectives)))
        return self.owner_of(key, group, g) if group.complements else g

    def action(self, key: str, vg: VerbalGroup, performer: Optional[str]) -> None:
        """A verb as an action with its roles; its complements are kept under their own keys."""
        vg = prepositional_verb(vg, self.library)
        try:
            self.unit.actions[key] = ground_action(
                vg, key, performer, self.referent, self.r.k, self.library,
                lambda noun: self.vocab.pronoun_class(noun) == "anaphoric", theme=self.vocab.theme_predicate,
                situation=self.vocab.situation_class)
        except Ungrounded as e:
            action = self.library.lookup(vg.verb) or self.library.unknown(vg.verb)
            cause = e.cause
            if isinstance(cause, EmptyGroup) and self.unit.sentence.type == "imperative":
                # "give me the": echo the order from the robot's side ("Give you what?")
                cause = EmptyGroup(vg.verb, tuple(g.noun for ic in vg.indirect if ic.prep is None
                                                  for g in ic.groups if g.pronoun and g.noun))
            self.unit.actions[key] = Action(action.concept, vg.verb, performer, negative=vg.negative, cause=cause)

    # ------------------------------------------------------------ copula complements
    def attributes(self, prefix: str, vg: VerbalGroup, exclude: tuple = (), generic: bool = False) -> None:
        """What "X is ..." says: features, classes, owners, other individuals, places (thesis 5.3.1)."""
        for i, obj in enumerate(vg.direct_objects):
            key = f"{prefix}.direct_objects.{i}"
            noun = (obj.noun or "").lower()
            if noun in self.vocab.possessive_pronouns:
                self.owned(key, obj, self.vocab.possessive_pronouns[noun])      # "mine", "his"
            elif not noun:
                self.features(key, obj)                      # "blue", "Sofia's"
            elif forms.is_wh(obj, self.vocab):
                self.describe(key, forms.strip_wh(obj, self.vocab))
            elif obj.proper or obj.pronoun or (forms.is_definite(obj, self.vocab) and not generic
                                               and not self.r.k.find_class(noun)):
                self.ground(key, obj, exclude)               # "Toto is Jerry", "you are me", "X is the toto"
            elif vg.negative and not generic and forms.is_definite(obj, self.vocab) and not self.possessed(obj) \
                    and self.ground(key, obj, exclude).ok:
                pass                                         # "the red cup is not the blue cup": another one
            else:
                g = self.classify(key, obj, create=self.unit.learn or generic)
                if g.ok and not generic and self.possessed(obj):
                    self.owner_of(key, obj, g)               # "this is my glass", "that is Tom's cup"
        self.places(prefix, vg, exclude)

    def places(self, prefix: str, vg: VerbalGroup, exclude: tuple = ()) -> None:
        """The groups of the copula's location complements; a relational noun ("on my left") is a place."""
        for j, ic in enumerate(vg.indirect):
            predicate = self.vocab.place_predicate(ic.prep, ic.groups)
            if not predicate:
                continue
            for i, g in enumerate(ic.groups):
                key = f"{prefix}.indirect.{j}.groups.{i}"
                try:
                    place = self.r.place(g)
                except Ungrounded as e:
                    self.keep(key, Grounding(group=g, cause=e.cause))      # the anchor ("Tom's left")
                    continue
                except AmbiguousGroup as amb:
                    amb.key = key
                    raise
                if place is not None:
                    self.keep(key, Grounding(group=g, ids=place.ids, place=place))
                    continue
                anchor = self.ground(key, g, exclude)
                if anchor.ok and len(anchor.ids) == 1 and predicate in self.vocab.relational_nouns.values():
                    # "behind the fridge", "in front of me": the place individual there, if the scene has one
                    self.keep(key, replace(anchor, place=self.r.place_at(predicate, anchor.id)))

    def asserted(self, vg: VerbalGroup) -> tuple[str, ...]:
        """Predicates a copula asserts, so that disambiguation never asks about them."""
        preds = [self.r.adjective(a)[0] for o in vg.direct_objects if not o.noun for a, _ in o.adjectives]
        preds += [p for p in (self.vocab.place_predicate(ic.prep, ic.groups) for ic in vg.indirect) if p]
        preds += [p for ic in vg.indirect for g in ic.groups for p in (self.vocab.relational_noun(g),) if p]
        if any(o.det in self.vocab.possessive_determiners or o.complements for o in vg.direct_objects):
            preds.append(OWNER)
        return tuple(dict.fromkeys(preds))

    # ------------------------------------------------------------ possession
    def possessed(self, group: NominalGroup) -> bool:
        """Does the group say whose it is ("my cup", "Tom's cup")?"""
        return bool(self.vocab.possessive_determiners.get((group.det or "").lower()) or group.complements)

    def owner_of(self, key: str, group: NominalGroup, g: Grounding) -> Grounding:
        """Add to what a copula's object says (its class, its features) who owns it: the possessive determiner's
        owner or the noun complement ("Tom's")."""
        kind = self.vocab.possessive_determiners.get((group.det or "").lower())
        if kind:
            owner = self.r.owner(kind)
            if owner is None:
                return self.keep(key, replace(g, cause=UnclearReference(group.det or "")))
            return self.keep(key, replace(g, features=g.features + ((OWNER, owner),)))
        owners = []
        for n, c in enumerate(group.complements):
            o = self.ground(f"{key}.complements.{n}", c)
            if not o.ok:
                return self.keep(key, replace(g, cause=o.cause))
            owners += [(OWNER, i) for i in o.ids]
        return self.keep(key, replace(g, features=g.features + tuple(owners)))

    def owned(self, key: str, group: NominalGroup, kind: str) -> Grounding:
        """"the tape is mine", "the cup is his": the owner a possessive pronoun stands for."""
        owner = self.r.owner(kind)
        if owner is None:
            return self.keep(key, Grounding(group=group, cause=UnclearReference(group.noun or "")))
        return self.keep(key, Grounding(group=group, features=((OWNER, owner),)))

    # ------------------------------------------------------------ by intent
    def read(self, intent: str, sentence: Sentence, prefix: str = "") -> None:
        """Ground what a sentence of this intent needs (``prefix`` for subordinates: "verbs.0.subordinates.1.")."""
        self.r.named_nouns = nouns_of(sentence, self.vocab)
        reader = {"information": self.information, "desire": self.desire, "question": self.question,
                  "polar": self.polar, "learn": self.learning}.get(intent)
        if reader:
            reader(sentence, prefix)

    def learning(self, sentence: Sentence, prefix: str) -> None:
        """"learn that ...", "remember that I want ...": each subordinate, new concepts allowed."""
        self.unit.learn = self.r.learn = True
        for n, sub in enumerate(sentence.verbs[0].subordinates):
            kind = "desire" if forms.intent(sub, self.vocab) == "desire" else "information"
            self.read(kind, sub, f"{prefix}verbs.0.subordinates.{n}.")

    def information(self, sentence: Sentence, prefix: str) -> None:
        """Statements: copulas, relations, events."""
        for j, vg in enumerate(sentence.verbs):
            key = f"{prefix}verbs.{j}"
            verb = (vg.verb or "").lower()
            if verb == forms.COPULA:
                self.copula(sentence, vg, key, prefix)
            elif verb in self.vocab.relation_verbs:
                self.subjects(sentence, prefix)
                self.relation_objects(vg, key)
            elif vg.passive:
                self.passive(sentence, vg, key, prefix)
            else:
                for i, s in enumerate(sentence.subject):
                    performer = self.ground(f"{prefix}subject.{i}", s)
                    if performer.ok:
                        self.action(f"{key}.{i}", vg, performer.id)

    def passive(self, sentence: Sentence, vg: VerbalGroup, key: str, prefix: str) -> None:
        """"the cup was taken by Tom": the subject is what the action acts on; "by" says who performs it
        (nobody said: left open)."""
        agent = next((ic for ic in vg.indirect if (ic.prep or "").lower() in self.vocab.agent_prepositions
                      and ic.groups), None)
        performer = None
        if agent is not None:
            g = self.ground(f"{key}.agent", agent.groups[0])
            performer = g.id if g.ok else None
        active = replace(vg, passive=False, direct_objects=tuple(sentence.subject) + vg.direct_objects,
                         indirect=tuple(ic for ic in vg.indirect if ic is not agent))
        self.action(f"{key}.0", active, performer)

    def copula(self, sentence: Sentence, vg: VerbalGroup, key: str, prefix: str) -> None:
        if forms.generic_copula(sentence, vg, self.vocab):
            vg = self.nouns_for_class_adjectives(vg)
            self.unit.actions.pop(key, None)
            if any(o.noun for o in vg.direct_objects):
                for i, g in enumerate(sentence.subject):
                    self.classify(f"{prefix}subject.{i}", g, create=True)
                self.attributes(key, vg, generic=True)
                return
        if forms.existential(sentence, vg, self.vocab):
            for i, g in enumerate(sentence.subject):
                self.describe(f"{prefix}subject.{i}", g, "?obj")
            self.attributes(key, vg)
            return
        exclude = self.asserted(vg)
        self.subjects(sentence, prefix, exclude)
        self.attributes(key, vg, exclude)

    def nouns_for_class_adjectives(self, vg: VerbalGroup) -> VerbalGroup:
        """"mugs are tableware": a lone "adjective" that names a class (not a feature value) is a noun."""
        objects = []
        for obj in vg.direct_objects:
            if not obj.noun and len(obj.adjectives) == 1:
                adj = obj.adjectives[0][0]
                is_value = any(kind == "instance" for _, kind in self.r.k.lookup_any(adj))
                if not is_value and self.r.k.find_class(adj):
                    obj = replace(obj, noun=adj, adjectives=(), quantifier="all")
            objects.append(obj)
        return replace(vg, direct_objects=tuple(objects))

    def subjects(self, sentence: Sentence, prefix: str, exclude: tuple = ()) -> None:
        for i, g in enumerate(sentence.subject):
            self.ground(f"{prefix}subject.{i}", g, exclude)

    def relation_objects(self, vg: VerbalGroup, key: str) -> None:
        for i, g in enumerate(vg.direct_objects):
            self.ground(f"{key}.direct_objects.{i}", g)
        for j, ic in enumerate(vg.indirect):
            for i, g in enumerate(ic.groups):
                self.ground(f"{key}.indirect.{j}.groups.{i}", g)

    # ------------------------------------------------------------ desires (thesis 5.3.2)
    def desire(self, sentence: Sentence, prefix: str) -> None:
        """Orders and requests: the actions the speaker desires, with their roles."""
        vocab, k = self.vocab, self.r.k
        if not sentence.verbs and sentence.subject:
            # "juice please": the robot gives the things to the speaker
            self.action(f"{prefix}order", to_speaker(vocab.goal_object_action, sentence.subject), k.robot)
            return
        wanted = forms.speaker_request(sentence, vocab)
        if wanted:
            # "can I have the wine?": the robot gives it to the speaker
            self.action(f"{prefix}order", to_speaker(wanted, sentence.verbs[0].direct_objects), k.robot)
            return
        for j, vg in enumerate(sentence.verbs):
            key = f"{prefix}verbs.{j}"
            if sentence.type == "statement" and forms.is_goal(vg, vocab):
                self.goal(sentence, vg, key, prefix)
                continue
            performer = k.robot
            if sentence.type in ("yes_no_question", "statement") and sentence.subject:
                # "can you give me...": the subject performs; a name before "you" is a vocative
                robotic = [i for i, g in enumerate(sentence.subject) if vocab.pronoun_class(g.noun) == "robot"]
                i = robotic[0] if robotic else 0
                g = self.ground(f"{prefix}subject.{i}", sentence.subject[i])
                if not g.ok:
                    continue
                performer = g.id
            self.action(key, vg, performer)

    def goal(self, sentence: Sentence, vg: VerbalGroup, key: str, prefix: str) -> None:
        """"I want you to give me the bottle", "I want to sand it", "I want the juice", "Tom wants the box"."""
        k = self.r.k
        desirer = self.ground(f"{prefix}subject.0", sentence.subject[0]) if sentence.subject else None
        who = desirer.id if desirer is not None and desirer.ok else k.speaker
        if vg.secondary:
            performer = who
            if vg.direct_objects:
                g = self.ground(f"{key}.direct_objects.0", vg.direct_objects[0])
                performer = g.id if g.ok else who
            for m, sec in enumerate(vg.secondary):
                self.action(f"{key}.secondary.{m}", sec, performer)
            return
        # "I want the juice": a situation where the desirer receives it; who brings it about is left open
        receiver = sentence.subject[0] if sentence.subject else ME
        wanted = VerbalGroup(verb=self.vocab.goal_object_action, tense="imperative", direct_objects=vg.direct_objects,
                             indirect=(IndirectComplement(prep=None, groups=(receiver,)),))
        self.action(f"{key}.goal", wanted, None)

    # ------------------------------------------------------------ questions (thesis 5.3.3)
    def question(self, sentence: Sentence, prefix: str) -> None:
        """w-questions: what each form asks about."""
        vocab = self.vocab
        vg = sentence.verbs[0] if sentence.verbs else VerbalGroup(verb=forms.COPULA)
        form = forms.question_form(sentence, vocab)
        self.unit.form = form
        key = f"{prefix}verbs.0"
        if form == "where":
            for i, g in enumerate(sentence.subject):
                self.ground(f"{prefix}subject.{i}", forms.located(g, vg, vocab))
        elif form == "feature":
            predicate = vocab.feature_aims[(sentence.aim or "").lower()]
            if sentence.subject:
                self.ground(f"{prefix}subject.0", forms.located(sentence.subject[0], vg, vocab), exclude=(predicate,))
        elif form == "count":
            self.count(sentence, vg, key, prefix)
        elif form == "owner":
            self.owner(sentence, vg, key, prefix)
        elif form == "stranded":
            self.stranded(sentence, vg, key, prefix)
        elif form == "located":
            target = forms.identity_target(sentence, vg, vocab)
            if target:
                self.ground(target[0], forms.located(target[1], vg, vocab))
        elif form == "there":
            self.places(key, vg)
            self.described(sentence, prefix)
            for i, g in enumerate(sentence.subject):
                if not g.noun and g.adjectives:
                    self.features(f"{prefix}subject.{i}", g)      # "what is hot and on the counter?"
        elif form == "which":
            self.described(sentence, prefix)
            self.attributes(key, vg)
        elif form == "identity":
            self.identity(sentence, vg)
        elif form == "featured":
            key, group = forms.identity_target(sentence, vg, vocab)
            word = group.adjectives[0][0] if len(group.adjectives) == 1 else ""
            if (sentence.aim or "").lower() == "person" and word and self.r.k.find_instances_named(word):
                # "who is carl": a lower-case name the tagger took for an adjective
                self.unit.form = "identity"
                self.ground(key, replace(group, noun=word, adjectives=()))
            else:
                self.features(key, group)           # "what is orange?": the things that are
        elif form == "relation":
            self.relation_question(sentence, vg, key, prefix)
        elif form in ("action", "doings"):
            self.situation(sentence, vg, key, prefix)
        elif form == "asked":
            self.subjects(sentence, prefix)

    def described(self, sentence: Sentence, prefix: str) -> None:
        """The questioned group's own description ("which *tape* is on the table?")."""
        for i, g in enumerate(sentence.subject):
            if forms.is_wh(g, self.vocab) and g.noun and g.noun.lower() not in self.vocab.wh_words:
                self.describe(f"{prefix}subject.{i}", forms.strip_wh(g, self.vocab))

    def identity(self, sentence: Sentence, vg: VerbalGroup) -> None:
        """"what is this?", "who is Tom?", "what is a teacup?" (a definition)."""
        target = forms.identity_target(sentence, vg, self.vocab)
        if target is None:
            return
        key, group = target
        if (forms.is_indefinite(group, self.vocab) or forms.is_generic(group)) and group.noun \
                and self.r.k.find_class(group.noun):
            self.classify(key, group)
        else:
            self.ground(key, group)

    def count(self, sentence: Sentence, vg: VerbalGroup, key: str, prefix: str) -> None:
        """"how many bottles are on the table?", "how many cups do you see?"."""
        counted = next(((f"{prefix}subject.{i}", g) for i, g in enumerate(sentence.subject)
                        if g.noun and self.vocab.pronoun_class(g.noun) not in ("speaker", "robot")), None) or \
            next(((f"{key}.direct_objects.{i}", g) for i, g in enumerate(vg.direct_objects)
                  if g.noun and self.vocab.pronoun_class(g.noun) not in ("speaker", "robot")), None)
        if counted is None:
            return
        self.describe(counted[0], forms.strip_wh(counted[1], self.vocab))
        self.places(key, vg)
        if self.vocab.relation_verbs.get((vg.verb or "").lower()):
            for i, g in enumerate(sentence.subject):
                if f"{prefix}subject.{i}" != counted[0]:
                    self.ground(f"{prefix}subject.{i}", g)
                    break

    def owner(self, sentence: Sentence, vg: VerbalGroup, key: str, prefix: str) -> None:
        """"whose tape is it?", "whose tape is on the table?"."""
        for where, groups in ((f"{prefix}subject", sentence.subject), (f"{key}.direct_objects", vg.direct_objects)):
            for i, g in enumerate(groups):
                if not forms.is_wh(g, self.vocab):
                    self.ground(f"{where}.{i}", g)
                    return
        wh = next((g for g in tuple(sentence.subject) + tuple(vg.direct_objects)
                   if g.noun and g.noun.lower() not in self.vocab.wh_words), None)
        if wh is not None:
            target = replace(wh, det="the", relatives=wh.relatives + ((Sentence(type="statement", verbs=(
                VerbalGroup(verb=forms.COPULA, indirect=vg.indirect),)),) if vg.indirect else ()))
            self.ground(f"{prefix}owned", target)

    def stranded(self, sentence: Sentence, vg: VerbalGroup, key: str, prefix: str) -> None:
        """"what is the toolbox on?", "which box is the tape in?"."""
        preds = tuple(p for p in (self.vocab.preposition_predicate(ic.prep) for ic in vg.indirect if not ic.groups) if p)
        for where, groups in ((f"{prefix}subject", sentence.subject), (f"{key}.direct_objects", vg.direct_objects)):
            hit = next((i for i, g in enumerate(groups) if not forms.is_wh(g, self.vocab)), None)
            if hit is not None:
                self.ground(f"{where}.{hit}", groups[hit], exclude=preds)
                break
        self.described(sentence, prefix)
        self.places(key, vg)

    def relation_question(self, sentence: Sentence, vg: VerbalGroup, key: str, prefix: str) -> None:
        """"what do you see?", "who sees the bottle?", "which tape does Tom see?", "which bottles can I see?",
        "what do you know about the box?": the perceiver or knower, what describes the asked things, the rest."""
        vocab = self.vocab
        subj = next((i for i, g in enumerate(sentence.subject) if not forms.is_wh(g, vocab)), None)
        if subj is not None:
            self.ground(f"{prefix}subject.{subj}", sentence.subject[subj])
        objects = [(f"{key}.direct_objects.{i}", g) for i, g in enumerate(vg.direct_objects)]
        objects += [(f"{key}.indirect.{j}.groups.{i}", g) for j, ic in enumerate(vg.indirect)
                    for i, g in enumerate(ic.groups)]
        asked = subj is not None and (sentence.aim or "") in ("choice", "thing")
        for k, g in objects:
            if forms.is_wh(g, vocab):
                if g.noun and g.noun.lower() not in vocab.wh_words:
                    self.describe(k, forms.strip_wh(g, vocab))      # "which tape does Tom see?"
            elif asked and not g.det and not g.proper and not g.pronoun and ".direct_objects." in k:
                self.describe(k, forms.strip_wh(g, vocab))          # "which bottles can I see?" (no determiner)
            else:
                self.ground(k, g)

    def situation(self, sentence: Sentence, vg: VerbalGroup, key: str, prefix: str) -> None:
        """"who gave the atlas to Lena?", "did you take the dictionary?", "what did you do?": the groups that
        describe an action of the KB (the questioned ones described, if they say what they are)."""
        for i, g in enumerate(sentence.subject):
            if not forms.is_wh(g, self.vocab):
                self.ground(f"{prefix}subject.{i}", g)
        groups = [(f"{key}.direct_objects.{i}", g) for i, g in enumerate(vg.direct_objects)]
        groups += [(f"{key}.indirect.{j}.groups.{i}", g) for j, ic in enumerate(vg.indirect)
                   for i, g in enumerate(ic.groups)]
        for k, g in groups:
            if not forms.is_wh(g, self.vocab):
                self.ground(k, g)
            elif g.noun and g.noun.lower() not in self.vocab.wh_words:
                self.describe(k, forms.strip_wh(g, self.vocab))        # "which book did Marco give?"

    # ------------------------------------------------------------ polar questions
    def polar(self, sentence: Sentence, prefix: str) -> None:
        """Yes/no questions: the facts they ask about."""
        vocab = self.vocab
        vg = sentence.verbs[0] if sentence.verbs else VerbalGroup(verb=forms.COPULA)
        key = f"{prefix}verbs.0"
        verb = (vg.verb or forms.COPULA).lower()
        if verb == forms.COPULA and not sentence.subject and len(vg.direct_objects) == 1 \
                and forms.is_indefinite(vg.direct_objects[0], vocab) and forms.locations(vg, vocab):
            # "is anything behind the sofa?": the indefinite object is the subject
            vg = replace(vg, direct_objects=())
            self.unit.sentence = sentence = replace(sentence, subject=sentence.verbs[0].direct_objects,
                                                    verbs=(vg,) + tuple(sentence.verbs[1:]))
        if verb == forms.COPULA and sentence.subject:
            first = sentence.subject[0]
            if forms.is_generic(first) and vg.direct_objects and vg.direct_objects[0].noun:
                self.unit.form = "taxonomy"          # "are bananas fruits?"
                self.classify(f"{prefix}subject.0", first)
                self.classify(f"{key}.direct_objects.0", vg.direct_objects[0])
                return
            if forms.is_indefinite(first, vocab) and first.noun and not any(o.noun for o in vg.direct_objects):
                self.unit.form = "existential"       # "is there a bottle on the table?"
                self.describe(f"{prefix}subject.0", first)
                self.attributes(key, vg)
                return
            self.unit.form = "copula"
            subjects = list(sentence.subject)
            if vg.direct_objects and forms.locations(vg, vocab):
                # "are the cups on the table red?": the place says which cups, the attribute is asked
                subjects = [forms.located(g, vg, vocab) for g in subjects]
                vg = forms.without_locations(vg, vocab)
            exclude = self.asserted(vg)
            for i, g in enumerate(subjects):
                self.ground(f"{prefix}subject.{i}", g, exclude)
            self.attributes(key, vg, exclude)
            return
        if verb in vocab.relation_verbs:
            self.unit.form = "relation"
            self.subjects(sentence, prefix)
            for i, g in enumerate(vg.direct_objects):
                if forms.is_indefinite(g, vocab) and vocab.relation_verbs[verb] != vocab.knowing_predicate:
                    self.describe(f"{key}.direct_objects.{i}", g)       # "do you see a mug?", "anything"
                else:
                    self.ground(f"{key}.direct_objects.{i}", g)
            for j, ic in enumerate(vg.indirect):
                for i, g in enumerate(ic.groups):
                    self.ground(f"{key}.indirect.{j}.groups.{i}", g)
        else:
            self.unit.form = "action"              # "did you take the dictionary?"
            self.situation(sentence, vg, key, prefix)

