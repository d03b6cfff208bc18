"""Data files: YAML with line numbers, validated by a schema, one clear error naming file, line and key."""

from __future__ import annotations

import textwrap
from typing import Optional

import pytest

from action_library import load as load_actions
from dialogs import datafiles
from dialogs.datafiles import DataFileError, Schema


class Role(Schema):
    slot: str
    optional: bool = False


class Thing(Schema):
    name: str
    roles: list[Role] = []
    synonyms: list[str] = []


class Things(Schema):
    things: dict[str, Optional[Thing]]


def write(tmp_path, text: str, name: str = "data.yaml"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text).lstrip("\n"), encoding="utf-8")
    return path


def error_of(path, schema=Things) -> DataFileError:
    with pytest.raises(DataFileError) as err:
        datafiles.load(path, schema)
    return err.value


def test_good_file_gives_the_typed_data(tmp_path):
    path = write(tmp_path, """
        things:
          cup: {name: Cup, synonyms: [mug, "on"], roles: [{slot: a, optional: true}]}
          spoon:
        """)
    data = datafiles.load(path, Things)
    assert data.things["cup"].roles[0].optional is True
    assert data.things["cup"].synonyms == ["mug", "on"] and data.things["spoon"] is None


def test_misspelt_key_names_file_line_key_and_the_right_spelling(tmp_path):
    path = write(tmp_path, """
        things:
          cup:
            name: Cup
            synonym: [mug]
        """)
    err = error_of(path)
    assert str(err) == f"{path}:4: things.cup.synonym: unknown key (did you mean 'synonyms'?)"
    assert (err.file, err.line, err.key) == (str(path), 4, "things.cup.synonym")


def test_wrong_types_are_refused_not_coerced(tmp_path):
    # YAML 1.2 booleans: `yes` stays a string, and a string is not a boolean.
    path = write(tmp_path, """
        things:
          cup:
            name: Cup
            roles:
              - {slot: a}
              - {slot: b, optional: yes}
          fork: {name: 3}
        """)
    err = error_of(path)
    lines = str(err).splitlines()
    assert lines == [f"{path}:6: things.cup.roles[1].optional: input should be a valid boolean, got 'yes'",
                     f"{path}:7: things.fork.name: input should be a valid string, got 3"]


def test_missing_key_points_at_its_parent(tmp_path):
    path = write(tmp_path, """
        things:
          cup:
            synonyms: []
        """)
    assert str(error_of(path)) == f"{path}:2: things.cup.name: missing (required)"


def test_yaml_syntax_error_has_its_line(tmp_path):
    path = write(tmp_path, "things:\n  cup: {name: Cup\n  fork: {}\n")
    err = error_of(path)
    assert err.line == 3 and err.key == "(file)" and "invalid YAML" in err.reason


def test_unreadable_file(tmp_path):
    err = error_of(tmp_path / "nowhere.yaml")
    assert "cannot read the file" in str(err) and "nowhere.yaml" in str(err)
    bad = tmp_path / "latin1.yaml"
    bad.write_bytes(b"things: {caf\xe9: {name: x}}\n")
    assert "cannot read the file" in str(error_of(bad))


# The action library: the three mistakes issue 13 found, and more.
BAD_LIBRARIES = {
    "misspelt key": ("""
        actions:
          give:
            concept: Give
            synonym: [hand, pass]
        """, ":4: actions.give.synonym: unknown key (did you mean 'synonyms'?)"),
    "bad slot": ("""
        actions:
          give:
            roles:
              - {slot: subject, predicate: performedBy, default: robot}
              - {slot: dative, predicate: receivedBy}
        """, ":5: actions.give.roles[1].slot: input should be 'subject', 'direct_object', 'indirect' or "
             "'bare_indirect', got 'dative'"),
    "wrong type": ("""
        actions:
          give:
            synonyms: hand
        """, ":3: actions.give.synonyms: input should be a valid list, got 'hand'"),
    "preps on a slot without preposition": ("""
        actions:
          give:
            roles:
              - {slot: direct_object, predicate: actsOnObject, preps: [to]}
        """, ":4: actions.give.roles[0]: preps only apply to the 'indirect' slot"),
    "a synonym claimed twice": ("""
        actions:
          give: {synonyms: [hand]}
          pass: {synonyms: [hand]}
        """, ":3: actions.pass.synonyms[0]: 'hand' already means the action 'give'"),
    "no actions": ("fallback_predicate: involves\n", ":1: actions: missing (required)"),
}


@pytest.mark.parametrize("name", sorted(BAD_LIBRARIES))
def test_bad_action_library_is_refused_with_file_line_and_key(tmp_path, name):
    text, expected = BAD_LIBRARIES[name]
    path = write(tmp_path, text, "actions.yaml")
    with pytest.raises(DataFileError) as err:
        load_actions(path)
    assert str(err.value).startswith(f"{path}{expected}"), str(err.value)


def test_chat_refuses_a_bad_action_library_in_one_line(tmp_path, monkeypatch):
    """The start-up of a front end says what is wrong, no traceback (DIALOGS_ACTIONS names the file)."""
    import subprocess
    import sys
    from pathlib import Path

    path = write(tmp_path, BAD_LIBRARIES["bad slot"][0], "actions.yaml")
    dialogs = Path(sys.executable).with_name("dialogs")
    env = {**__import__("os").environ, "DIALOGS_ACTIONS": str(path)}
    done = subprocess.run([str(dialogs), "chat"], input="hello\n", capture_output=True, text=True, env=env,
                          timeout=120)
    assert done.returncode == 2, done
    assert "Traceback" not in done.stderr
    assert f"{path}:5: actions.give.roles[1].slot" in done.stderr, done.stderr
