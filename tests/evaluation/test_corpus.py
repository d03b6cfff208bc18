"""Malformed corpus files: exit status 2, a message naming file, case and key, and no case runs."""

import textwrap

import pytest

from dialogs.cli import main
from dialogs.evaluation.corpus import load_suite
from dialogs.scenario import ScenarioError

GOOD_CASE = """
  - id: ok
    turns:
      - say: hello
"""

MALFORMED = {
    # name: (yaml text, words the message must contain)
    "not-a-mapping": ("- a\n- b\n", ["(file)"]),
    "invalid-yaml": ("suite: x\ncases: [\n", ["invalid YAML"]),
    "missing-suite": ("cases:" + GOOD_CASE, [":1: suite: missing"]),
    "missing-cases": ("suite: s\n", [":1: cases: missing"]),
    "unknown-suite-key": ("suite: s\ncasess: []\ncases:" + GOOD_CASE, [":2: casess: unknown key (did you mean 'cases'?)"]),
    "case-without-id": ("suite: s\ncases:\n  - turns: [{say: hi}]\n", ["cases[0].id"]),
    "duplicate-id": ("suite: s\ncases:" + GOOD_CASE + GOOD_CASE, ["case 'ok'", "duplicate"]),
    "no-turns": ("suite: s\ncases:\n  - id: c1\n", [":3: case 'c1': cases[0].turns: missing"]),
    "turn-without-say": ("suite: s\ncases:\n  - id: c1\n    turns: [{expect: {reply: x}}]\n",
                         ["case 'c1'", "turns[0].say"]),
    "typo-in-expect": ("suite: s\ncases:\n  - id: c1\n    turns: [{say: hi, expect: {statments: [a b c]}}]\n",
                       ["case 'c1'", "turns[0].expect.statments", "unknown key"]),
    "two-term-statement": ("suite: s\ncases:\n  - id: c1\n    kb: {human: [banana hasColor]}\n    turns: [{say: hi}]\n",
                           ["case 'c1'", "kb.human[0]", "subject predicate object"]),
    "star-in-kb": ("suite: s\nkb: {all: ['* rdf:type Banana']}\ncases:" + GOOD_CASE, ["kb.all[0]", "only allowed in patterns"]),
    "bad-regex": ("suite: s\ncases:\n  - id: c1\n    turns: [{say: hi, expect: {reply: '(unclosed'}}]\n",
                  ["case 'c1'", "turns[0].expect.reply", "regular expression"]),
    "clarify-without-answer": ("suite: s\ncases:\n  - id: c1\n    turns: [{say: hi, clarify: [{question: x}]}]\n",
                               ["case 'c1'", "turns[0].clarify[0].answer"]),
    "bad-understood": ("suite: s\ncases:\n  - id: c1\n    turns: [{say: hi, expect: {understood: maybe}}]\n",
                       ["turns[0].expect.understood"]),
    "bad-answer": ("suite: s\ncases:\n  - id: c1\n    turns: [{say: hi, expect: {answer: {a: b}}}]\n",
                   ["turns[0].expect.answer"]),
    "bad-before-action": ("suite: s\ncases:\n  - id: c1\n    turns: [{say: hi, before: {insert: {human: [a b c]}}}]\n",
                          ["turns[0].before.insert"]),
    "bad-holds-pattern": ("suite: s\ncases:\n  - id: c1\n    turns: [{say: hi, expect: {holds: {human: [a b]}}}]\n",
                          ["turns[0].expect.holds.human[0]"]),
    "missing-ontology": ("suite: s\nontology: nowhere.ttl\ncases:" + GOOD_CASE, [":2: ontology: no such ontology file", "nowhere.ttl"]),
    "bad-speaker": ("suite: s\ncases:\n  - id: c1\n    speaker: 'two words'\n    turns: [{say: hi}]\n",
                    [":4: case 'c1': cases[0].speaker: must be an id"]),
}


@pytest.mark.parametrize("name", sorted(MALFORMED))
def test_malformed_file_exits_2_naming_file_case_and_key(tmp_path, capsys, name):
    text, words = MALFORMED[name]
    good = tmp_path / "a-good.yaml"
    good.write_text("suite: good\ncases:" + GOOD_CASE)
    bad = tmp_path / f"{name}.yaml"
    bad.write_text(text)
    status = main(["eval", str(tmp_path)])
    out, err = capsys.readouterr()
    assert status == 2
    assert str(bad) in err
    for word in words:
        assert word in err, f"{word!r} not in {err!r}"
    assert out == "", "no case may run when a file is malformed"


def test_missing_path_exits_2(tmp_path, capsys):
    assert main(["eval", str(tmp_path / "nope.yaml")]) == 2
    assert "nope.yaml" in capsys.readouterr().err


def test_bad_filter_regex_exits_2(tmp_path, capsys):
    (tmp_path / "a.yaml").write_text("suite: good\ncases:" + GOOD_CASE)
    assert main(["eval", str(tmp_path), "--filter", "("]) == 2
    assert "--filter" in capsys.readouterr().err


def test_valid_file_loads_with_defaults_and_yaml_words_stay_strings(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text(textwrap.dedent("""
        suite: s
        speaker: tom
        kb:
          all: [videoTape1 rdf:type VideoTape]
          jerry: [videoTape1 isVisible true]
        cases:
          - id: c1
            turns:
              - say: no
                expect: {answer: yes}
              - speaker: bob
                say: on
                clarify: [{answer: yes}]
                expect: {answer: [a, b], understood: false}
    """))
    suite = load_suite(path)
    assert suite.scenario.speaker == "tom" and suite.scenario.robot == "myself"
    assert suite.scenario.ontology == "commonsense"
    case = suite.cases[0]
    assert [t.say for t in case.turns] == ["no", "on"]
    assert case.turns[0].speaker == "tom" and case.turns[1].speaker == "bob"
    assert case.turns[0].expect.answer == "yes"
    assert case.turns[1].expect.answer == frozenset({"a", "b"})
    assert case.turns[1].clarify[0].question is None and case.turns[1].clarify[0].answer == "yes"
    assert set(case.agents) == {"jerry", "tom", "bob"}


def test_scenario_error_message_names_everything():
    err = ScenarioError("f.yaml", "cases[3].turns[1].say", "missing", line=12, case="c7")
    assert str(err) == "f.yaml:12: case 'c7': cases[3].turns[1].say: missing"
