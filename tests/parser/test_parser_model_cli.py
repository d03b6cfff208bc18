"""The JSON contract, the spaCy loader and the ``dialogs parse`` command (through a real subprocess)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from dialogs.parser.model import ParseResult

ROOT = Path(__file__).resolve().parents[2]
DIALOGS = ROOT / ".venv" / "bin" / "dialogs"
SENTENCE_KEYS = {"text", "type", "aim", "vocative", "subject", "verbs"}
NG_KEYS = {"det", "noun", "proper", "pronoun", "adjectives", "quantifier", "number", "ordinal",
           "complements", "relatives", "conjunction"}
EXTRA_NG_KEYS = {"negative", "text"}      # extra keys, allowed by the spec
VG_KEYS = {"verb", "tense", "negative", "modal", "passive", "direct_objects", "indirect", "secondary",
           "adverbs", "subordinates", "conjunction"}


def _check_sentence(s):
    assert SENTENCE_KEYS <= set(s)
    for g in s["subject"] + ([s["vocative"]] if s["vocative"] else []):
        _check_ng(g)
    for v in s["verbs"]:
        _check_vg(v)


def _check_ng(g):
    assert NG_KEYS <= set(g) and set(g) - NG_KEYS <= EXTRA_NG_KEYS
    assert isinstance(g.get("text", ""), str)
    for a in g["adjectives"]:
        assert isinstance(a[0], str) and isinstance(a[1], list)
    for c in g["complements"]:
        _check_ng(c)
    for r in g["relatives"]:
        _check_sentence(r)


def _check_vg(v):
    assert set(v) == VG_KEYS
    for g in v["direct_objects"]:
        _check_ng(g)
    for i in v["indirect"]:
        assert set(i) == {"prep", "groups"}
        for g in i["groups"]:
            _check_ng(g)
    for s in v["secondary"]:
        _check_vg(s)
    for s in v["subordinates"]:
        _check_sentence(s)


def test_json_has_the_spec_keys_and_round_trips(parse):
    result = parse("remember that I want you to give me my nice blue bottle. Jido, the one that is on the table?")
    data = result.to_json()
    assert {"input", "preprocessed", "sentences"} <= set(data)
    for s in data["sentences"]:
        _check_sentence(s)
    again = ParseResult.from_json(json.loads(json.dumps(data)))
    assert again == result


def test_load_nlp_is_cached(nlp):
    from dialogs.nlp import load_nlp

    assert load_nlp() is nlp
    assert "ner" not in nlp.pipe_names and "parser" in nlp.pipe_names


@pytest.mark.slow
def test_unknown_model_gives_a_clear_error():
    code = ("import os; os.environ['DIALOGS_SPACY_MODEL']='no_such_model_xyz';"
            "from dialogs.nlp import load_nlp, ModelNotFound\n"
            "try:\n    load_nlp()\nexcept ModelNotFound as e:\n    print('ERR', e)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert "ERR" in out.stdout and "no_such_model_xyz" in out.stdout and "Install" in out.stdout


def _run(*args, stdin=None):
    env = dict(os.environ)
    return subprocess.run([str(DIALOGS), "parse", *args], input=stdin, capture_output=True, text=True,
                          timeout=180, env=env)


@pytest.fixture(scope="module")
def cli():
    assert DIALOGS.exists(), f"no {DIALOGS}: the package is not installed (make venv)"
    return _run


@pytest.mark.slow
def test_cli_tree_like_figure_5_3(cli):
    out = cli("remember that I want you to give me my nice blue bottle.")
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert lines[0] == ">> IMPERATIVE"
    text = out.stdout
    for fragment in ("VP: remember", "SUBSENTENCE (aim: that)", "NP: I", "VP: want", "NP: you",
                     "secondary VP: give", "NP: my nice blue bottle", "NP: me"):
        assert fragment in text, fragment


@pytest.mark.slow
def test_cli_json_argument_and_stdin(cli):
    out = cli("--json", "Jido,", "give", "me", "the", "bottle")
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert data["sentences"][0]["type"] == "imperative"
    assert data["sentences"][0]["vocative"]["noun"] == "Jido"
    out = cli("--json", stdin="What's in the box?\nThe green one.\n")
    data = json.loads(out.stdout)
    assert [s["type"] for s in data["sentences"]] == ["w_question", "statement"]


@pytest.mark.slow
def test_cli_lines_gives_json_lines(cli):
    out = cli("--json", "--lines", stdin="yes\n\nGive me the juice\nthe green one\n")
    assert out.returncode == 0, out.stderr
    rows = [json.loads(line) for line in out.stdout.splitlines()]
    assert [r["input"] for r in rows] == ["yes", "", "Give me the juice", "the green one"]
    assert rows[0]["sentences"][0]["type"] == "agreement"
    assert rows[1]["sentences"][0]["type"] == "unknown"
    assert rows[2]["sentences"][0]["verbs"][0]["verb"] == "give"


@pytest.mark.slow
def test_cli_lines_tree(cli):
    out = cli("--lines", stdin="Stop!\nlook at this phone\n")
    assert out.returncode == 0
    assert out.stdout.count(">> IMPERATIVE") == 2


@pytest.mark.slow
def test_cli_odd_stdin(cli):
    out = cli("--json", stdin="\x00\x01 😀 {\"a\": [1,2]} " + "x" * 50_000)
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout)["truncated"] is True


def test_group_text_round_trips_and_is_not_compared(parse):
    from dataclasses import replace

    from dialogs.parser.model import NominalGroup

    result = parse("where is lord of the robots?")
    g = result.sentences[0].subject[0]
    assert g.text == "lord of the robots" and g.complements[0].text == "the robots"
    again = NominalGroup.from_json(json.loads(json.dumps(g.to_json())))
    assert again.text == g.text
    assert replace(g, text="other words") == g and hash(replace(g, text=None)) == hash(g)
    assert "text" not in NominalGroup(noun="cup").to_json()
