"""The chat REPL in-process (real scene, KB, session): commands, help, farewell, unknown speakers."""

from __future__ import annotations

import io

import pytest

from dialogs.evaluation.instrument import RecordingKB
from dialogs.repl import Chat, matching
from dialogs.scene import open_scene
from dialogs.session import Session


@pytest.fixture(scope="module")
def scene():
    scene = open_scene(None)     # the built-in living room
    yield scene
    scene.kb.close()


def chat_as(scene, speaker: str = "tom") -> tuple[Chat, io.StringIO]:
    out = io.StringIO()
    kb = RecordingKB(scene.kb, record=False)
    return Chat(Session(kb, speaker, scene.robot), kb, out), out


def test_help_is_the_repl_s_not_the_verb(scene):
    chat, out = chat_as(scene)
    for line in ("help", "?", "  HELP "):
        chat.line(line)
    text = out.getvalue()
    assert text.count("Commands (not said to the robot)") == 3
    assert ":debug" in text and ":kb PATTERN" in text and ":quit" in text and "what is in the box?" in text
    assert "I'll help" not in text and chat.session.history == []    # the session never saw it


def test_farewell_is_answered_and_closes_the_chat(scene):
    chat, out = chat_as(scene)
    chat.line("where is the toolbox?")
    assert not chat.closed
    chat.line("bye")
    assert chat.closed and out.getvalue().strip().splitlines()[-1]   # answered before closing


def test_quit_closes_without_a_reply(scene):
    chat, out = chat_as(scene)
    chat.line(":quit")
    assert chat.closed and out.getvalue() == ""


def test_kb_command_shows_the_robot_s_and_the_speaker_s_model(scene):
    chat, out = chat_as(scene, "tom")
    chat.line(":kb ?x isIn cardBoardBox")
    lines = out.getvalue().splitlines()
    assert "  [myself] videoTape2 isIn cardBoardBox" in lines
    assert "  [tom] videoTape2 isIn cardBoardBox" in lines
    chat2, out2 = chat_as(scene, "jerry")        # Jerry has not seen the tape in the box
    chat2.line(":kb * isIn cardBoardBox")
    assert "  [jerry] (nothing matches)" in out2.getvalue().splitlines()
    assert matching(scene.kb, '?t rdfs:label "Jido-E"', "myself") == ['videoTape2 rdfs:label "Jido-E"']


def test_bad_commands_say_what_to_do(scene):
    chat, out = chat_as(scene)
    chat.line(":kb isIn")
    chat.line(':kb a "unclosed b')
    chat.line(":frobnicate")
    lines = out.getvalue().splitlines()
    assert lines[0].startswith("(give a pattern of three terms")
    assert lines[1].startswith("(the KB refused the pattern")
    assert lines[2] == "(unknown command ':frobnicate': type help for the commands)"
    assert chat.session.history == []


def test_debug_toggles(scene):
    chat, out = chat_as(scene)
    chat.line(":debug")
    chat.line("where is the toolbox?")
    chat.line(":debug")
    chat.line("where is the toolbox?")
    text = out.getvalue()
    assert text.count("  kb: ") > 0 and text.count("  parse: ") == 1 and "(debug off)" in text


def test_unknown_speaker_gets_a_warning_known_ones_none(scene):
    assert scene.ensure_agent("jerry") is None and scene.ensure_agent("tom") is None
    warning = scene.ensure_agent("nobody_yet")
    assert "'nobody_yet'" in warning and "'all'" in warning
    assert scene.kb.exist(["toolbox isOn table"], models=["nobody_yet"])
    assert scene.ensure_agent("nobody_yet") is None
