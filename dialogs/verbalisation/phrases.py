"""Noun phrases, lists and relations in English, from KB ids (never ids when a label exists).

``Describer`` names individuals from the speaker's point of view: the speaker
is "you", the robot is "I"/"me", a labelled individual is its label
("Jido-E"), anything else "the" + the label of its most specific class
("the video tape").
"""

from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path
from typing import Iterable, Optional, Sequence

import yaml

from dialogs.parser.model import NominalGroup

PHRASES_FILE = Path(__file__).with_name("phrases.yaml")
_WORDS = re.compile(r"(?<=[a-z0-9])(?=[A-Z])|_|-")


@lru_cache(maxsize=1)
@lru_cache(maxsize=1)
def phrases() -> dict:
    """The verbalisation data (phrases.yaml), read once (callers only read it)."""
    return yaml.safe_load(PHRASES_FILE.read_text(encoding="utf-8"))


def join(items: Iterable[str], conjunction: str = "and") -> str:
    """"a", "a and b", "a, b and c"."""
    items = [i for i in items if i]
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + f" {conjunction} " + items[-1]


def indefinite(noun: str) -> str:
    """"a banana", "an apple"."""
    return ("an " if noun[:1].lower() in "aeiou" else "a ") + noun


def plural(noun: str) -> str:
    """Plural of a noun phrase's head (last word)."""
    head, _, last = noun.rpartition(" ")
    table = phrases().get("plurals", {})
    if last in table:
        p = table[last]
    elif re.search(r"(s|x|z|ch|sh)$", last):
        p = last + "es"
    elif re.search(r"[^aeiou]y$", last):
        p = last[:-1] + "ies"
    else:
        p = last + "s"
    return f"{head} {p}".strip()


def number_word(n: int) -> str:
    """"two" for 2 (digits above twelve)."""
    words = phrases().get("numbers", [])
    return words[n] if 0 <= n < len(words) else str(n)


def capitalise(text: str) -> str:
    """First letter upper case."""
    return text[:1].upper() + text[1:] if text else text


def words_of(ident: str) -> str:
    """"VideoTape" → "video tape", "cardboard_box" → "cardboard box"."""
    return " ".join(w.lower() for w in _WORDS.split(str(ident)) if w)


def location_phrase(predicate: str) -> Optional[str]:
    """The preposition of a location predicate (isOn → "on")."""
    return phrases()["locations"].get(predicate)


def relation_verb(predicate: str, third_person: bool = True) -> str:
    """The verb of a relation predicate (sees → "sees" / "see")."""
    forms = phrases()["relations"].get(predicate)
    if not forms:
        w = words_of(predicate)
        return w if third_person else w
    return forms[0] if third_person else forms[1]


def feature_name(predicate: str) -> str:
    """What a feature predicate is called (hasColor → "colour")."""
    return phrases()["features"].get(predicate, words_of(predicate))


class Describer:
    """Names KB individuals and classes for the speaker."""

    def __init__(self, knowledge):
        self.k = knowledge

    def class_name(self, cls: Optional[str]) -> str:
        """A class as a common noun: its label, or its id split into words."""
        if not cls:
            return "thing"
        name = self.k.label(cls) or words_of(cls)
        return name if name.isupper() else name.lower()

    def most_specific_class(self, ident: str) -> Optional[str]:
        """The most specific class of an individual (speaker's model, else robot's)."""
        hidden = phrases()["unspeakable_classes"]
        classes = [c for c in self.k.classes_of(ident, direct=True) if c not in hidden]
        if not classes:
            classes = [c for c in self.k.classes_of(ident, direct=True, models=[self.k.robot]) if c not in hidden]
        return sorted(classes)[0] if classes else None

    def name(self, ident: str, role: str = "object", definite: bool = True) -> str:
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
        named_after = self.k.find_class(re.sub(r"[\d_ ]+$", "", words_of(ident)).strip() or ident)
        specific = self.most_specific_class(ident)
        cls = specific if specific and (not named_after or specific == named_after
                                         or named_after in self.k.superclasses(specific)) else named_after
        if cls:
            noun = self.class_name(cls)
            return f"the {noun}" if definite else indefinite(noun)
        return words_of(ident) or ident

    def names(self, ids: Sequence[str], conjunction: str = "and", role: str = "object") -> str:
        """Several individuals: "the banana and Jido-E"; namesakes told apart ("the blue bottle and the red bottle").

        More than ``list_cap`` of them are counted, with a few examples, instead of listed."""
        cap = phrases().get("list_cap", 10)
        if len(ids) > cap:
            examples = self.names(list(ids)[:3], "and", role)
            return f"{number_word(len(ids))} things, among them {examples}"
        plain = [self.name(i, role) for i in ids]
        said = list(plain)
        for i, text in enumerate(plain):
            namesakes = [ids[j] for j, t in enumerate(plain) if t == text]
            if len(namesakes) > 1 and text.startswith("the "):
                feature = self._own_feature(ids[i], namesakes)
                if feature:
                    said[i] = f"the {feature} {text[4:]}"
        return join(said, conjunction)

    def _own_feature(self, ident: str, namesakes: Sequence[str]) -> Optional[str]:
        """A feature value of ``ident`` that none of its namesakes has ("blue")."""
        for pred in phrases()["features"]:
            mine = self.k.find([f"{ident} {pred} ?v"], "?v")
            theirs = {v for o in namesakes if o != ident for v in self.k.find([f"{o} {pred} ?v"], "?v")}
            own = [v for v in mine if v not in theirs]
            if own:
                return self.value(sorted(own, key=str)[0])
        return None

    def value(self, value) -> str:
        """A feature value or literal ("yellow", 3, true)."""
        if isinstance(value, bool):
            return "yes" if value else "no"
        if isinstance(value, (int, float)):
            return str(value)
        lab = self.k.label(value) if isinstance(value, str) and re.fullmatch(r"[\w\-]+", value) else None
        return lab or words_of(value) if isinstance(value, str) else str(value)

    def group(self, group: NominalGroup, ident: Optional[str] = None, role: str = "object") -> str:
        """Repeat the speaker's own words for a group, from the robot's side ("my bottle" → "your bottle")."""
        if ident is not None and (ident in (self.k.speaker, self.k.robot) or group.pronoun or group.proper):
            return self.name(ident, role)
        noun = (group.noun or "").strip()
        if not noun or _stands_for_anything(noun) and ident is not None:
            return self.name(ident, role) if ident is not None else "it"     # "the one", "the things"
        if ident is not None and not group.adjectives and not self.k.find_class(noun):
            # "jerry", "toto": a name typed in lower case; its label, else the name as a name
            if ident in (self.k.speaker, self.k.robot) or self.k.label(ident):
                return self.name(ident, role)
            return " ".join(w[:1].upper() + w[1:] for w in noun.split())
        det = (group.det or "the").lower()
        if ident is not None and det in ("this", "that", "these", "those"):
            return self.name(ident, role)       # "this box" was made clear by a gesture: say which
        det = phrases()["perspective_swap"].get(det, det)
        if det in phrases()["neutral_determiners"]:
            det = "the"
        adjs = [a for a, _ in group.adjectives]
        words = [det] + adjs + [noun]
        return " ".join(w for w in words if w)


def _stands_for_anything(noun: str) -> bool:
    """"one", "thing", "something": a noun that says nothing of its referent (named by its id instead)."""
    from dialogs.resolution.vocabulary import vocabulary
    return vocabulary().pronoun_class(noun) in ("substitute", "indefinite")


def say_fact(describer: "Describer", stmt: str, negative: bool = False) -> Optional[str]:
    """One statement as a clause: "the bottle is on the table", "I see the cup" (None when unspeakable)."""
    parts = stmt.split(" ", 2)
    if len(parts) != 3:
        return None
    s, p, o = parts
    subject = describer.name(s, "subject")
    be = "am" if s == describer.k.robot else "are" if s == describer.k.speaker else "is"
    be = be + " not" if negative else be
    if p == "rdf:type":
        return f"{subject} {be} {indefinite(describer.class_name(o))}"
    where = location_phrase(p)
    if where:
        return f"{subject} {be} {where} {describer.name(o)}"
    if p in phrases()["features"]:
        return f"{subject} {be} {describer.value(o)}"
    verb = relation_verb(p, third_person=s not in (describer.k.speaker, describer.k.robot))
    if verb and p in phrases()["relations"]:
        if negative:
            aux = "doesn't" if s not in (describer.k.speaker, describer.k.robot) else "don't"
            verb = f"{aux} {relation_verb(p, third_person=False)}"
        return f"{subject} {verb} {describer.name(o)}"
    return None
