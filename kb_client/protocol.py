"""The KB-API socket wire format (oro-server, minimalkb, knowledge_core, pykb), shared by server and client.

A request is the method name, then one JSON argument per line, optionally a last line
``{"kwargs": {...}}``, then ``#end#``.  Replies are ``ok\\n<json>#end#``,
``error\\n<ErrorType>\\n<message>#end#`` and, unsolicited, ``event\\n<event id>\\n<json>#end#``,
each followed by a newline as knowledge_core sends them (pyoro reads line by line).
The protocol has no escaping, so our encoders write a ``#end#`` that occurs inside a JSON
string as ``#\\u0065nd#`` (same string once decoded, never a false terminator), and the
server's framer does not take a ``#end#`` inside a JSON string (as pykb sends it) for the
end of the request: a literal holding the delimiter never desynchronises a connection.
Text must be valid Unicode (no lone surrogates) and JSON at most ``MAX_DEPTH`` deep.

The older pyoro client (oro-server's) sends ``str(arg)`` instead of JSON: bare strings
(``?x``, ``myself``) and Python list reprs (``['a b c']``); :func:`decode_request` accepts
those too, but a line that looks like JSON (``[``, ``{``, ``"``) must parse as JSON or a
Python literal, else it is an InvalidJSON error.
"""

from __future__ import annotations

import ast
import json
import re
from dataclasses import dataclass, field
from typing import Any

TERMINATOR = b"#end#"
MAX_MESSAGE_BYTES = 1 << 20  # 1 MiB: larger requests get an error reply and are discarded
MAX_DEPTH = 32               # nesting of a request's JSON arguments
DEFAULT_PORT = 6969

OK, ERROR, EVENT = "ok", "error", "event"


class ProtocolError(ValueError):
    """A message that does not follow the wire format (bad framing, invalid JSON, too big)."""

    def __init__(self, message: str, kind: str = "ProtocolError"):
        super().__init__(message)
        self.kind = kind


@dataclass(frozen=True)
class Request:
    """One decoded request: the method name, positional and keyword arguments."""

    method: str
    args: tuple = ()
    kwargs: dict = field(default_factory=dict)


@dataclass(frozen=True)
class Reply:
    """One decoded server message: ``status`` is ok, error or event."""

    status: str
    value: Any = None  # ok: the result; event: the event content
    error_type: str = ""  # error only
    message: str = ""  # error only
    event_id: str = ""  # event only


def _dumps(value: Any) -> str:
    """JSON on one line, non-JSON values (sets, tuples, dates...) made JSON, terminator escaped."""
    text = json.dumps(value, ensure_ascii=False, default=_jsonable)
    return text.replace("#end#", "#\\u0065nd#")


def _jsonable(value: Any) -> Any:
    """Fallback for json.dumps: sets/frozensets become sorted lists, anything else its str()."""
    if isinstance(value, (set, frozenset)):
        try:
            return sorted(value)
        except TypeError:
            return list(value)
    if hasattr(value, "isoformat"):
        return value.isoformat()
    return str(value)


def _one_line(text: str) -> str:
    """Error messages must fit on one line (pykb reads exactly three lines)."""
    return " ".join(str(text).split()).replace("#end#", "#end #")


def encode_request(method: str, *args: Any, **kwargs: Any) -> bytes:
    """Serialise a call the way pykb does."""
    lines = [method] + [_dumps(a) for a in args]
    if kwargs:
        lines.append(_dumps({"kwargs": kwargs}))
    try:
        return ("\n".join(lines) + "\n").encode("utf-8") + TERMINATOR
    except UnicodeEncodeError:
        raise ProtocolError(f"<{method}>: invalid text (a lone surrogate) in the arguments",
                            kind="InvalidText") from None


def decode_request(raw: bytes) -> Request:
    """Parse one request frame (without its terminator); raise ProtocolError on bad input."""
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise ProtocolError(f"request is not valid UTF-8: {e}") from None
    lines = [line.strip() for line in text.strip().split("\n")]
    lines = [line for line in lines if line]
    if not lines:
        raise ProtocolError("empty request: a method name was expected")
    method = lines[0]
    if not method.replace("_", "").isalnum():
        raise ProtocolError(f"invalid method name {method[:80]!r}")
    args = [_argument(method, number, line) for number, line in enumerate(lines[1:], start=1)]
    for number, arg in enumerate(args, start=1):
        _check_value(method, number, arg, 0)
    kwargs: dict = {}
    if args and isinstance(args[-1], dict) and set(args[-1]) == {"kwargs"}:
        kwargs = args.pop()["kwargs"]
        if not isinstance(kwargs, dict):
            raise ProtocolError(f"<{method}>: 'kwargs' must be a JSON object")
    return Request(method, tuple(args), kwargs)


def _argument(method: str, number: int, line: str) -> Any:
    """One argument line: JSON, or what pyoro sends (a Python literal, or a bare string)."""
    try:
        return json.loads(line)
    except RecursionError:
        raise ProtocolError(f"argument {number} of <{method}> is nested too deeply", kind="InvalidJSON") from None
    except ValueError as e:
        error = e
    if line[0] in "[{\"'(":
        try:
            return ast.literal_eval(line)
        except (ValueError, SyntaxError, MemoryError, RecursionError):
            raise ProtocolError(f"argument {number} of <{method}> is not valid JSON ({error}): {line[:80]}",
                                kind="InvalidJSON") from None
    return line  # pyoro: a string sent without quotes


def _check_value(method: str, number: int, value: Any, depth: int) -> None:
    """Refuse arguments nested deeper than MAX_DEPTH and text that is not valid Unicode."""
    if depth > MAX_DEPTH:
        raise ProtocolError(f"argument {number} of <{method}> is nested deeper than {MAX_DEPTH} levels",
                            kind="InvalidJSON")
    if isinstance(value, str):
        if not value.isascii() and not valid_text(value):
            raise ProtocolError(f"argument {number} of <{method}> holds invalid text (a lone surrogate)",
                                kind="InvalidText")
    elif isinstance(value, (list, tuple)):
        for v in value:
            _check_value(method, number, v, depth + 1)
    elif isinstance(value, dict):
        for k, v in value.items():
            _check_value(method, number, k, depth + 1)
            _check_value(method, number, v, depth + 1)


def valid_text(text: str) -> bool:
    """False for a string holding lone surrogates (it cannot be written as UTF-8)."""
    try:
        text.encode("utf-8")
    except UnicodeEncodeError:
        return False
    return True


def encode_ok(value: Any = None) -> bytes:
    """Successful reply; ``None`` is sent as ``null`` (pykb and knowledge_core read both)."""
    return f"ok\n{_dumps(value)}\n".encode("utf-8") + TERMINATOR + b"\n"


def encode_error(kind: str, message: str) -> bytes:
    """Error reply: a one-word type and a one-line message."""
    kind = "".join(ch for ch in str(kind) if ch.isalnum() or ch == "_") or "KbError"
    return f"error\n{kind}\n{_one_line(message)}\n".encode("utf-8") + TERMINATOR + b"\n"


def encode_event(event_id: str, content: Any) -> bytes:
    """Asynchronous event notification."""
    return f"event\n{_one_line(event_id)}\n{_dumps(content)}\n".encode("utf-8") + TERMINATOR + b"\n"


def decode_reply(raw: bytes) -> Reply:
    """Parse one server message (ours or knowledge_core's, which adds newlines)."""
    try:
        lines = raw.decode("utf-8").strip().split("\n")
    except UnicodeDecodeError as e:
        raise ProtocolError(f"reply is not valid UTF-8: {e}") from None
    status = lines[0].strip()
    try:
        if status == OK:
            body = "\n".join(lines[1:]).strip()
            return Reply(OK, json.loads(body) if body else None)
        if status == ERROR:
            kind = lines[1].strip() if len(lines) > 1 else "KbError"
            message = "\n".join(lines[2:]).strip() if len(lines) > 2 else "[no error message]"
            return Reply(ERROR, error_type=kind, message=message)
        if status == EVENT and len(lines) >= 3:
            return Reply(EVENT, json.loads("\n".join(lines[2:])), event_id=lines[1].strip())
    except ValueError as e:
        raise ProtocolError(f"invalid JSON in {status} reply: {e}") from None
    raise ProtocolError(f"unexpected message from the server: {raw[:80]!r}")


_ESCAPE = re.compile(rb"\\.")
_JSON_LINE = re.compile(rb"^[\[{\"]\s*[^\s']")  # JSON (a pyoro Python repr starts with ['...)


class FrameBuffer:
    """Accumulates received bytes and cuts them into messages at ``#end#``.

    A ``#end#`` inside a double-quoted JSON string of the current line is text, not the end
    of the message. A message growing past ``limit`` bytes is dropped (up to its terminator)
    and reported once as an oversized frame, so one bad request never blocks the connection
    or eats memory. With ``report_empty`` an empty message is reported (the server replies
    an error to it rather than leave the client waiting).
    """

    OVERSIZED = object()  # marker yielded in place of a dropped frame
    EMPTY = object()      # marker yielded for an empty frame (report_empty only)

    def __init__(self, limit: int = MAX_MESSAGE_BYTES, report_empty: bool = False):
        self.limit = limit
        self.report_empty = report_empty
        self._buf = bytearray()
        self._discarding = False
        self._scan = 0         # where to look for the next terminator
        self._line = 0         # start of the current line (for the JSON string check)
        self._inside = False   # between _line and _scan, an open JSON string?

    def _in_string(self, end: int) -> bool:
        """Is position ``end`` inside a JSON string of its line? (scans each byte once)"""
        seg = bytes(self._buf[self._scan:end])
        nl = seg.rfind(b"\n")
        if nl >= 0:
            self._inside = False
            self._line = self._scan + nl + 1
            seg = seg[nl + 1:]
        if not _JSON_LINE.match(bytes(self._buf[self._line:self._line + 64])):
            return False
        if _ESCAPE.sub(b"", seg).count(b'"') % 2:
            self._inside = not self._inside
        return self._inside

    def feed(self, data: bytes) -> list:
        """Add received bytes; return the complete frames (bytes, or OVERSIZED/EMPTY markers)."""
        self._buf += data
        frames: list = []
        while True:
            end = self._buf.find(TERMINATOR, self._scan)
            if end < 0:
                break
            if not self._discarding and self._in_string(end):
                self._scan = end + len(TERMINATOR)
                continue
            frame = bytes(self._buf[:end])
            del self._buf[: end + len(TERMINATOR)]
            self._scan = self._line = 0
            self._inside = False
            if self._discarding:
                self._discarding = False
            elif len(frame) > self.limit:
                frames.append(self.OVERSIZED)
            elif frame.strip():
                frames.append(frame)
            elif self.report_empty:
                frames.append(self.EMPTY)
        if len(self._buf) > self.limit:
            if not self._discarding:
                frames.append(self.OVERSIZED)
                self._discarding = True
            # keep only what could be the start of a terminator
            del self._buf[: len(self._buf) - (len(TERMINATOR) - 1)]
            self._scan = self._line = 0
            self._inside = False
        return frames

    @property
    def pending(self) -> int:
        """Bytes received but not yet part of a complete frame."""
        return len(self._buf)
