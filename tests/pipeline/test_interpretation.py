"""Content analysis on real parses: what kind of act each sentence is."""

import pytest

from dialogs.forms import intent
from dialogs.parser import parse

CASES = [
    ("The yellow banana is big!", "information"),
    ("Give me the banana.", "desire"),
    ("please give me the bottle", "desire"),
    ("Jido, can you give me the video tape?", "desire"),
    ("can you reach this tape?", "polar"),
    ("do you see the bottle?", "polar"),
    ("I want you to go to Toto.", "desire"),
    ("I'd like the juice", "desire"),
    ("I like bananas", "information"),
    ("Learn that this is a banana.", "learn"),
    ("where is the bottle?", "question"),
    ("what is in the box?", "question"),
    ("thanks!", "social"),
    ("hello", "social"),
    ("Bananas are fruits.", "information"),
]


@pytest.mark.parametrize("text,kind", CASES)
def test_content_analysis(text, kind, language):
    assert intent(parse(text, language.lexicon).sentences[0], language.vocab) == kind


@pytest.mark.parametrize("text,kind", [("Can I have the wine?", "desire"), ("thanks jido", "social"),
                                       ("jido can you give me the video tape", "desire")])
def test_sloppy_content_analysis(text, kind, language):
    assert intent(parse(text, language.lexicon).sentences[0], language.vocab) == kind
