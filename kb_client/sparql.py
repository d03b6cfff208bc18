"""SPARQL over one model's asserted and inferred statements, through rdflib's engine.

The model's triples are copied into an rdflib graph once per model version (cached),
the prefixes rdf, rdfs, owl, xsd, oro and ``:`` are predeclared, and results are
turned into the API's shapes (binding dicts, a bool, or sorted statements).
"""

from __future__ import annotations

from kb_client.api import KbError
from kb_client.query import SPARQL_PROLOGUE
from kb_client.terms import from_rdflib, statement, to_rdflib, to_value


class GraphCache:
    """One rdflib graph per model, rebuilt when the model's version changes."""

    def __init__(self) -> None:
        self._graphs: dict = {}   # model name -> (version, store, graph)

    def graph(self, model):
        """The rdflib graph holding the model's current triples."""
        from rdflib import Graph
        cached = self._graphs.get(model.name)
        if cached is None or cached[0] != model.version or cached[1] is not model.store:
            g = Graph()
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


def run(graph, query: str):
    """Run a query on a graph; KbError for a query rdflib cannot parse or evaluate."""
    from pyparsing import ParseException
    if not isinstance(query, str) or not query.strip():
        raise KbError("invalid SPARQL query: empty")
    try:
        res = graph.query(_with_prologue(query))
        if res.type == "ASK":
            return bool(res.askAnswer)
        if res.type == "SELECT":
            names = [str(v) for v in res.vars]
            return [{n: (to_value(from_rdflib(v)) if v is not None else None) for n, v in zip(names, r)}
                    for r in res]
        return sorted(statement(tuple(from_rdflib(x) for x in t)) for t in res)
    except (ParseException, ValueError) as err:
        raise KbError(f"invalid SPARQL query: {err}") from None
    except Exception as err:  # noqa: BLE001
        if type(err) is Exception:  # rdflib's way to report a bad query (unknown prefix...)
            raise KbError(f"invalid SPARQL query: {err}") from None
        raise
