"""Corpus cases in a dialogue mode (``mode``, ``opening``): validated like any key, played by the real harness."""

from __future__ import annotations

import json
import textwrap

from dialogs.cli import main

SCENE = """
suite: modes
speaker: human
kb:
  all: [table rdf:type Table, obj_7 rdf:type Object, obj_7 isOn table]
  myself: [obj_7 isVisible true]
cases:
"""


def write(tmp_path, cases: str):
    path = tmp_path / "modes.yaml"
    path.write_text(SCENE + textwrap.indent(textwrap.dedent(cases), "  "))
    return path


def test_a_case_opens_its_mode_and_checks_the_opening(tmp_path, capsys):
    path = write(tmp_path, """
        - id: opening-matches
          mode: odd-one-out
          opening: ^what is this thing on the table\\?$
          turns:
            - say: a mug
              expect:
                statements: [obj_7 rdf:type Mug]
        - id: opening-does-not-match
          mode: point-and-learn
          opening: what is this
          turns:
            - say: hello
        - id: no-mode-no-question
          turns:
            - say: a mug
              expect:
                understood: false
    """)
    report = tmp_path / "report.json"
    assert main(["eval", str(path), "--report", str(report)]) == 1
    out = capsys.readouterr().out
    assert "modes  opening-matches  pass" in out and "modes  no-mode-no-question  pass" in out
    assert "opening of the mode 'point-and-learn': 'Show me something and tell me what it is.' does not match " \
           "/what is this/" in out
    cases = {c["id"]: c for c in json.loads(report.read_text())["suites"][0]["cases"]}
    assert cases["opening-matches"]["opening"] == "What is this thing on the table?"
    assert "opening" not in cases["no-mode-no-question"]


def test_mode_questions_are_clarify_items(tmp_path, capsys):
    path = write(tmp_path, """
        - id: one-question-too-few
          mode: odd-one-out
          turns:
            - say: a samovar
    """)
    assert main(["eval", str(path)]) == 1
    assert "unexpected clarification question 'What is a samovar?'" in capsys.readouterr().out


def test_a_bad_mode_is_a_malformed_file(tmp_path, capsys):
    for mode, reason in (("spy", "no mode 'spy'"), ("{name: spy-guess, secret: obj_7}", "takes no option 'secret'"),
                         ("{name: spy-answer, colour: red}", "unknown mode option 'colour'")):
        path = write(tmp_path, f"""
            - id: bad
              mode: {mode}
              turns:
                - say: hello
        """)
        assert main(["eval", str(path)]) == 2
        err = capsys.readouterr().err
        assert "modes.yaml:" in err and "case 'bad': cases[0].mode" in err and reason in err, err
        assert main(["check", str(path)]) == 1
        capsys.readouterr()
