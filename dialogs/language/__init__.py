"""Everything Dialogs knows about English, loaded once and passed to every stage.

The data files of ``data/`` (closed-class words, the parser's word lists,
preprocessing, number words, the grounding vocabulary, the robot's phrases, the
dialogue modes' lines and words) and the action library are validated by the schemas of ``schema.py`` when loaded:
an unknown key, a wrong type or a bad slot is a :class:`LanguageDataError`
naming the file and the key. ``Language`` holds the views the stages read
(``lexicon`` for the parser, ``vocab`` for resolution and interpretation,
``phrases`` for verbalisation, ``actions`` for the verbs, ``modes`` for the
dialogue modes). Nothing reads these
files anywhere else, and no module keeps a global copy: front ends load a
``Language`` (``load_language()``) and hand it down.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Optional, Type, TypeVar, Union

import yaml
from pydantic import BaseModel, ValidationError

from action_library import DEFAULT_FILE as DEFAULT_ACTIONS
from action_library import ActionLibrary
from action_library import load as load_actions
from dialogs import datafiles
from dialogs.datafiles import DataFileError
from dialogs.language.lexicon import Lexicon, build_lexicon
from dialogs.language.schema import (
    GroundingFile,
    ModesFile,
    NumbersFile,
    ParserFile,
    PhrasesFile,
    PreprocessFile,
    WordsFile,
)
from dialogs.language.vocabulary import Vocabulary, build_vocabulary

DATA_DIR = Path(__file__).parent / "data"

M = TypeVar("M", bound=BaseModel)


#: A language data file is missing, malformed or holds an unknown key or a value of the wrong type.
LanguageDataError = DataFileError


class WordLoader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):   # libyaml when available: 5x faster
    """A YAML loader where yes/no/on/off stay words (YAML 1.1 would make them booleans)."""


WordLoader.yaml_implicit_resolvers = {
    first: [(tag, rx) for tag, rx in resolvers if tag != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}


@dataclass(frozen=True)
class Phrases:
    """How the robot says things (``phrases.yaml``), plus the determiners it replaces by "the"."""

    locations: dict
    places: dict                        # isLeftOf -> "left": a place named by its relation ("your left")
    vague_place_classes: tuple          # a place of these classes is named by its relation
    relations: dict
    features: dict
    plurals: dict
    past_tense: dict
    numbers: tuple
    perspective_swap: dict
    unspeakable_classes: tuple
    list_cap: int
    empty_group: str
    empty_group_plain: str
    truncated_input: str
    answer_not_understood: str
    internal_error: str
    help_reply: str
    social_replies: dict
    neutral_determiners: frozenset      # "this bowl" is repeated "the bowl"
    modes: Any = None                   # the dialogue modes' lines (``modes.yaml``: a ModePhrases)


@dataclass(frozen=True)
class Language:
    """The language data of one Dialogs instance, as each stage reads it."""

    lexicon: Lexicon
    vocab: Vocabulary
    phrases: Phrases
    actions: ActionLibrary
    modes: Any = None                   # the dialogue modes' data (``modes.yaml``: a ModesFile)


def read(path: Path, model: Type[M]) -> M:
    """One YAML data file validated against its schema; a mistake is a ``DataFileError`` naming the file,
    the line and the key (read again with line numbers only then: the usual load stays fast)."""
    try:
        with open(path, encoding="utf-8") as f:
            data = yaml.load(f, Loader=WordLoader)
        return model.model_validate(data if data is not None else {})
    except (OSError, UnicodeDecodeError, yaml.YAMLError, ValidationError):
        return datafiles.load(path, model)      # raises the DataFileError with file, line and key


def load_language(data_dir: Union[str, Path, None] = None,
                  actions: Union[str, Path, ActionLibrary, None] = None) -> Language:
    """Load and validate the language data (``data_dir``: a folder with the same files as ``data/``)."""
    folder = Path(data_dir) if data_dir else DATA_DIR
    words = read(folder / "words.yaml", WordsFile)
    parser = read(folder / "parser.yaml", ParserFile)
    lexicon = build_lexicon(words, parser, read(folder / "preprocess.yaml", PreprocessFile),
                            read(folder / "numbers.yaml", NumbersFile))
    vocab = build_vocabulary(words, read(folder / "grounding.yaml", GroundingFile), parser)
    p = read(folder / "phrases.yaml", PhrasesFile)
    modes = read(folder / "modes.yaml", ModesFile)
    neutral = frozenset(words.demonstratives) | frozenset(words.wh_words) | \
        frozenset(d for d, q in words.determiner_quantifiers.items() if q == "some")
    phrases = Phrases(locations=dict(p.locations), places=dict(p.places),
                      vague_place_classes=tuple(p.vague_place_classes), relations=dict(p.relations),
                      features=dict(p.features), plurals=dict(p.plurals), past_tense=dict(p.past_tense),
                      numbers=tuple(p.numbers), perspective_swap=dict(p.perspective_swap),
                      unspeakable_classes=tuple(p.unspeakable_classes), list_cap=p.list_cap,
                      empty_group=p.empty_group, empty_group_plain=p.empty_group_plain,
                      truncated_input=p.truncated_input, answer_not_understood=p.answer_not_understood,
                      internal_error=p.internal_error, help_reply=" ".join(p.help_reply.split()),
                      social_replies=dict(p.social_replies), neutral_determiners=neutral,
                      modes=modes.phrases)
    if not isinstance(actions, ActionLibrary):
        # a DataFileError when malformed; $DIALOGS_ACTIONS names another library for every command
        actions = load_actions(actions or os.environ.get("DIALOGS_ACTIONS") or DEFAULT_ACTIONS)
    return Language(lexicon=lexicon, vocab=vocab, phrases=phrases, actions=actions, modes=modes)


def check_language(data_dir: Optional[Union[str, Path]] = None) -> None:
    """Validate the language data files; raises LanguageDataError on the first bad file."""
    load_language(data_dir)
