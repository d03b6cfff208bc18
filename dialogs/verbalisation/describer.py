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


class Lexical(Protocol):
    """What the verbaliser may ask about KB terms (answers come from the speaker's model, then the robot's)."""

    speaker: str
    robot: str

    def label(self, term: str) -> Optional[str]: ...
    def direct_classes(self, term: str) -> list[str]: ...
    def superclasses(self, cls: str) -> list[str]: ...
    def find_class(self, noun: str) -> Optional[str]: ...
    def values(self, term: str, predicate: str) -> list: ...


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

    def names(self, ids: Sequence[str], conjunction: str = "and", role: str = "object") -> str:
        """Several individuals: "the banana and Jido-E"; namesakes told apart ("the blue bottle and the red bottle").

        More than ``list_cap`` of them are counted, with a few examples, instead of listed."""
        cap = self.en.phrases.list_cap
        ids = list(ids)
        if len(ids) > cap:
            examples = self.names(ids[:3], "and", role)
            return f"{self.en.number(len(ids))} things, among them {examples}"
        plain = [self.name(i, role) for i in ids]
        said = list(plain)
        for i, text in enumerate(plain):
            namesakes = [ids[j] for j, t in enumerate(plain) if t == text]
            if len(namesakes) > 1 and text.startswith("the "):
                feature = self.own_feature(ids[i], namesakes)
                if feature:
                    said[i] = f"the {feature} {text[4:]}"
        return join(said, conjunction)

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

    def fact(self, stmt, negative: bool = False, names: Optional[dict] = None) -> Optional[str]:
        """One statement as a clause: "the bottle is on the table", "I see the cup" (None when unspeakable);
        ``names``: how to say some of the terms ("the red pen")."""
        s, p, o = stmt
        subject = (names or {}).get(s) or self.name(s, "subject")
        be = "am" if s == self.k.robot else "are" if s == self.k.speaker else "is"
        be = be + " not" if negative else be
        if p == "rdf:type":
            return f"{subject} {be} {indefinite(self.class_name(o))}"
        where = self.en.location(p)
        if where:
            return f"{subject} {be} {where} {self.name(o)}"
        if p in self.en.features:
            return f"{subject} {be} {self.value(o)}"
        if self.en.is_relation(p):
            third = s not in (self.k.speaker, self.k.robot)
            verb = self.en.relation(p, third_person=third)
            if negative:
                verb = f"{'doesn' if third else 'don'}'t {self.en.relation(p, third_person=False)}"
            return f"{subject} {verb} {self.name(o)}"
        return None
