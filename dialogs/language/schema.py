"""The shapes of the language data files, checked when they are loaded.

One pydantic model per file of ``dialogs/language/data/``; unknown keys and
wrong types are refused (``extra="forbid"``) with the file and the key, so a
typo in a word list is an error at start-up, not a silently ignored entry.
"""

from __future__ import annotations

from typing import Annotated, Literal, Optional

from pydantic import Field

from dialogs.datafiles import Schema

Quantifier = Literal["one", "some", "all", "digit", "none"]
Owner = Literal["speaker", "robot", "agent", "anaphoric"]   # agent: the last agent spoken about
SentenceType = Literal["greeting", "farewell", "gratitude", "agreement", "disagreement", "apology",
                       "exclamation"]
Words = list[str]


class _Strict(Schema):
    """Unknown keys refused, values of the wrong type refused (no coercion)."""


class PossessiveDeterminer(_Strict):
    pronoun: str                       # the personal pronoun it stands for ("its" → "it")
    owner: Optional[Owner] = None      # who owns the thing (belongsTo); none for "whose"


class WordsFile(_Strict):
    """``words.yaml``: closed-class words shared by every stage."""

    wh_words: Words
    articles: Words
    demonstratives: Words
    substitutes: Words
    possessive_determiners: dict[str, PossessiveDeterminer]
    possessive_pronouns: dict[str, Owner]
    indefinite_pronouns: dict[str, Quantifier]
    determiner_quantifiers: dict[str, Quantifier]
    modals: Words
    polite_words: Words


class Aims(_Strict):
    phrases: dict[str, str]
    attributes: dict[str, str]
    words: dict[str, str]
    opinion_wh: Words
    opinion_verbs: Words
    opinion_prepositions: Words
    exclamative_wh: Words


class ParserFile(_Strict):
    """``parser.yaml``: the word lists of the parser's rules."""

    social: dict[SentenceType, Words]
    addressable_social: list[SentenceType]
    starts: Words
    initial_conjunctions: Words
    addressees: Words
    aims: Aims
    future_auxiliaries: Words
    conditional_modals: Words
    multiword_prepositions: list[Words]
    spatial_prepositions: Words
    directional_prepositions: Words
    comitative_prepositions: Words
    location_verbs: Words
    imperative_verbs: Words
    bare_infinitive_verbs: Words
    naming_verbs: Words
    linking_verbs: Words
    direction_words: Words
    phrasal_verbs: Words
    particles: Words
    activity_verbs: Words
    compound_adjectives: Words
    dative_verbs: Words
    dative_pronouns: Words
    tag_words: Words
    surrogate_verbs: dict[str, str]
    surrogate_name: str
    name_links: Words


class PreprocessFile(_Strict):
    """``preprocess.yaml``: text normalisation before spaCy."""

    contractions: dict[str, str]
    suffixes: dict[str, str]
    s_is_after: Words
    s_has_after_next: Words
    d_had_before: Words
    typos: dict[str, str]
    abbreviations: Words


class NumbersFile(_Strict):
    """``numbers.yaml``: number words."""

    units: dict[str, int]
    tens: dict[str, int]
    scales: dict[str, int]
    ordinals: dict[str, int]


class Pronouns(_Strict):
    speaker: Words
    robot: Words
    anaphoric: Words
    place: Words


class GroundingFile(_Strict):
    """``grounding.yaml``: how words become KB descriptions, facts, desires and queries."""

    pronouns: Pronouns
    generic_nouns: Words
    generic_excluded_classes: Words
    generic_classes: dict[str, str]
    generic_referent_cap: int = Field(gt=0)
    plural_pronouns: Words
    relative_pronouns: Words
    focus_predicates: Words
    visible_patterns: Words
    hidden_patterns: Words
    adjective_categories: dict[str, str]
    default_adjective_predicate: str
    adjective_statements: dict[str, str]
    feature_aims: dict[str, str]
    special_adjectives: dict[Literal["other", "ordinal", "same"], Words]
    personal_pronouns: Words
    agent_prepositions: Words
    max_created: int = Field(gt=0)
    agent_class: str
    prepositions: dict[str, str]
    directions: Words
    relational_nouns: dict[str, str]
    place_prepositions: Words
    place_sides: Words
    place_class: str
    place_excluded_classes: Words
    elsewhere_predicates: Words
    contrast_conjunctions: Words
    denying_conjunctions: Words
    location_predicates: Words
    location_root: str
    capability_verbs: Words
    relation_verbs: dict[str, str]
    knowing_predicate: str
    perception_predicate: str
    desire_predicate: str
    about_prepositions: Words
    implied_location_predicates: Words
    chained_location_predicates: Words
    embedding_verbs: Words
    describing_verbs: Words
    asking_verbs: Words
    help_verbs: Words
    situation_class: str
    any_action_verbs: Words
    goal_verbs: dict[str, Literal["any", "conditional"]]
    goal_object_action: str
    theme_predicate: str
    tense_times: dict[str, str]
    request_modals: Words
    speaker_request_modals: Words
    speaker_request_verbs: dict[str, str]
    learning_verbs: Words


class PhrasesFile(_Strict):
    """``phrases.yaml``: how the robot says things."""

    locations: dict[str, str]
    places: dict[str, str]
    vague_place_classes: Words
    relations: dict[str, Annotated[list[str], Field(min_length=2, max_length=2)]]   # [third person, base]
    features: dict[str, str]
    plurals: dict[str, str]
    past_tense: dict[str, str]
    numbers: Words
    perspective_swap: dict[str, str]
    unspeakable_classes: Words
    list_cap: int = Field(gt=0)
    empty_group: str
    empty_group_plain: str
    truncated_input: str
    answer_not_understood: str
    internal_error: str
    help_reply: str
    social_replies: dict[SentenceType, str]


class ModePhrases(_Strict):
    """The robot's lines in the dialogue modes (templates, see ``modes.yaml``)."""

    learn_opening: str
    ask_concept: str
    ask_object: str
    learnt_kind: str
    learnt_object: str
    never_mind: str
    odd_ask_object: str
    odd_ask_kind: str
    odd_it: str
    odd_none_unknown: str
    odd_all_known: str
    odd_one: str
    odd_several: str
    odd_nothing: str
    guess_opening: str
    guess_kind: str
    guess_kind_open: str
    guess_feature: str
    guess_feature_open: str
    guess_place: str
    guess_yes_no: str
    guess_is: str
    guess_found: str
    guess_lost: str
    guess_tie: str
    guess_wrong: str
    think_opening: str
    think_nothing: str
    think_yes: str
    think_no: str
    think_unknown: str
    think_told: str
    think_secret: str
    think_which: str
    think_found: str
    think_reveal: str
    think_again: str


class ModesFile(_Strict):
    """``modes.yaml``: the dialogue modes' lines, the words they read, what they take from the ontology."""

    phrases: ModePhrases
    dont_know: Words
    give_up: Words
    kind_nouns: Words
    unclassifying_classes: Words
    not_objects: Words
    setting_predicates: Words
    max_options: int = Field(gt=1)
    max_questions: int = Field(gt=0)
