"""The language data: one Language, loaded from validated files; a mistake names the file, the line and the key."""

import shutil
from pathlib import Path

import pytest

from dialogs.datafiles import DataFileError
from dialogs.language import DATA_DIR, load_language


@pytest.fixture
def data(tmp_path):
    folder = tmp_path / "data"
    shutil.copytree(DATA_DIR, folder)
    return folder


def _replace(path: Path, old: str, new: str) -> None:
    text = path.read_text(encoding="utf-8")
    assert old in text
    path.write_text(text.replace(old, new, 1), encoding="utf-8")


def test_the_shipped_language_loads_and_holds_no_overlap():
    lang = load_language()
    # closed-class words are written once (words.yaml) and seen the same way by every stage
    assert lang.lexicon.wh_words == lang.vocab.wh_words
    assert set(lang.vocab.possessive_determiners) <= lang.lexicon.possessive_determiners
    assert "please" in lang.lexicon.polite_words and "please" in lang.vocab.polite_words
    assert "yes" in lang.vocab.yes_words and "no" in lang.vocab.no_words


def test_a_misspelt_key_is_refused_with_file_line_and_key(data):
    _replace(data / "grounding.yaml", "focus_predicates:", "focus_predicate:")
    with pytest.raises(DataFileError) as err:
        load_language(data)
    text = str(err.value)
    line = next(n for n, t in enumerate((data / "grounding.yaml").read_text().splitlines(), 1)
                if t.startswith("focus_predicate:"))
    assert f"grounding.yaml:{line}: focus_predicate: unknown key" in text and "focus_predicates" in text


def test_a_value_of_the_wrong_type_is_refused(data):
    _replace(data / "grounding.yaml", "generic_referent_cap: 10", "generic_referent_cap: ten")
    with pytest.raises(DataFileError, match=r"grounding\.yaml:\d+: generic_referent_cap"):
        load_language(data)


def test_a_broken_yaml_file_is_refused_with_its_line(data):
    (data / "phrases.yaml").write_text("locations: [unclosed\n", encoding="utf-8")
    with pytest.raises(DataFileError, match=r"phrases\.yaml:\d+"):
        load_language(data)
