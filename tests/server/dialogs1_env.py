"""Create (once) the virtual environment holding the original Dialogs 1.0 from PyPI.

Its top-level package is also called ``dialogs``, so it cannot share our ``.venv``. The
environment is ``<repo>/.venv-dialogs1`` (git-ignored), with ``dialogs==1.0`` and the pykb it
talks to the KB with; only PyPI is needed. ``python tests/server/dialogs1_env.py`` builds it
by hand; the test suite calls :func:`ensure` (a no-op when it is already there).
"""

import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
VENV = os.path.join(ROOT, ".venv-dialogs1")
PACKAGES = ["dialogs==1.0", "pykb==2.5.0"]
STAMP = os.path.join(VENV, ".installed-" + "-".join(PACKAGES))


def python_path(venv: str = VENV) -> str:
    return os.path.join(venv, "bin", "python")


def ensure(venv: str = VENV, base_python: str = sys.executable) -> str:
    """Build the environment if missing or incomplete; return its python. Raises on failure."""
    stamp = STAMP if venv == VENV else os.path.join(venv, os.path.basename(STAMP))
    if os.path.exists(stamp) and os.path.exists(python_path(venv)):
        return python_path(venv)
    if not os.path.exists(python_path(venv)):
        subprocess.run([base_python, "-m", "venv", "--clear", venv], check=True, capture_output=True, text=True)
    pip = [python_path(venv), "-m", "pip", "install", "--quiet", "--disable-pip-version-check"]
    done = subprocess.run(pip + PACKAGES, capture_output=True, text=True, timeout=600)
    if done.returncode != 0:
        raise RuntimeError(f"could not install {' '.join(PACKAGES)} into {venv}:\n{done.stderr[-2000:]}")
    with open(stamp, "w") as f:
        f.write("\n".join(PACKAGES) + "\n")
    return python_path(venv)


if __name__ == "__main__":
    print(ensure())
