"""The project as a newcomer gets it: a declared licence, and a ``make clean`` that leaves a fresh clone."""

from __future__ import annotations

import shutil
import subprocess
import sys
import tomllib
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_the_licence_is_declared_and_shipped():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert project["license"] == "MIT" and project["license-files"] == ["LICENSE"]
    text = (ROOT / "LICENSE").read_text()
    assert text.startswith("MIT License") and "oro.owl" in text and "Creative Commons Attribution 3.0" in text


@pytest.mark.needs("make")
def test_make_clean_removes_everything_gitignore_lists(tmp_path):
    """Every pattern of .gitignore is what the build or the tests create: make clean must remove it all."""
    shutil.copy(ROOT / "Makefile", tmp_path / "Makefile")
    keep = tmp_path / "dialogs" / "scene.py"
    keep.parent.mkdir()
    keep.write_text("# source: must stay\n")
    made = []
    for pattern in (ROOT / ".gitignore").read_text().split():
        name = pattern.rstrip("/").replace("*", "x")
        for place in (tmp_path / name, tmp_path / "dialogs" / name):
            place.parent.mkdir(parents=True, exist_ok=True)
            if pattern.endswith("/"):
                place.mkdir(exist_ok=True)
                (place / "inside").write_text("")
            else:
                place.write_text("")
            made.append(place)
            if not name.startswith(("__pycache__", "x.pyc")):
                break   # only caches appear below the top folder
    done = subprocess.run(["make", "-s", "clean"], cwd=tmp_path, capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    left = [str(p.relative_to(tmp_path)) for p in made if p.exists()]
    assert not left, f"make clean left {left}"
    assert keep.exists()


@pytest.mark.slow
@pytest.mark.needs("git")
def test_the_wheel_ships_the_pages_and_the_vendored_graph_library_with_its_licence(tmp_path):
    """The KB view draws with a vendored Cytoscape.js (no CDN): an installed package must serve it, licence included."""
    listed = subprocess.run(["git", "ls-files", "--cached", "--others", "--exclude-standard"], cwd=ROOT,
                            capture_output=True, text=True, timeout=60, check=True).stdout.split("\n")
    source = tmp_path / "source"
    for name in filter(None, listed):
        if (ROOT / name).is_file():
            (source / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy(ROOT / name, source / name)
    built = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(tmp_path / "dist"),
                            str(source)], capture_output=True, text=True, timeout=600)
    assert built.returncode == 0, built.stderr[-2000:]
    (wheel,) = (tmp_path / "dist").glob("dialogs-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    vendor = "dialogs/rest/static/vendor/cytoscape/"
    for name in (vendor + "cytoscape.min.js", vendor + "LICENSE", vendor + "README.md", "dialogs/rest/static/kb.html",
                 "dialogs/rest/static/kb.js", "dialogs/rest/static/kb.css", "dialogs/rest/static/index.html"):
        assert name in names, f"{name} is not in the wheel"
    assert "The Cytoscape Consortium" in zipfile.ZipFile(wheel).read(vendor + "LICENSE").decode()
