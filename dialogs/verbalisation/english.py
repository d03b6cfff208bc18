"""English morphology and word choices the robot's replies need, from the phrases data.

Plurals, articles, lists, number words, the preposition of a location
predicate, the verb of a relation: small pure functions over ``Phrases``
(``dialogs/language/data/phrases.yaml``), testable without a KB.
"""

from __future__ import annotations

import re
from typing import Iterable, Optional

from dialogs.language import Phrases

_WORDS = re.compile(r"(?<=[a-z0-9])(?=[A-Z])|_|-")


def join(items: Iterable[str], conjunction: str = "and") -> str:
    """"a", "a and b", "a, b and c"."""
    items = [i for i in items if i]
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + f" {conjunction} " + items[-1]


def indefinite(noun: str) -> str:
    """"a banana", "an apple"."""
    return ("an " if noun[:1].lower() in "aeiou" else "a ") + noun


def capitalise(text: str) -> str:
    """First letter upper case."""
    return text[:1].upper() + text[1:] if text else text


def words_of(ident: str) -> str:
    """"VideoTape" → "video tape", "cardboard_box" → "cardboard box"."""
    return " ".join(w.lower() for w in _WORDS.split(str(ident)) if w)


def inner(phrase: str) -> str:
    """A capitalised subject phrase used inside a sentence: "The cup" → "the cup"; "I" and names stay."""
    first = phrase.split(" ", 1)[0]
    return phrase[:1].lower() + phrase[1:] if first in ("The", "A", "An", "It", "You", "Your", "My") else phrase


# Regular inflections: (pattern of the word's end, letters cut, ending), the first match applies
PLURAL = ((r"(s|x|z|ch|sh)$", 0, "es"), (r"[^aeiou]y$", 1, "ies"), (r"$", 0, "s"))
PAST = ((r"e$", 0, "d"), (r"[^aeiou]y$", 1, "ied"), (r"$", 0, "ed"))
THIRD = ((r"(s|x|z|ch|sh|o)$", 0, "es"), (r"[^aeiou]y$", 1, "ies"), (r"$", 0, "s"))


def inflect(word: str, irregular: dict, rules) -> str:
    """A form of a word: from the table of irregular forms, else by the first regular rule that matches."""
    if word in irregular:
        return irregular[word]
    for pattern, cut, ending in rules:
        if re.search(pattern, word):
            return word[:len(word) - cut] + ending
    return word


class English:
    """Word forms and phrase choices, from the language's ``phrases`` data."""

    def __init__(self, phrases: Phrases):
        self.phrases = phrases

    def plural(self, noun: str) -> str:
        """Plural of a noun phrase's head (last word)."""
        head, _, last = noun.rpartition(" ")
        return f"{head} {inflect(last, self.phrases.plurals, PLURAL)}".strip()

    def past(self, verb: str) -> str:
        """The past tense of a verb ("give" → "gave", "pick up" → "picked up", "carry" → "carried")."""
        head, _, rest = verb.partition(" ")
        return f"{inflect(head, self.phrases.past_tense, PAST)} {rest}".strip()

    def present(self, verb: str, third_person: bool) -> str:
        """The present tense of a verb ("gives" for Tom, "give" for you)."""
        head, _, rest = verb.partition(" ")
        if third_person:
            head = inflect(head, {"have": "has", "be": "is"}, THIRD)
        return f"{head} {rest}".strip()

    def number(self, n: int) -> str:
        """"two" for 2 (digits above the words the data has)."""
        words = self.phrases.numbers
        return words[n] if 0 <= n < len(words) else str(n)

    def location(self, predicate: str) -> Optional[str]:
        """The preposition of a location predicate (isOn → "on"), None for other predicates."""
        return self.phrases.locations.get(predicate)

    def relation(self, predicate: str, third_person: bool = True) -> str:
        """The verb of a relation predicate (sees → "sees" / "see")."""
        forms = self.phrases.relations.get(predicate)
        if not forms:
            return words_of(predicate)
        return forms[0] if third_person else forms[1]

    def is_relation(self, predicate: str) -> bool:
        return predicate in self.phrases.relations

    def feature(self, predicate: str) -> str:
        """What a feature predicate is called (hasColor → "colour")."""
        return self.phrases.features.get(predicate, words_of(predicate))

    @property
    def features(self) -> tuple[str, ...]:
        """The feature predicates the robot can name a thing by (hasColor, hasSize, ...)."""
        return tuple(self.phrases.features)

    def swap(self, word: str) -> str:
        """A word of the speaker's, from the robot's side ("my" → "your")."""
        return self.phrases.perspective_swap.get(word.lower(), word)
