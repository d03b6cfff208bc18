"""Every case of corpus/phenomena-*.yaml passes through the real parser, Session and embedded KB."""

from pathlib import Path

import pytest

from dialogs.evaluation.corpus import load_suite
from dialogs.evaluation.runner import Harness

CORPUS = Path(__file__).resolve().parents[2] / "corpus"
SUITES = [load_suite(p) for p in sorted(CORPUS.glob("phenomena-*.yaml"))]
CASES = [(s, c) for s in SUITES for c in s.cases]


@pytest.fixture(scope="module")
def harness():
    h = Harness("embedded")
    yield h
    h.close()


def test_enough_phenomena_cases():
    assert len(CASES) >= 80


@pytest.mark.slow   # `dialogs eval corpus/` plays them too
@pytest.mark.parametrize("suite,case", CASES, ids=[f"{s.name}/{c.id}" for s, c in CASES])
def test_case(harness, suite, case):
    result = harness.run_case(suite, case)
    assert result.passed, "\n".join(result.failures)
