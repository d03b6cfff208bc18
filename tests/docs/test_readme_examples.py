"""Every example of the README runs as written (issue 13): a newcomer copies them first.

- the utterances the Quick start says to try, in order, in the built-in scene: none may fail;
- every ``dialogs ...`` line of a ``sh`` block, run by bash from the repository root: exit status 0,
  no traceback (``make`` lines are the commands that run this very suite, and are not run here);
- every ``python`` block, run as a script: it must print exactly the ``text`` block that follows it.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
README = (ROOT / "README.md").read_text(encoding="utf-8")
BIN = Path(sys.executable).parent


def blocks(language: str) -> list[tuple[str, int]]:
    """The fenced blocks of one language, with the offset where each ends."""
    return [(m.group(1), m.end()) for m in re.finditer(rf"```{language}\n(.*?)```", README, re.S)]


def shell_lines() -> list[str]:
    return [line.split("  #")[0].strip() for text, _ in blocks("sh") for line in text.splitlines()
            if line.strip().startswith(("dialogs ", "printf "))]


def python_examples() -> list[tuple[str, str]]:
    """Each python block and the text block right after it (its output)."""
    out = []
    for code, end in blocks("python"):
        following = re.match(r"\s*```text\n(.*?)```", README[end:], re.S)
        assert following, "a python example of the README must be followed by a ```text block of its output"
        out.append((code, following.group(1)))
    return out


def env() -> dict:
    return {**os.environ, "PATH": f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}"}


def test_the_utterances_to_try_all_work_in_the_built_in_scene():
    from dialogs.scene import open_scene

    paragraph = README[README.index("In the chat, try"):].split("\n\n")[0]
    utterances = re.findall(r"`([^`]+)`", paragraph.split("; type")[0])
    assert len(utterances) >= 5 and utterances[-1] == "bye", utterances
    scene = open_scene(None)
    try:
        session = scene.new_session()
        replies = [session.handle(u) for u in utterances]
    finally:
        scene.kb.close()
    failed = [(u, r.text) for u, r in zip(utterances, replies) if r.kind == "failure"]
    assert not failed, f"README utterances the robot cannot handle: {failed}"
    assert replies[-1].closing


@pytest.mark.slow
@pytest.mark.parametrize("line", shell_lines())
def test_shell_example_runs(line):
    done = subprocess.run(["bash", "-o", "pipefail", "-c", line], cwd=ROOT, env=env(), capture_output=True,
                          text=True, timeout=300, stdin=subprocess.DEVNULL)
    assert done.returncode == 0, f"{line}\n{done.stdout[-2000:]}\n{done.stderr[-2000:]}"
    assert "Traceback" not in done.stderr and done.stdout.strip()


@pytest.mark.slow
@pytest.mark.parametrize("code,output", python_examples())
def test_python_example_prints_what_the_readme_shows(code, output, tmp_path):
    script = tmp_path / "example.py"
    script.write_text(code)
    done = subprocess.run([sys.executable, str(script)], cwd=tmp_path, env=env(), capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 0, done.stderr
    assert done.stdout == output, f"the README shows:\n{output}\nthe example prints:\n{done.stdout}"


def test_the_examples_are_found():
    assert len(shell_lines()) >= 4 and len(python_examples()) >= 1
    assert "../shared" not in README     # a clone has no ../shared: every format is in docs/spec/
    for path in re.findall(r"`((?:docs|dialogs|action_library|kb_client|corpus)/[\w./-]+)`", README):
        assert (ROOT / path).exists() or path == "docs/ARCHITECTURE.md", f"the README names a missing {path}"
