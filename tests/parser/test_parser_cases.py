"""Table-driven parser tests: each case of ``cases/*.yaml`` is an input and the partial structure expected.

Case keys: ``text``; ``s`` (list of partial SENTENCE objects, one per parsed
sentence, see ``parser_matcher.py``); optional ``pre`` (expected preprocessed text);
optional ``why`` (what the case covers).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from parser_matcher import check_case, load_cases

CASES_DIR = Path(__file__).parent / "cases"
CASES = [(f.stem, c) for f in sorted(CASES_DIR.glob("*.yaml")) for c in load_cases(f)]


@pytest.mark.parametrize("case", [c for _, c in CASES], ids=[f"{f}:{c['text'][:50]}" for f, c in CASES])
def test_case(parse, case):
    check_case(parse, case)


def test_enough_cases():
    files = {f for f, _ in CASES}
    assert {"thesis", "constructions", "sloppy"} <= files
    assert sum(1 for f, _ in CASES if f != "thesis") >= 150
