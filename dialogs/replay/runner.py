"""The replay itself: read a recording, make the same fresh KB, play each line again, stop at the first divergence.

Lines are played in file order. A KB request from a client (``"in": null``) is
sent again, its generated ids renamed to the replay's, and its result compared.
A dialogue step (``session``, ``turn``; written when it ended, after the KB
requests it made, which are tagged ``"in": "turn 3"``) is run again through a
``Session`` over the fresh KB; the requests it makes now are compared, one by
one and in order, with its recorded ones, then its reply with the recorded reply.
With ``speed`` (1 = as recorded), each client request and step starts when its
recorded time says; ``speed=None`` (``--fast``) does not wait. Lifespans
(an ``ActiveConcept`` lasts 10 s) run on the clock: only the recorded pace
expires them where they expired during the recording.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterator, Optional

from dialogs.replay.compare import Ids, difference, same, shown
from kb_client.api import KB, KbError
from kb_client.record import RecordingKB, jsonable, read_header

#: Python-API methods a ``dialogs serve`` recording may name (the KB contract's public methods).
API_METHODS = frozenset(n for n in dir(KB) if not n.startswith("_") and callable(getattr(KB, n))) - {"close"}
NOT_REPLAYED = frozenset({"close"})           # dialogs-kb: the connection's business, not the KB's
NOT_COMPARED = frozenset({"stats"})           # dialogs-kb: uptime and request counts differ by nature
STEPS = ("session", "turn")


class ReplayError(Exception):
    """The recording cannot be replayed: not a recording, a malformed line, a KB that cannot be reached."""


@dataclass
class Divergence:
    """The first line whose replay differs from the recording."""

    line: int
    message: str


@dataclass
class Summary:
    """What a replay did."""

    requests: int = 0
    steps: int = 0
    divergence: Optional[Divergence] = None
    stopped_at: Optional[float] = None       # --until: the recorded time the replay stopped at
    notes: list[str] = field(default_factory=list)


class MemorySink:
    """Where the replay's own KB requests go during a step (the ``Recorder`` interface of ``RecordingKB``)."""

    def __init__(self) -> None:
        self.calls: list[dict[str, Any]] = []

    def call(self, client: str, method: str, args: list, kwargs: dict, run: Callable[[], Any]) -> Any:
        entry: dict[str, Any] = {"method": method, "args": args, "kwargs": kwargs}
        self.calls.append(entry)
        try:
            result = run()
        except Exception as exc:
            entry["error"] = {"type": type(exc).__name__, "message": str(exc)}
            raise
        entry["result"] = jsonable(result)
        return result


# ------------------------------------------------------------------ reading
def read(path: Path) -> tuple[dict[str, Any], Iterator[tuple[int, dict[str, Any]]]]:
    """The header and the numbered lines of a recording (read lazily); ReplayError names a bad line."""
    try:
        handle = open(path, encoding="utf-8")
    except OSError as exc:
        raise ReplayError(f"{path}: cannot read: {exc.strerror or exc}") from None
    header = read_header(handle.readline())
    if header is None:
        handle.close()
        raise ReplayError(f"{path}:1: not a recording of dialogs serve or dialogs-kb (no header line)")
    if header.get("program") not in ("dialogs serve", "dialogs-kb"):
        handle.close()
        raise ReplayError(f"{path}:1: unknown program {str(header.get('program'))[:40]!r}")

    def lines() -> Iterator[tuple[int, dict[str, Any]]]:
        with handle:
            for number, text in enumerate(handle, start=2):
                if text.strip():
                    yield number, _checked(path, number, text)

    return header, lines()


def _checked(path: Path, number: int, text: str) -> dict[str, Any]:
    """One line, parsed and checked for the keys its kind needs."""
    try:
        line = json.loads(text)
    except ValueError as exc:
        raise ReplayError(f"{path}:{number}: not JSON ({exc.msg})") from None
    if not isinstance(line, dict) or line.get("kind") not in ("kb",) + STEPS:
        raise ReplayError(f"{path}:{number}: expected a line of kind kb, session or turn")
    needed = {"kb": ("t", "method", "args", "kwargs"), "session": ("t", "n", "speaker"),
              "turn": ("t", "n", "session", "text", "reply")}[line["kind"]]
    missing = [k for k in needed if k not in line]
    if missing or not isinstance(line["t"], (int, float)):
        raise ReplayError(f"{path}:{number}: a {line['kind']} line needs {', '.join(missing) or 'a number t'}")
    if line["kind"] == "kb" and ("result" not in line) == ("error" not in line):
        raise ReplayError(f"{path}:{number}: a kb line has a result or an error")
    return line


# ------------------------------------------------------------------ where requests go
class Target:
    """The fresh KB of a replay and how a recorded request is sent to it."""

    def __init__(self, header: dict[str, Any], address: str):
        self.program = header["program"]
        self.spec = header.get("kb") or {}
        self.address = address
        self.notes: list[str] = []
        self.sink = MemorySink()
        try:
            self.kb = self._fresh()
        except (KbError, OSError) as exc:
            raise ReplayError(f"cannot make a fresh KB ({address}): {exc}") from None
        self.recorded = RecordingKB(self.kb, self.sink, client="replay")   # what dialogue steps talk to

    def _fresh(self) -> Any:
        if self.program == "dialogs serve":
            from dialogs.scenario import new_kb
            return new_kb(self.spec.get("ontology", "commonsense"), self.address, self.spec.get("agents", ()))
        import kb_client
        from kb_client.access import Policy
        from kb_client.server import KBService
        if self.spec.get("persist"):
            self.notes.append("the recorded dialogs-kb restored a --persist directory: the replay starts from "
                              "the ontologies only, and may diverge where the restored knowledge mattered")
        if self.address in ("embedded", "", None):
            kb = kb_client.connect("embedded", ontologies=self.spec.get("ontologies") or None,
                                   commonsense=self.spec.get("commonsense", True))
            self.service = KBService(kb, Policy(tuple(self.spec.get("data_dirs", ()))))
            self.connection = _Connection()
            return kb
        kb = kb_client.connect(self.address)
        kb.reset()
        if self.spec.get("ontologies") or not self.spec.get("commonsense", True):
            self.notes.append(f"{self.address} was reset to its own ontologies, not the recorded server's")
        self.service = None
        return kb

    def request(self, method: str, args: list, kwargs: dict) -> Any:
        """Send one recorded client request (KbError and the server's errors pass through)."""
        if self.program == "dialogs serve":
            if method not in API_METHODS:
                raise ReplayError(f"unknown KB method {method[:40]!r}")
            args = [None if a == "<callback>" else a for a in args]
            kwargs = {k: None if v == "<callback>" else v for k, v in kwargs.items()}
            return getattr(self.kb, method)(*args, **kwargs)
        if self.service is None:
            return self.kb.request(method, args, kwargs)
        from kb_client.protocol import Request
        return self.service.call(self.connection, Request(method, tuple(args), dict(kwargs)))

    def close(self) -> None:
        try:
            self.kb.close()
        except Exception:
            pass


class _Connection:
    """The one client of an embedded dialogs-kb replay: authenticated, its events dropped."""

    peer, id, authenticated, closed = "replay", 0, True, False

    def __init__(self) -> None:
        self.subscriptions: set = set()

    def push_event(self, event_id: str, content: Any) -> None:
        pass


# ------------------------------------------------------------------ playing
def call_text(entry: dict[str, Any]) -> str:
    """``find(['?x isIn cardBoardBox'], models=['tom'])``, cut to a readable length."""
    parts = [shown(a, 100) for a in entry.get("args", [])]
    parts += [f"{k}={shown(v, 60)}" for k, v in entry.get("kwargs", {}).items() if v is not None]
    return f"{entry['method']}({', '.join(parts)})"


class Replayer:
    """``Replayer(path, "embedded", speed=None).run()`` → a Summary (its ``divergence`` is the first one)."""

    def __init__(self, path: Path, address: str = "embedded", speed: Optional[float] = 1.0,
                 until: Optional[float] = None, say: Callable[[str], None] = lambda text: None):
        self.path = Path(path)
        self.header, self.lines = read(self.path)
        self.address, self.speed, self.until, self.say = address, speed, until, say
        self.ids = Ids()
        self.pending: dict[str, list[tuple[int, dict[str, Any]]]] = {}
        self.sessions: dict[str, Any] = {}
        self.summary = Summary()
        self._scene: Any = None
        self._start: Optional[tuple[float, float]] = None

    def run(self) -> Summary:
        target = Target(self.header, self.address)
        self.summary.notes.extend(target.notes)
        try:
            for number, line in self.lines:
                if not (line["kind"] == "kb" and line.get("in")) and self.until is not None and line["t"] > self.until:
                    self.summary.stopped_at = self.until
                    break
                divergence = self._play(target, number, line)
                if divergence is not None:
                    self.summary.divergence = divergence
                    break
            else:
                for tag, lines in self.pending.items():
                    self.summary.notes.append(f"{len(lines)} KB request(s) of {tag} (from line {lines[0][0]}) were "
                                              "not replayed: the recording ends before that step did")
        finally:
            target.close()
        return self.summary

    def _play(self, target: Target, number: int, line: dict[str, Any]) -> Optional[Divergence]:
        if line["kind"] == "kb" and line.get("in"):
            self.pending.setdefault(str(line["in"]), []).append((number, line))
            return None
        self._wait(line["t"])
        if line["kind"] == "kb":
            return self._request(target, number, line)
        return self._step(target, number, line)

    def _wait(self, t: float) -> None:
        """Sleep until the recorded time ``t`` comes (scaled by the speed); no waiting with --fast."""
        if self.speed is None:
            return
        now = time.monotonic()
        if self._start is None:
            self._start = (now, t)
        due = self._start[0] + (t - self._start[1]) / self.speed
        if due > now:
            time.sleep(due - now)

    def _request(self, target: Target, number: int, line: dict[str, Any]) -> Optional[Divergence]:
        """A client's request, sent again with the replay's ids."""
        from kb_client.record import SECRET_METHODS
        method = str(line["method"])
        args, kwargs = self.ids.translate(line["args"]), self.ids.translate(line["kwargs"])
        if method in NOT_REPLAYED or (method in SECRET_METHODS and "<token>" in [*args, *kwargs.values()]):
            return None
        self.summary.requests += 1
        try:
            result, error = jsonable(target.request(method, list(args), dict(kwargs))), None
        except ReplayError as exc:
            raise ReplayError(f"{self.path}:{number}: {exc}") from None
        except Exception as exc:   # the KB's answer to the request: compared with the recorded one
            result, error = None, {"type": type(exc).__name__, "message": str(exc)}
        if method in NOT_COMPARED:
            return None
        return self._outcome(number, call_text(line), line, result, error)

    def _outcome(self, number: int, what: str, line: dict[str, Any], result: Any,
                 error: Optional[dict]) -> Optional[Divergence]:
        """Compare a request's result (or error) with the recorded one."""
        if "error" in line:
            recorded = str((line["error"] or {}).get("message", ""))
            if error is None:
                return Divergence(number, f"{what} returned {shown(result)}; the recording has the error "
                                          f"{shown(recorded)}")
            message = error["message"]
            if not (same(recorded, message, self.ids) or same(recorded, message.split(": ", 1)[-1], self.ids)):
                return Divergence(number, f"{what} failed with {shown(message)}; the recording has the error "
                                          f"{shown(recorded)}")
            return None
        if error is not None:
            return Divergence(number, f"{what} failed ({error['type']}: {shown(error['message'])}); the recording "
                                      f"has the result {shown(line['result'])}")
        if not same(line["result"], result, self.ids):
            return Divergence(number, f"{what} returned another result: {difference(line['result'], result, self.ids)}")
        return None

    # ------------------------------------------------------------ dialogue steps
    def _step(self, target: Target, number: int, line: dict[str, Any]) -> Optional[Divergence]:
        """Run a session opening or a turn again; compare the KB requests it makes, then its reply."""
        tag = f"{line['kind']} {line['n']}"
        where = f"{tag} ({line.get('speaker', '?')}" + (f": {shown(line['text'], 80)})" if "text" in line else ")")
        recorded = self.pending.pop(tag, [])
        target.sink.calls = []
        outcome = self._run_step(target, number, line)
        calls = target.sink.calls
        self.summary.steps += 1
        for i, (rec_number, rec) in enumerate(recorded):
            if i >= len(calls):
                return Divergence(rec_number, f"{where}: the replay made {len(calls)} KB request(s) where the "
                                              f"recording has {len(recorded)}; it did not ask {call_text(rec)}")
            call = calls[i]
            trial = self.ids.copy()
            if call["method"] != rec["method"] or not same(rec["args"], call["args"], trial) \
                    or not same(rec["kwargs"], call["kwargs"], trial):
                return Divergence(rec_number, f"{where}: the replay asked {call_text(call)} where the recording "
                                              f"has {call_text(rec)}")
            self.ids.adopt(trial)
            divergence = self._outcome(rec_number, f"{where}: {call_text(rec)}", rec, call.get("result"),
                                       call.get("error"))
            if divergence is not None:
                return divergence
        if len(calls) > len(recorded):
            return Divergence(number, f"{where}: the replay made {len(calls) - len(recorded)} more KB request(s) "
                                      f"than recorded, the first {call_text(calls[len(recorded)])}")
        if line["kind"] == "turn":
            return self._reply(number, where, line["reply"], outcome)
        return None

    def _run_step(self, target: Target, number: int, line: dict[str, Any]) -> Any:
        """What the step's route did: open a session (as ``POST /v1/sessions``), or take a turn."""
        if self.header["program"] != "dialogs serve":
            raise ReplayError(f"{self.path}:{number}: a dialogs-kb recording has no dialogue steps")
        if line["kind"] == "session":
            scene = self.scene(target)
            scene.ensure_agent(line["speaker"])
            if line.get("session") and not line.get("refused"):
                session = self.sessions[line["session"]] = scene.new_session(line["speaker"])
                self._enter_mode(session, number, line.get("mode"))
            self.say(f"line {number}: session {line['n']} opened for {line['speaker']}")
            return None
        session = self.sessions.get(line["session"])
        if session is None:
            raise ReplayError(f"{self.path}:{number}: a turn of session {shown(line['session'], 40)}, which no "
                              "earlier session line opened")
        reply = jsonable(session.handle(line["text"]).to_json())
        self.say(f"line {number}: turn {line['n']} {line.get('speaker', '?')}: {line['text']!r} -> {reply['text']!r}")
        return reply

    def _enter_mode(self, session: Any, number: int, recorded: Any) -> None:
        """Put a replayed session in its recorded dialogue mode (an unseeded spy-answer may pick another secret)."""
        from dialogs.modes import PLAIN, ModeError, enter, mode_spec
        try:
            spec = mode_spec(recorded)
        except ModeError as exc:
            raise ReplayError(f"{self.path}:{number}: mode: {exc}") from None
        if spec.name != PLAIN:
            enter(session, spec)

    def scene(self, target: Target) -> Any:
        """The scene of the replayed sessions: the recorded robot, speaker and shared statements, the fresh KB."""
        if self._scene is None:
            from dialogs.scene import Scene
            spec = self.header.get("kb") or {}
            self._scene = Scene(kb=target.recorded, robot=spec.get("robot", "myself"),
                                speaker=spec.get("speaker", "human"), shared=tuple(spec.get("shared", ())))
        return self._scene

    def _reply(self, number: int, where: str, recorded: Any, replayed: Any) -> Optional[Divergence]:
        """Compare a turn's reply field by field, to say which one differs."""
        if not isinstance(recorded, dict):
            return Divergence(number, f"{where}: the recorded reply is not an object")
        for key in sorted(set(recorded) | set(replayed)):
            if key not in recorded or key not in replayed:
                return Divergence(number, f"{where}: the reply has no {key!r} in the "
                                          f"{'recording' if key not in recorded else 'replay'}")
            if not same(recorded[key], replayed[key], self.ids):
                return Divergence(number, f"{where}: the reply's {key} differs: "
                                          f"{difference(recorded[key], replayed[key], self.ids)}")
        return None
