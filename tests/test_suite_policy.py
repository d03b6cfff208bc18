"""The suite's own rules (tests/conftest.py): a missing system package fails under CI, slow tests are marked."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

TESTS = Path(__file__).parent

NEEDY = '''
import pytest

@pytest.mark.needs("no-such-program-dialogs-test", file="/no/such/file")
def test_needs_what_is_missing():
    pass

@pytest.mark.needs("sh")
def test_needs_what_is_there():
    pass
'''


def run_pytest(tmp_path: Path, ci: str | None) -> subprocess.CompletedProcess:
    """Run pytest on a small test file with this suite's conftest as a plugin."""
    (tmp_path / "test_needy.py").write_text(NEEDY)
    env = {k: v for k, v in os.environ.items() if k != "CI"}
    if ci is not None:
        env["CI"] = ci
    env["PYTHONPATH"] = str(TESTS)
    return subprocess.run([sys.executable, "-m", "pytest", "-q", "-rsf", "-p", "conftest", "-p", "no:cacheprovider",
                           str(tmp_path / "test_needy.py")], capture_output=True, text=True, env=env, cwd=tmp_path,
                          timeout=120)


def test_missing_system_package_skips_off_ci_and_fails_under_ci(tmp_path):
    off = run_pytest(tmp_path, None)
    assert off.returncode == 0, off.stdout
    assert "1 passed" in off.stdout and "1 skipped" in off.stdout
    assert "program 'no-such-program-dialogs-test'" in off.stdout and "file /no/such/file" in off.stdout
    for value in ("true", "1"):
        on = run_pytest(tmp_path, value)
        assert on.returncode == 1, on.stdout
        assert "missing under CI: program 'no-such-program-dialogs-test'" in on.stdout
        assert "1 passed" in on.stdout and "1 error" in on.stdout   # failed in set-up: an error, not a skip
    assert run_pytest(tmp_path, "false").returncode == 0
