"""The linguistic knowledge of the pipeline, loaded from ``vocabulary.yaml``.

Pronoun classes, determiners, adjective categories, prepositions, relation and
goal verbs: data that the resolution and interpretation stages consult instead
of hard-coding word lists.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Optional

import yaml

VOCABULARY_FILE = Path(__file__).with_name("vocabulary.yaml")


@dataclass(frozen=True)
class Vocabulary:
    """Word lists and word → predicate tables (see vocabulary.yaml for their meaning)."""

    pronouns: dict
    plural_pronouns: frozenset
    generic_excluded_classes: tuple
    generic_classes: dict
    generic_referent_cap: int
    possessive_determiners: dict
    possessive_pronouns: dict
    demonstrative_determiners: frozenset
    indefinite_determiners: frozenset
    relative_pronouns: frozenset
    focus_predicates: tuple
    visible_patterns: tuple
    hidden_patterns: tuple
    adjective_categories: dict
    default_adjective_predicate: str
    adjective_statements: dict
    feature_aims: dict
    special_adjectives: dict
    prepositions: dict
    location_predicates: tuple
    location_root: str
    directions: frozenset
    relation_verbs: dict
    goal_verbs: dict
    goal_object_action: str
    capability_verbs: frozenset
    request_modals: frozenset
    speaker_request_modals: frozenset
    speaker_request_verbs: dict
    learning_verbs: frozenset
    polite_words: frozenset
    yes_words: frozenset
    no_words: frozenset
    social_replies: dict

    def pronoun_class(self, word: Optional[str]) -> Optional[str]:
        """``speaker``, ``robot``, ``anaphoric``, ``demonstrative``, ``substitute``... or None."""
        w = (word or "").lower()
        for cls, words in self.pronouns.items():
            if w in words:
                return cls
        return None

    def is_other(self, adjective: str) -> bool:
        """"other", "another", "different": the group excludes what was just mentioned."""
        return adjective.lower() in self.special_adjectives.get("other", ())

    def preposition_predicate(self, prep: Optional[str]) -> Optional[str]:
        """The spatial predicate of a preposition ("next to" → isNextTo), or None."""
        return self.prepositions.get((prep or "").lower().strip())


@lru_cache(maxsize=1)
def vocabulary() -> Vocabulary:
    """The shipped vocabulary, loaded once."""
    d = yaml.safe_load(VOCABULARY_FILE.read_text(encoding="utf-8"))
    lower = lambda xs: frozenset(str(x).lower() for x in xs)  # noqa: E731
    return Vocabulary(
        pronouns={k: lower(v) for k, v in d["pronouns"].items()},
        plural_pronouns=lower(d.get("plural_pronouns", [])),
        generic_excluded_classes=tuple(d.get("generic_excluded_classes", [])),
        generic_classes={str(k).lower(): v for k, v in d.get("generic_classes", {}).items()},
        generic_referent_cap=int(d.get("generic_referent_cap", 10)),
        possessive_determiners={str(k).lower(): v for k, v in d["possessive_determiners"].items()},
        possessive_pronouns={str(k).lower(): v for k, v in d["possessive_pronouns"].items()},
        demonstrative_determiners=lower(d["demonstrative_determiners"]),
        indefinite_determiners=lower(d["indefinite_determiners"]),
        relative_pronouns=lower(d["relative_pronouns"]),
        focus_predicates=tuple(d["focus_predicates"]),
        visible_patterns=tuple(d["visible_patterns"]),
        hidden_patterns=tuple(d["hidden_patterns"]),
        adjective_categories=dict(d["adjective_categories"]),
        default_adjective_predicate=d["default_adjective_predicate"],
        adjective_statements={str(k).lower(): tuple(str(v).split(" ", 1)) for k, v in
                              d.get("adjective_statements", {}).items()},
        feature_aims={str(k).lower(): v for k, v in d["feature_aims"].items()},
        special_adjectives={k: lower(v) for k, v in d["special_adjectives"].items()},
        prepositions={str(k).lower(): v for k, v in d["prepositions"].items()},
        location_predicates=tuple(d["location_predicates"]),
        location_root=d["location_root"],
        directions=lower(d.get("directions", [])),
        relation_verbs={str(k).lower(): v for k, v in d["relation_verbs"].items()},
        goal_verbs={str(k).lower(): str(v) for k, v in d["goal_verbs"].items()},
        goal_object_action=d.get("goal_object_action", "give"),
        capability_verbs=lower(d["capability_verbs"]),
        request_modals=lower(d["request_modals"]),
        speaker_request_modals=lower(d.get("speaker_request_modals", [])),
        speaker_request_verbs={str(k).lower(): v for k, v in d.get("speaker_request_verbs", {}).items()},
        learning_verbs=lower(d["learning_verbs"]),
        polite_words=lower(d.get("polite_words", [])),
        yes_words=lower(d["yes_words"]),
        no_words=lower(d["no_words"]),
        social_replies=dict(d["social_replies"]),
    )
