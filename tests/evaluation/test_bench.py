"""bench/dialogue.py runs and prints its numbers (no speed assertion: goals live in the bench output)."""

import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.slow
def test_dialogue_bench_prints_latency_and_shares(tmp_path):
    (tmp_path / "tiny.yaml").write_text(textwrap.dedent("""
        suite: tiny
        cases:
          - id: c1
            kb: {human: [banana_01 rdf:type Banana, banana_01 hasColor yellow]}
            turns:
              - say: The yellow banana is big.
              - say: Give me the banana.
    """))
    result = subprocess.run([sys.executable, str(ROOT / "bench" / "dialogue.py"), str(tmp_path), "--no-startup"],
                            capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert result.returncode == 0, result.stderr
    out = result.stdout
    assert "turns: 2 in 1 cases" in out
    assert "turn latency: p50 " in out and "p95 " in out
    for share in ("spaCy", "parser rules", "KB calls", "rest"):
        assert share in out
    assert "turn latency over RemoteKB (dialogs-kb on loopback, 2 turns): p50 " in out
