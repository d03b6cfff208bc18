"""Any input gives a ParseResult, quickly: empty, punctuation, huge, emoji, control characters, other languages."""

from __future__ import annotations

import json
import time

import pytest

from dialogs.parser.preprocess import MAX_CHARS, MAX_SENTENCES

ODD_INPUTS = [
    "", " ", "\n\n", "...", "?!?!", ",,,", "-", "😀😀😀", "👍", "\x00\x01\x07\x1b[31m", "\t\r\n",
    "{}", "[]", "\"\"", "'", "''''", "\\", "give me the {bottle}", "give me the \"bottle\"",
    "Gib mir die Flasche", "Donne-moi la bouteille", "给我瓶子", "бутылка", "مرحبا",
    "1234567890", "3.14", "a", "the", "of of of of", "and and and", "? ? ?", "!!!!!!!!",
    "e.g. i.e. etc.", "http://example.com/a?b=c", "<script>alert(1)</script>", "DROP TABLE;",
    "bottle" * 200, "the " * 3000, ("give me the bottle, " * 500), "a" * 100_000,
    "give me the bottle of the box of the cup of the plate of the table of the room " * 30,
    "very " * 400 + "big",
]


@pytest.mark.parametrize("text", ODD_INPUTS, ids=[repr(t[:20]) for t in ODD_INPUTS])
def test_never_crashes(parse, text):
    start = time.perf_counter()
    result = parse(text)
    elapsed = time.perf_counter() - start
    data = result.to_json()
    json.dumps(data)                       # serialisable
    assert data["input"] == text
    assert data["sentences"], "at least one sentence, 'unknown' if nothing better"
    for s in data["sentences"]:
        assert s["type"] in ("statement", "imperative", "yes_no_question", "w_question", "agreement",
                             "disagreement", "greeting", "farewell", "gratitude", "apology",
                             "exclamation", "start", "unknown")
    assert elapsed < 10, f"took {elapsed:.1f}s"


def test_nothing_parseable_is_unknown(parse):
    for text in ("", "...", "😀", "\x00\x07"):
        sentences = parse(text).sentences
        assert [s.type for s in sentences] == ["unknown"]


def test_long_input_is_truncated_and_says_so(parse):
    text = "Give me the bottle. " * 200
    result = parse(text)
    assert result.truncated is True
    assert result.to_json()["truncated"] is True
    assert len(result.sentences) <= MAX_SENTENCES * 3
    assert all(s.type == "imperative" for s in result.sentences)
    big = parse("x" * (MAX_CHARS * 20))
    assert big.truncated is True and len(big.preprocessed) <= MAX_CHARS


def test_short_input_is_not_truncated(parse):
    assert parse("Give me the bottle.").truncated is False


def test_non_string_input(parse):
    assert parse(None).sentences[0].type == "unknown"
    assert parse(42).input == "42"


def test_quotes_and_braces_in_a_word_are_kept_out_of_structure(parse):
    s = parse('give me the "red" {bottle}').sentences[0]
    assert s.type == "imperative"
    obj = s.verbs[0].direct_objects[0]
    assert obj.noun == "bottle" and obj.adjectives == (("red", ()),)


@pytest.mark.parametrize("text", ["Gib mir die Flasche", "Dame la botella por favor", "Donne moi la bouteille",
                                  "asdf qwerty zxcv", "给我瓶子", "Дай мне бутылку"])
def test_other_languages_and_gibberish_are_unknown(parse, text):
    assert [s.type for s in parse(text).sentences] == ["unknown"]


@pytest.mark.parametrize("text", ["put the zorglub on the flibbertigibbet", "give Jido-E to Tom",
                                  "Xavier Brossard and Nicolas Darrot are here"])
def test_unknown_words_in_english_are_parsed(parse, text):
    assert parse(text).sentences[0].type in ("imperative", "statement")


# ------------------------------------------------------------------ errors are seen (issue 9, point 8)
def test_a_rule_bug_keeps_the_input_and_is_logged_with_its_traceback(lexicon, caplog):
    """A broken word list makes a rule raise on one sentence (the tag-question rule): that sentence is kept
    (type unknown), the other sentence of the input is parsed, and the bug is logged at error level with
    its traceback."""
    import dataclasses
    import logging

    from dialogs.parser import parse

    broken = dataclasses.replace(lexicon, tag_words=None)      # ``word in None`` raises TypeError
    with caplog.at_level(logging.ERROR, logger="dialogs.parser"):
        result = parse("The cup is red, right? Give me the cup.", broken)
    assert [s.type for s in result.sentences] == ["unknown", "imperative"]
    assert result.sentences[0].text == "The cup is red, right?"
    errors = [r for r in caplog.records if r.levelno == logging.ERROR]
    assert len(errors) == 1 and "The cup is red, right?" in errors[0].getMessage()
    assert errors[0].exc_info and errors[0].exc_info[0] is TypeError


def test_an_impossible_repaired_tree_keeps_the_old_one_and_is_logged(nlp, caplog):
    """spaCy refuses a head out of range (ValueError) and accepts a cycle that no rule could walk: either way
    the repair is dropped with a warning, and the doc keeps spaCy's own tree."""
    import logging

    from dialogs.parser.repair import _arrays, _rebuilt

    doc = nlp("give me the red cup")
    heads, deps, tags, pos, lemmas = _arrays(doc)
    with caplog.at_level(logging.WARNING, logger="dialogs.parser"):
        assert _rebuilt(doc, doc, [0, 0, 9, 4, 0], deps, tags, pos, lemmas) is doc
        assert _rebuilt(doc, doc, [1, 0, 4, 4, 0], deps, tags, pos, lemmas) is doc
        assert _rebuilt(doc, None, heads, deps, tags, ["VERB", "PRON", "DET", "NOPE", "NOUN"], lemmas) is None
    warnings = [r for r in caplog.records if r.levelno == logging.WARNING]
    assert len(warnings) == 3 and all("give me the red cup" in r.getMessage() for r in warnings)
    rebuilt = _rebuilt(doc, None, heads, deps, tags, pos, lemmas)
    assert [t.head.i for t in rebuilt] == heads
