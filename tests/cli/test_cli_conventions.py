"""Conventions of the ``dialogs`` command line: help and exit status, --version and --log-level everywhere,
a busy port said before anything loads, ``dialogs check``."""

from __future__ import annotations

import socket
import subprocess
import sys
from pathlib import Path

import pytest

from dialogs import __version__
from dialogs.cli import COMMANDS, main

ROOT = Path(__file__).resolve().parents[2]
DIALOGS = Path(sys.executable).with_name("dialogs")


@pytest.fixture(autouse=True)
def wide_help(monkeypatch):
    monkeypatch.setenv("COLUMNS", "400")    # argparse wraps at hyphens: keep every help line whole


def test_no_command_prints_help_on_stderr_and_exits_2(capsys):
    assert main([]) == 2
    out, err = capsys.readouterr()
    assert out == "" and "COMMAND" in err and "Exit status" in err and "docs/spec/" in err


@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_every_command_has_version_log_level_and_documented_exit_status(command, capsys):
    with pytest.raises(SystemExit) as stop:
        main([command, "--help"])
    assert stop.value.code == 0
    help_text = capsys.readouterr().out
    assert "--log-level" in help_text and "--version" in help_text
    assert "Exit status" in " ".join(help_text.split()), help_text
    assert "shared/" not in help_text.replace("docs/spec", "")   # formats are documented in the repository
    with pytest.raises(SystemExit) as stop:
        main([command, "--version"])
    assert stop.value.code == 0 and capsys.readouterr().out.strip() == f"dialogs {__version__}"


def test_formats_are_pointed_to_in_the_repository(capsys):
    for command, spec in (("parse", "docs/spec/parse-format.md"), ("eval", "docs/spec/corpus-format.md"),
                          ("chat", "docs/spec/scenario-format.md")):
        with pytest.raises(SystemExit):
            main([command, "--help"])
        assert spec in " ".join(capsys.readouterr().out.split()), command
        assert (ROOT / spec).is_file()


def test_a_busy_port_is_said_in_one_line_before_loading_anything():
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        done = subprocess.run([str(DIALOGS), "serve", "--port", str(port)], capture_output=True, text=True,
                              timeout=60, env={"PATH": "/usr/bin:/bin", "DIALOGS_ACTIONS": "/nonexistent"})
    # DIALOGS_ACTIONS points nowhere: had the server loaded its scene first, that error would show instead
    assert done.returncode == 2, done
    assert done.stderr.strip().splitlines() == [
        f"dialogs serve: port {port} on 127.0.0.1 is already in use (another dialogs serve?); choose one with --port"]


def test_check_validates_without_running(tmp_path, capsys):
    bad = tmp_path / "scene.yaml"
    bad.write_text("speaker: tom\nkb:\n  tom:\n    - cup_1 rdf:type Cup\n    - cup_1 isOn\n")
    good = [str(ROOT / "corpus" / "thesis-moving-to-london.yaml"), str(ROOT / "action_library" / "actions.yaml"),
            str(ROOT / "dialogs" / "data" / "living_room.yaml")]
    assert main(["check", *good]) == 0
    out = capsys.readouterr().out.splitlines()
    assert [line.split(": ok (")[1].split(",")[0] for line in out] == ["corpus file", "action library", "scenario"]
    assert main(["check", str(bad), *good]) == 1
    out, err = capsys.readouterr()
    assert err.strip() == f"{bad}:5: kb.tom[1]: invalid statement 'cup_1 isOn': expected 3 terms " \
                          "(subject predicate object), got 2"
    assert out.count(": ok (") == 3
    assert main(["check", str(tmp_path / "none.yaml")]) == 1
    assert "cannot read the file" in capsys.readouterr().err
