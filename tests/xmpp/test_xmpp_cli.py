"""The option parsing of ``dialogs xmpp`` (no server needed): JIDs, speakers, server address, password file."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from dialogs.xmpp.cli import parse_allow, parse_server, read_password

DIALOGS = Path(sys.executable).with_name("dialogs")


def test_allow_maps_bare_jids_to_speakers():
    assert parse_allow(["tom@example.org", "jerry@example.org/phone=JERRY", "x.y@example.org"]) == {
        "tom@example.org": "tom", "jerry@example.org": "JERRY", "x.y@example.org": "x.y"}


@pytest.mark.parametrize("entry", ["not a jid@@", "o'brien@example.org", "tom@example.org=a b", "@example.org",
                                   "all@example.org", "tom@example.org=myself"])
def test_allow_refuses_what_cannot_be_a_speaker(entry):
    with pytest.raises(ValueError, match="--allow"):
        parse_allow([entry])


def test_server_address():
    assert parse_server(None) is None
    assert parse_server("xmpp.example.org") == ("xmpp.example.org", 5222)
    assert parse_server("127.0.0.1:15222") == ("127.0.0.1", 15222)
    assert parse_server("[::1]:5223") == ("::1", 5223)
    for bad in ("host:0", "host:x", ":5222"):
        with pytest.raises(ValueError):
            parse_server(bad)


def test_password_file_trailing_newline_is_ignored(tmp_path):
    (tmp_path / "pw").write_text("se cret \n")
    assert read_password(tmp_path / "pw") == "se cret "
    (tmp_path / "empty").write_text("\n")
    with pytest.raises(ValueError, match="empty"):
        read_password(tmp_path / "empty")


@pytest.mark.parametrize("args,message", [
    (["--jid", "nodomain", "--password-file", "/dev/null"], "not a JID"),
    (["--jid", "robot@example.org", "--password-file", "/no/such/file"], "No such file"),
    (["--jid", "robot@example.org", "--password-file", "PW", "--server", "h:99999"], "h:99999"),
    (["--jid", "robot@example.org", "--password-file", "PW", "--ca-file", "/no/ca.pem"], "no such CA file"),
])
def test_bad_options_exit_with_a_clear_message(tmp_path, args, message):
    (tmp_path / "PW").write_text("pw\n")
    args = [str(tmp_path / "PW") if a == "PW" else a for a in args]
    result = subprocess.run([str(DIALOGS), "xmpp", *args], capture_output=True, text=True, timeout=60,
                            stdin=subprocess.DEVNULL)
    assert result.returncode == 2, result.stderr
    assert message in result.stderr and "Traceback" not in result.stderr, result.stderr
