"""The harness itself, end to end: real pipeline, real embedded KB, small corpus files in a temp dir.

Each expectation key is exercised on both paths. Pass paths rely only on the
most basic behaviour of the thesis examples (figure 5.4-5.6 level) or on the
KB itself (``holds`` on the initial knowledge); fail paths are provoked
deliberately (an expectation that cannot hold), so they do not depend on fine
pipeline behaviour. The corpus runs once per module and every test reads the
results.
"""

from __future__ import annotations

import json
import textwrap

import pytest

from dialogs.cli import main

BANANAS = """
      human:
        - banana_01 rdf:type Banana
        - banana_01 hasColor yellow
        - banana_02 rdf:type Banana
        - banana_02 hasColor green
"""

CORPUS = f"""
suite: harness
speaker: human
kb:
  all:
    - table_1 rdf:type Table
cases:
  # ---------------------------------------------------------------- passing
  - id: pass-statements-absent-reply
    kb:
      human: [banana_01 rdf:type Banana, banana_01 hasColor yellow]
    turns:
      - say: The yellow banana is big.
        expect:
          statements: ["* * *", banana_01 hasSize big]
          absent: [nothing_here neverAdded anything, "?x neverAdded ?x"]
          reply: "."
  - id: pass-holds-initial-and-joint
    kb:{BANANAS}
    turns:
      - say: The yellow banana is big.
        expect:
          holds:
            human: [banana_01 hasColor yellow, "?b rdf:type Banana", "?b hasColor green"]
            all: [table_1 rdf:type Table]
  - id: pass-before-then-holds
    turns:
      - before:
          add: {{human: [cup_1 rdf:type Cup, cup_1 isOn table_1]}}
        say: What is on the table?
        expect:
          holds:
            human: [cup_1 isOn table_1]
            myself: [table_1 rdf:type Table]
          absent: [cup_1 isOn table_1]
  - id: pass-clarify
    kb:{BANANAS}
    turns:
      - say: The banana is good.
        clarify:
          - question: yellow.*green|green.*yellow
            answer: The green one.
        expect:
          statements: [banana_02 hasFeature good]
  - id: pass-clarify-any-question
    kb:{BANANAS}
    turns:
      - say: The banana is good.
        clarify:
          - answer: The green one.
  - id: pass-not-understood
    turns:
      - say: Give me the flurbotron.
        expect:
          understood: false
  - id: pass-removed
    kb:
      all: [bottle_1 rdf:type Bottle, bottle_1 isOn table_1]
    turns:
      - say: The bottle is not on the table.
        expect:
          removed: [bottle_1 isOn table_1, "?b isOn ?t"]
  - id: pass-answer
    kb:
      all: [cup_1 rdf:type Cup, cup_1 isOn table_1]
    turns:
      - say: What is on the table?
        expect:
          answer: [cup_1]
  # ---------------------------------------------------------------- failing
  - id: fail-statements
    kb:
      human: [banana_01 rdf:type Banana, banana_01 hasColor yellow]
    turns:
      - say: The yellow banana is big.
        expect:
          statements: [nothing_here neverAdded anything]
  - id: fail-statements-joint
    kb:
      human: [banana_01 rdf:type Banana, banana_01 hasColor yellow]
    turns:
      - say: The yellow banana is big.
        expect:
          statements: ["?x hasSize big", "?x neverAdded ?y"]
  - id: fail-absent
    kb:
      human: [banana_01 rdf:type Banana, banana_01 hasColor yellow]
    turns:
      - say: The yellow banana is big.
        expect:
          absent: ["* * *"]
  - id: fail-removed
    kb:
      human: [banana_01 rdf:type Banana, banana_01 hasColor yellow]
    turns:
      - say: The yellow banana is big.
        expect:
          removed: ["* * *"]
  - id: fail-holds
    kb:{BANANAS}
    turns:
      - say: The yellow banana is big.
        expect:
          holds:
            human: ["?b hasColor yellow", "?b hasColor green"]
  - id: fail-answer
    kb:
      all: [cup_1 rdf:type Cup, cup_1 isOn table_1]
    turns:
      - say: What is on the table?
        expect:
          answer: [not_the_cup]
  - id: fail-answer-polar
    kb:
      all: [cup_1 rdf:type Cup, cup_1 isOn table_1]
    turns:
      - say: What is on the table?
        expect:
          answer: yes
  - id: fail-reply
    turns:
      - say: Hello!
        expect:
          reply: zzz-never-said-zzz
  - id: fail-understood-false
    kb:
      human: [banana_01 rdf:type Banana, banana_01 hasColor yellow]
    turns:
      - say: The yellow banana is big.
        expect:
          understood: false
  - id: fail-understood-default
    turns:
      - say: Give me the flurbotron.
  - id: fail-clarify-unexpected
    kb:{BANANAS}
    turns:
      - say: The banana is good.
  - id: fail-clarify-too-few-asked
    kb:{BANANAS}
    turns:
      - say: The banana is good.
        clarify:
          - answer: The green one.
          - answer: The green one.
  - id: fail-clarify-regex
    kb:{BANANAS}
    turns:
      - say: The banana is good.
        clarify:
          - question: zzz-no-such-question
            answer: The green one.
  - id: fail-first-turn-stops-the-case
    turns:
      - say: Hello!
        expect:
          reply: zzz-never-said-zzz
      - say: Hello again!
"""


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    """Run the corpus once: (exit status, stdout lines, report dict)."""
    folder = tmp_path_factory.mktemp("corpus")
    (folder / "harness.yaml").write_text(textwrap.dedent(CORPUS))
    report = folder / "report.json"
    import contextlib
    import io
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        status = main(["eval", str(folder), "--report", str(report)])
    return status, out.getvalue().splitlines(), json.loads(report.read_text())


def case(run, case_id):
    _status, _lines, report = run
    return next(c for s in report["suites"] for c in s["cases"] if c["id"] == case_id)


def line(run, case_id):
    _status, lines, _report = run
    return next(l for l in lines if f"  {case_id}  " in l)


PASSING = ["pass-statements-absent-reply", "pass-holds-initial-and-joint", "pass-before-then-holds", "pass-clarify",
           "pass-clarify-any-question", "pass-not-understood", "pass-removed", "pass-answer"]

FAILING = {
    # id: words the first failure must contain
    "fail-statements": ["no added statement matches nothing_here neverAdded anything"],
    "fail-statements-joint": ["?x neverAdded ?y"],
    "fail-absent": ["absent pattern * * *"],
    "fail-removed": ["no removed statement matches * * *", "removed: nothing"],
    "fail-holds": ["does not hold in model human"],
    "fail-answer": ["expected [not_the_cup]"],
    "fail-answer-polar": ["expected yes"],
    "fail-reply": ["does not match /zzz-never-said-zzz/"],
    "fail-understood-false": ["expected the system to say it could not understand"],
    "fail-understood-default": ["did not understand"],
    "fail-clarify-unexpected": ["unexpected clarification question", "expected 0 questions"],
    "fail-clarify-too-few-asked": ["expected 2 clarification questions, the system asked 1"],
    "fail-clarify-regex": ["does not match /zzz-no-such-question/"],
    "fail-first-turn-stops-the-case": ["turn 1"],
}


@pytest.mark.parametrize("case_id", PASSING)
def test_pass_paths(run, case_id):
    assert case(run, case_id)["passed"], case(run, case_id)["failures"]
    assert "  pass  " in line(run, case_id)


@pytest.mark.parametrize("case_id", sorted(FAILING))
def test_fail_paths_say_what_failed(run, case_id):
    result = case(run, case_id)
    assert not result["passed"]
    for words in FAILING[case_id]:
        assert words in result["failures"][0], result["failures"]
        assert words in line(run, case_id)


def test_a_failed_turn_ends_its_case(run):
    assert len(case(run, "fail-first-turn-stops-the-case")["turns"]) == 1


def test_exit_status_and_closing_line(run):
    status, lines, report = run
    assert status == 1
    assert lines[-1] == f"{len(PASSING)} passed, {len(FAILING)} failed"
    assert len(lines) == len(PASSING) + len(FAILING) + 3          # the cases, a table of one suite, the total
    assert lines[-3].split() == ["suite", "passed", "failed", "p50", "ms"]
    assert lines[-2].split()[:3] == ["harness", str(len(PASSING)), str(len(FAILING))]
    assert lines[0].startswith("harness  pass-statements-absent-reply  pass  ") and lines[0].endswith(" ms")


def test_report_shape(run):
    _status, _lines, report = run
    assert set(report) == {"passed", "failed", "latency_ms", "suites"}
    assert (report["passed"], report["failed"]) == (len(PASSING), len(FAILING))
    assert set(report["latency_ms"]) == {"p50", "p95"}
    assert 0 < report["latency_ms"]["p50"] <= report["latency_ms"]["p95"]
    (suite,) = report["suites"]
    assert set(suite) == {"suite", "file", "cases"} and suite["suite"] == "harness"
    assert suite["file"].endswith("harness.yaml")
    for c in suite["cases"]:
        assert set(c) == {"id", "passed", "failures", "turns"}
        for t in c["turns"]:
            assert set(t) == {"speaker", "say", "reply", "clarifications", "added", "removed", "answer", "latency_ms",
                              "kb_calls", "kb_calls_max"}
            assert isinstance(t["kb_calls"], int) and t["kb_calls"] >= 0
            assert 0 <= t["kb_calls_max"] <= t["kb_calls"]
            assert t["speaker"] == "human" and isinstance(t["added"], list) and t["latency_ms"] >= 0
    clarified = case(run, "pass-clarify")["turns"][0]
    assert clarified["clarifications"][0]["answer"] == "The green one."
    assert "banana_02 hasFeature good" in clarified["added"]
    assert case(run, "pass-answer")["turns"][0]["answer"] == ["cup_1"]


def test_filter_and_exit_0(tmp_path, capsys):
    (tmp_path / "h.yaml").write_text(textwrap.dedent(CORPUS))
    assert main(["eval", str(tmp_path), "--filter", "harness/pass-(answer|not-understood)$"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[-1] == "2 passed, 0 failed"


def test_cases_start_from_a_fresh_kb(tmp_path, capsys):
    """What a case adds must not leak into the next case."""
    (tmp_path / "fresh.yaml").write_text(textwrap.dedent("""
        suite: fresh
        cases:
          - id: adds
            turns:
              - before: {add: {human: [leak_1 rdf:type Cup]}}
                say: Hello!
                expect: {holds: {human: [leak_1 rdf:type Cup]}}
          - id: does-not-see-it
            turns:
              - say: Hello!
                expect: {holds: {human: [leak_1 rdf:type Cup]}}
    """))
    assert main(["eval", str(tmp_path)]) == 1
    out = capsys.readouterr().out
    assert "fresh  adds  pass" in out and "fresh  does-not-see-it  FAIL" in out
