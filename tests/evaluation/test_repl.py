"""``dialogs chat`` driven through subprocesses: piped stdin, and a pseudo-terminal (real pipeline, KB, scene)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from .terminal import Terminal

ROOT = Path(__file__).resolve().parents[2]


def chat(stdin: str, *args: str, timeout: float = 120) -> subprocess.CompletedProcess:
    exe = Path(sys.executable).with_name("dialogs")
    cmd = [str(exe), "chat", *args] if exe.exists() else [sys.executable, "-m", "dialogs.cli", "chat", *args]
    return subprocess.run(cmd, input=stdin.encode("utf-8", "surrogateescape"), capture_output=True,
                          timeout=timeout, cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT)})


pytestmark = pytest.mark.slow   # every test here runs `dialogs chat` as a process


@pytest.fixture(scope="module")
def living_room():
    """One chat in the built-in scene: a question, its clarification answer, bad inputs, then quit."""
    lines = [
        "what is in the box?",
        "the cardboard box",
        "",                                   # empty line: skipped
        'give me the "{weird}" thing',        # quotes and braces in a word
        "x" * 100_000,                        # 100 kB line
        "quit",
        "this line comes after quit and must not be processed",
    ]
    return chat("\n".join(lines) + "\n")


def test_piped_chat_replies_once_per_input_without_prompt(living_room):
    out = living_room.stdout.decode()
    assert living_room.returncode == 0, living_room.stderr.decode()
    replies = out.splitlines()
    assert len(replies) == 4, replies          # empty line skipped, nothing after quit
    assert "tom>" not in out and "Ctrl-D" not in out   # no prompt, no banner when stdin is not a tty
    assert "Traceback" not in living_room.stderr.decode()


def test_living_room_is_loaded_by_default(living_room):
    question, answer = living_room.stdout.decode().splitlines()[:2]
    assert "box" in question.lower()           # the scene has boxes: a question or an answer about one
    assert "Jido-E" in question + answer       # the tape in the cardboard box is named by its label


def test_end_of_input_exits_cleanly_and_bad_bytes_do_not_crash():
    result = chat("hello\n\udcff\udcfe broken bytes\n")
    assert result.returncode == 0, result.stderr.decode()
    assert len(result.stdout.decode().splitlines()) == 2
    assert "Traceback" not in result.stderr.decode()


def test_debug_shows_parse_kb_calls_and_statements():
    result = chat("the toolbox is next to the cardboard box\n", "--debug", "--speaker", "jerry")
    out = result.stdout.decode()
    assert result.returncode == 0, result.stderr.decode()
    assert "  parse: " in out and '"type": "statement"' in out
    assert "  kb: " in out
    assert "  + [" in out                     # what the turn added, per model
    # one line per referent, before the details: what each group stood for, and how it was chosen
    assert "  resolved 'the toolbox' → toolbox   [subject.0]" in out
    assert "kb calls: " in out


def test_debug_says_how_a_referent_was_chosen():
    out = chat("where is the other tape?\ngive it to me\n", "--debug").stdout.decode()
    assert "resolved 'the other tape' → videoTape" in out
    assert "(by: last mentioned)" in out


def test_scenario_option_and_bad_scenario(tmp_path):
    scene = tmp_path / "scene.yaml"
    scene.write_text("speaker: alice\nkb:\n  all: [cup_1 rdf:type Cup, table_1 rdf:type Table, cup_1 isOn table_1]\n")
    result = chat("what is on the table?\n", "--scenario", str(scene))
    assert result.returncode == 0, result.stderr.decode()
    assert "cup" in result.stdout.decode().lower()

    bad = tmp_path / "bad.yaml"
    bad.write_text("kb:\n  all: [cup_1 rdf:type]\n")
    result = chat("hello\n", "--scenario", str(bad))
    assert result.returncode == 2
    err = result.stderr.decode()
    assert str(bad) in err and "kb.all[0]" in err and "Traceback" not in err


def test_interactive_prompt_history_ctrl_c_and_ctrl_d(tmp_path):
    """In a terminal: banner, prompt, readline history (up arrow), Ctrl-C keeps the chat, Ctrl-D leaves it."""
    exe = Path(sys.executable).with_name("dialogs")
    env = {"DIALOGS_HISTORY": str(tmp_path / "history"), "PYTHONPATH": str(ROOT)}
    with Terminal([str(exe), "chat"], env=env) as term:
        term.expect(b"tom> ")
        assert b"Ctrl-D" in term.seen and b'"help"' in term.seen
        term.write(b"what is in the box?\r")
        term.expect(b"toolbox")
        term.seen = term.seen[term.seen.index(b"toolbox"):]
        term.expect(b"tom> ")
        term.wait_until_reading()
        term.write(b"\x03")                 # Ctrl-C at the prompt: a new prompt, still running
        term.forget()
        term.expect(b"tom> ")
        term.write(b"\x1b[A\x1b[A")          # up arrow twice: back in history
        term.expect(b"what is in the box?")
        term.write(b"\x15")                  # Ctrl-U: clear the line
        term.write(b"\x04")                  # Ctrl-D: leave
        assert term.wait() == 0


def test_farewell_ends_the_chat_and_an_unknown_speaker_is_warned():
    result = chat("help\nwhere is the toolbox?\nbye\nwhere is the toolbox?\n", "--speaker", "nobody")
    assert result.returncode == 0, result.stderr.decode()
    out, err = result.stdout.decode(), result.stderr.decode()
    assert "Commands (not said to the robot)" in out
    assert out.count("The toolbox is") == 1 and "toolbox" not in out.splitlines()[-1]   # nothing after "bye"
    assert "warning: the scene does not know the speaker 'nobody'" in err and "Traceback" not in err
