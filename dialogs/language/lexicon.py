"""The parser's view of the language data: word lists as sets and maps, in one frozen object.

Built by ``dialogs.language`` from ``words.yaml``, ``parser.yaml``,
``preprocess.yaml`` and ``numbers.yaml``; the parser's modules receive it as an
argument and never read a file themselves.
"""

from __future__ import annotations

from dataclasses import dataclass

from dialogs.language.schema import NumbersFile, ParserFile, PreprocessFile, WordsFile


@dataclass(frozen=True)
class Lexicon:
    """Everything the parser knows about English words."""

    social: dict[str, str]                  # phrase -> sentence type
    addressable_social: frozenset[str]      # social kinds after which a noun is an addressee
    starts: frozenset[str]
    initial_conjunctions: frozenset[str]
    addressees: frozenset[str]
    aim_phrases: dict[str, str]
    aim_attributes: dict[str, str]
    aim_words: dict[str, str]
    opinion_wh: frozenset[str]               # "what/how do you think of X": aim opinion
    opinion_verbs: frozenset[str]
    opinion_prepositions: frozenset[str]
    exclamative_wh: frozenset[str]           # "what a mess!": an exclamation
    wh_words: frozenset[str]
    modals: frozenset[str]
    future_auxiliaries: frozenset[str]
    conditional_modals: frozenset[str]      # the modals whose verb has the tense "conditional"
    multiword_prepositions: tuple[tuple[str, ...], ...]
    multiword_by_first: dict[str, tuple[tuple[str, ...], ...]]   # first word -> sequences, longest first
    spatial_prepositions: frozenset[str]
    directional_prepositions: frozenset[str]  # source and goal: "from the hallway to the attic"
    comitative_prepositions: frozenset[str]  # "with Tom": a companion of the action
    location_verbs: frozenset[str]
    imperative_verbs: frozenset[str]
    bare_infinitive_verbs: frozenset[str]
    naming_verbs: frozenset[str]             # "name the cat Tom": an object with its name or predicate after it
    linking_verbs: frozenset[str]
    direction_words: frozenset[str]
    indefinite_pronouns: dict[str, str]
    determiner_quantifiers: dict[str, str]
    possessive_determiners: frozenset[str]
    articles: frozenset[str]                 # never a noun: "the", "a", "an"
    pronoun_nouns: frozenset[str]            # substitutes and demonstratives: "one", "this"
    substitutes: frozenset[str]              # "one", "ones"
    possessive_pronouns: frozenset[str]
    phrasal_verbs: frozenset[str]
    particles: frozenset[str]                # adverbial particles a phrasal verb keeps ("come back")
    activity_verbs: frozenset[str]           # verbs joined by the gerund of an activity ("go hiking")
    possessive_owners: dict[str, str]        # possessive determiner -> the pronoun it stands for
    compound_adjectives: frozenset[str]
    dative_verbs: frozenset[str]
    dative_pronouns: frozenset[str]
    speaker_pronouns: frozenset[str]         # "i", "we": the subject pronouns of the speaker
    hearer_pronouns: frozenset[str]          # "you": the subject pronoun of the one addressed
    tag_words: frozenset[str]
    polite_words: frozenset[str]
    surrogate_verbs: dict[str, str]          # verb spaCy misreads -> synonym it parses well
    surrogate_name: str                      # a name spaCy parses well, in place of ids and titles
    name_links: tuple[str, ...]              # lower-case words inside a title ("Lord of the Robots")
    # preprocessing
    contractions: dict[str, str]
    suffixes: tuple[tuple[str, str], ...]    # longest first
    s_is_after: frozenset[str]
    s_has_after_next: frozenset[str]
    d_had_before: frozenset[str]
    typos: dict[str, str]
    abbreviations: frozenset[str]
    # number words
    units: dict[str, int]
    tens: dict[str, int]
    scales: dict[str, int]
    ordinals: dict[str, int]


def build_lexicon(words: WordsFile, parser: ParserFile, pre: PreprocessFile, numbers: NumbersFile) -> Lexicon:
    """The parser's lexicon from the validated data files."""
    social = {phrase: kind for kind, phrases in parser.social.items() for phrase in phrases}
    mwp = sorted((tuple(p) for p in parser.multiword_prepositions), key=len, reverse=True)
    s = frozenset
    return Lexicon(
        social=social,
        addressable_social=s(parser.addressable_social),
        starts=s(parser.starts),
        initial_conjunctions=s(parser.initial_conjunctions),
        addressees=s(parser.addressees),
        aim_phrases=dict(parser.aims.phrases),
        aim_attributes=dict(parser.aims.attributes),
        aim_words=dict(parser.aims.words),
        opinion_wh=s(parser.aims.opinion_wh),
        opinion_verbs=s(parser.aims.opinion_verbs),
        opinion_prepositions=s(parser.aims.opinion_prepositions),
        exclamative_wh=s(parser.aims.exclamative_wh),
        wh_words=s(words.wh_words),
        modals=s(words.modals),
        future_auxiliaries=s(parser.future_auxiliaries),
        conditional_modals=s(parser.conditional_modals),
        multiword_prepositions=tuple(mwp),
        multiword_by_first={w: tuple(p for p in mwp if p[0] == w) for w in {p[0] for p in mwp}},
        spatial_prepositions=s(parser.spatial_prepositions),
        directional_prepositions=s(parser.directional_prepositions),
        comitative_prepositions=s(parser.comitative_prepositions),
        location_verbs=s(parser.location_verbs),
        imperative_verbs=s(parser.imperative_verbs),
        bare_infinitive_verbs=s(parser.bare_infinitive_verbs),
        naming_verbs=s(parser.naming_verbs),
        linking_verbs=s(parser.linking_verbs),
        direction_words=s(parser.direction_words),
        indefinite_pronouns=dict(words.indefinite_pronouns),
        determiner_quantifiers=dict(words.determiner_quantifiers),
        possessive_determiners=s(words.possessive_determiners),
        articles=s(words.articles),
        pronoun_nouns=s(words.substitutes) | s(words.demonstratives),
        substitutes=s(words.substitutes),
        possessive_pronouns=s(words.possessive_pronouns),
        phrasal_verbs=s(parser.phrasal_verbs),
        particles=s(parser.particles),
        activity_verbs=s(parser.activity_verbs),
        possessive_owners={d: p.pronoun for d, p in words.possessive_determiners.items() if d != "whose"},
        compound_adjectives=s(parser.compound_adjectives),
        dative_verbs=s(parser.dative_verbs),
        dative_pronouns=s(parser.dative_pronouns),
        speaker_pronouns=s(d.pronoun.lower() for d in words.possessive_determiners.values() if d.owner == "speaker"),
        hearer_pronouns=s(d.pronoun.lower() for d in words.possessive_determiners.values() if d.owner == "robot"),
        tag_words=s(parser.tag_words),
        polite_words=s(words.polite_words),
        surrogate_verbs=dict(parser.surrogate_verbs),
        surrogate_name=parser.surrogate_name,
        name_links=tuple(parser.name_links),
        contractions={k.lower(): v for k, v in pre.contractions.items()},
        suffixes=tuple(sorted(pre.suffixes.items(), key=lambda kv: -len(kv[0]))),
        s_is_after=s(pre.s_is_after),
        s_has_after_next=s(pre.s_has_after_next),
        d_had_before=s(pre.d_had_before),
        typos={k.lower(): v for k, v in pre.typos.items()},
        abbreviations=s(pre.abbreviations),
        units=dict(numbers.units),
        tens=dict(numbers.tens),
        scales=dict(numbers.scales),
        ordinals=dict(numbers.ordinals),
    )
