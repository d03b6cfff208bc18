"""``dialogs eval PATH... [--kb embedded|HOST:PORT] [--report FILE.json] [--filter REGEX]``.

Runs corpus files against the real pipeline; prints one line per case and a
closing ``N passed, M failed``. Exit status: 0 all passed, 1 some failed,
2 malformed corpus file (nothing runs) or unusable arguments.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Declare the command-line options of ``dialogs eval``."""
    parser.epilog = ("Every case runs from a fresh KB. Exit status: 0 all cases passed, 1 some failed, "
                     "2 malformed corpus file (nothing runs). Format: docs/spec/corpus-format.md.")
    parser.add_argument("paths", nargs="+", metavar="PATH",
                        help="corpus files, or folders searched for *.yaml")
    parser.add_argument("--kb", default="embedded", metavar="embedded|HOST:PORT",
                        help="the embedded KB (default) or a KB-API server, reset before each case")
    parser.add_argument("--report", metavar="FILE.json", help="also write a JSON report of every turn")
    parser.add_argument("--filter", metavar="REGEX",
                        help="run only the cases whose 'suite/id' matches REGEX (search)")


def run(args: argparse.Namespace) -> int:
    """Load and validate every file first, then play the cases; return the exit status."""
    from dialogs.evaluation.corpus import find_corpus_files, load_suite
    from dialogs.scenario import ScenarioError

    try:
        wanted = re.compile(args.filter) if args.filter else None
    except re.error as exc:
        print(f"dialogs eval: invalid --filter regex {args.filter!r}: {exc}", file=sys.stderr)
        return 2
    try:
        suites = [load_suite(f) for f in find_corpus_files(args.paths)]
    except ScenarioError as exc:
        print(f"dialogs eval: malformed corpus file: {exc}", file=sys.stderr)
        return 2
    if not suites:
        print("dialogs eval: no corpus file (*.yaml) found in " + " ".join(args.paths), file=sys.stderr)

    from dialogs.evaluation.report import build_report
    from dialogs.evaluation.runner import Harness

    harness = Harness(args.kb)
    if args.kb not in ("embedded", "") and suites:
        try:
            harness.fresh_kb(suites[0])
        except Exception as exc:
            print(f"dialogs eval: cannot use the KB at {args.kb}: {exc}", file=sys.stderr)
            return 2
    runs = []
    passed = failed = 0
    try:
        for suite in suites:
            results = []
            for case in suite.cases:
                if wanted and not wanted.search(f"{suite.name}/{case.id}"):
                    continue
                result = harness.run_case(suite, case)
                results.append(result)
                if result.passed:
                    passed += 1
                    print(f"{suite.name}  {case.id}  pass  {result.ms:.0f} ms", flush=True)
                else:
                    failed += 1
                    reason = " ".join(result.failures[0].split())   # one line per case, whatever the message
                    print(f"{suite.name}  {case.id}  FAIL  {reason}  {result.ms:.0f} ms", flush=True)
            runs.append((suite, results))
    finally:
        harness.close()
    print(f"{passed} passed, {failed} failed")
    if args.report:
        try:
            Path(args.report).write_text(json.dumps(build_report(runs), indent=2, ensure_ascii=False) + "\n",
                                         encoding="utf-8")
        except OSError as exc:
            print(f"dialogs eval: cannot write the report {args.report}: {exc}", file=sys.stderr)
            return 2
    return 0 if failed == 0 else 1
