"""Reading and validating corpus files (``docs/spec/corpus-format.md``) into typed, frozen cases.

Validation is complete before anything runs: a malformed file raises
``DataFileError`` naming the file, the line, the case and the key, so that the harness can
refuse the whole run (exit status 2) instead of failing cases for the wrong
reason. Unknown keys are errors too: a typo such as ``statments`` would
otherwise make a case pass without checking anything.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any, Optional, Union

from pydantic import AfterValidator, BeforeValidator, Field, StringConstraints

from dialogs import datafiles
from dialogs.datafiles import Document, Schema
from dialogs.evaluation.patterns import PatternError, parse_statement
from dialogs.scenario import (Id, KbSpec, Scenario, ScenarioError, ScenarioFile, agents_of, is_id, kb_mapping,
                              one_or_more, scenario_of)

BEFORE_KEYS = ("add", "remove", "update")
POLAR = ("yes", "no", "unknown")

KBMapping = dict[str, tuple[str, ...]]


@dataclass(frozen=True)
class Clarify:
    """One expected clarification question (regex, None = any question) and the speaker's answer."""

    question: Optional[str]
    answer: str


@dataclass(frozen=True)
class Expect:
    """What must hold once a turn is complete; None/empty means "not checked"."""

    statements: tuple[str, ...] = ()
    absent: tuple[str, ...] = ()
    removed: tuple[str, ...] = ()
    holds: dict[str, tuple[str, ...]] = field(default_factory=dict)
    answer: Union[frozenset[str], str, None] = None
    reply: Optional[str] = None
    understood: bool = True


@dataclass(frozen=True)
class Turn:
    """One utterance of a case, with the perception changes before it and what is expected after."""

    speaker: str
    say: str
    before: dict[str, KBMapping] = field(default_factory=dict)   # add/remove/update → {model: stmts}
    clarify: tuple[Clarify, ...] = ()
    expect: Expect = field(default_factory=Expect)


@dataclass(frozen=True)
class Case:
    """One dialogue played from a fresh KB."""

    id: str
    turns: tuple[Turn, ...]
    kb: KBMapping = field(default_factory=dict)
    description: str = ""
    source: str = ""
    agents: tuple[str, ...] = ()     # every agent model of the case (kb keys and speakers), robot excluded
    speaker: str = "human"           # the case's default speaker (the one a ``mode`` applies to)
    mode: Any = None                 # dialogs.modes.ModeSpec of the case's speaker, None: the plain dialogue
    opening: Optional[str] = None    # regex the robot's opening line of the mode must match


@dataclass(frozen=True)
class Suite:
    """A corpus file: a scenario header plus its cases."""

    name: str
    file: Path
    scenario: Scenario
    cases: tuple[Case, ...]
    description: str = ""


def _pattern(text: str) -> str:
    """A statement pattern (``*`` and ``?var`` allowed)."""
    try:
        parse_statement(text, allow_patterns=True)
    except PatternError as exc:
        raise ValueError(str(exc)) from None
    return text.strip()


def _text(value: Any) -> Any:
    """Numbers are accepted as their text (``say: 42``)."""
    return str(value) if isinstance(value, (int, float)) and not isinstance(value, bool) else value


def _regex(text: str) -> str:
    """A string that compiles as a (case-insensitive) regular expression."""
    try:
        re.compile(text, re.IGNORECASE)
    except re.error as exc:
        raise ValueError(f"invalid regular expression {text!r}: {exc}") from None
    return text


def _mode(value: Any) -> Any:
    """A dialogue mode: its name, or a mapping with its options (``dialogs.modes``)."""
    from dialogs.modes import ModeError, mode_spec
    if isinstance(value, dict):
        value = {k: tuple(v) if isinstance(v, list) else v for k, v in value.items()}
    try:
        return mode_spec(value)
    except (ModeError, TypeError) as exc:
        raise ValueError(str(exc)) from None


def _answer(value: Any) -> Union[frozenset[str], str]:
    """The expected answer: a set of ids, or yes/no/unknown (YAML booleans accepted)."""
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, str) and value.strip().lower() in POLAR:
        return value.strip().lower()
    values = [value] if isinstance(value, str) else value
    if not isinstance(values, list) or not all(is_id(v) for v in values):
        raise ValueError(f"must be a list of KB ids or yes/no/unknown, got {value!r}")
    return frozenset(values)


Text = Annotated[str, BeforeValidator(_text), StringConstraints(min_length=1, pattern=r"\S")]
FreeText = Annotated[str, BeforeValidator(_text)]
Patterns = Annotated[list[Annotated[str, AfterValidator(_pattern)]], BeforeValidator(one_or_more)]
Regex = Annotated[str, BeforeValidator(_text), AfterValidator(_regex)]


class ExpectSpec(Schema):
    """``expect``: what must hold once a turn is complete."""

    statements: Patterns = []
    absent: Patterns = []
    removed: Patterns = []
    holds: dict[Id, Patterns] = {}
    answer: Annotated[Any, AfterValidator(_answer)] = None
    reply: Optional[Regex] = None
    understood: bool = True


class BeforeSpec(Schema):
    """``before``: perception changes applied just before the utterance."""

    add: KbSpec = None
    remove: KbSpec = None
    update: KbSpec = None


class ClarifySpec(Schema):
    """One expected clarification question (a regex, or any) and the speaker's answer."""

    question: Optional[Regex] = None
    answer: Text


class TurnSpec(Schema):
    """One turn as written in the file."""

    speaker: Optional[Id] = None
    before: Optional[BeforeSpec] = None
    say: Text
    clarify: list[ClarifySpec] = []
    expect: Optional[ExpectSpec] = None


class CaseSpec(Schema):
    """One case as written in the file."""

    id: Text
    description: FreeText = ""
    source: FreeText = ""
    speaker: Optional[Id] = None
    kb: KbSpec = None
    mode: Annotated[Any, AfterValidator(_mode)] = None
    opening: Optional[Regex] = None
    turns: Annotated[list[TurnSpec], Field(min_length=1)]


class CorpusFile(ScenarioFile):
    """A whole corpus file: the scenario header, a suite name and its cases."""

    suite: Text
    description: FreeText = ""
    cases: list[CaseSpec]


def _expect(spec: Optional[ExpectSpec]) -> Expect:
    """The typed expectations of a turn."""
    if spec is None:
        return Expect()
    return Expect(statements=tuple(spec.statements), absent=tuple(spec.absent), removed=tuple(spec.removed),
                  holds=kb_mapping(spec.holds), answer=spec.answer if "answer" in spec.model_fields_set else None,
                  reply=spec.reply, understood=spec.understood)


def _turn(spec: TurnSpec, speaker: str) -> Turn:
    """The typed turn; its speaker defaults to the case's."""
    before = {action: kb_mapping(getattr(spec.before, action))
              for action in BEFORE_KEYS if spec.before is not None and getattr(spec.before, action) is not None}
    return Turn(speaker=spec.speaker or speaker, say=spec.say, before=before,
                clarify=tuple(Clarify(question=c.question, answer=c.answer) for c in spec.clarify),
                expect=_expect(spec.expect))


def _case(spec: CaseSpec, suite: Scenario) -> Case:
    """The typed case; its agents are every model key and speaker it involves."""
    speaker = spec.speaker or suite.speaker
    kb = kb_mapping(spec.kb)
    turns = tuple(_turn(t, speaker) for t in spec.turns)
    mappings = [suite.kb, kb] + [m for t in turns for m in t.before.values()] + [t.expect.holds for t in turns]
    agents = agents_of(mappings, [suite.speaker, speaker] + [t.speaker for t in turns], suite.robot)
    mode = spec.mode if "mode" in spec.model_fields_set else None
    return Case(id=spec.id, turns=turns, kb=kb, description=spec.description, source=spec.source,
                agents=tuple(agents), speaker=speaker, mode=mode, opening=spec.opening)


def suite_from_document(doc: Document) -> Suite:
    """Validate a parsed corpus file whole and type it."""
    def case_of(path: tuple) -> Optional[str]:
        """The id of the case a key path lies in, for the messages."""
        if len(path) >= 2 and path[0] == "cases" and isinstance(path[1], int):
            item = doc.data["cases"][path[1]]
            if isinstance(item, dict) and isinstance(item.get("id"), (str, int)):
                return str(item["id"])
        return None

    spec = doc.validate(CorpusFile, case_of)
    seen: set[str] = set()
    for i, case in enumerate(spec.cases):
        if case.id in seen:
            raise doc.error(("cases", i, "id"), "duplicate case id in this suite", case.id)
        seen.add(case.id)
    scenario = scenario_of(spec, doc)
    return Suite(name=spec.suite, file=Path(doc.file), scenario=scenario,
                 cases=tuple(_case(c, scenario) for c in spec.cases), description=spec.description)


def load_suite(path: Any) -> Suite:
    """Read and fully validate one corpus file (DataFileError naming file, line, case and key)."""
    return suite_from_document(datafiles.read(path))


def find_corpus_files(paths: list[Any]) -> list[Path]:
    """Corpus files named on the command line; folders are searched recursively for ``*.yaml``."""
    files: list[Path] = []
    for p in map(Path, paths):
        if p.is_dir():
            files.extend(sorted(q for q in p.rglob("*.yaml") if q.is_file()))
        elif p.is_file():
            files.append(p)
        else:
            raise ScenarioError(p, "(file)", "no such file or folder")
    return list(dict.fromkeys(files))
