"""Preprocessing and numbers in words, without spaCy."""

from __future__ import annotations

import pytest

from dialogs.parser.numbers import convert_number_words, ordinal_suffix, ordinal_value
from dialogs.parser.preprocess import preprocess, split_sentences

EXPANSIONS = [
    ("I'm here", "I am here"),
    ("you're nice", "you are nice"),
    ("it's red", "it is red"),
    ("it's been done", "it has been done"),
    ("what's that", "what is that"),
    ("where's the cup", "where is the cup"),
    ("Tom's cup", "Tom's cup"),                # possessive kept
    ("I'll go", "I will go"),
    ("I'd like tea", "I would like tea"),
    ("I'd better go", "I had better go"),
    ("we've seen it", "we have seen it"),
    ("don't", "do not"),
    ("Don't touch", "Do not touch"),
    ("isn't it", "is not it"),
    ("can't", "can not"),
    ("cannot", "can not"),
    ("won't", "will not"),
    ("shan't", "shall not"),
    ("let's go", "let us go"),
    ("I wanna go", "I want to go"),
    ("I'm gonna go", "I am going to go"),
    ("I gotta go", "I got to go"),
    ("lemme see", "let me see"),
    ("dont", "do not"),
    ("whats up", "what is up"),
    ("im tired", "I am tired"),
    ("cant", "can not"),
    ("wont", "will not"),
    ("thats it", "that is it"),
    ("youre", "you are"),
    ("isnt", "is not"),
    ("pls give", "please give"),
    ("plz give", "please give"),
    ("i am", "I am"),
    ("it’s a cup", "it is a cup"),
    ("GIVE ME THE BOTTLE", "give me the bottle"),
    ("the WHITE CLUSTER", "the white cluster"),
    ("PR2 is here", "PR2 is here"),
    ("I see", "I see"),
    ("twenty two", "22"),
    ("twenty-two", "22"),
    ("one hundred and five cups", "105 cups"),
    ("the thirty thousand twenty eighth", "the 30028th"),
    ("the twenty first", "the 21st"),
    ("two cups", "two cups"),
    ("the fourth", "the fourth"),
    ("coffee-cup", "coffee-cup"),
    ("give me the bottle,, now", "give me the bottle, now"),
    ("what??", "what?"),
    ("wow!!!", "wow!"),
    (", give it", "give it"),
    ("give it ,.", "give it."),
    ("give me the cup please", "give me the cup"),
    ("give me the cup, please!", "give me the cup!"),
    ("please give me the cup", "please give me the cup"),
    ("hello 😀", "hello"),
    ("a\x00b", "a b"),
    ("we leave at 9:30", "we leave at 9:30"),          # a clock time is one word
    ("it opens at 9 a.m.", "it opens at 9 a.m."),      # so is a dotted abbreviation
    ("ratio 10:300", "ratio 10: 300"),                 # no clock time
]


@pytest.mark.parametrize("raw,expected", EXPANSIONS)
def test_preprocess(raw, expected, lexicon):
    assert preprocess(raw, lexicon).text == expected


def test_sentence_splitting(lexicon):
    assert split_sentences("Hello. Give me the cup! Is it red? yes; ok", lexicon) == [
        "Hello.", "Give me the cup!", "Is it red?", "yes;", "ok"]
    assert split_sentences("Mr. Smith is here. Yes.", lexicon) == ["Mr. Smith is here.", "Yes."]
    assert split_sentences("It costs 3.5 euros.", lexicon) == ["It costs 3.5 euros."]
    assert split_sentences("We leave at 9 a.m. tomorrow.", lexicon) == ["We leave at 9 a.m. tomorrow."]
    assert split_sentences("line one\nline two", lexicon) == ["line one", "line two"]


def test_preprocess_is_bounded(lexicon):
    p = preprocess("word " * 100_000, lexicon)
    assert p.truncated and len(p.text) <= 5000
    p = preprocess("Hi. " * 100, lexicon)
    assert p.truncated and len(p.sentences) == 20


@pytest.mark.parametrize("words,expected", [
    ("nineteen", "nineteen"), ("ninety nine", "99"), ("three hundred", "300"),
    ("two thousand and twelve", "2012"), ("one million two hundred thousand", "1200000"),
    ("one two three", "one two three"), ("twenty twenty", "twenty twenty"),
    ("the hundredth", "the hundredth"), ("two hundredth", "200th"), ("five thousandth", "5000th"),
])
def test_number_words(words, expected, lexicon):
    assert " ".join(convert_number_words(words.split(), lexicon)) == expected


def test_ordinals(lexicon):
    assert ordinal_value("fourth", lexicon) == 4 and ordinal_value("4th", lexicon) == 4 and ordinal_value("22nd", lexicon) == 22
    assert ordinal_value("bottle", lexicon) is None
    assert [ordinal_suffix(n) for n in (1, 2, 3, 4, 11, 12, 13, 21, 22, 101, 111)] == \
        ["st", "nd", "rd", "th", "th", "th", "th", "st", "nd", "st", "th"]
