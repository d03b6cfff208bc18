"""bench/spy.py plays every Spy game of a scene and counts the robot's questions against the bound."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.slow
def test_spy_bench_finds_every_object_within_the_bound():
    """The thesis' scene (figure 6.9): three things the human can see, each found in at most
    ceil(log2 3) + 1 = 3 questions (two at most: the type, then the colour)."""
    result = subprocess.run([sys.executable, str(ROOT / "bench" / "spy.py"), str(ROOT / "corpus" / "modes-spy-game.yaml")],
                            capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert result.returncode == 0, result.stderr
    rows = {line.split()[0]: line.split()[1:] for line in result.stdout.splitlines()[1:-2]}
    assert rows == {"modes-spy-game": ["3", "3", "2", "1.67", "3"]}, result.stdout
    assert "spy-guess: 3 games over 1 scenes" in result.stdout and "found 3, ties 0" in result.stdout \
        and "questions per game: max 2, mean 1.67" in result.stdout
    assert result.stdout.rstrip().endswith("questions per game within ⌈log2(candidates)⌉ + 1: 3 of 3")
