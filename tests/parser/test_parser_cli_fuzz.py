"""``dialogs parse --json --lines`` over 10,000 random lines: no traceback, one JSON line per input line.

The lines are made from a fixed seed: random printable text, random bytes decoded with replacement,
lines of punctuation, English-like word salad, and a few long lines (the parser's bounds cut them).
A real subprocess reads them on its standard input, as a tool would pipe them.
"""

from __future__ import annotations

import json
import os
import random
import string
import subprocess
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
DIALOGS = ROOT / ".venv" / "bin" / "dialogs"
LINES = 10_000
# words that reach the rules (vocatives, lists, particles, questions), not only the preprocessing
WORDS = ("the a Jido please give me cup , and or but so well what who to whom how about kind of up off "
         "back go hiking could should not never ago tomorrow is are you I it on in from Tom robot ? ! . "
         "green or blue second fifth three four let help make the of was been have will").split()
PUNCTUATION = string.punctuation + "…«»¿¡–—·•"


def _random_line(rng: random.Random) -> str:
    """One input line (never a line break inside: the CLI splits on them)."""
    kind = rng.random()
    if kind < 0.30:
        line = "".join(rng.choice(string.printable) for _ in range(rng.randint(0, 80)))
    elif kind < 0.50:
        line = bytes(rng.randrange(256) for _ in range(rng.randint(0, 120))).decode("utf-8", errors="replace")
    elif kind < 0.60:
        line = "".join(rng.choice(PUNCTUATION + " ") for _ in range(rng.randint(1, 60)))
    elif kind < 0.99:
        line = " ".join(rng.choice(WORDS) for _ in range(rng.randint(1, 25)))
    else:   # long lines: past the 5,000 characters, the 20 sentences and the 60 words a sentence
        line = " ".join(rng.choice(WORDS) for _ in range(rng.randint(300, 1500)))
    return line.replace("\r", " ").replace("\n", " ")


def _run(stdin: bytes, timeout: float) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONIOENCODING="")    # the CLI must cope with the locale's own encoding
    return subprocess.run([str(DIALOGS), "parse", "--json", "--lines"], input=stdin, capture_output=True,
                          timeout=timeout, env=env)


@pytest.fixture(scope="module")
def cli():
    if not DIALOGS.exists():
        pytest.skip("no .venv/bin/dialogs (run make venv)")
    return _run


@pytest.mark.timeout(900)
def test_ten_thousand_random_lines(cli):
    rng = random.Random(11)
    lines = [_random_line(rng) for _ in range(LINES)]
    start = time.perf_counter()
    out = cli(("\n".join(lines) + "\n").encode("utf-8"), timeout=850)
    elapsed = time.perf_counter() - start
    stderr = out.stderr.decode("utf-8", errors="replace")
    assert out.returncode == 0, stderr[-2000:]
    assert "Traceback" not in stderr, stderr[-2000:]
    rows = out.stdout.decode("utf-8").split("\n")
    assert rows[-1] == "" and len(rows) - 1 == LINES, f"{len(rows) - 1} output lines for {LINES} input lines"
    for line, row in zip(lines, rows):
        data = json.loads(row)
        assert data["input"] == line and data["sentences"]
    print(f"{LINES} random lines in {elapsed:.0f} s")


def test_undecodable_bytes_and_odd_line_ends(cli):
    """Bytes that are no UTF-8, a NUL, a carriage return inside a line and no final line break."""
    stdin = b"give me the \xff\xfe cup\n\x00\x01\x02\nhello\rthere\n\xc3\x28 Jido, \xe2\x82 stop"
    out = cli(stdin, timeout=120)
    stderr = out.stderr.decode("utf-8", errors="replace")
    assert out.returncode == 0 and "Traceback" not in stderr, stderr[-2000:]
    rows = [json.loads(r) for r in out.stdout.decode("utf-8").splitlines()]
    assert len(rows) == 4      # a line ends at a line feed only
    assert rows[0]["input"] == "give me the \ufffd\ufffd cup" and rows[0]["sentences"][0]["type"] == "imperative"
    assert rows[3]["sentences"][-1]["verbs"][0]["verb"] == "stop"
