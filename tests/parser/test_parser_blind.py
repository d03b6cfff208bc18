"""Blind parser cases, written from the parse format alone (issue 11) and kept unchanged: ``blind/*.yaml``
(round 1, 200 cases), ``blind2/*.yaml`` (round 2, 84 cases, written by someone else) and ``blind3/*.yaml``
(round 3, 84 cases, by a third writer) and ``blind4/*.yaml`` (round 4, 84 cases, a fourth writer).

Same format and matching as ``cases/`` (``parser_matcher.py``). A case is never edited to make it
pass. Those the parser does not pass are marked ``xfail`` (strict, so a fix shows) with the reason:
``NOT_YET`` for expectations that follow the spec but that the parser does not meet yet,
``AGAINST_SPEC`` for expectations that the spec rules out (none so far).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from parser_matcher import check_case, load_cases

HERE = Path(__file__).parent
SETS = {"blind": 200, "blind2": 84, "blind3": 84, "blind4": 84}           # folder -> number of cases
GROUPS = {"complements", "coordination", "modality", "phrasal", "questions", "short", "vocatives"}
CASES = [(s, f.stem, c) for s in SETS for f in sorted((HERE / s).glob("*.yaml")) for c in load_cases(f)]

_PREPOSITIONAL_VERB = ("'run into' (meet by chance) is read as verb + preposition + object, like 'sit in the "
                       "chair': the language data's phrasal_verbs list, which makes 'look after' and 'fill in' "
                       "keep their particle, leaves it out on purpose, because for a robot 'run into the "
                       "kitchen' is a motion to a place; nothing in the sentence tells the two apart, and "
                       "the spaCy model carries no multi-word verb either")
_NAME_OR_TITLE = ("a capitalised first word before a comma is a name ('Sofia', kept as typed) or a title "
                  "('Doctor', 'Professor', lower-cased in blind2 and blind3): nothing in the sentence tells them "
                  "apart, nor does the model: its WordNet lists are lower-cased and hold 'sofia' (the city) as a "
                  "common noun, its entity recogniser finds no person there, and its tagger's NN/NNP on such "
                  "words was no better than chance over 24 titles and 26 names in a few frames")
NOT_YET = {
    ("blind", "phrasal", "I ran into Paolo at the bakery."): _PREPOSITIONAL_VERB,
    ("blind2", "phrasal", "I ran into Carla at the station."): _PREPOSITIONAL_VERB,
    ("blind3", "phrasal", "I ran into my old teacher at the station."): _PREPOSITIONAL_VERB,
    ("blind3", "vocatives", "Sofia, are you ready?"): _NAME_OR_TITLE,
    ("blind4", "phrasal", "I ran into the director at the market."): _PREPOSITIONAL_VERB,
}
AGAINST_SPEC: dict[tuple[str, str, str], str] = {}


def _param(folder: str, stem: str, case: dict):
    key = (folder, stem, case["text"])
    reason = AGAINST_SPEC.get(key) or NOT_YET.get(key)
    marks = [pytest.mark.xfail(reason=reason, strict=True)] if reason else []
    return pytest.param(case, marks=marks, id=f"{folder}:{stem}:{case['text'][:50]}")


@pytest.mark.parametrize("case", [_param(s, f, c) for s, f, c in CASES])
def test_blind_case(parse, case):
    check_case(parse, case)


@pytest.mark.parametrize("folder", list(SETS))
def test_blind_set_is_complete(folder):
    """Every set has its cases in the 7 groups of issue 11, and every marked case is still among them."""
    cases = [(f, c) for s, f, c in CASES if s == folder]
    assert {f for f, _ in cases} == GROUPS
    assert len(cases) == SETS[folder]
    keys = {(folder, f, c["text"]) for f, c in cases}
    marked = {k for k in set(NOT_YET) | set(AGAINST_SPEC) if k[0] == folder}
    assert marked <= keys
