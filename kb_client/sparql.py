"""SPARQL over one model's asserted and inferred statements, through rdflib's engine.

The model's triples are copied into an rdflib graph once per model version (cached),
the prefixes rdf, rdfs, owl, xsd, oro and ``:`` are predeclared, and results are
turned into the API's shapes (binding dicts, a bool, or sorted statements).
"""

from __future__ import annotations

import threading
import time

from kb_client.api import KbError
from kb_client.query import SPARQL_PROLOGUE, TooLong
from kb_client.terms import check_text, from_rdflib, statement, to_rdflib, to_value

#: Algebra nodes refused: SERVICE would make the server send requests, FROM / FROM NAMED
#: would make rdflib fetch graphs from the web (or read files).
_REFUSED = {"ServiceGraphPattern": "SERVICE (the KB does not reach the network)",
            "DatasetClause": "FROM / FROM NAMED (queries run on the model's own statements)"}

_deadline = threading.local()


def _bounded_graph_class():
    """An rdflib Graph whose triple scans stop the query once the thread's deadline is past."""
    from rdflib import Graph

    class BoundedGraph(Graph):
        """rdflib's engine calls ``triples`` for every pattern of every partial solution."""

        def triples(self, pattern):
            end = getattr(_deadline, "end", None)
            for n, t in enumerate(Graph.triples(self, pattern)):
                if end is not None and not n & 1023 and time.monotonic() > end:
                    raise TooLong()
                yield t
            if end is not None and time.monotonic() > end:
                raise TooLong()

    return BoundedGraph


class GraphCache:
    """One rdflib graph per model, rebuilt when the model's version changes."""

    def __init__(self) -> None:
        self._graphs: dict = {}   # model name -> (version, store, graph)

    def graph(self, model):
        """The rdflib graph holding the model's current triples."""
        cached = self._graphs.get(model.name)
        if cached is None or cached[0] != model.version or cached[1] is not model.store:
            g = _bounded_graph_class()()
            for t in model.store:
                g.add(tuple(to_rdflib(x) for x in t))
            cached = self._graphs[model.name] = (model.version, model.store, g)
        return cached[2]

    def forget(self, name: str) -> None:
        """Drop a model's graph (the model was removed)."""
        self._graphs.pop(name, None)


def _with_prologue(query: str) -> str:
    """The query with our prefixes declared, unless it declares its own."""
    if query.lstrip().lower().startswith("prefix"):
        return query
    return SPARQL_PROLOGUE + query


def _walk(node, found: set) -> None:
    """Names of every algebra node of a translated query."""
    from rdflib.plugins.sparql.parserutils import CompValue
    if isinstance(node, CompValue):
        found.add(node.name)
        for v in node.values():
            _walk(v, found)
    elif isinstance(node, (list, tuple)):
        for v in node:
            _walk(v, found)


def prepare(query: str):
    """Parse and translate a query; KbError if it is malformed or reaches outside the model."""
    from pyparsing import ParseException
    from rdflib.plugins.sparql.algebra import translateQuery
    from rdflib.plugins.sparql.parser import parseQuery
    if not isinstance(query, str) or not query.strip():
        raise KbError("invalid SPARQL query: empty")
    check_text(query, "SPARQL query")
    try:
        prepared = translateQuery(parseQuery(_with_prologue(query)))
    except (ParseException, ValueError) as err:
        raise KbError(f"invalid SPARQL query: {err}") from None
    except Exception as err:  # noqa: BLE001
        if type(err) is Exception:  # rdflib's way to report a bad query (unknown prefix...)
            raise KbError(f"invalid SPARQL query: {err}") from None
        raise
    found: set = set()
    _walk(prepared.algebra, found)
    for name, what in _REFUSED.items():
        if name in found:
            raise KbError(f"SPARQL {what} is not allowed")
    return prepared


def run(graph, query: str, timeout: float = None):
    """Run a query on a graph (stopped with KbError after ``timeout`` seconds); KbError for a
    query rdflib cannot parse or evaluate, or one that reaches outside the model."""
    prepared = prepare(query)
    _deadline.end = time.monotonic() + timeout if timeout else None
    try:
        res = graph.query(prepared)
        if res.type == "ASK":
            return bool(res.askAnswer)
        if res.type == "SELECT":
            names = [str(v) for v in res.vars]
            return [{n: (to_value(from_rdflib(v)) if v is not None else None) for n, v in zip(names, r)}
                    for r in res]
        return sorted(statement(tuple(from_rdflib(x) for x in t)) for t in res)
    except TooLong:
        raise KbError(f"query took too long (over {timeout:g} s): stopped") from None
    except ValueError as err:
        raise KbError(f"invalid SPARQL query: {err}") from None
    finally:
        _deadline.end = None
