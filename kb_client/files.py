"""RDF files in and out of the knowledge base (``load``, ``save`` and the initial ontologies).

Formats by extension (``.ttl``, ``.owl``/``.rdf``/``.xml``, ``.nt``, ``.n3``, ``.jsonld``),
else sniffed by trying each parser in turn. Blank nodes get a per-load prefix so
two files never share one by accident.
"""

from __future__ import annotations

import itertools
import logging
import os
import xml.sax

from kb_client.api import KbError
from kb_client.terms import PREFIXES, from_rdflib, statement, to_rdflib

log = logging.getLogger("kb_client")

FORMATS = {".ttl": "turtle", ".turtle": "turtle", ".owl": "xml", ".rdf": "xml", ".xml": "xml",
           ".nt": "nt", ".n3": "n3", ".jsonld": "json-ld", ".json": "json-ld", ".trig": "trig"}

_LOAD_COUNTER = itertools.count()


def _parse_errors() -> tuple:
    """The exception types rdflib's parsers raise for a file they cannot read."""
    from rdflib.exceptions import Error
    return (SyntaxError, ValueError, xml.sax.SAXException, Error)


def read_rdf(path: str) -> list:
    """Parse an RDF file into internal triples (format by extension, else sniffed)."""
    from rdflib import Graph
    if not isinstance(path, str) or not path:
        raise KbError(f"invalid path {path!r}")
    if not os.path.isfile(path):
        raise KbError(f"cannot load '{path}': no such file")
    fmt = FORMATS.get(os.path.splitext(path)[1].lower())
    tried = [fmt] if fmt else []
    tried += [f for f in ("turtle", "xml", "nt", "n3", "json-ld") if f not in tried]
    for f in tried:
        g = Graph()
        try:
            g.parse(path, format=f)
        except _parse_errors() as err:  # its message quotes the file: logged, never replied
            log.debug("%s is not %s: %s", path, f, err)
            continue
        except Exception:  # noqa: BLE001 - a crash inside rdflib's parser on this input
            log.exception("rdflib's %s parser failed on %s", f, path)
            continue
        prefix = "l%d_" % next(_LOAD_COUNTER)
        return [(from_rdflib(s, prefix), from_rdflib(p, prefix), from_rdflib(o, prefix))
                for s, p, o in g]
    raise KbError(f"cannot load '{path}': not a readable RDF file (tried {', '.join(tried)}; "
                  "the parsers' messages are in the KB's debug log)")


def read_statements(path: str) -> list:
    """An RDF file's content as infix statements, for a client to send (a server reads no
    client's files): ``kb.add(read_statements("scene.ttl"), models=["all"])``."""
    return [statement(t) for t in read_rdf(path)]


def write_rdf(path: str, triples) -> None:
    """Write triples to a file (format by extension; Turtle otherwise)."""
    from rdflib import Graph
    if not isinstance(path, str) or not path:
        raise KbError(f"invalid path {path!r}")
    fmt = FORMATS.get(os.path.splitext(path)[1].lower(), "turtle")
    g = Graph()
    for p, ns in PREFIXES.items():
        g.bind(p, ns)
    for t in triples:
        g.add(tuple(to_rdflib(x) for x in t))
    try:
        g.serialize(destination=path, format=fmt, encoding="utf-8")
    except OSError as err:
        raise KbError(f"cannot save to '{path}': {err}") from None
