"""The JSON report of an evaluation run (shape fixed by ``docs/spec/corpus-format.md``) and latency stats."""

from __future__ import annotations

import math
from typing import Any, Iterable

from dialogs.evaluation.corpus import Suite
from dialogs.evaluation.runner import CaseResult


def percentile(values: Iterable[float], q: float) -> float:
    """Nearest-rank percentile (``q`` in 0..100) of the values; 0.0 when there are none."""
    ordered = sorted(values)
    if not ordered:
        return 0.0
    rank = max(1, math.ceil(q / 100 * len(ordered)))
    return ordered[min(rank, len(ordered)) - 1]


def turn_latencies(results: Iterable[CaseResult]) -> list[float]:
    """Latency of every turn played, in milliseconds."""
    return [t.latency_ms for r in results for t in r.turns]


def build_report(runs: list[tuple[Suite, list[CaseResult]]]) -> dict[str, Any]:
    """``{"passed", "failed", "latency_ms": {"p50", "p95"}, "suites": [...]}`` for the suites run."""
    results = [r for _suite, rs in runs for r in rs]
    latencies = turn_latencies(results)
    return {
        "passed": sum(r.passed for r in results),
        "failed": sum(not r.passed for r in results),
        "latency_ms": {"p50": round(percentile(latencies, 50), 3), "p95": round(percentile(latencies, 95), 3)},
        "suites": [{"suite": suite.name, "file": str(suite.file), "cases": [r.to_json() for r in rs]}
                   for suite, rs in runs],
    }


def summary_table(runs: list[tuple[Suite, list[CaseResult]]]) -> list[str]:
    """One line per suite run (cases passed, failed, p50 turn latency), aligned, under a header."""
    rows = [(suite.name, str(sum(r.passed for r in rs)), str(sum(not r.passed for r in rs)),
             f"{percentile(turn_latencies(rs), 50):.0f}") for suite, rs in runs if rs]
    header = ("suite", "passed", "failed", "p50 ms")
    width = max([len(header[0])] + [len(r[0]) for r in rows])
    line = "{:<%d}  {:>6}  {:>6}  {:>6}" % width
    return [line.format(*header)] + [line.format(*row) for row in rows]


def junit_xml(runs: list[tuple[Suite, list[CaseResult]]]) -> str:
    """The run as JUnit XML: a ``testsuite`` per corpus file, a ``testcase`` per case, failures in words."""
    from xml.etree import ElementTree as ET

    results = [r for _suite, rs in runs for r in rs]
    root = ET.Element("testsuites", name="dialogs eval", tests=str(len(results)),
                      failures=str(sum(not r.passed for r in results)),
                      time=f"{sum(r.ms for r in results) / 1000:.3f}")
    for suite, rs in runs:
        node = ET.SubElement(root, "testsuite", name=suite.name, file=str(suite.file), tests=str(len(rs)),
                             failures=str(sum(not r.passed for r in rs)), errors="0", skipped="0",
                             time=f"{sum(r.ms for r in rs) / 1000:.3f}")
        for r in rs:
            case = ET.SubElement(node, "testcase", classname=suite.name, name=r.id, file=str(suite.file),
                                 time=f"{r.ms / 1000:.3f}")
            if not r.passed:
                failure = ET.SubElement(case, "failure", message=" ".join(r.failures[0].split()))
                failure.text = "\n".join(r.failures)
    ET.indent(root)
    return '<?xml version="1.0" encoding="utf-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"
