"""The grounding stages' view of the language data (``words.yaml`` and ``grounding.yaml``).

Pronoun classes, determiners, adjective categories, prepositions, relation and
goal verbs: data that the resolution and interpretation stages consult instead
of hard-coding word lists. Built by ``dialogs.language``; stages receive it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

from dialogs.language.schema import GroundingFile, ParserFile, WordsFile


@dataclass(frozen=True)
class Vocabulary:
    """Word lists and word → predicate tables (see grounding.yaml and words.yaml for their meaning)."""

    pronouns: dict
    plural_pronouns: frozenset
    generic_excluded_classes: tuple
    generic_classes: dict
    generic_referent_cap: int
    possessive_determiners: dict
    possessive_pronouns: dict
    demonstrative_determiners: frozenset
    indefinite_determiners: frozenset
    articles: frozenset
    wh_words: frozenset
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
    relational_nouns: dict                  # "left" → isLeftOf: a place named by its relation to an anchor
    place_prepositions: frozenset           # "to": a place only before a relational noun ("to my left")
    place_sides: frozenset                  # "the left side": a relational adjective on these nouns
    place_class: str                        # of a place created for "put it on my left"
    place_excluded_classes: tuple           # individuals of these classes are things, never such places
    elsewhere_predicates: frozenset         # "X is not on Y": X is on some other place
    contrast_conjunctions: frozenset        # "not red *but* blue": asserted instead
    denying_conjunctions: frozenset         # "neither red *nor* blue": denied too
    relation_verbs: dict
    knowing_predicate: str
    perception_predicate: str
    desire_predicate: str
    agent_class: str
    about_prepositions: tuple
    implied_location_predicates: tuple
    chained_location_predicates: frozenset
    embedding_verbs: frozenset
    describing_verbs: frozenset
    asking_verbs: frozenset
    agent_prepositions: frozenset
    aim_words: dict                         # wh-word -> aim (parser.yaml), for embedded questions
    help_verbs: frozenset
    situation_class: str
    any_action_verbs: frozenset
    goal_verbs: dict
    goal_object_action: str
    theme_predicate: str
    personal_pronouns: frozenset
    max_created: int
    tense_times: dict
    capability_verbs: frozenset
    request_modals: frozenset
    speaker_request_modals: frozenset
    speaker_request_verbs: dict
    learning_verbs: frozenset
    polite_words: frozenset
    yes_words: frozenset
    no_words: frozenset
    social_types: tuple                     # sentence types of social turns (greeting, gratitude, ...)

    def pronoun_class(self, word: Optional[str]) -> Optional[str]:
        """``speaker``, ``robot``, ``anaphoric``, ``demonstrative``, ``substitute``... or None."""
        w = (word or "").lower()
        for cls, words in self.pronouns.items():
            if w in words:
                return cls
        return None

    def is_same(self, adjective: str) -> bool:
        """"the same cup": the one of that kind spoken about last."""
        return adjective.lower() in self.special_adjectives.get("same", ())

    def is_other(self, adjective: str) -> bool:
        """"other", "another", "different": the group excludes what was just mentioned."""
        return adjective.lower() in self.special_adjectives.get("other", ())

    def relational_noun(self, group) -> Optional[str]:
        """The spatial predicate a group naming a relational place stands for ("my left" → isLeftOf, also "the
        left side", "the left hand side"), or None."""
        noun = (getattr(group, "noun", None) or "").lower().strip()
        if noun in self.relational_nouns:
            return self.relational_nouns[noun]
        if noun in self.place_sides:
            words = [a.lower() for a, _ in group.adjectives] + (group.text or "").lower().split()
            words = [w.replace("-", "").removesuffix("hand") for w in words]       # "right-hand side"
            return next((self.relational_nouns[w] for w in words if w in self.relational_nouns), None)
        return None

    def preposition_predicate(self, prep: Optional[str]) -> Optional[str]:
        """The spatial predicate of a preposition ("next to" → isNextTo), or None."""
        return self.prepositions.get((prep or "").lower().strip())

    def place_predicate(self, prep: Optional[str], groups=()) -> Optional[str]:
        """The spatial predicate of a place complement: its preposition's, or ``location_root`` for "to" and the
        like before relational nouns only ("to my left"); None when the complement says no place."""
        pred = self.preposition_predicate(prep)
        if pred is None and (prep or "").lower().strip() in self.place_prepositions and groups \
                and all(self.relational_noun(g) for g in groups):
            return self.location_root
        return pred


def build_vocabulary(words: WordsFile, grounding: GroundingFile, parser: ParserFile) -> Vocabulary:
    """The grounding stages' vocabulary from the validated data files."""
    g = grounding
    lower = lambda xs: frozenset(str(x).lower() for x in xs)  # noqa: E731
    indefinite_dets = [d for d, q in words.determiner_quantifiers.items() if q == "some"]
    pronouns = {
        "speaker": lower(g.pronouns.speaker),
        "robot": lower(g.pronouns.robot),
        "anaphoric": lower(g.pronouns.anaphoric),
        "demonstrative": lower(words.demonstratives),
        "substitute": lower(words.substitutes),
        "place": lower(g.pronouns.place),
        "interrogative": lower(words.wh_words),
        "indefinite": lower(list(words.indefinite_pronouns) + g.generic_nouns),
    }
    return Vocabulary(
        pronouns=pronouns,
        plural_pronouns=lower(g.plural_pronouns),
        generic_excluded_classes=tuple(g.generic_excluded_classes),
        generic_classes={k.lower(): v for k, v in g.generic_classes.items()},
        generic_referent_cap=g.generic_referent_cap,
        possessive_determiners={d: p.owner for d, p in words.possessive_determiners.items() if p.owner},
        possessive_pronouns=dict(words.possessive_pronouns),
        demonstrative_determiners=lower(words.demonstratives),
        indefinite_determiners=lower(indefinite_dets),
        articles=lower(words.articles),
        wh_words=lower(words.wh_words),
        relative_pronouns=lower(g.relative_pronouns),
        focus_predicates=tuple(g.focus_predicates),
        visible_patterns=tuple(g.visible_patterns),
        hidden_patterns=tuple(g.hidden_patterns),
        adjective_categories=dict(g.adjective_categories),
        default_adjective_predicate=g.default_adjective_predicate,
        adjective_statements={k.lower(): tuple(v.split(" ", 1)) for k, v in g.adjective_statements.items()},
        feature_aims={k.lower(): v for k, v in g.feature_aims.items()},
        special_adjectives={k: lower(v) for k, v in g.special_adjectives.items()},
        prepositions={k.lower(): v for k, v in g.prepositions.items()},
        location_predicates=tuple(g.location_predicates),
        location_root=g.location_root,
        directions=lower(g.directions),
        relational_nouns={k.lower(): v for k, v in g.relational_nouns.items()},
        place_prepositions=lower(g.place_prepositions),
        place_sides=lower(g.place_sides),
        place_class=g.place_class,
        place_excluded_classes=tuple(g.place_excluded_classes),
        elsewhere_predicates=frozenset(g.elsewhere_predicates),
        contrast_conjunctions=lower(g.contrast_conjunctions),
        denying_conjunctions=lower(g.denying_conjunctions),
        relation_verbs={k.lower(): v for k, v in g.relation_verbs.items()},
        knowing_predicate=g.knowing_predicate,
        perception_predicate=g.perception_predicate,
        desire_predicate=g.desire_predicate,
        agent_class=g.agent_class,
        about_prepositions=tuple(str(x).lower() for x in g.about_prepositions),
        implied_location_predicates=tuple(g.implied_location_predicates),
        chained_location_predicates=frozenset(g.chained_location_predicates),
        embedding_verbs=lower(g.embedding_verbs),
        describing_verbs=lower(g.describing_verbs),
        asking_verbs=lower(g.asking_verbs),
        agent_prepositions=lower(g.agent_prepositions),
        aim_words={k.lower(): v for k, v in parser.aims.words.items()},
        help_verbs=lower(g.help_verbs),
        situation_class=g.situation_class,
        any_action_verbs=lower(g.any_action_verbs),
        goal_verbs=dict(g.goal_verbs),
        goal_object_action=g.goal_object_action,
        theme_predicate=g.theme_predicate,
        personal_pronouns=lower(g.personal_pronouns),
        max_created=g.max_created,
        tense_times=dict(g.tense_times),
        capability_verbs=lower(g.capability_verbs),
        request_modals=lower(g.request_modals),
        speaker_request_modals=lower(g.speaker_request_modals),
        speaker_request_verbs={k.lower(): v for k, v in g.speaker_request_verbs.items()},
        learning_verbs=lower(g.learning_verbs),
        polite_words=lower(words.polite_words),
        yes_words=lower(parser.social["agreement"]),
        no_words=lower(parser.social["disagreement"]),
        social_types=tuple(parser.social),
    )
