"""Watching the pipeline from the outside: a KB proxy that records and times every KB call.

The REPL's ``--debug`` shows the recorded queries; ``bench/dialogue.py`` sums
their time. The proxy forwards everything unchanged, so the pipeline works on
it exactly as on the KB itself (no knowledge of pipeline internals needed).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any, Callable

#: KB methods that only read (shown as "queries" by the REPL).
QUERY_METHODS = frozenset({
    "find", "exist", "check", "check_consistency", "lookup", "about", "label", "details", "classesof",
    "instancesof", "subclassesof", "superclassesof", "common_ancestors", "first_different_ancestors",
    "discriminate", "differences", "similarities", "models", "sparql", "__getitem__", "__contains__",
})


@dataclass(frozen=True)
class KBCall:
    """One call made to the KB: method, arguments, a short view of the result, seconds spent."""

    method: str
    args: tuple
    kwargs: dict
    result: Any
    seconds: float

    def describe(self, limit: int = 200) -> str:
        """``find(['?x isIn cardBoardBox'], models=['tom']) → [{'x': 'videoTape2'}]`` cut to ``limit``."""
        parts = [repr(a) for a in self.args] + [f"{k}={v!r}" for k, v in self.kwargs.items()]
        text = f"{self.method}({', '.join(parts)}) → {self.result!r}"
        return text if len(text) <= limit else text[: limit - 1] + "…"


class RecordingKB:
    """Wraps a KB: every method call is forwarded, timed and (optionally) recorded."""

    def __init__(self, kb: Any, record: bool = True):
        object.__setattr__(self, "_kb", kb)
        object.__setattr__(self, "_record", record)
        object.__setattr__(self, "calls", [])
        object.__setattr__(self, "seconds", 0.0)
        object.__setattr__(self, "count", 0)

    def _timed(self, name: str, method: Callable) -> Callable:
        """Wrap one KB method so that its calls are timed and recorded."""
        def call(*args: Any, **kwargs: Any) -> Any:
            start = time.perf_counter()
            try:
                result = method(*args, **kwargs)
            except Exception as exc:
                result = exc
                raise
            finally:
                spent = time.perf_counter() - start
                object.__setattr__(self, "seconds", self.seconds + spent)
                object.__setattr__(self, "count", self.count + 1)
                if self._record:
                    self.calls.append(KBCall(name, args, kwargs, result, spent))
            return result
        call.__name__ = name
        call.__doc__ = getattr(method, "__doc__", None)
        return call

    def __getattr__(self, name: str) -> Any:
        value = getattr(self._kb, name)
        if callable(value) and not name.startswith("_"):
            return self._timed(name, value)
        return value

    def __setattr__(self, name: str, value: Any) -> None:
        setattr(self._kb, name, value)

    def __contains__(self, item: str) -> bool:
        return self._timed("__contains__", self._kb.__contains__)(item)

    def __getitem__(self, query: Any) -> Any:
        return self._timed("__getitem__", self._kb.__getitem__)(query)

    def __iadd__(self, stmts: Any) -> "RecordingKB":
        self.update(stmts)
        return self

    def __isub__(self, stmts: Any) -> "RecordingKB":
        self.remove(stmts)
        return self

    def set_recording(self, on: bool) -> None:
        """Start or stop recording the calls (timing goes on either way)."""
        object.__setattr__(self, "_record", on)
        if not on:
            self.calls.clear()

    def take_calls(self) -> list[KBCall]:
        """The calls recorded since the last ``take_calls`` (and forget them)."""
        calls = list(self.calls)
        self.calls.clear()
        return calls

    def reset_timing(self) -> None:
        """Zero the time and call counters and forget the recorded calls."""
        object.__setattr__(self, "seconds", 0.0)
        object.__setattr__(self, "count", 0)
        self.calls.clear()
