"""The parser's word lists, loaded once from ``data/*.yaml`` into a frozen object."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import yaml

DATA = Path(__file__).parent / "data"


class WordLoader(yaml.SafeLoader):
    """A YAML loader where yes/no/on/off stay words (YAML 1.1 would make them booleans)."""


WordLoader.yaml_implicit_resolvers = {
    first: [(tag, rx) for tag, rx in resolvers if tag != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}


def load_yaml(name: str) -> dict[str, Any]:
    """Read one of the parser's data files."""
    with open(DATA / name, encoding="utf-8") as f:
        return yaml.load(f, Loader=WordLoader) or {}


@dataclass(frozen=True)
class Lexicon:
    """Everything ``build.py`` knows about English words, as sets and maps."""

    social: dict[str, str]                  # phrase -> sentence type
    addressable_social: frozenset[str]      # social kinds after which a noun is an addressee
    starts: frozenset[str]
    initial_conjunctions: frozenset[str]
    addressees: frozenset[str]
    aim_phrases: dict[str, str]
    aim_attributes: dict[str, str]
    aim_words: dict[str, str]
    wh_words: frozenset[str]
    modals: frozenset[str]
    future_auxiliaries: frozenset[str]
    multiword_prepositions: tuple[tuple[str, ...], ...]
    multiword_by_first: dict[str, tuple[tuple[str, ...], ...]]   # first word -> sequences, longest first
    spatial_prepositions: frozenset[str]
    location_verbs: frozenset[str]
    imperative_verbs: frozenset[str]
    bare_infinitive_verbs: frozenset[str]
    linking_verbs: frozenset[str]
    direction_words: frozenset[str]
    indefinite_pronouns: dict[str, str]
    determiner_quantifiers: dict[str, str]
    possessive_determiners: frozenset[str]
    articles: frozenset[str]                 # never a noun: "the", "a", "an"
    pronoun_nouns: frozenset[str]
    possessive_pronouns: frozenset[str]
    phrasal_verbs: frozenset[str]
    possessive_owners: dict[str, str]
    compound_adjectives: frozenset[str]
    dative_verbs: frozenset[str]
    dative_pronouns: frozenset[str]
    tag_words: frozenset[str]
    surrogate_verbs: dict[str, str]          # verb spaCy misreads -> synonym it parses well
    surrogate_name: str                      # a name spaCy parses well, in place of ids and titles
    name_links: tuple[str, ...]              # lower-case words inside a title ("Lord of the Robots")


@lru_cache(maxsize=1)
def lexicon() -> Lexicon:
    """The lexicon of ``data/lexicon.yaml``."""
    d = load_yaml("lexicon.yaml")
    social = {phrase: kind for kind, phrases in d["social"].items() for phrase in phrases}
    mwp = sorted((tuple(p) for p in d["multiword_prepositions"]), key=len, reverse=True)
    s = lambda key: frozenset(str(w) for w in d[key])  # noqa: E731
    return Lexicon(
        social=social,
        addressable_social=s("addressable_social"),
        starts=s("starts"),
        initial_conjunctions=s("initial_conjunctions"),
        addressees=s("addressees"),
        aim_phrases=dict(d["aims"]["phrases"]),
        aim_attributes=dict(d["aims"]["attributes"]),
        aim_words=dict(d["aims"]["words"]),
        wh_words=s("wh_words"),
        modals=s("modals"),
        future_auxiliaries=s("future_auxiliaries"),
        multiword_prepositions=tuple(mwp),
        multiword_by_first={w: tuple(p for p in mwp if p[0] == w) for w in {p[0] for p in mwp}},
        spatial_prepositions=s("spatial_prepositions"),
        location_verbs=s("location_verbs"),
        imperative_verbs=s("imperative_verbs"),
        bare_infinitive_verbs=s("bare_infinitive_verbs"),
        linking_verbs=s("linking_verbs"),
        direction_words=s("direction_words"),
        indefinite_pronouns=dict(d["indefinite_pronouns"]),
        determiner_quantifiers=dict(d["determiner_quantifiers"]),
        possessive_determiners=s("possessive_determiners"),
        articles=s("articles"),
        pronoun_nouns=s("pronoun_nouns"),
        possessive_pronouns=s("possessive_pronouns"),
        phrasal_verbs=s("phrasal_verbs"),
        possessive_owners=dict(d["possessive_owners"]),
        compound_adjectives=s("compound_adjectives"),
        dative_verbs=s("dative_verbs"),
        dative_pronouns=s("dative_pronouns"),
        tag_words=s("tag_words"),
        surrogate_verbs=dict(d["surrogate_verbs"]),
        surrogate_name=str(d["surrogate_name"]),
        name_links=tuple(str(w) for w in d["name_links"]),
    )
