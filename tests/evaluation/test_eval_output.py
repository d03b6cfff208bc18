"""What ``dialogs eval`` prints and writes: the spec's lines, a table per suite, JUnit XML, a bar on a terminal."""

from __future__ import annotations

import sys
from pathlib import Path
from xml.etree import ElementTree as ET

import pytest

from .terminal import Terminal

from dialogs.cli import main

CORPUS = """
suite: {name}
kb:
  human: [tape_1 rdf:type VideoTape, tape_1 isOn table_1, table_1 rdf:type Table]
cases:
  - id: where-is-the-tape
    turns:
      - say: where is the tape?
        expect: {{answer: [table_1]}}
  - id: wrong-on-purpose
    turns:
      - say: where is the tape?
        expect: {{answer: [nowhere_1]}}
"""


@pytest.fixture
def corpus(tmp_path):
    for name in ("alpha", "beta"):
        (tmp_path / f"{name}.yaml").write_text(CORPUS.format(name=name))
    return tmp_path


def test_lines_table_and_junit(corpus, tmp_path, capsys):
    junit = tmp_path / "out" / "junit.xml"
    junit.parent.mkdir()
    assert main(["eval", str(corpus), "--junit", str(junit)]) == 1
    out, err = capsys.readouterr()
    lines = out.splitlines()
    assert lines[0].startswith("alpha  where-is-the-tape  pass  ")
    assert lines[1].startswith("alpha  wrong-on-purpose  FAIL  ")
    assert lines[4].split() == ["suite", "passed", "failed", "p50", "ms"]
    assert lines[5].split()[:3] == ["alpha", "1", "1"] and lines[6].split()[:3] == ["beta", "1", "1"]
    assert lines[-1] == "2 passed, 2 failed"        # the spec's last line stays last
    assert "\r" not in err and "cases" not in err    # no progress bar when piped

    root = ET.parse(junit).getroot()
    assert root.tag == "testsuites" and root.get("tests") == "4" and root.get("failures") == "2"
    suites = root.findall("testsuite")
    assert [s.get("name") for s in suites] == ["alpha", "beta"]
    cases = suites[0].findall("testcase")
    assert [c.get("name") for c in cases] == ["where-is-the-tape", "wrong-on-purpose"]
    assert cases[0].find("failure") is None
    failure = cases[1].find("failure")
    assert "nowhere_1" in failure.get("message") and failure.text


def test_unwritable_junit_file_is_exit_2(corpus, tmp_path, capsys):
    assert main(["eval", str(corpus / "alpha.yaml"), "--junit", str(tmp_path / "no" / "dir" / "j.xml")]) == 2
    assert "cannot write the JUnit file" in capsys.readouterr().err


@pytest.mark.slow
def test_progress_bar_on_a_terminal(corpus):
    exe = Path(sys.executable).with_name("dialogs")
    with Terminal([str(exe), "eval", str(corpus)]) as term:
        text = term.expect(b"2 passed, 2 failed").decode(errors="replace")
        assert term.wait() == 1
    assert "] 0/4 cases" in text and "] 2/4 cases, 1 failed" in text, text
