"""``dialogs eval PATH... [--kb embedded|HOST:PORT] [--report FILE.json] [--junit FILE.xml] [--filter REGEX]``.

Runs corpus files against the real pipeline; prints one line per case, a table
per suite, and a closing ``N passed, M failed`` (``docs/spec/corpus-format.md``).
On a terminal a progress bar shows on stderr while the cases run (never when
piped: then the output is exactly the spec's lines and the table). Exit status: 0 all passed, 1 some failed, 2 malformed corpus file
(nothing runs) or unusable arguments.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path
from typing import Any, Callable, Optional


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Declare the command-line options of ``dialogs eval``."""
    parser.epilog = ("Every case runs from a fresh KB. Exit status: 0 all cases passed, 1 some failed, "
                     "2 malformed corpus file (nothing runs) or unusable arguments. "
                     "Format: docs/spec/corpus-format.md.")
    parser.add_argument("paths", nargs="+", metavar="PATH",
                        help="corpus files, or folders searched for *.yaml")
    parser.add_argument("--kb", default="embedded", metavar="embedded|HOST:PORT",
                        help="the embedded KB (default) or a KB-API server, reset before each case")
    parser.add_argument("--report", metavar="FILE.json", help="also write a JSON report of every turn")
    parser.add_argument("--junit", metavar="FILE.xml", help="also write JUnit XML (for CI systems)")
    parser.add_argument("--filter", metavar="REGEX",
                        help="run only the cases whose 'suite/id' matches REGEX (search)")


def _fail(message: str) -> int:
    print(f"dialogs eval: {message}", file=sys.stderr)
    return 2


def run(args: argparse.Namespace) -> int:
    """Load and validate every file first, then play the cases; return the exit status."""
    from dialogs.evaluation.corpus import find_corpus_files, load_suite
    from dialogs.scenario import ScenarioError

    try:
        wanted = re.compile(args.filter) if args.filter else None
    except re.error as exc:
        return _fail(f"invalid --filter regex {args.filter!r}: {exc}")
    try:
        suites = [load_suite(f) for f in find_corpus_files(args.paths)]
    except ScenarioError as exc:
        return _fail(f"malformed corpus file: {exc}")
    if not suites:
        print("dialogs eval: no corpus file (*.yaml) found in " + " ".join(args.paths), file=sys.stderr)
    chosen = [(s, [c for c in s.cases if not wanted or wanted.search(f"{s.name}/{c.id}")]) for s in suites]

    from dialogs.evaluation.report import build_report, junit_xml, summary_table
    from dialogs.evaluation.runner import Harness

    harness = Harness(args.kb)
    if args.kb not in ("embedded", "") and suites:
        try:
            harness.fresh_kb(suites[0])
        except Exception as exc:
            return _fail(f"cannot use the KB at {args.kb}: {exc}")
    try:
        runs = play(harness, chosen)
    finally:
        harness.close()
    results = [r for _suite, rs in runs for r in rs]
    for line in summary_table(runs):
        print(line)
    failed = sum(not r.passed for r in results)
    print(f"{len(results) - failed} passed, {failed} failed")
    written = [_write(args.report, lambda: json.dumps(build_report(runs), indent=2, ensure_ascii=False) + "\n",
                      "report"),
               _write(args.junit, lambda: junit_xml(runs), "JUnit file")]
    if not all(written):
        return 2
    return 0 if failed == 0 else 1


def play(harness: Any, chosen: list[tuple[Any, list[Any]]]) -> list[tuple[Any, list[Any]]]:
    """Play the chosen cases of every suite, printing one line per case (and a progress bar on a terminal)."""
    bar = Progress(sum(len(cases) for _s, cases in chosen)) if sys.stdout.isatty() and sys.stderr.isatty() else None
    runs = []
    try:
        for suite, cases in chosen:
            results = []
            for case in cases:
                result = harness.run_case(suite, case)
                results.append(result)
                if bar is not None:
                    bar.clear()
                print(_case_line(suite.name, result), flush=True)
                if bar is not None:
                    bar.step(result.passed)
            runs.append((suite, results))
    finally:
        if bar is not None:
            bar.clear()
    return runs


def _case_line(suite: str, result: Any) -> str:
    """The spec's line for one case: suite, id, pass or FAIL with the first failure in words, milliseconds."""
    if result.passed:
        return f"{suite}  {result.id}  pass  {result.ms:.0f} ms"
    reason = " ".join(result.failures[0].split())   # one line per case, whatever the message
    return f"{suite}  {result.id}  FAIL  {reason}  {result.ms:.0f} ms"


class Progress:
    """A one-line progress bar on stderr (a terminal): ``[#####.....] 12/40 cases, 1 failed``."""

    WIDTH = 30

    def __init__(self, total: int):
        self.total, self.done, self.failed = total, 0, 0
        self.draw()

    def step(self, passed: bool) -> None:
        """One more case played; redraw."""
        self.done += 1
        self.failed += not passed
        self.draw()

    def draw(self) -> None:
        filled = self.WIDTH * self.done // max(self.total, 1)
        failed = f", {self.failed} failed" if self.failed else ""
        sys.stderr.write(f"\r[{'#' * filled}{'.' * (self.WIDTH - filled)}] {self.done}/{self.total} cases{failed}")
        sys.stderr.flush()

    def clear(self) -> None:
        """Erase the bar (before a line is printed, and at the end)."""
        sys.stderr.write("\r\x1b[K")
        sys.stderr.flush()


def _write(path: Optional[str], text: Callable[[], str], what: str) -> bool:
    """Write an output file if asked; False (after saying why) when it cannot be written."""
    if not path:
        return True
    try:
        Path(path).write_text(text(), encoding="utf-8")
        return True
    except OSError as exc:
        print(f"dialogs eval: cannot write the {what} {path}: {exc}", file=sys.stderr)
        return False
