"""Recording KB requests (and dialogue turns) as JSON Lines, for ``dialogs replay`` (thesis 4.3.1).

One JSON object a line, written and flushed as it happens:

- line 1, the header: ``{"record": "dialogs", "format": 1, "program": "dialogs-kb" | "dialogs serve",
  "started": ISO time, "kb": {...how to make the same fresh KB...}}``;
- a KB request: ``{"t": seconds since start, "kind": "kb", "client": who, "in": null or "turn 3" /
  "session 1" (the dialogue step that made it), "method", "args", "kwargs", "result" or "error":
  {"type", "message"}, "ms"}``;
- a dialogue step (``dialogs serve``): ``{"t", "kind": "session" | "turn", "n", ...}`` with the fields
  its writer gives (speaker, text, reply...). Its KB requests come before it, tagged ``"in"``.

The file is the operator's (named on the command line of ``dialogs-kb`` or ``dialogs serve``); no
client can name it or read it. Secrets are not written: the arguments of ``auth`` and ``hello`` are
replaced by ``"<token>"``. Values that are not JSON (sets, tuples) are written as lists.
"""

from __future__ import annotations

import contextlib
import datetime
import itertools
import json
import threading
import time
from typing import Any, Callable, Iterator, Optional

from kb_client.protocol import _jsonable   # sets as sorted lists, dates as ISO text, as on the wire

FORMAT = 1
SECRET_METHODS = frozenset({"auth", "hello"})   # their arguments are the server's token
NOT_RECORDED = frozenset({"close"})             # Python-API methods that are not requests to the KB


def jsonable(value: Any) -> Any:
    """``value`` as JSON would give it back (tuples and sets as lists, other objects as text)."""
    return json.loads(dumps(value))


def dumps(value: Any) -> str:
    return json.dumps(value, ensure_ascii=False, default=_jsonable)


class Recorder:
    """A JSON Lines file of KB requests and dialogue steps; thread-safe, each line flushed at once."""

    def __init__(self, path: str, program: str, kb: dict[str, Any]):
        self.path = path
        self._file = open(path, "w", encoding="utf-8")
        self._lock = threading.Lock()
        self._start = time.monotonic()
        self._numbers = itertools.count(1)
        self._where = threading.local()
        self._write({"record": "dialogs", "format": FORMAT, "program": program,
                     "started": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="milliseconds"),
                     "kb": kb})

    def _write(self, line: dict[str, Any]) -> None:
        text = dumps(line)
        with self._lock:
            if not self._file.closed:
                self._file.write(text + "\n")
                self._file.flush()

    def now(self) -> float:
        """Seconds since the recording started."""
        return round(time.monotonic() - self._start, 6)

    # ------------------------------------------------------------ KB requests
    def call(self, client: str, method: str, args: tuple, kwargs: dict, run: Callable[[], Any]) -> Any:
        """Run one KB request and write it with its result (or error); the result (or exception) passes through."""
        started, t = time.perf_counter(), self.now()
        line: dict[str, Any] = {"t": t, "kind": "kb", "client": client, "in": getattr(self._where, "step", None),
                                "method": method}
        if method in SECRET_METHODS and (args or kwargs):
            line.update(args=["<token>"] * len(args), kwargs={k: "<token>" for k in kwargs})
        else:
            line.update(args=list(args), kwargs=dict(kwargs))
        try:
            result = run()
        except BaseException as exc:
            line["error"] = {"type": type(exc).__name__, "message": str(exc)}
            line["ms"] = round((time.perf_counter() - started) * 1000, 3)
            self._write(line)
            raise
        line["result"] = result
        line["ms"] = round((time.perf_counter() - started) * 1000, 3)
        self._write(line)
        return result

    # ------------------------------------------------------------ dialogue steps
    @contextlib.contextmanager
    def step(self, kind: str) -> Iterator[dict[str, Any]]:
        """``with recorder.step("turn") as line: ...; line.update(text=..., reply=...)``: the KB requests
        made inside (on this thread) are tagged with the step, whose line is written at the end."""
        n = next(self._numbers)
        line: dict[str, Any] = {"t": self.now(), "kind": kind, "n": n}
        outer = getattr(self._where, "step", None)
        self._where.step = f"{kind} {n}"
        started = time.perf_counter()
        try:
            yield line
        finally:
            self._where.step = outer
            line["ms"] = round((time.perf_counter() - started) * 1000, 3)
            self._write(line)

    def close(self) -> None:
        with self._lock:
            self._file.close()


class RecordingKB:
    """A KB whose every API call is written to a Recorder (as ``client``) before its result is returned.

    Anything else (attributes, ``close``) goes to the wrapped KB, available as ``inner``; a subscription's
    callback is written as ``"<callback>"``."""

    def __init__(self, inner: Any, recorder: Recorder, client: str = "dialogs"):
        self.inner = inner
        self.recorder = recorder
        self.client = client

    def __getattr__(self, name: str) -> Any:
        target = getattr(self.inner, name)
        if name.startswith("_") or name in NOT_RECORDED or not callable(target):
            return target

        def recorded(*args: Any, **kwargs: Any) -> Any:
            shown_args, shown_kwargs = args, kwargs
            if name == "subscribe":
                shown_args = tuple("<callback>" if callable(a) else a for a in args)
                shown_kwargs = {k: "<callback>" if callable(v) else v for k, v in kwargs.items()}
            return self.recorder.call(self.client, name, jsonable(list(shown_args)), jsonable(shown_kwargs),
                                      lambda: target(*args, **kwargs))

        return recorded

def read_header(first_line: str) -> Optional[dict[str, Any]]:
    """The header of a recording, or None when the line is not one."""
    try:
        header = json.loads(first_line)
    except ValueError:
        return None
    if not isinstance(header, dict) or header.get("record") != "dialogs":
        return None
    return header
