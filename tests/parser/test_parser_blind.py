"""Blind parser cases: ``blind/*.yaml``, written from the parse format alone (issue 11), kept unchanged.

Same format and matching as ``cases/`` (``parser_matcher.py``). A case is never edited to make it
pass. Those the parser does not pass are marked ``xfail`` (strict, so a fix shows) with the reason:
``NOT_YET`` for expectations that follow the spec but that the parser does not meet yet,
``AGAINST_SPEC`` for expectations that the spec rules out (none so far).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from parser_matcher import check_case, load_cases

BLIND_DIR = Path(__file__).parent / "blind"
CASES = [(f.stem, c) for f in sorted(BLIND_DIR.glob("*.yaml")) for c in load_cases(f)]

_PREPOSITIONAL_VERB = ("a prepositional verb ('look after', 'run into', 'fill in') is read by spaCy as "
                       "verb + preposition + object, like 'sit in the chair'; telling them apart needs a "
                       "lexicon of prepositional verbs, which the parser does not have yet")
NOT_YET = {
    ("phrasal", "Fill in the form."): _PREPOSITIONAL_VERB,
    ("phrasal", "My sister looks after the twins."): _PREPOSITIONAL_VERB,
    ("phrasal", "I ran into Paolo at the bakery."): _PREPOSITIONAL_VERB,
}
AGAINST_SPEC: dict[tuple[str, str], str] = {}


def _param(stem: str, case: dict):
    key = (stem, case["text"])
    reason = AGAINST_SPEC.get(key) or NOT_YET.get(key)
    marks = [pytest.mark.xfail(reason=reason, strict=True)] if reason else []
    return pytest.param(case, marks=marks, id=f"{stem}:{case['text'][:50]}")


@pytest.mark.parametrize("case", [_param(f, c) for f, c in CASES])
def test_blind_case(parse, case):
    check_case(parse, case)


def test_blind_set_is_complete():
    """The 200 cases of the 7 groups of issue 11, and every marked case still among them."""
    assert {f for f, _ in CASES} == {"complements", "coordination", "modality", "phrasal", "questions",
                                     "short", "vocatives"}
    assert len(CASES) == 200
    keys = {(f, c["text"]) for f, c in CASES}
    assert set(NOT_YET) <= keys and set(AGAINST_SPEC) <= keys
