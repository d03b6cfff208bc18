"""``dialogs chat --mode`` and the ``:mode`` command: in-process, and as a process with piped stdin."""

from __future__ import annotations

import io
import os
import subprocess
import sys
from pathlib import Path

import pytest

from dialogs.evaluation.instrument import RecordingKB
from dialogs.repl import Chat
from dialogs.scenario import build_kb, load_scenario
from dialogs.session import Session
from tests.modes.conftest import SPY

ROOT = Path(__file__).resolve().parents[2]


def test_mode_command_shows_starts_and_refuses_modes(language):
    kb = build_kb(load_scenario(SPY))
    try:
        out = io.StringIO()
        recorder = RecordingKB(kb, record=False)
        chat = Chat(Session(recorder, "human", language=language), recorder, out)
        chat.line(":mode")
        chat.line(":mode spy-answer")
        chat.line("is it on the table?")
        chat.line(":mode nonsense")
        chat.line(":mode chat")
        chat.line("is the cup on the table?")
        lines = out.getvalue().splitlines()
        assert lines[:3] == ["(mode chat)", "(mode spy-answer)",
                             "I'm thinking of something you can see. Ask me about it, for instance \"is it on the "
                             "table?\"."]
        assert lines[3] == "Yes."                  # whatever it thinks of: the three things are on the table
        assert lines[4].startswith("(no mode 'nonsense' (modes: chat, point-and-learn")
        assert lines[5:] == ["(mode chat)", "Yes, the cup is on the table."]
        assert [u for u, _ in chat.session.history] == ["", "is it on the table?", "is the cup on the table?"]
    finally:
        kb.close()


@pytest.mark.slow
def test_chat_mode_option_prints_the_opening_then_plays():
    exe = Path(sys.executable).with_name("dialogs")
    result = subprocess.run([str(exe), "chat", "--scenario", str(SPY), "--mode", "spy-guess"],
                            input=b"It is a tableware.\nBottle.\nBlue.\n", capture_output=True, timeout=120, cwd=ROOT,
                            env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert result.returncode == 0, result.stderr.decode()
    assert result.stdout.decode().splitlines() == [
        "Think of something you can see, and give me a hint.",
        "What kind of thing is it: a bottle or a cup?",
        "What colour is it: blue or yellow?",
        "The object is the blue bottle!",
    ]
    bad = subprocess.run([str(exe), "chat", "--mode", "spy"], capture_output=True, timeout=60, cwd=ROOT)
    assert bad.returncode == 2 and b"invalid choice: 'spy'" in bad.stderr
