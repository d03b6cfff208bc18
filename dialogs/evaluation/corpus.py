"""Reading and validating corpus files (``../shared/spec/corpus-format.md``) into typed, frozen cases.

Validation is complete before anything runs: a malformed file raises
``ScenarioError`` naming the file, the case and the key, so that the harness can
refuse the whole run (exit status 2) instead of failing cases for the wrong
reason. Unknown keys are errors too: a typo such as ``statments`` would
otherwise make a case pass without checking anything.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional, Union

from dialogs.scenario import (ScenarioError, Scenario, agents_of, check_id, parse_kb_mapping, parse_statements,
                              read_yaml, scenario_from_mapping)

SUITE_KEYS = ("suite", "description", "ontology", "robot", "speaker", "kb", "cases")
CASE_KEYS = ("id", "description", "source", "speaker", "kb", "turns")
TURN_KEYS = ("speaker", "before", "say", "clarify", "expect")
BEFORE_KEYS = ("add", "remove", "update")
CLARIFY_KEYS = ("question", "answer")
EXPECT_KEYS = ("statements", "absent", "removed", "holds", "answer", "reply", "understood")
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


@dataclass(frozen=True)
class Suite:
    """A corpus file: a scenario header plus its cases."""

    name: str
    file: Path
    scenario: Scenario
    cases: tuple[Case, ...]
    description: str = ""


def _unknown_keys(data: dict, allowed: tuple[str, ...], file: Path, where: str, case: Optional[str]) -> None:
    """Refuse keys outside ``allowed`` (typos would silently disable checks)."""
    for key in data:
        if key not in allowed:
            raise ScenarioError(file, f"{where}{key}" if where else str(key),
                                f"unknown key (expected one of: {', '.join(allowed)})", case)


def _text(value: Any, file: Path, key: str, case: Optional[str], *, required: bool = True) -> str:
    """A string field; numbers are accepted as their text (``say: 42``)."""
    if value is None and not required:
        return ""
    if isinstance(value, bool) or not isinstance(value, (str, int, float)):
        raise ScenarioError(file, key, f"must be a string, got {value!r}", case)
    value = str(value)
    if required and not value.strip():
        raise ScenarioError(file, key, "must not be empty", case)
    return value


def _regex(value: Any, file: Path, key: str, case: Optional[str]) -> str:
    """A string that must compile as a regular expression."""
    text = _text(value, file, key, case)
    try:
        re.compile(text, re.IGNORECASE)
    except re.error as exc:
        raise ScenarioError(file, key, f"invalid regular expression {text!r}: {exc}", case) from None
    return text


def _answer(value: Any, file: Path, key: str, case: Optional[str]) -> Union[frozenset[str], str]:
    """The expected answer: a set of ids, or yes/no/unknown (YAML booleans accepted)."""
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, str):
        if value.strip().lower() in POLAR:
            return value.strip().lower()
        return frozenset([check_id(value, file, key, case)])
    if isinstance(value, list):
        return frozenset(check_id(v, file, f"{key}[{i}]", case) for i, v in enumerate(value))
    raise ScenarioError(file, key, f"must be a list of KB ids or yes/no/unknown, got {value!r}", case)


def _expect(data: Any, file: Path, key: str, case: Optional[str]) -> Expect:
    """Validate an ``expect`` mapping."""
    if data is None:
        return Expect()
    if not isinstance(data, dict):
        raise ScenarioError(file, key, "must be a mapping", case)
    _unknown_keys(data, EXPECT_KEYS, file, f"{key}.", case)
    holds: dict[str, tuple[str, ...]] = {}
    if "holds" in data:
        if not isinstance(data["holds"], dict):
            raise ScenarioError(file, f"{key}.holds", "must be a mapping model → patterns", case)
        for model, patterns in data["holds"].items():
            check_id(model, file, f"{key}.holds.{model}", case)
            holds[model] = parse_statements(patterns, file, f"{key}.holds.{model}", case, patterns=True)
    understood = data.get("understood", True)
    if not isinstance(understood, bool):
        raise ScenarioError(file, f"{key}.understood", f"must be true or false, got {understood!r}", case)
    return Expect(
        statements=parse_statements(data.get("statements", []), file, f"{key}.statements", case, patterns=True),
        absent=parse_statements(data.get("absent", []), file, f"{key}.absent", case, patterns=True),
        removed=parse_statements(data.get("removed", []), file, f"{key}.removed", case, patterns=True),
        holds=holds,
        answer=_answer(data["answer"], file, f"{key}.answer", case) if "answer" in data else None,
        reply=_regex(data["reply"], file, f"{key}.reply", case) if "reply" in data else None,
        understood=understood,
    )


def _before(data: Any, file: Path, key: str, case: Optional[str]) -> dict[str, KBMapping]:
    """Validate a ``before`` mapping (add/remove/update → model → statements)."""
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise ScenarioError(file, key, "must be a mapping with add/remove/update", case)
    _unknown_keys(data, BEFORE_KEYS, file, f"{key}.", case)
    return {action: parse_kb_mapping(data[action], file, f"{key}.{action}", case)
            for action in BEFORE_KEYS if action in data}


def _clarify(data: Any, file: Path, key: str, case: Optional[str]) -> tuple[Clarify, ...]:
    """Validate a ``clarify`` list of {question, answer}."""
    if data is None:
        return ()
    if not isinstance(data, list):
        raise ScenarioError(file, key, "must be a list of {question, answer}", case)
    out = []
    for i, item in enumerate(data):
        where = f"{key}[{i}]"
        if not isinstance(item, dict):
            raise ScenarioError(file, where, "must be a mapping {question: REGEX, answer: TEXT}", case)
        _unknown_keys(item, CLARIFY_KEYS, file, f"{where}.", case)
        if "answer" not in item:
            raise ScenarioError(file, f"{where}.answer", "missing (the speaker's reply to the question)", case)
        question = _regex(item["question"], file, f"{where}.question", case) if item.get("question") is not None else None
        out.append(Clarify(question=question, answer=_text(item["answer"], file, f"{where}.answer", case)))
    return tuple(out)


def _case(data: Any, index: int, suite: Scenario, file: Path, seen: set[str]) -> Case:
    """Validate one case; its agents are every model key and speaker it involves."""
    if not isinstance(data, dict):
        raise ScenarioError(file, f"cases[{index}]", "must be a mapping with id and turns")
    if "id" not in data:
        raise ScenarioError(file, f"cases[{index}].id", "missing")
    case_id = _text(data["id"], file, f"cases[{index}].id", None)
    if case_id in seen:
        raise ScenarioError(file, "id", "duplicate case id in this suite", case_id)
    seen.add(case_id)
    _unknown_keys(data, CASE_KEYS, file, "", case_id)
    case_speaker = check_id(data["speaker"], file, "speaker", case_id) if "speaker" in data else suite.speaker
    kb = parse_kb_mapping(data.get("kb"), file, "kb", case_id)
    raw_turns = data.get("turns")
    if not isinstance(raw_turns, list) or not raw_turns:
        raise ScenarioError(file, "turns", "must be a non-empty list of turns", case_id)
    turns = []
    for i, raw in enumerate(raw_turns):
        key = f"turns[{i}]"
        if not isinstance(raw, dict):
            raise ScenarioError(file, key, "must be a mapping with at least 'say'", case_id)
        _unknown_keys(raw, TURN_KEYS, file, f"{key}.", case_id)
        if "say" not in raw:
            raise ScenarioError(file, f"{key}.say", "missing (the utterance)", case_id)
        turns.append(Turn(
            speaker=check_id(raw["speaker"], file, f"{key}.speaker", case_id) if "speaker" in raw else case_speaker,
            say=_text(raw["say"], file, f"{key}.say", case_id),
            before=_before(raw.get("before"), file, f"{key}.before", case_id),
            clarify=_clarify(raw.get("clarify"), file, f"{key}.clarify", case_id),
            expect=_expect(raw.get("expect"), file, f"{key}.expect", case_id),
        ))
    mappings = [suite.kb, kb] + [m for t in turns for m in t.before.values()] + [t.expect.holds for t in turns]
    agents = agents_of(mappings, [suite.speaker, case_speaker] + [t.speaker for t in turns], suite.robot)
    return Case(id=case_id, turns=tuple(turns), kb=kb,
                description=_text(data.get("description"), file, "description", case_id, required=False),
                source=_text(data.get("source"), file, "source", case_id, required=False),
                agents=tuple(agents))


def load_suite(path: Any) -> Suite:
    """Read and fully validate one corpus file."""
    file = Path(path)
    data = read_yaml(file)
    if not isinstance(data, dict):
        raise ScenarioError(file, "(file)", "must hold one YAML mapping with 'suite' and 'cases'")
    _unknown_keys(data, SUITE_KEYS, file, "", None)
    if "suite" not in data:
        raise ScenarioError(file, "suite", "missing (the suite name)")
    name = _text(data["suite"], file, "suite", None)
    scenario = scenario_from_mapping({k: v for k, v in data.items() if k in ("ontology", "robot", "speaker", "kb")},
                                     file)
    cases = data.get("cases")
    if not isinstance(cases, list):
        raise ScenarioError(file, "cases", "missing or not a list of cases")
    seen: set[str] = set()
    return Suite(name=name, file=file, scenario=scenario,
                 cases=tuple(_case(c, i, scenario, file, seen) for i, c in enumerate(cases)),
                 description=_text(data.get("description"), file, "description", None, required=False))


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
