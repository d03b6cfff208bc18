"""RemoteKB: the KB Python API over the KB-API socket protocol (dialogs-kb or knowledge_core).

One TCP connection, one request in flight at a time (a lock makes it safe to share between
threads), a reader thread that routes replies to the caller and events to a delivery thread
that runs the callbacks. After a server restart the next call reconnects and re-subscribes.
Against a knowledge_core server the calls are mapped onto its smaller API; what it lacks
raises a KbError that says so.
"""

from __future__ import annotations

import inspect
import itertools
import logging
import queue
import re
import socket
import threading
from dataclasses import dataclass
from typing import Any, Callable, Optional, Sequence

from kb_client import protocol
from kb_client.api import KB, ROBOT_MODEL, KbError, as_list, lifespan_seconds
from kb_client.terms import parse_pattern, parse_statement

log = logging.getLogger("kb_client.remote")

_LOST = object()  # reply-queue marker: the connection went away


@dataclass
class _Subscription:
    """What is needed to re-create a subscription on a restarted server."""

    patterns: list
    one_shot: bool
    models: Any
    callback: Optional[Callable]
    server_id: str = ""
    active: bool = True


class RemoteKB(KB):
    """A :class:`~kb_client.api.KB` whose knowledge lives in a KB-API server."""

    def __init__(self, host: str = "127.0.0.1", port: int = protocol.DEFAULT_PORT,
                 connect_timeout: float = 5.0, timeout: float = 60.0, token: Optional[str] = None):
        self.host, self.port = host, int(port)
        self.token = token  # sent first on every connection when the server has a --token-file
        self.connect_timeout, self.timeout = connect_timeout, timeout
        self.events: queue.Queue = queue.Queue()
        self._lock = threading.RLock()  # one request/reply exchange at a time
        self._subs_lock = threading.Lock()  # held while a subscription gets its id
        self._sock: Optional[socket.socket] = None
        self._replies: queue.Queue = queue.Queue()
        self._incoming: queue.Queue = queue.Queue()  # (server id, content) from the reader
        self._subs: dict = {}  # our event id -> _Subscription
        self._by_server_id: dict = {}  # server event id -> our event id
        self._local_ids = itertools.count(1)
        self._closed = False
        self.peer = "dialogs-kb"
        with self._lock:
            self._connect()
        self._delivery = threading.Thread(target=self._deliver_events, name="remote-kb-events", daemon=True)
        self._delivery.start()

    # ------------------------------------------------------------ connection
    def _connect(self) -> None:
        """Open the socket, start its reader, identify the server, restore subscriptions."""
        try:
            sock = socket.create_connection((self.host, self.port), timeout=self.connect_timeout)
        except socket.timeout:
            raise KbError(f"cannot connect to the knowledge base at {self.host}:{self.port}: "
                          f"no answer within {self.connect_timeout:g} s") from None
        except OSError as e:
            raise KbError(f"cannot connect to the knowledge base at {self.host}:{self.port}: "
                          f"{e.strerror or e} (is dialogs-kb running?)") from None
        sock.settimeout(None)
        sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        self._sock = sock
        self._replies = queue.Queue()
        threading.Thread(target=self._read, args=(sock, self._replies), name="remote-kb-reader",
                         daemon=True).start()
        if self.token is not None:
            self._exchange("auth", (self.token,), {})
        hello = self._exchange("hello", (), {})
        self.peer = "knowledge_core" if "knowledgecore" in str(hello).lower() else "dialogs-kb"
        with self._subs_lock:
            self._by_server_id.clear()
            for our_id, sub in self._subs.items():
                if sub.active:
                    sub.server_id = self._server_subscribe(sub)
                    self._by_server_id[sub.server_id] = our_id

    def _read(self, sock: socket.socket, replies: queue.Queue) -> None:
        """Reader thread: replies to ``replies``, events to the delivery thread."""
        frames = protocol.FrameBuffer(limit=1 << 30)
        try:
            while True:
                data = sock.recv(1 << 16)
                if not data:
                    break
                for frame in frames.feed(data):
                    reply = protocol.decode_reply(frame)
                    if reply.status == protocol.EVENT:
                        self._incoming.put((reply.event_id, reply.value))
                    else:
                        replies.put(reply)
        except (OSError, protocol.ProtocolError) as e:
            log.debug("connection to %s:%s ended: %s", self.host, self.port, e)
        replies.put(_LOST)

    def _drop(self) -> None:
        sock, self._sock = self._sock, None
        if sock is not None:
            try:
                sock.shutdown(socket.SHUT_RDWR)
            except OSError:
                pass
            sock.close()

    def _exchange(self, method: str, args: tuple, kwargs: dict) -> Any:
        """Send one request and wait for its reply (lock held, socket open)."""
        try:
            data = protocol.encode_request(method, *args, **kwargs)
        except protocol.ProtocolError as e:
            raise KbError(f"{e.kind}: {e}") from None
        try:
            self._sock.sendall(data)
        except OSError as e:
            self._drop()
            raise KbError(f"connection to the knowledge base at {self.host}:{self.port} lost "
                          f"while sending <{method}>: {e.strerror or e}") from None
        try:
            reply = self._replies.get(timeout=self.timeout)
        except queue.Empty:
            self._drop()  # a late reply would be taken for the next one
            raise KbError(f"no reply from the knowledge base at {self.host}:{self.port} to <{method}> "
                          f"within {self.timeout:g} s") from None
        if reply is _LOST:
            self._drop()
            raise KbError(f"connection to the knowledge base at {self.host}:{self.port} lost "
                          f"during <{method}>")
        if reply.status == protocol.ERROR:
            raise KbError(f"{reply.error_type}: {reply.message}")
        return reply.value

    def _alive(self) -> bool:
        """Is the socket open and not reported closed by the reader?"""
        if self._sock is None:
            return False
        try:
            item = self._replies.get_nowait()
        except queue.Empty:
            return True
        if item is _LOST:
            self._drop()
            return False
        log.warning("discarding an unexpected reply from %s:%s", self.host, self.port)
        return True

    def _call(self, method: str, *args: Any, **kwargs: Any) -> Any:
        """Remote call; reconnects first if the server went away since the last call."""
        with self._lock:
            if self._closed:
                raise KbError("this knowledge base connection is closed")
            if not self._alive():
                self._connect()
            return self._exchange(method, args, kwargs)

    def request(self, method: str, args: Sequence = (), kwargs: Optional[dict] = None) -> Any:
        """One request as it goes on the wire (any method the server has, the legacy names too), its result
        as the server sent it: for tools that replay recorded requests (``dialogs replay``)."""
        return self._call(method, *args, **(kwargs or {}))

    def _kc(self) -> bool:
        """Talking to a knowledge_core server (which has a smaller API)?"""
        with self._lock:
            if self._sock is None and not self._closed:
                self._connect()
        return self.peer == "knowledge_core"

    def _unsupported(self, what: str) -> KbError:
        return KbError(f"the knowledge_core server at {self.host}:{self.port} has no {what}")

    # --------------------------------------------------------------- events
    def _deliver_events(self) -> None:
        """Delivery thread: run callbacks (or fill ``events``) in arrival order."""
        while True:
            item = self._incoming.get()
            if item is None:
                return
            server_id, content = item
            with self._subs_lock:  # the event may overtake the reply to subscribe()
                our_id = self._by_server_id.get(server_id)
                sub = self._subs.get(our_id)
            if sub is None or not sub.active:
                continue
            if self.peer == "knowledge_core":
                content = [_kc_row(r) for r in content]
            if sub.one_shot:
                sub.active = False
                self._subs.pop(our_id, None)
            try:
                if sub.callback is not None:
                    sub.callback(content)
                else:
                    self.events.put((our_id, content))
            except Exception:  # a faulty callback must not stop the others
                log.exception("event callback for %s failed", our_id)

    def _server_subscribe(self, sub: _Subscription) -> str:
        patterns = [_kc_pattern(p) for p in sub.patterns] if self.peer == "knowledge_core" else sub.patterns
        return self._exchange("subscribe", (patterns, sub.one_shot, sub.models), {})

    def subscribe(self, patterns, callback=None, one_shot=False, models=None) -> str:
        patterns = as_list(patterns, "patterns")
        if callback is not None and not callable(callback):
            raise KbError(f"invalid callback {callback!r}: not callable")
        sub = _Subscription(patterns, bool(one_shot), models, callback)
        with self._lock:
            if self._closed:
                raise KbError("this knowledge base connection is closed")
            if not self._alive():
                self._connect()
            with self._subs_lock:
                sub.server_id = self._server_subscribe(sub)
                # our ids stay valid across reconnections (the server's change)
                our_id = sub.server_id
                if our_id in self._subs:
                    our_id = f"{sub.server_id}_{next(self._local_ids)}"
                self._subs[our_id] = sub
                self._by_server_id[sub.server_id] = our_id
        return our_id

    def unsubscribe(self, event_id) -> bool:
        with self._lock:
            sub = self._subs.pop(event_id, None) if isinstance(event_id, str) else None
            if sub is None:
                return False
            sub.active = False
            if self.peer != "knowledge_core" and self._sock is not None:  # knowledge_core cannot unsubscribe
                try:
                    self._call("unsubscribe", sub.server_id)
                except KbError:
                    pass
            return True

    # -------------------------------------------------------------- service
    def hello(self) -> str:
        return self._call("hello")

    def methods(self) -> list:
        out = []
        for name, fn in inspect.getmembers(type(self), inspect.isfunction):
            if not name.startswith("_") and hasattr(KB, name):   # the API, not helpers such as request()
                params = [p for p in inspect.signature(fn).parameters if p != "self"]
                out.append("%s(%s)" % (name, ", ".join(params)))
        return sorted(out)

    def close(self) -> None:
        with self._lock:
            if self._closed:
                return
            self._closed = True
            if self._sock is not None:
                try:
                    self._sock.sendall(protocol.encode_request("close"))
                except OSError:
                    pass
            self._drop()
        self._incoming.put(None)
        if self._delivery is not threading.current_thread():
            self._delivery.join(timeout=2)

    # ------------------------------------------------------ changing knowledge
    def _write(self, method: str, stmts, *rest) -> bool:
        """add/update/remove; lists too big for one request (1 MiB) go in chunks, after every
        statement was checked here, so a bad one still fails the whole call before anything is sent."""
        stmts = as_list(stmts)
        size = sum(len(s.encode("utf-8", "replace")) + 4 for s in stmts)
        if size < protocol.MAX_MESSAGE_BYTES // 2:
            return self._call(method, stmts, *rest)
        check = parse_pattern if method == "remove" else parse_statement
        for s in stmts:
            check(s)
        chunk, chunk_size = [], 0
        for s in stmts:
            chunk.append(s)
            chunk_size += len(s.encode("utf-8", "replace")) + 4
            if chunk_size > protocol.MAX_MESSAGE_BYTES // 4:
                self._call(method, chunk, *rest)
                chunk, chunk_size = [], 0
        if chunk:
            self._call(method, chunk, *rest)
        return True

    def add(self, stmts, models=None, lifespan=0) -> bool:
        if self._kc():
            self._call("revise", _kc_stmts(stmts), {"method": "add", "models": _kc_models(models),
                                                    "lifespan": lifespan_seconds(lifespan)})
            return True
        return self._write("add", stmts, models, lifespan)

    def remove(self, stmts, models=None) -> bool:
        if self._kc():
            self._call("remove", _kc_stmts(stmts), _kc_models(models))
            return True
        return self._write("remove", stmts, models)

    def update(self, stmts, models=None, lifespan=0) -> bool:
        if self._kc():
            self._call("update", _kc_stmts(stmts), _kc_models(models), lifespan_seconds(lifespan))
            return True
        return self._write("update", stmts, models, lifespan)

    def revise(self, stmts, policy) -> dict:
        if self._kc():
            method = policy.get("method", "add") if isinstance(policy, dict) else None
            if method not in ("add", "update", "retract"):
                raise self._unsupported(f"consistency-checked revision (policy method {method!r}); "
                                        "it would silently add without checking")
            stmts = _kc_stmts(stmts)
            self._call("revise", stmts, dict(policy, models=_kc_models(policy.get("models"))))
            done = sorted(stmts)
            return {"added": [] if method == "retract" else done, "removed": done if method == "retract" else [],
                    "rejected": []}
        return self._call("revise", stmts, policy)

    def addrules(self, rules, models=None) -> bool:
        if self._kc():
            raise self._unsupported("rules (addrules)")
        return self._call("addrules", rules, models)

    # ---------------------------------------------------------------- queries
    def find(self, patterns, vars=None, models=None, constraints=None) -> list:
        if self._kc():
            if constraints:
                raise self._unsupported("constraints (SPARQL filters) in find")
            patterns = [_kc_pattern(p) for p in as_list(patterns, "patterns")]
            if vars:
                vars = [v if v.startswith("?") else "?" + v for v in vars]
            rows = self._call("find", patterns, vars, _kc_models(models))
            if rows and isinstance(rows[0], str):  # no variable: knowledge_core echoes the patterns
                return [{}]
            unique = {tuple(sorted(r.items())): _kc_row(r) for r in rows}
            return sorted(unique.values(), key=_sort_key)
        return self._call("find", patterns, vars, models, constraints)

    def exist(self, stmts, models=None) -> bool:
        if self._kc():
            return self._call("exist", [_kc_pattern(p) for p in as_list(stmts)], _kc_models(models))
        return self._call("exist", stmts, models)

    def check(self, stmts, models=None) -> bool:
        if self._kc():
            raise self._unsupported("consistency check (check)")
        return self._call("check", stmts, models=models)  # keyword: our semantics, not oro-server's

    def check_consistency(self, models=None) -> dict:
        if self._kc():
            raise self._unsupported("consistency check (check_consistency)")
        return self._call("check_consistency", models)

    def lookup(self, text, models=None) -> list:
        if self._kc():
            return sorted([list(r) for r in self._call("lookup", text, _kc_models(models))])
        return self._call("lookup", text, models)

    def about(self, term, models=None) -> list:
        if self._kc():
            rows = self._call("about", term, _kc_models(models))
            return sorted({" ".join(_kc_text(t) for t in r) for r in rows})
        return self._call("about", term, models)

    def label(self, term, models=None) -> dict:
        return self._call("label", term, _kc_models(models) if self._kc() else models)

    def details(self, term, models=None) -> dict:
        return self._call("details", term, _kc_models(models) if self._kc() else models)

    # --------------------------------------------------------------- taxonomy
    def classesof(self, term, direct=False, models=None) -> list:
        if self._kc():
            if direct:
                raise self._unsupported("direct classes (its classesof(direct=True) means 'asserted')")
            return sorted(set(self._call("classesof", term, False, _kc_models(models))))
        return self._call("classesof", term, direct, models)

    def _kc_column(self, pattern: str, exclude: str, models) -> list:
        rows = self.find([pattern], ["?x"], models)
        return sorted({r["x"] for r in rows} - {exclude, "owl:Nothing"})

    def instancesof(self, cls, direct=False, models=None) -> list:
        if self._kc():
            if direct:
                raise self._unsupported("direct instances (instancesof(direct=True))")
            return self._kc_column(f"?x rdf:type {cls}", "", models)
        return self._call("instancesof", cls, direct, models)

    def subclassesof(self, cls, direct=False, models=None) -> list:
        if self._kc():
            if direct:
                raise self._unsupported("direct subclasses (subclassesof(direct=True))")
            return self._kc_column(f"?x rdfs:subClassOf {cls}", cls, models)
        return self._call("subclassesof", cls, direct, models)

    def superclassesof(self, cls, direct=False, models=None) -> list:
        if self._kc():
            if direct:
                raise self._unsupported("direct superclasses (superclassesof(direct=True))")
            return self._kc_column(f"{cls} rdfs:subClassOf ?x", cls, models)
        return self._call("superclassesof", cls, direct, models)

    # --------------------------------------------------------- categorisation
    def common_ancestors(self, a, b, models=None) -> list:
        if self._kc():
            raise self._unsupported("common_ancestors")
        return self._call("common_ancestors", a, b, models)

    def first_different_ancestors(self, a, b, models=None) -> list:
        if self._kc():
            raise self._unsupported("first_different_ancestors")
        return self._call("first_different_ancestors", a, b, models)

    def discriminate(self, individuals, models=None, exclude=()) -> list:
        if self._kc():
            raise self._unsupported("discriminate")
        # keywords: our ranked result, not oro-server's [complete, partial] lists
        return self._call("discriminate", individuals, models=models, exclude=list(exclude))

    def differences(self, a, b, models=None) -> list:
        if self._kc():
            raise self._unsupported("differences")
        return self._call("differences", a, b, models)

    def similarities(self, a, b, models=None) -> list:
        if self._kc():
            raise self._unsupported("similarities")
        return self._call("similarities", a, b, models)

    # ----------------------------------------------------------------- models
    def models(self) -> list:
        if self._kc():
            raise self._unsupported("way to list models (models)")
        return self._call("models")

    def create_model(self, model_id) -> bool:
        if self._kc():  # knowledge_core creates a model the first time it is named
            self._call("exist", [], [model_id])
            return True
        return self._call("create_model", model_id)

    def remove_model(self, model_id) -> bool:
        if self._kc():
            raise self._unsupported("way to remove a model (remove_model)")
        return self._call("remove_model", model_id)

    def release_model(self, model_id) -> bool:
        if self._kc():
            return True  # knowledge_core never drops a model: nothing to release
        return self._call("release_model", model_id)

    def reset(self, models=None) -> bool:
        if self._kc():
            raise self._unsupported("reset (only clear, which also drops the ontologies)")
        return self._call("reset", models)

    def clear(self) -> bool:
        self._call("clear")
        with self._lock:  # the server cancelled every subscription
            for sub in self._subs.values():
                sub.active = False
            self._subs.clear()
            self._by_server_id.clear()
        return True

    # -------------------------------------------------------------------- I/O
    def load(self, path, models=None) -> bool:
        if self._kc():
            self._call("load", path, _kc_models(models))
            return True
        return self._call("load", path, models)

    def save(self, path, model=None) -> bool:
        if self._kc():
            raise self._unsupported("save to a chosen file (its save writes <dir>/<basename>-<model>.rdf)")
        return self._call("save", path, model)

    def sparql(self, query, model=None) -> Any:
        if self._kc():
            return _sparql_json(self._call("sparql", query, _kc_models(model)))
        return self._call("sparql", query, model)


# ------------------------------------------------------------- knowledge_core dialect
_KC_NS = {"http://kb.openrobots.org#": "", "http://www.w3.org/1999/02/22-rdf-syntax-ns#": "rdf:",
          "http://www.w3.org/2000/01/rdf-schema#": "rdfs:", "http://www.w3.org/2002/07/owl#": "owl:",
          "http://www.w3.org/2001/XMLSchema#": "xsd:", "http://sw.opencyc.org/concept/": "cyc:"}
_anon = itertools.count(1)


def _kc_models(models) -> Any:
    """Our model conventions -> knowledge_core's (its robot model is called ``default``)."""
    if models is None:
        return None
    if isinstance(models, str):
        models = [models]
    return ["default" if m in (ROBOT_MODEL, None, "") else m for m in models]


def _kc_stmts(stmts) -> list:
    return [_kc_pattern(s) for s in as_list(stmts)]


def _kc_pattern(pattern: str) -> str:
    """``*``/``_`` (ours) -> pykb's ``?__anonN`` anonymous variables, which knowledge_core knows."""
    return re.sub(r"(?<!\S)[*_](?!\S)", lambda m: "?__anon%d" % next(_anon), pattern)


def _kc_value(v: Any) -> Any:
    """knowledge_core writes string literals in quotes: strip them (our results are values)."""
    if isinstance(v, str) and len(v) >= 2 and v[0] == '"' and v[-1] == '"':
        return v[1:-1]
    return v


def _kc_row(row: dict) -> dict:
    return {k: _kc_value(v) for k, v in row.items()}


def _kc_text(term: Any) -> str:
    if isinstance(term, bool):
        return "true" if term else "false"
    return str(term)


def _sort_key(row: dict) -> tuple:
    return tuple((str(type(v)), str(v)) for _k, v in sorted(row.items()))


def _short(iri: str) -> str:
    for ns, prefix in _KC_NS.items():
        if iri.startswith(ns):
            return prefix + iri[len(ns):]
    return f"<{iri}>"


def _sparql_json(res: Any) -> Any:
    """SPARQL 1.1 JSON results (what knowledge_core returns) -> our shapes (bool or binding dicts)."""
    if not isinstance(res, dict):
        return res
    if "boolean" in res:
        return bool(res["boolean"])
    rows = []
    for b in res.get("results", {}).get("bindings", []):
        row = {}
        for var, cell in b.items():
            if cell.get("type") == "uri":
                row[var] = _short(cell["value"])
            elif cell.get("type") == "literal" or cell.get("type") == "typed-literal":
                row[var] = _typed(cell["value"], cell.get("datatype", ""))
            else:
                row[var] = "_:" + cell.get("value", "")
        rows.append(row)
    return rows


def _typed(value: str, datatype: str) -> Any:
    kind = datatype.rsplit("#", 1)[-1]
    try:
        if kind in ("integer", "int", "long", "short", "nonNegativeInteger", "positiveInteger"):
            return int(value)
        if kind in ("double", "float", "decimal"):
            return float(value)
        if kind == "boolean":
            return value in ("true", "1")
    except ValueError:
        pass
    return value
