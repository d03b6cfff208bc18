"""Reading the speaker's answers to the modes' questions, from the parse and the vocabulary.

"yes" / "no" (the parser's agreement and disagreement, or their words), "I
don't know" and "I give up" (``modes.yaml``), the group an answer gives ("a
mug", "it is a kind of container", "on the table"), the class such a group
names (a known one, or the id of a new one), and a Spy game hint as a
description of the thing thought of ("it is a tableware" → ``?x rdf:type
Tableware``). Reads only.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any, Optional, Sequence

from dialogs.dialogue.answers import answer_group as elliptic_group
from dialogs.dialogue.answers import normalise
from dialogs.gateway import singular
from dialogs.parser.model import NominalGroup, Sentence, VerbalGroup
from dialogs.resolution.nominal import AmbiguousGroup, Resolver, Ungrounded
from dialogs.statements import Statement, camel_case, is_word_name

VAR = "?x"


def _said_in(text: str, phrases: Sequence[str]) -> bool:
    return normalise(text) in {normalise(p) for p in phrases}


def agrees(sentences: Sequence[Sentence], text: str, vocab: Any) -> bool:
    """"yes", "yeah", "it is" (the parser's agreement)."""
    return bool(sentences) and sentences[0].type == "agreement" or normalise(text) in vocab.yes_words


def disagrees(sentences: Sequence[Sentence], text: str, vocab: Any) -> bool:
    """"no", "nope", "neither"."""
    return bool(sentences) and sentences[0].type == "disagreement" or normalise(text) in vocab.no_words


def dont_know(text: str, data: Any) -> bool:
    """"I don't know", "none of them"."""
    return _said_in(text, data.dont_know)


def gives_up(text: str, data: Any) -> bool:
    """"I give up", "tell me"."""
    return _said_in(text, data.give_up)


def copula(sentence: Sentence) -> Optional[VerbalGroup]:
    """The verbal group of "X is Y" (none for other verbs)."""
    return next((vg for vg in sentence.verbs if (vg.verb or "") in ("be", "")), None) if sentence.verbs else None


def answer_group(sentences: Sequence[Sentence]) -> Optional[NominalGroup]:
    """The group an answer gives: "a mug", "it is a mug" (its attribute), "it's on the table" (the one there)."""
    for sentence in sentences:
        vg = copula(sentence)
        if vg is not None and vg.direct_objects:
            return vg.direct_objects[0]
        if vg is not None and vg.indirect:
            return elliptic_group(replace(sentence, subject=()))
        group = elliptic_group(sentence)
        if group is not None:
            return group
    return None


def class_group(group: Optional[NominalGroup], data: Any) -> Optional[NominalGroup]:
    """The group naming the class in an answer: "a kind of container" → "container"."""
    if group is None:
        return None
    if (group.noun or "").lower() in data.kind_nouns and group.complements:
        return group.complements[0]
    return group


def class_named(group: NominalGroup, k: Any, vocab: Any) -> tuple[Optional[str], Optional[str]]:
    """(the known class the group names, or None; the id of a new class for its noun, or None)."""
    noun = (group.noun or "").strip()
    if not noun or group.pronoun or vocab.pronoun_class(noun):
        return None, None
    words = " ".join([a for a, _ in group.adjectives] + [noun])
    for text in dict.fromkeys([words, noun]):
        cls = k.find_class(text)
        if cls:
            return cls, None
    new = camel_case(singular(noun.lower()))          # "a red zorglub": the class is Zorglub, red a feature
    return None, (new if is_word_name(new) else None)


def hint(sentences: Sequence[Sentence], resolver: Resolver, vocab: Any) -> Optional[list[Statement]]:
    """A Spy game hint as patterns on ``?x`` ("it is a red tableware on the table", "I spy something red",
    "something on the table"); None when the input says nothing of the thing (or names an unknown class)."""
    patterns: list[Statement] = []
    for sentence in sentences:
        for group, places in _described_groups(sentence):
            try:
                if group is not None:
                    patterns += resolver.describe(group, VAR).patterns
                for prep, place in places:
                    pred = vocab.preposition_predicate(prep)
                    if pred:
                        patterns.append(Statement(VAR, pred, resolver.ground(place).id))
            except (Ungrounded, AmbiguousGroup):
                return None
    return list(dict.fromkeys(patterns)) or None


def _described_groups(sentence: Sentence):
    """(group, [(preposition, place group)]) pairs a hint sentence says the thing is."""
    vg = copula(sentence)
    if vg is not None and sentence.subject:
        places = [(ic.prep, g) for ic in vg.indirect for g in ic.groups if ic.prep]
        return [(g, []) for g in vg.direct_objects] + ([(None, places)] if places else [])
    if sentence.verbs and sentence.verbs[0].direct_objects:
        return [(g, []) for g in sentence.verbs[0].direct_objects]      # "I spy something red"
    if sentence.verbs:
        return [(g, []) for ic in sentence.verbs[0].indirect for g in ic.groups]   # "I'm thinking of a cup"
    return [(g, []) for g in sentence.subject] if sentence.fragment == "nominal" else []
