"""dialogs-kb: one EmbeddedKB served to many clients over the KB-API socket protocol (thesis 4.1).

Speaks the knowledge_core / pykb method names (plus the rest of our Python API) and the legacy
oro-server names of thesis appendix D with oro-server's result shapes, so pykb, pyoro-style
clients, the original Dialogs and our RemoteKB all work against it. The methods are a dispatch
table (``build_table``); KB calls run one at a time on a worker thread (SPARQL on a pool of its
own), the asyncio loop only moves bytes, so a slow request never stops event delivery.
What clients may do (files, token, read-only) is ``access.Policy``'s business.

    dialogs-kb [--host 127.0.0.1] [--port 6969] [--data-dir DIR] [--token-file FILE] [ONTOLOGY...]
"""

from __future__ import annotations

import argparse
import asyncio
import concurrent.futures
import inspect
import itertools
import logging
import os
import re
import signal
import socket
import sys
import threading
import time
from dataclasses import dataclass
from typing import Any, Callable, Optional

from kb_client import protocol
from kb_client.access import Policy, is_loopback, looks_like_http, read_token
from kb_client.api import KB, MEMORY_PROFILES, KbError, lifespan_seconds

log = logging.getLogger("kb_client.server")

VERSION = "0.1.0"
MAX_WRITE_BUFFER = 64 << 20  # a client that stops reading its events is dropped past 64 MiB
MAX_CONNECTIONS = 64         # default connection limit (--max-connections)
SLOW_METHODS = frozenset({"sparql", "query"})  # run on their own pool: they never hold the others up
HTTP_REFUSAL = (b"HTTP/1.1 400 Bad Request\r\nContent-Type: text/plain\r\nConnection: close\r\n"
                b"Content-Length: 52\r\n\r\nthis is a KB-API socket server, not an HTTP server\r\n")
KINDS = ("instance", "class", "object_property", "datatype_property")
_VAR = re.compile(r"^\?\w+$")


class WrongArguments(KbError):
    """The request's arguments do not fit the method's signature."""


class CloseConnection(Exception):
    """Raised by the ``close`` method: the connection ends without a reply (as knowledge_core)."""


class Refused(KbError):
    """The server's policy does not allow this call (token missing, read-only client, files)."""


class AuthenticationFailed(KbError):
    """Wrong token: the error is replied, then the connection is closed."""


# ------------------------------------------------------------------ connections
class Connection:
    """One client: where its replies and events go, and the subscriptions it owns."""

    _ids = itertools.count(1)

    def __init__(self, loop: asyncio.AbstractEventLoop, writer: asyncio.StreamWriter):
        self.loop = loop
        self.writer = writer
        self.id = next(self._ids)
        peer = writer.get_extra_info("peername")
        self.peer = "%s:%s" % peer[:2] if peer else "?"
        self.subscriptions: set = set()
        self.closed = False
        self.authenticated = False
        self.hang_up = False  # close once the current reply is written (wrong token)

    def write(self, data: bytes) -> None:
        """Queue bytes for the client (event-loop thread only); drop hopeless readers."""
        if self.closed or self.writer.is_closing():
            return
        self.writer.write(data)
        if self.writer.transport.get_write_buffer_size() > MAX_WRITE_BUFFER:
            log.warning("client %s does not read its messages: disconnecting it", self.peer)
            self.closed = True
            self.writer.transport.abort()

    def push_event(self, event_id: str, content: Any) -> None:
        """Send an event from any thread (the KB's event thread calls this)."""
        if not self.closed:
            self.loop.call_soon_threadsafe(self.write, protocol.encode_event(event_id, content))


@dataclass(frozen=True)
class Method:
    """One entry of the dispatch table: ``handler(service, connection, *args, **kwargs)``."""

    name: str
    handler: Callable
    doc: str
    signature: inspect.Signature  # of the wire arguments (service and connection removed)

    def call(self, service: "KBService", conn: Optional[Connection], args: tuple, kwargs: dict) -> Any:
        try:
            bound = self.signature.bind(*args, **kwargs)
        except TypeError as e:
            raise WrongArguments(f"{self.name}{self.signature}: {e}") from None
        for name, value in bound.arguments.items():
            if name in MODEL_PARAMETERS:
                bound.arguments[name] = legacy_models(value)
            elif name == "policy" and isinstance(value, dict) and "models" in value:
                bound.arguments[name] = dict(value, models=legacy_models(value["models"]))
        return self.handler(service, conn, *bound.args, **bound.kwargs)


#: Wire parameters naming models (mapped from the legacy ``<agent>_model`` names).
MODEL_PARAMETERS = frozenset({"models", "model", "agent", "model_id"})


def legacy_models(value: Any) -> Any:
    """oro-server / Dialogs 1.0 model names -> ours: ``default_model`` (and ``default``) is the
    robot's model, ``<agent>_model`` the agent's (Dialogs 1.0's ``get_model_mapping``)."""
    if isinstance(value, list):
        return [legacy_models(v) for v in value]
    if isinstance(value, str) and value.endswith("_model") and len(value) > 6:
        agent = value[:-6]
        return "myself" if agent == "default" else agent
    return value


# ------------------------------------------------------------------ helpers
def _is_profile(value: Any) -> bool:
    """An oro-server memory profile name (SHORTTERM, EPISODIC, LONGTERM, DEFAULT...)?"""
    if not isinstance(value, str):
        return False
    key = value.strip().lower().replace("-", "_").replace(" ", "_")
    return key in MEMORY_PROFILES or key in ("shortterm", "longterm", "default", "")


def _seconds(profile: Any) -> float:
    """Memory profile or seconds -> seconds (``DEFAULT`` and ``""`` are long term)."""
    if profile is None or (isinstance(profile, str) and profile.strip().lower() in ("", "default")):
        return 0.0
    return lifespan_seconds(profile)


def _is_var_list(value: Any) -> bool:
    return isinstance(value, list) and bool(value) and all(isinstance(v, str) and _VAR.match(v) for v in value)


def _column(rows: list) -> list:
    """oro-server's find result: the values of the (single) selected variable."""
    return [next(iter(r.values())) for r in rows if r]


def _labels(kb: KB, ids: list) -> dict:
    """oro-server taxonomy result: ``{id: label}`` (the id when there is no label)."""
    return {i: kb.label(i).get("default", i) for i in ids}


def _text(value: Any) -> str:
    """A result value written back as a statement term."""
    if isinstance(value, bool):
        return "true" if value else "false"
    return str(value)


def _pykb_anonymous(kb: KB, patterns: Any, vars: Any, models: Any, constraints: Any) -> list:
    """knowledge_core's treatment of pykb's ``*`` (sent as ``?__xyz``): anonymous variables are
    dropped when named ones are selected, otherwise renamed var1, var2..."""
    if isinstance(vars, list) and any(isinstance(v, str) and v.startswith("?__") for v in vars):
        named = [v for v in vars if not v.startswith("?__")]
        if named:
            return kb.find(patterns, named, models, constraints)
        rows = kb.find(patterns, vars, models, constraints)
        names = [v.lstrip("?") for v in vars]
        return [{"var%d" % (names.index(k) + 1): val for k, val in r.items()} for r in rows]
    return kb.find(patterns, vars, models, constraints)


# ------------------------------------------------------------------ the service
class KBService:
    """The methods the server answers, over one KB shared by every connection."""

    def __init__(self, kb: KB, policy: Optional[Policy] = None):
        self.kb = kb
        self.policy = policy or Policy()
        self.started = time.time()
        self.requests = 0
        self.clients: set = set()
        self.owner: dict = {}  # event id -> Connection
        self.table = build_table()
        self.recorder = None   # a kb_client.record.Recorder: every request is written there (--record)

    def call(self, conn: Optional[Connection], request: protocol.Request) -> Any:
        """Run one request (worker thread); raise KbError subclasses for client mistakes."""
        if self.recorder is None:
            return self._dispatch(conn, request)
        client = f"{conn.peer}#{conn.id}" if conn is not None else "local"
        return self.recorder.call(client, request.method, request.args, request.kwargs,
                                  lambda: self._dispatch(conn, request))

    def _dispatch(self, conn: Optional[Connection], request: protocol.Request) -> Any:
        method = self.table.get(request.method)
        if method is None:
            raise UnknownMethod(f"unknown method '{request.method}' (call 'methods' or 'help' for the list)")
        refusal = self.policy.may_call(request.method, conn is None or conn.authenticated)
        if refusal:
            raise Refused(refusal)
        return method.call(self, conn, request.args, request.kwargs)

    # --- subscriptions, shared by subscribe and registerEvent
    def subscribe(self, conn: Connection, patterns, one_shot, models, transform=None) -> str:
        box: dict = {"early": []}
        ready = threading.Lock()

        def deliver(bindings):
            with ready:  # an event may fire before kb.subscribe() has returned its id
                if "id" not in box:
                    box["early"].append(bindings)
                    return
            conn.push_event(box["id"], transform(bindings) if transform else bindings)
            if one_shot:
                self.forget(box["id"])

        evt = self.kb.subscribe(patterns, deliver, bool(one_shot), models)
        self.owner[evt] = conn
        if conn is not None:
            conn.subscriptions.add(evt)
        with ready:
            box["id"] = evt
            early = box.pop("early")
        for bindings in early:
            deliver(bindings)
        return evt

    def unsubscribe(self, conn: Optional[Connection], event_id: Any) -> bool:
        if not isinstance(event_id, str) or self.owner.get(event_id) is not conn:
            return False
        self.forget(event_id)
        return self.kb.unsubscribe(event_id) or True

    def forget(self, event_id: str) -> None:
        conn = self.owner.pop(event_id, None)
        if conn is not None:
            conn.subscriptions.discard(event_id)

    def drop_connection(self, conn: Connection) -> None:
        for evt in list(conn.subscriptions):
            self.forget(evt)
            self.kb.unsubscribe(evt)
        self.clients.discard(conn)


class UnknownMethod(KbError):
    """No such method in the dispatch table."""


# ------------------------------------------------------------------ handlers
# Each handler is ``fn(service, conn, *wire_args)``; its signature (minus the first two) is the
# method's wire signature, checked before the call.

def _passthrough(name: str) -> Callable:
    """A Python-API method served as is (knowledge_core argument conventions)."""
    target = getattr(KB, name)
    params = [p for p in inspect.signature(target).parameters.values() if p.name != "self"]

    def handler(service, conn, *args, **kwargs):
        return getattr(service.kb, name)(*args, **kwargs)

    handler.__signature__ = inspect.Signature(
        [inspect.Parameter("service", inspect.Parameter.POSITIONAL_ONLY),
         inspect.Parameter("conn", inspect.Parameter.POSITIONAL_ONLY)] + params)
    handler.__doc__ = (inspect.getdoc(target) or name).split("\n")[0]
    return handler


def h_hello(service, conn, token=None):
    """Server name and version (checks the connection); ``hello(token)`` also authenticates."""
    if token is not None:
        h_auth(service, conn, token)
    return f"dialogs-kb {VERSION}: {service.kb.hello()}"


def h_auth(service, conn, token):
    """Give the server's shared token (needed first when it has one); a wrong one closes the connection."""
    if service.policy.token is None:
        return True
    if not service.policy.check_token(token):
        raise AuthenticationFailed("wrong token: closing the connection")
    if conn is not None:
        conn.authenticated = True
    return True


def h_load(service, conn, path, models=None):
    """Add an RDF file's statements; the file must be under one of the server's ``--data-dir``."""
    return service.kb.load(service.policy.file(path, for_writing=False), models)


def h_version(service, conn):
    """Version of dialogs-kb."""
    return VERSION


def h_methods(service, conn):
    """The available methods as sorted ``name(args)`` strings (pykb builds its proxies from it)."""
    return sorted(m.name + _params(m.signature) for m in service.table.values())


def h_list_methods(service, conn):
    """oro-server: ``{signature: description}`` of every method."""
    return {m.name + _params(m.signature): m.doc for m in sorted(service.table.values(), key=lambda m: m.name)}


def h_list_simple(service, conn):
    """oro-server: the bare method names."""
    return sorted(service.table)


def h_help(service, conn):
    """A human-readable list of the methods with their signatures."""
    return "\n".join(f"{m.name}{_params(m.signature)}: {m.doc}" for m in sorted(service.table.values(), key=lambda m: m.name))


def h_close(service, conn):
    """End this connection (no reply, as knowledge_core)."""
    raise CloseConnection()


def h_stats(service, conn):
    """Server statistics: uptime, clients, requests served, models, subscriptions."""
    return {"server": "dialogs-kb", "version": VERSION, "uptime": round(time.time() - service.started, 3),
            "clients": len(service.clients), "requests": service.requests,
            "models": service.kb.models(), "subscriptions": len(service.owner)}


def h_add(service, conn, stmts, models=None, lifespan=0):
    """Add statements; an oro-server memory profile may stand in for ``models`` (``add(stmts, "EPISODIC")``)."""
    if _is_profile(models):
        models, lifespan = None, _seconds(models)
    return service.kb.add(stmts, models, _seconds(lifespan))


def h_find(service, conn, *args, **kwargs):
    """``find(patterns, vars=None, models=None, constraints=None)`` -> binding dicts (knowledge_core);
    ``find("?var", patterns[, filters])`` -> values (oro-server); ``find(["?v"], patterns[, constraints])``
    -> values of a single variable (old KB-API order, used by Dialogs 1.0)."""
    kb = service.kb
    if args and isinstance(args[0], str) and _VAR.match(args[0]):
        var, rest = args[0], args[1:]
        names = ("patterns", "filters", "models")
        call = _bind("find", names, rest, kwargs, required=1)
        return _column(kb.find(call["patterns"], [var], legacy_models(call.get("models")), call.get("filters")))
    if len(args) >= 2 and _is_var_list(args[0]) and not _is_var_list(args[1]):
        call = _bind("find", ("patterns", "constraints", "models"), args[1:], kwargs, required=1)
        rows = kb.find(call["patterns"], args[0], legacy_models(call.get("models")), call.get("constraints"))
        return _column(rows) if len(args[0]) == 1 else rows
    call = _bind("find", ("patterns", "vars", "models", "constraints"), args, kwargs, required=1)
    return _pykb_anonymous(kb, call["patterns"], call.get("vars"), legacy_models(call.get("models")),
                           call.get("constraints"))


def _bind(name: str, names: tuple, args: tuple, kwargs: dict, required: int) -> dict:
    """Positional + keyword arguments of an overloaded method -> dict, or WrongArguments."""
    if len(args) > len(names):
        raise WrongArguments(f"{name}: too many arguments (expected at most {', '.join(names)})")
    call = dict(zip(names, args))
    for k, v in kwargs.items():
        if k not in names or k in call:
            raise WrongArguments(f"{name}: unexpected or repeated argument '{k}'")
        call[k] = v
    missing = [n for n in names[:required] if n not in call]
    if missing:
        raise WrongArguments(f"{name}: missing argument '{missing[0]}'")
    return call


def h_lookup(service, conn, text, models=None):
    """``[[id, kind], ...]`` matching an id or label; ``lookup(text, kind)`` (oro) -> ids of that kind."""
    if isinstance(models, str) and models in KINDS:
        return [i for i, k in service.kb.lookup(text) if k == models]
    return service.kb.lookup(text, models)


def h_check(service, conn, stmts, *args, **kwargs):
    """oro-server ``check(stmts)``: do the statements hold (asserted or inferred)? With more
    arguments (``models=...``) it is our API's consistency check (would they keep it consistent?)."""
    if not args and not kwargs:
        return service.kb.exist(stmts)
    call = _bind("check", ("models",), args, kwargs, required=0)
    return service.kb.check(stmts, legacy_models(call.get("models")))


def h_discriminate(service, conn, individuals, *args, **kwargs):
    """Our API: ranked discriminant properties (``models=``, ``exclude=``). oro-server's
    one-argument ``discriminate(set)`` gives ``[complete properties, partial properties]``."""
    if not args and not kwargs:
        return _oro_discriminants(service.kb.discriminate(individuals))
    call = _bind("discriminate", ("models", "exclude"), args, kwargs, required=0)
    return service.kb.discriminate(individuals, legacy_models(call.get("models")), call.get("exclude", ()))


def _oro_discriminants(ranked: list) -> list:
    return [[d["property"] for d in ranked if d["complete"]], [d["property"] for d in ranked if not d["complete"]]]


def h_clear(service, conn, stmts=None):
    """``clear()`` empties the KB (knowledge_core); ``clear(stmts)`` removes statements (oro-server)."""
    if stmts is None:
        done = service.kb.clear()
        for evt in list(service.owner):  # clearing cancelled every subscription
            service.forget(evt)
        return done
    return service.kb.remove(stmts)


def h_save(service, conn, path=None, model=None):
    """Save a model's asserted statements under the server's ``--data-dir`` (``save()`` picks a
    file name there; oro's ``save(agent, path)`` order is accepted)."""
    if path is None:
        path = service.policy.file(time.strftime("dialogs-kb-%Y%m%d-%H%M%S.ttl"), for_writing=True)
        service.kb.save(path, model)
        return path
    if isinstance(model, str) and os.path.splitext(model)[1] and not os.path.splitext(str(path))[1]:
        path, model = model, path
    return service.kb.save(service.policy.file(path, for_writing=True), model)


def h_subscribe(service, conn, patterns, one_shot=False, models=None):
    """Watch patterns; events ``[{var: value}, ...]`` of new bindings go to this connection only."""
    return service.subscribe(conn, patterns, one_shot, models)


def h_unsubscribe(service, conn, event_id):
    """Cancel one of this connection's subscriptions; True if it existed."""
    return service.unsubscribe(conn, event_id)


# --- oro-server legacy names (appendix D)
def h_safe_add(service, conn, stmts, profile=None):
    """Add the statements that keep the robot's model consistent; False if one was rejected."""
    return not service.kb.safe_add(stmts, None, _seconds(profile))


def h_check_consistency(service, conn, stmts=None, models=None):
    """``checkConsistency()``: is the model consistent? ``checkConsistency(stmts)``: would they keep it so?"""
    if stmts is None:
        return service.kb.check_consistency(models)["consistent"]
    return service.kb.check(stmts, models)


def h_get_label(service, conn, concept, lang=None):
    """The label of a concept (in ``lang`` if given and available), else its id."""
    labels = service.kb.label(concept)
    return labels.get(lang, labels["default"]) if lang else labels["default"]


def h_get_infos(service, conn, term):
    """Statements (asserted and inferred) the resource is part of."""
    return service.kb.about(term)


def h_details(service, conn, term, lang=None):
    """knowledge_core-style description of a resource."""
    return service.kb.details(term)


def h_query(service, conn, var, query):
    """SPARQL query; the values bound to ``var``."""
    rows = service.kb.sparql(query)
    key = var.lstrip("?")
    return [r[key] for r in rows if key in r] if isinstance(rows, list) else rows


def h_reset(service, conn, models=None):
    """Back to the initial ontologies (every model when no argument)."""
    return service.kb.reset(models)


def h_list_agents(service, conn):
    """The agents the robot has a cognitive model for (the model ids, ``myself`` included)."""
    return service.kb.models()


def h_find_for_agent(service, conn, agent, var, stmts, filters=None):
    """oro-server: values of ``var`` matching ``stmts`` in ``agent``'s model."""
    return _column(service.kb.find(stmts, [var], [agent], filters))


def h_lookup_for_agent(service, conn, agent, text, kind=None):
    """oro-server: ``[[id, kind], ...]`` in an agent's model (ids only when ``kind`` is given)."""
    found = service.kb.lookup(text, [agent])
    return [i for i, k in found if k == kind] if kind else found


def h_add_for_agent(service, conn, agent, stmts, profile=None):
    """Add statements to an agent's model."""
    return service.kb.add(stmts, [agent], _seconds(profile))


def h_safe_add_for_agent(service, conn, agent, stmts, profile=None):
    """Add the statements that keep the agent's model consistent; False if one was rejected."""
    return not service.kb.safe_add(stmts, [agent], _seconds(profile))


def h_remove_for_agent(service, conn, agent, stmts):
    """Remove statements (or patterns) from an agent's model."""
    return service.kb.remove(stmts, [agent])


def h_update_for_agent(service, conn, agent, stmts, profile=None):
    """Update (functional properties replaced) in an agent's model."""
    return service.kb.update(stmts, [agent], _seconds(profile))


def h_discriminate_for_agent(service, conn, agent, individuals):
    """oro-server: ``[complete, partial]`` discriminant properties in an agent's model."""
    return _oro_discriminants(service.kb.discriminate(individuals, [agent]))


def h_check_consistency_for_agent(service, conn, agent):
    """Is an agent's model consistent?"""
    return service.kb.check_consistency([agent])["consistent"]


def h_get_infos_for_agent(service, conn, agent, term):
    """Statements the resource is part of, in an agent's model."""
    return service.kb.about(term, [agent])


def h_get_differences(service, conn, a, b):
    """oro-server: ``[[statements about a], [statements about b]]`` per differing property."""
    return [[[f"{a} {d['property']} {_text(v)}" for v in d["a"]], [f"{b} {d['property']} {_text(v)}" for v in d["b"]]]
            for d in service.kb.differences(a, b)]


def h_get_similarities(service, conn, a, b):
    """oro-server: shared features as ``"?concept property value"`` statements."""
    return [f"?concept {s['property']} {_text(v)}" for s in service.kb.similarities(a, b) for v in s["values"]]


def _taxonomy(method: str, direct: bool) -> Callable:
    def handler(service, conn, term):
        return _labels(service.kb, getattr(service.kb, method)(term, direct))
    handler.__doc__ = f"oro-server: {{id: label}} of the {'direct ' if direct else ''}{method[:-2]} of a term."
    return handler


_TRIGGERS = {"ON_TRUE": False, "ON_TRUE_ONE_SHOT": True}


def _register(service, conn, agent, args) -> str:
    """``[type, triggering, [variable,] pattern]`` of oro-server's registerEvent."""
    if len(args) == 3:
        (kind, trigger, pattern), var = args, None
    elif len(args) == 4:
        kind, trigger, var, pattern = args
    else:
        raise WrongArguments("registerEvent(type, triggering, [variable,] pattern): "
                             f"expected 3 or 4 arguments, got {len(args)}")
    trigger = str(trigger).upper()
    if trigger not in _TRIGGERS:
        raise KbError(f"event triggering '{trigger}' is not supported (use {' or '.join(_TRIGGERS)})")
    kind = str(kind).upper()
    if kind not in ("NEW_INSTANCE", "NEW_INSTANCE_ONE_SHOT", "FACT_CHECKING", "NEW_CLASS_INSTANCE"):
        raise KbError(f"event type '{kind}' is not supported (use NEW_INSTANCE or FACT_CHECKING)")
    one_shot = _TRIGGERS[trigger] or kind.endswith("ONE_SHOT")
    transform = None
    if kind.startswith("NEW_INSTANCE") and var:
        key = str(var).lstrip("?")
        transform = lambda rows: [r[key] for r in rows if key in r]  # noqa: E731
    return service.subscribe(conn, pattern, one_shot, [agent] if agent else None, transform)


def h_register_event(service, conn, *args):
    """oro-server: ``registerEvent(type, triggering, [variable,] pattern)`` -> event id
    (NEW_INSTANCE events carry the new values of ``variable``)."""
    return _register(service, conn, None, args)


def h_register_event_for_agent(service, conn, agent, *args):
    """oro-server: ``registerEventForAgent(agent, type, triggering, [variable,] pattern)``."""
    return _register(service, conn, agent, args)


def h_clear_event(service, conn, *args):
    """oro-server: ``clearEvent(id)`` or ``clearEvent(model, id)``."""
    if len(args) not in (1, 2):
        raise WrongArguments("clearEvent([model,] event_id)")
    return service.unsubscribe(conn, args[-1])


def h_clear_events(service, conn, agent=None):
    """Cancel every subscription of this connection (on one agent's model if given)."""
    for evt in list(conn.subscriptions if conn else ()):
        service.unsubscribe(conn, evt)
    return True


def _params(sig: inspect.Signature) -> str:
    return "(" + ", ".join(("*" + p.name) if p.kind is p.VAR_POSITIONAL else ("**" + p.name)
                           if p.kind is p.VAR_KEYWORD else p.name for p in sig.parameters.values()) + ")"


# Python-API methods served unchanged (knowledge_core names and argument order).
PASSTHROUGH = ("remove", "update", "revise", "safe_add", "addrules", "exist", "check_consistency",
               "about", "label", "details", "classesof", "instancesof", "subclassesof",
               "superclassesof", "common_ancestors", "first_different_ancestors", "differences",
               "similarities", "models", "create_model", "remove_model", "release_model", "sparql")

# Every other wire name -> handler. Aliases from the thesis' Knowledge API (appendix C) included.
HANDLERS = {
    "hello": h_hello, "auth": h_auth, "load": h_load, "version": h_version, "methods": h_methods,
    "close": h_close,
    "add": h_add, "find": h_find, "findmpe": h_find, "lookup": h_lookup, "check": h_check,
    "discriminate": h_discriminate, "clear": h_clear, "save": h_save, "reset": h_reset,
    "subscribe": h_subscribe, "unsubscribe": h_unsubscribe, "retract": _passthrough("remove"),
    "addmodel": _passthrough("create_model"), "removemodel": _passthrough("remove_model"),
    "isconsistent": h_check_consistency,
    # oro-server 0.8 (appendix D)
    "safeAdd": h_safe_add, "checkConsistency": h_check_consistency, "getLabel": h_get_label,
    "getInfos": h_get_infos, "getResourceDetails": h_details, "query": h_query,
    "listAgents": h_list_agents, "findForAgent": h_find_for_agent, "lookupForAgent": h_lookup_for_agent,
    "addForAgent": h_add_for_agent, "safeAddForAgent": h_safe_add_for_agent,
    "removeForAgent": h_remove_for_agent, "clearForAgent": h_remove_for_agent,
    "updateForAgent": h_update_for_agent, "discriminateForAgent": h_discriminate_for_agent,
    "checkConsistencyForAgent": h_check_consistency_for_agent, "getInfosForAgent": h_get_infos_for_agent,
    "getDifferences": h_get_differences, "getSimilarities": h_get_similarities,
    "getClassesOf": _taxonomy("classesof", False), "getDirectClassesOf": _taxonomy("classesof", True),
    "getInstancesOf": _taxonomy("instancesof", False), "getDirectInstancesOf": _taxonomy("instancesof", True),
    "getSubclassesOf": _taxonomy("subclassesof", False), "getDirectSubclassesOf": _taxonomy("subclassesof", True),
    "getSuperclassesOf": _taxonomy("superclassesof", False),
    "getDirectSuperclassesOf": _taxonomy("superclassesof", True),
    "registerEvent": h_register_event, "registerEventForAgent": h_register_event_for_agent,
    "clearEvent": h_clear_event, "clearEvents": h_clear_events, "clearEventsForAgent": h_clear_events,
    "stats": h_stats, "listMethods": h_list_methods, "listSimpleMethods": h_list_simple, "help": h_help,
}


def build_table() -> dict:
    """The dispatch table: wire method name -> Method."""
    handlers = {name: _passthrough(name) for name in PASSTHROUGH}
    handlers.update(HANDLERS)
    table = {}
    for name, fn in handlers.items():
        sig = inspect.signature(fn)
        wire = sig.replace(parameters=list(sig.parameters.values())[2:])
        table[name] = Method(name, fn, (inspect.getdoc(fn) or name).split("\n")[0], wire)
    return table


# ------------------------------------------------------------------ the socket server
class KBServer:
    """asyncio front-end: frames requests, runs them on one worker thread, writes replies."""

    def __init__(self, kb: KB, host: str = "127.0.0.1", port: int = protocol.DEFAULT_PORT,
                 policy: Optional[Policy] = None, max_connections: int = MAX_CONNECTIONS,
                 sock: Optional[socket.socket] = None):
        self.service = KBService(kb, policy)
        self.host, self.port = host, port
        self.max_connections = max_connections
        self._sock = sock  # already bound (main binds before loading the ontologies)
        self._worker = concurrent.futures.ThreadPoolExecutor(max_workers=1, thread_name_prefix="kb-worker")
        self._slow = concurrent.futures.ThreadPoolExecutor(max_workers=2, thread_name_prefix="kb-sparql")
        # a persistent KB: fsyncs run here, one covering every write made meanwhile (group commit)
        self._syncer = concurrent.futures.ThreadPoolExecutor(max_workers=1, thread_name_prefix="kb-fsync")
        self._journaled = getattr(kb, "_journal", None) is not None
        if self._journaled:
            kb.sync_writes = False
        self._server: Optional[asyncio.base_events.Server] = None
        self._tasks: set = set()

    async def start(self) -> None:
        if self._sock is not None:
            self._server = await asyncio.start_server(self._serve, sock=self._sock, limit=1 << 16)
        else:
            self._server = await asyncio.start_server(self._serve, self.host, self.port, limit=1 << 16)
        self.port = self._server.sockets[0].getsockname()[1]

    async def stop(self) -> None:
        """Stop accepting, end every connection, wait for the running request."""
        if self._server is not None:
            self._server.close()
        for conn in list(self.service.clients):
            conn.closed = True
            conn.writer.close()
        for task in list(self._tasks):
            task.cancel()
        await asyncio.gather(*self._tasks, return_exceptions=True)
        self._worker.shutdown(wait=True)
        self._slow.shutdown(wait=True)
        self._syncer.shutdown(wait=True)

    async def _serve(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        loop = asyncio.get_running_loop()
        task = asyncio.current_task()
        self._tasks.add(task)
        conn = Connection(loop, writer)
        if len(self.service.clients) >= self.max_connections:
            log.warning("refusing client %s: %d connections already", conn.peer, self.max_connections)
            writer.write(protocol.encode_error("TooManyConnections",
                                               f"this server accepts at most {self.max_connections} connections"))
            writer.close()
            self._tasks.discard(task)
            return
        self.service.clients.add(conn)
        log.debug("client %s connected", conn.peer)
        try:
            await self._read_requests(conn, reader, writer)
        except (ConnectionError, asyncio.CancelledError):
            pass
        finally:
            conn.closed = True
            self.service.drop_connection(conn)
            writer.close()
            self._tasks.discard(task)
            log.debug("client %s disconnected", conn.peer)

    async def _read_requests(self, conn: Connection, reader, writer) -> None:
        """Answer the connection's frames in order until it closes (or must be closed)."""
        frames = protocol.FrameBuffer(report_empty=True)
        first = True
        while not conn.closed:
            data = await reader.read(1 << 16)
            if not data:
                if frames.pending:
                    log.debug("client %s left in the middle of a request (%d bytes dropped)",
                              conn.peer, frames.pending)
                return
            if first and looks_like_http(data):
                return self._refuse_http(conn)
            first = False
            for frame in frames.feed(data):
                if isinstance(frame, bytes) and looks_like_http(frame):
                    return self._refuse_http(conn)
                reply = await self._answer(conn, frame)
                if reply is None:  # 'close'
                    return
                conn.write(reply)
                if conn.hang_up:
                    await writer.drain()
                    return
            await writer.drain()

    def _call(self, conn: Connection, request) -> tuple:
        """Worker thread: the result, and the journal line to make durable before replying (0: none)."""
        try:
            return self.service.call(conn, request), (self.service.kb.journal_seq() if self._journaled else 0)
        except BaseException:
            if self._journaled:
                seq = self.service.kb.journal_seq()  # a failed call may have written some ops
                if seq:
                    self.service.kb.sync(seq)
            raise

    def _refuse_http(self, conn: Connection) -> None:
        """An HTTP request (perhaps a web page's): answer 400 and hang up, run nothing."""
        log.warning("client %s sent an HTTP request: refused, connection closed", conn.peer)
        conn.write(HTTP_REFUSAL)

    async def _answer(self, conn: Connection, frame) -> Optional[bytes]:
        """One frame -> the encoded reply (None to close the connection)."""
        start = time.perf_counter()
        method = "?"
        try:
            if frame is protocol.FrameBuffer.OVERSIZED:
                raise protocol.ProtocolError(f"request larger than {protocol.MAX_MESSAGE_BYTES} bytes: ignored",
                                             kind="RequestTooLarge")
            if frame is protocol.FrameBuffer.EMPTY:
                raise protocol.ProtocolError("empty request: a method name was expected")
            request = protocol.decode_request(frame)
            method = request.method
            self.service.requests += 1
            loop = asyncio.get_running_loop()
            pool = self._slow if method in SLOW_METHODS else self._worker
            result, seq = await loop.run_in_executor(pool, self._call, conn, request)
            if seq:  # acknowledged only once on disk
                await loop.run_in_executor(self._syncer, self.service.kb.sync, seq)
            reply, status = protocol.encode_ok(result), "ok"
        except CloseConnection:
            log.debug("%s close()", conn.peer)
            return None
        except protocol.ProtocolError as e:
            reply, status = protocol.encode_error(e.kind, str(e)), e.kind
        except KbError as e:
            kind = type(e).__name__ if type(e) in _ERROR_KINDS else "KbError"
            reply, status = protocol.encode_error(kind, str(e) or kind), kind
            conn.hang_up = type(e) is AuthenticationFailed
        except Exception as e:  # a bug must cost one request, never the server
            log.exception("request %s from %s failed", method, conn.peer)
            reply, status = protocol.encode_error("InternalError", f"{type(e).__name__}: {e}"), "InternalError"
        log.debug("%s %s -> %s (%.2f ms)", conn.peer, method, status, (time.perf_counter() - start) * 1000)
        return reply


_ERROR_KINDS = (WrongArguments, UnknownMethod, Refused, AuthenticationFailed)


class ServerThread:
    """Run a KBServer on its own event-loop thread (tests, benchmarks, embedding in a program)."""

    def __init__(self, kb: KB, host: str = "127.0.0.1", port: int = 0, policy: Optional[Policy] = None,
                 max_connections: int = MAX_CONNECTIONS):
        self.kb = kb
        self.server = KBServer(kb, host, port, policy, max_connections)
        self._loop = asyncio.new_event_loop()
        self._ready = threading.Event()
        self._thread = threading.Thread(target=self._run, name="dialogs-kb", daemon=True)
        self._error: Optional[BaseException] = None

    @property
    def port(self) -> int:
        return self.server.port

    @property
    def address(self) -> str:
        return f"{self.server.host}:{self.server.port}"

    def start(self) -> "ServerThread":
        self._thread.start()
        self._ready.wait(10)
        if self._error:
            raise KbError(f"dialogs-kb could not start: {self._error}")
        return self

    def _run(self) -> None:
        asyncio.set_event_loop(self._loop)
        try:
            self._loop.run_until_complete(self.server.start())
        except OSError as e:  # port in use...: start() reports it
            self._error = e
            self._ready.set()
            return
        except BaseException as e:  # a bug: logged here, and start() fails
            log.exception("dialogs-kb could not start")
            self._error = e
            self._ready.set()
            return
        self._ready.set()
        self._loop.run_forever()
        self._loop.run_until_complete(self.server.stop())
        self._loop.close()

    def stop(self, close_kb: bool = True) -> None:
        if self._thread.is_alive():
            self._loop.call_soon_threadsafe(self._loop.stop)
            self._thread.join(10)
        if close_kb:
            self.kb.close()

    def __enter__(self) -> "ServerThread":
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()


async def serve(server: KBServer) -> None:
    """Serve until SIGINT/SIGTERM."""
    await server.start()
    stop = asyncio.Event()
    loop = asyncio.get_running_loop()
    for sig in (signal.SIGINT, signal.SIGTERM):
        loop.add_signal_handler(sig, stop.set)
    log.info("dialogs-kb %s listening on %s:%d", VERSION, server.host, server.port)
    print(f"dialogs-kb ready on {server.host}:{server.port}", flush=True)
    await stop.wait()
    log.info("stopping")
    await server.stop()


def _port(text: str) -> int:
    """argparse type: a TCP port number, 0-65535."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a port number") from None
    if not 0 <= value <= 65535:
        raise argparse.ArgumentTypeError(f"port {value} is out of range (0-65535)")
    return value


def _positive(text: str) -> float:
    """argparse type: a number of seconds > 0."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a number") from None
    if not value > 0:
        raise argparse.ArgumentTypeError(f"{text} must be > 0")
    return value


EXIT_CODES = """exit codes:
  0  stopped by SIGINT or SIGTERM
  1  the address or port cannot be used (e.g. the port is busy)
  2  bad command line or configuration (unreadable ontology, token file, data or persist directory,
     a --record file that cannot be written)"""


def parser() -> argparse.ArgumentParser:
    """The command line of dialogs-kb."""
    ap = argparse.ArgumentParser(prog="dialogs-kb", epilog=EXIT_CODES,
                                 formatter_class=argparse.RawDescriptionHelpFormatter, description=(
        "Serve the Dialogs knowledge base over the KB-API socket protocol "
        "(knowledge_core/pykb and oro-server method names)."))
    ap.add_argument("--version", action="version", version=f"dialogs-kb {VERSION}")
    ap.add_argument("--host", default="127.0.0.1",
                    help="address to bind (default: 127.0.0.1, local only; others need --token-file)")
    ap.add_argument("--port", type=_port, default=protocol.DEFAULT_PORT,
                    help="TCP port (default: %(default)s; 0 picks a free one)")
    ap.add_argument("--data-dir", action="append", default=[], metavar="DIR",
                    help="directory whose files clients may load and save (repeatable; default: none, "
                         "so load and save are refused)")
    ap.add_argument("--token-file", metavar="FILE",
                    help="file holding a shared secret (>= 16 characters) that clients send first (auth)")
    ap.add_argument("--allow-read-only", action="store_true",
                    help="with --token-file: clients without the token may still read (not write)")
    ap.add_argument("--max-connections", type=int, default=MAX_CONNECTIONS, metavar="N",
                    help="connection limit (default: %(default)s)")
    ap.add_argument("--query-timeout", type=_positive, default=None, metavar="SECONDS",
                    help="a query taking longer is stopped with an error (default: 2)")
    ap.add_argument("--idle-timeout", type=_positive, default=None, metavar="SECONDS",
                    help="released models of agents not in the scene are dropped after this idle time "
                         "(default: 60)")
    ap.add_argument("--persist", metavar="DIR",
                    help="journal every acknowledged change in DIR and restore it on start")
    ap.add_argument("--no-commonsense", action="store_true", help="do not load the shipped common-sense ontology")
    ap.add_argument("--record", metavar="FILE",
                    help="write every request (time, client, method, arguments, result) to FILE as JSON Lines, "
                         "for 'dialogs replay FILE' (FILE is overwritten; tokens are not written)")
    ap.add_argument("--log-level", default=None, type=str.upper,
                    choices=["DEBUG", "INFO", "WARNING", "ERROR"], help="log level (default: INFO)")
    ap.add_argument("-v", "--verbose", action="store_true", help="log every request (same as --log-level DEBUG)")
    ap.add_argument("ontology", nargs="*", help="extra ontologies (Turtle, RDF/XML, N-Triples) to load")
    return ap


def _policy(args) -> Policy:
    """The access policy from the command line (KbError for a bad configuration)."""
    for d in args.data_dir:
        if not os.path.isdir(d):
            raise KbError(f"--data-dir {d}: no such directory")
    token = read_token(args.token_file) if args.token_file else None
    if token is None and not is_loopback(args.host):
        raise KbError(f"--host {args.host} is reachable from other machines: give --token-file too")
    if args.allow_read_only and token is None:
        raise KbError("--allow-read-only needs --token-file (read-only is for clients without the token)")
    return Policy(tuple(args.data_dir), token, args.allow_read_only)


def _kb_options(args) -> dict:
    """EmbeddedKB keyword arguments from the command line."""
    options = {"ontologies": args.ontology or None, "commonsense": not args.no_commonsense}
    if args.query_timeout:
        options["query_timeout"] = args.query_timeout
    if args.idle_timeout:
        options["idle_timeout"] = args.idle_timeout
    if args.persist:
        options["persist"] = args.persist
    return options


def main(argv: Optional[list] = None) -> int:
    args = parser().parse_args(argv)
    level = "DEBUG" if args.verbose else (args.log_level or "INFO")
    logging.basicConfig(level=getattr(logging, level), format="%(asctime)s %(name)s %(levelname)s %(message)s")
    try:
        policy = _policy(args)
    except KbError as e:
        print(f"dialogs-kb: {e}", file=sys.stderr)
        return 2
    try:  # bind first: a busy port is reported at once, before the ontologies are loaded
        sock = socket.create_server((args.host, args.port), reuse_port=False)
    except OSError as e:
        print(f"dialogs-kb: cannot listen on {args.host}:{args.port}: {e.strerror or e}", file=sys.stderr)
        return 1
    try:
        recorder = _recorder(args)
    except OSError as e:
        sock.close()
        print(f"dialogs-kb: cannot write --record {args.record}: {e.strerror or e}", file=sys.stderr)
        return 2
    from kb_client.embedded import EmbeddedKB
    try:
        kb = EmbeddedKB(**_kb_options(args))
    except KbError as e:
        sock.close()
        print(f"dialogs-kb: {e}", file=sys.stderr)
        return 2
    server = KBServer(kb, args.host, args.port, policy, args.max_connections, sock=sock)
    server.service.recorder = recorder
    try:
        asyncio.run(serve(server))
    finally:
        kb.close()
        if recorder is not None:
            recorder.close()
    return 0


def _recorder(args):
    """The --record file (None without the option); its header says how to make the same fresh KB."""
    if not args.record:
        return None
    from kb_client.record import Recorder
    return Recorder(args.record, "dialogs-kb", {
        "commonsense": not args.no_commonsense, "ontologies": [os.path.abspath(p) for p in args.ontology],
        "data_dirs": [os.path.abspath(d) for d in args.data_dir], "persist": bool(args.persist)})


if __name__ == "__main__":
    sys.exit(main())
