"""Naming KB individuals and classes for the speaker (never an internal id when a name exists).

``Describer`` names things from the speaker's point of view: the speaker is
"you", the robot is "I"/"me", a labelled individual is its label ("Jido-E"),
anything else "the" + the label of its most specific class ("the video tape").
What it knows of a thing comes through the narrow ``Lexical`` protocol (labels,
classes, feature values), which the KB gateway implements and tests can fill
from a dict, so verbalisation is tested without a KB.
"""

from __future__ import annotations

import re
from typing import Optional, Protocol, Sequence

from dialogs.parser.model import NominalGroup
from dialogs.statements import is_generated
from dialogs.verbalisation.english import English, indefinite, join, words_of


_BE_CLAUSE = re.compile(r"(.+? (?:is|are|am)(?: not)? )(.+)")


class Lexical(Protocol):
    """What the verbaliser may ask about KB terms (answers come from the speaker's model, then the robot's)."""

    speaker: str
    robot: str

    def label(self, term: str) -> Optional[str]: ...
    def direct_classes(self, term: str) -> list[str]: ...
    def superclasses(self, cls: str) -> list[str]: ...
    def find_class(self, noun: str) -> Optional[str]: ...
    def values(self, term: str, predicate: str) -> list: ...
    def instances(self, cls: str) -> list[str]: ...


class Describer:
    """Names KB individuals and classes for the speaker."""

    def __init__(self, lexical: Lexical, english: English, substitutes: frozenset = frozenset(),
                 demonstratives: frozenset = frozenset(), location_predicates: Sequence[str] = ()):
        self.k = lexical
        self.en = english
        self.substitutes = substitutes          # nouns that say nothing of the thing ("one", "thing")
        self.demonstratives = demonstratives    # "this", "that": a gesture made it clear
        self.location_predicates = tuple(location_predicates)   # where things are, most specific first

    def class_name(self, cls: Optional[str]) -> str:
        """A class as a common noun: its label, or its id split into words."""
        if not cls:
            return "thing"
        name = self.k.label(cls) or words_of(cls.split(":")[-1])
        return name if name.isupper() else name.lower()

    def most_specific_class(self, ident: str) -> Optional[str]:
        """The most specific speakable class of an individual."""
        hidden = self.en.phrases.unspeakable_classes
        classes = [c for c in self.k.direct_classes(ident) if c not in hidden]
        return sorted(classes)[0] if classes else None

    def name(self, ident, role: str = "object", definite: bool = True) -> str:
        """"you", "me"/"I", "Jido-E", "the video tape" (role: subject|object|possessive)."""
        if ident == self.k.speaker:
            return {"subject": "you", "object": "you", "possessive": "your"}[role]
        if ident == self.k.robot:
            return {"subject": "I", "object": "me", "possessive": "my"}[role]
        if isinstance(ident, bool):
            return "yes" if ident else "no"
        if not isinstance(ident, str):
            return str(ident)
        lab = self.k.label(ident)
        if lab:
            # "Jido-E" is a name; a lower-case label ("cardboard box") is a common noun and takes "the"
            return lab if not lab[:1].islower() else (f"the {lab}" if definite else indefinite(lab))
        named_after = self.k.find_class(re.sub(r"[\d_ ]+$", "", words_of(ident)).strip() or ident) \
            if not is_generated(ident) else None
        specific = self.most_specific_class(ident)
        if specific is None or specific in self.en.phrases.vague_place_classes:
            if is_generated(ident):
                return "something"              # "X is not on Y": X is on something else
            place = self.place_of(ident)
            if place:
                return place                    # "your left", "the back of the oven"
        cls = specific if specific and (not named_after or specific == named_after
                                         or named_after in self.k.superclasses(specific)) else named_after
        if cls:
            noun = self.class_name(cls)
            return f"the {noun}" if definite else indefinite(noun)
        return "something" if is_generated(ident) else (words_of(ident) or ident)

    def place_of(self, ident: str) -> Optional[str]:
        """A place individual by its relation to an anchor ("your left", "the back of the oven"), or None."""
        for predicate, noun in self.en.phrases.places.items():
            anchors = [a for a in self.k.values(ident, predicate) if a != ident]
            if anchors:
                return self.place(noun, anchors[0])
        return None

    def place(self, noun: str, anchor: str) -> str:
        """A relational place from the robot's side: "your left", "my right", "Tom's left", "the back of the box"."""
        if anchor in (self.k.speaker, self.k.robot):
            return f"{self.name(anchor, 'possessive')} {noun}"
        return f"the {noun} of {self.name(anchor)}"

    def names(self, ids: Sequence[str], conjunction: str = "and", role: str = "object",
              among: Sequence[str] = ()) -> str:
        """Several individuals: "the banana and Jido-E"; namesakes told apart ("the blue bottle and the red bottle"),
        also from the others ``among`` which they were chosen ("the green binder", of two binders).

        More than ``list_cap`` of them are counted, with a few examples, instead of listed."""
        cap = self.en.phrases.list_cap
        ids = list(ids)
        if len(ids) > cap:
            examples = self.names(ids[:3], "and", role)
            return f"{self.en.number(len(ids))} things, among them {examples}"
        plain = [self.name(i, role) for i in ids]
        said = list(plain)
        others = [o for o in dict.fromkeys(among) if o not in ids]
        other_names = [self.name(o, role) for o in others]
        for i, text in enumerate(plain):
            namesakes = [ids[j] for j, t in enumerate(plain) if t == text] + \
                [others[j] for j, t in enumerate(other_names) if t == text]
            if len(namesakes) > 1 and text.startswith("the "):
                feature = self.own_feature(ids[i], namesakes)
                if feature:
                    said[i] = f"the {feature} {text[4:]}"
        # namesakes nothing tells apart are counted: "the toolbox and two wrenches"
        out: list[str] = []
        for text in said:
            same = said.count(text)
            if same > 1 and text.startswith("the "):
                if text not in out and f"{self.en.number(same)} {self.en.plural(text[4:])}" not in out:
                    out.append(f"{self.en.number(same)} {self.en.plural(text[4:])}")
            else:
                out.append(text)
        return join(out, conjunction)

    def kin(self, cls: Optional[str]) -> list[str]:
        """The things of a class, to tell one of them apart (none when there are too many to name them all)."""
        found = self.k.instances(cls) if cls else []
        return found if len(found) <= self.en.phrases.list_cap else []

    def apart(self, ids: Sequence[str], role: str = "object") -> str:
        """Things the robot answers with, each named apart from the others of its kind ("the red marker")."""
        ids = list(ids)
        if len(ids) > self.en.phrases.list_cap:
            return self.names(ids, role=role)
        kinds = dict.fromkeys(c for c in (self.most_specific_class(i) for i in ids if isinstance(i, str)) if c)
        return self.names(ids, role=role, among=[x for c in kinds for x in self.kin(c)])

    def distinct(self, ident, role: str = "object") -> str:
        """A thing named apart from the others of its kind in the speaker's world ("the red marker", when there
        are two markers), for things the robot names by itself rather than in the speaker's words."""
        if not isinstance(ident, str) or ident in (self.k.speaker, self.k.robot):
            return self.name(ident, role)
        return self.names([ident], role=role, among=self.kin(self.most_specific_class(ident)))

    def own_feature(self, ident: str, namesakes: Sequence[str], generic: bool = True) -> Optional[str]:
        """A feature value of ``ident`` that none of its namesakes has ("blue"); ``generic``: also the catch-all
        feature predicate (the last of the phrases' features, hasFeature: "broken")."""
        features = self.en.features if generic else self.en.features[:-1]
        for pred in features:
            mine = self.k.values(ident, pred)
            theirs = {v for o in namesakes if o != ident for v in self.k.values(o, pred)}
            own = [v for v in mine if v not in theirs]
            if own:
                return self.value(sorted(own, key=str)[0])
        return None

    def distinguished(self, ident: str, among: Sequence[str], group: Optional[NominalGroup] = None) -> str:
        """``ident`` named so that it stands out from the others of ``among`` ("the red stapler", "the novel",
        "Jido-E", "the calculator on the desk")."""
        others = [o for o in among if o != ident]
        plain = self.name(ident)
        if not plain.startswith("the ") or all(self.name(o) != plain for o in others):
            return plain                            # a label, or a class of its own
        feature = self.own_feature(ident, list(among), generic=False)
        if feature:
            return f"the {feature} {plain[4:]}"
        for pred in self.location_predicates:
            mine = self.k.values(ident, pred)
            theirs = {v for o in others for v in self.k.values(o, pred)}
            own = [v for v in mine if v not in theirs]
            where = self.en.location(pred)
            if own and where:
                return f"{plain} {where} {self.name(own[0])}"
        feature = self.own_feature(ident, list(among))          # "the broken calculator" as a last resort
        return f"the {feature} {plain[4:]}" if feature else plain

    def value(self, value) -> str:
        """A feature value or literal ("yellow", 3, true)."""
        if isinstance(value, bool):
            return "yes" if value else "no"
        if isinstance(value, (int, float)):
            return str(value)
        if not isinstance(value, str):
            return str(value)
        lab = self.k.label(value) if re.fullmatch(r"[\w\-]+", value) else None
        return lab or words_of(value)

    def group(self, group: NominalGroup, ident: Optional[str] = None, role: str = "object") -> str:
        """Repeat the speaker's own words for a group, from the robot's side ("my bottle" → "your bottle")."""
        if ident is not None and (ident in (self.k.speaker, self.k.robot) or group.pronoun or group.proper):
            return self.name(ident, role)
        noun = (group.noun or "").strip()
        if not noun or noun.lower() in self.substitutes and ident is not None:
            return self.name(ident, role) if ident is not None else "it"     # "the one", "the things"
        kind = self.most_specific_class(ident) if ident is not None and not self.k.find_class(noun) else None
        if kind and self.class_name(kind).endswith(" " + noun.lower()):
            noun = self.class_name(kind)            # "the first aid kit": the parser kept "aid kit" as the noun
        if ident is not None and not group.adjectives and not self.k.find_class(noun) \
                and noun.lower() not in self.en.phrases.places.values():
            # "jerry", "toto": a name typed in lower case; its label, else the name as a name
            if self.k.label(ident):
                return self.name(ident, role)
            return " ".join(w[:1].upper() + w[1:] for w in noun.split())
        det = (group.det or "the").lower()
        if ident is not None and det in self.demonstratives:
            return self.name(ident, role)       # "this box" was made clear by a gesture: say which
        det = self.en.swap(det)
        if det in self.en.phrases.neutral_determiners:
            det = "the"
        owner = group.complements[0] if group.complements and not group.det else None
        if owner is not None and owner.proper and owner.noun:
            det = f"{owner.noun}'s"             # "Tom's left", "Tom's cup"
        words = [det] + [a for a, _ in group.adjectives] + [noun]
        said = " ".join(w for w in words if w)
        typed = (group.text or "").split()
        if ident is None and typed and not set(said.split()[1:]) >= set(w.lower() for w in typed[1:]):
            # the words as typed say more ("the left hand side of the box"), from the robot's side
            return " ".join([det] + [self.en.swap(w) for w in typed[1:]])
        return said

    def fact(self, stmt, negative: bool = False, names: Optional[dict] = None, among: Sequence[str] = (),
             subjects: Sequence[str] = (), objects: Sequence[str] = ()) -> Optional[str]:
        """One statement as a clause: "the bottle is on the table", "I see the cup" (None when unspeakable).

        ``names``: how to say some of the terms ("the red pen", chosen by the context); ``subjects``: several
        subjects of the same fact ("the red mug and the white mug are on the counter"); ``among``: the other
        things of the sentence, from which namesakes are told apart ("the red mug")."""
        s, p, o = stmt
        names = names or {}
        subjects = list(subjects) or [s]
        subject = names[s] if subjects == [s] and s in names else self.names(subjects, role="subject", among=among)
        plural = len(subjects) > 1
        be = "are" if plural else "am" if s == self.k.robot else "are" if s == self.k.speaker else "is"
        be = be + " not" if negative else be
        objects = list(objects) or [o]
        thing = self.names(objects, among=list(among) + subjects) if isinstance(o, str) else self.name(o)
        if p == "rdf:type":
            kind = self.class_name(o)
            return f"{subject} {be} {self.en.plural(kind) if plural else indefinite(kind)}"
        where = self.en.location(p)
        if where:
            return f"{subject} {be} {where} {thing}"
        if p in self.en.features:
            return f"{subject} {be} {self.value(o)}"
        if self.en.is_relation(p):
            third = plural is False and s not in (self.k.speaker, self.k.robot)
            verb = self.en.relation(p, third_person=third)
            if negative:
                verb = f"{'doesn' if third else 'don'}'t {self.en.relation(p, third_person=False)}"
            return f"{subject} {verb} {thing}"
        return None

    def facts(self, facts: Sequence[tuple], among: Sequence[str] = (), apart: bool = False) -> list[str]:
        """(statement, negative) pairs as clauses, the facts that differ only by their subject said once, and
        namesakes told apart ("the red mug is on the left of the white mug"), also from those ``among`` (and,
        ``apart``, from all the things of their kinds)."""
        ids = [t for stmt, _ in facts for t in (stmt[0], stmt[2]) if isinstance(t, str)] + list(among)
        if apart:           # told apart from every other thing of their kinds ("the white mug")
            kinds = dict.fromkeys(c for c in (self.most_specific_class(x[2]) for x, _ in facts
                                              if isinstance(x[2], str) and not x[2].startswith('"')
                                              and (self.en.location(x[1]) or self.en.is_relation(x[1]))) if c)
            ids += [x for c in list(kinds)[:self.en.phrases.list_cap] for x in self.kin(c)]
        by_object: dict = {}
        for stmt, negative in facts:
            by_object.setdefault((stmt[1], stmt[2], negative), []).append(stmt)
        # facts left with one subject that differ only by their object: "I see the box and the toolbox"
        by_subject: dict = {}
        for (p, o, negative), stmts in by_object.items():
            subjects = tuple(dict.fromkeys(x[0] for x in stmts))
            key = (subjects, p, negative) if len(subjects) == 1 and p not in ("rdf:type",) and \
                isinstance(o, str) and (self.en.is_relation(p) or self.en.location(p)) else (subjects, p, o, negative)
            by_subject.setdefault(key, []).append(stmts[0])
        out: list[str] = []
        for key, stmts in by_subject.items():
            subjects, negative = list(key[0]), key[-1]
            objects = list(dict.fromkeys(x[2] for x in stmts))
            clause = self.fact(stmts[0], negative, among=ids, subjects=subjects,
                               objects=objects if len(objects) > 1 else ())
            if clause and clause not in out:
                out.append(clause)
        return self.merged(out)

    @staticmethod
    def merged(clauses: list[str]) -> list[str]:
        """"the cup is red", "the cup is on the table" → "the cup is red and on the table" (same subject, "be")."""
        out: list[tuple[Optional[str], list[str]]] = []
        for clause in clauses:
            m = _BE_CLAUSE.match(clause)
            if m and out and out[-1][0] == m.group(1):
                out[-1][1].append(m.group(2))
            else:
                out.append((m.group(1), [m.group(2)]) if m else (None, [clause]))
        return [prefix + join(parts) if prefix else parts[0] for prefix, parts in out]
