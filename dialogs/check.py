"""``dialogs check FILE...``: validate data files without running anything.

Each file is recognised by its keys: an action library (``actions``), a corpus
file (``suite`` / ``cases``), or else a scenario file. Folders are searched for
``*.yaml``. Every problem is printed as ``file:line: key.path: reason``.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any, Callable


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Declare the arguments of ``dialogs check``."""
    parser.add_argument("paths", nargs="+", metavar="FILE",
                        help="action libraries, corpus files, scenario files, or folders searched for *.yaml")
    parser.epilog = ("Formats: docs/spec/corpus-format.md, docs/spec/scenario-format.md, action_library/README.md. "
                     "Exit status: 0 every file is valid, 1 some file is not (or cannot be read).")


def _library(path: Path) -> str:
    from action_library import load

    return f"action library, {len(load(path).actions)} actions"


def _corpus(path: Path) -> str:
    from dialogs.evaluation.corpus import load_suite

    suite = load_suite(path)
    return f"corpus file, suite {suite.name!r}, {len(suite.cases)} cases"


def _scenario(path: Path) -> str:
    from dialogs.scenario import load_scenario

    scenario = load_scenario(path)
    return f"scenario, speaker {scenario.speaker!r}, {sum(map(len, scenario.kb.values()))} statements"


def kind_of(data: Any) -> Callable[[Path], str]:
    """The checker for a parsed file, by its top-level keys."""
    if isinstance(data, dict) and "actions" in data:
        return _library
    if isinstance(data, dict) and ("cases" in data or "suite" in data):
        return _corpus
    return _scenario


def check(path: Path) -> tuple[bool, str]:
    """Validate one file: (valid, what it is or every problem, one per line)."""
    from dialogs import datafiles

    try:
        return True, f"{path}: ok ({kind_of(datafiles.read(path).data)(path)})"
    except datafiles.DataFileError as exc:
        return False, str(exc)


def files_in(paths: list[str]) -> list[Path]:
    """The files named, folders searched recursively for *.yaml (missing paths kept: they fail to read)."""
    found: list[Path] = []
    for p in map(Path, paths):
        found.extend(sorted(p.rglob("*.yaml")) if p.is_dir() else [p])
    return list(dict.fromkeys(found))


def run(args: argparse.Namespace) -> int:
    """Check every file; print one line per valid file and every problem of the others."""
    failed = 0
    for path in files_in(args.paths):
        valid, text = check(path)
        print(text, file=sys.stdout if valid else sys.stderr)
        failed += not valid
    return 1 if failed else 0
