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
