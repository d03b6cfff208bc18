"""Terms and statements: parsing the infix syntax of appendix C and converting terms.

Internally a term is an interned string in its short statement syntax: ``banana``
(default namespace), ``rdf:type`` (known prefix), ``<http://x/y>`` (other IRI),
``_:b0`` (blank node), ``"text"``, ``"text"@fr``, ``"3"^^xsd:integer`` (literals,
canonically escaped) and ``?x`` (variables). Triples are tuples of three terms;
a statement string is simply ``" ".join(triple)``.
"""

from __future__ import annotations

import functools
import itertools
import re
import sys
from functools import lru_cache

from kb_client.api import DEFAULT_NAMESPACE, KbError

PREFIXES = {
    "rdf": "http://www.w3.org/1999/02/22-rdf-syntax-ns#",
    "rdfs": "http://www.w3.org/2000/01/rdf-schema#",
    "owl": "http://www.w3.org/2002/07/owl#",
    "xsd": "http://www.w3.org/2001/XMLSchema#",
    "oro": DEFAULT_NAMESPACE,
    "cyc": "http://sw.opencyc.org/concept/",
    "swrl": "http://www.w3.org/2003/11/swrl#",
    "swrlb": "http://www.w3.org/2003/11/swrlb#",
    "skos": "http://www.w3.org/2004/02/skos/core#",
    "dc": "http://purl.org/dc/elements/1.1/",
    "foaf": "http://xmlns.com/foaf/0.1/",
}
# Namespaces tried longest first when shortening an IRI.
_NS_ORDER = sorted(((ns, p) for p, ns in PREFIXES.items() if p != "oro"),
                   key=lambda x: -len(x[0]))

NAME_RE = re.compile(r"[^\W\d][\w\-]*(?:\.[\w\-]+)*\Z")
_LOCAL_RE = re.compile(r"[\w\-]+(?:\.[\w\-]+)*\Z")

_LIT_SUFFIX = r'(?:@[A-Za-z]+(?:-[A-Za-z0-9]+)*|\^\^(?:<[^<>"{}|^`\\\s]*>|[A-Za-z][\w\-]*:[\w\-]+))?'
_TOKEN_RE = re.compile(r"""
    (?P<dq>"(?:[^"\\\n]|\\.)*"%(suf)s)
  | (?P<sq>'(?:[^'\\\n]|\\.)*'%(suf)s)
  | (?P<iri><[^<>"{}|^`\\\s]*>)
  | (?P<var>\?[A-Za-z_]\w*)
  | (?P<star>\*)
  | (?P<bnode>_:[A-Za-z0-9_]+)
  | (?P<num>[+-]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][+-]?\d+)?)
  | (?P<name>[^\W\d][\w\-]*(?:\.[\w\-]+)*(?::[\w\-]+(?:\.[\w\-]+)*)?)
""" % {"suf": _LIT_SUFFIX}, re.VERBOSE)

RDF_TYPE = "rdf:type"
RDFS_LABEL = "rdfs:label"
XSD_INTEGER = "xsd:integer"

_INT_TYPES = {"xsd:" + t for t in (
    "integer", "int", "long", "short", "byte", "nonNegativeInteger", "positiveInteger",
    "negativeInteger", "nonPositiveInteger", "unsignedLong", "unsignedInt",
    "unsignedShort", "unsignedByte")}
_FLOAT_TYPES = {"xsd:decimal", "xsd:double", "xsd:float"}

_anon_counter = itertools.count()
intern = sys.intern

#: Texts longer than this are not cached: the caches stay bounded in bytes, not just in entries.
CACHED_TEXT = 512


def short_cache(maxsize: int):
    """lru_cache for functions of one string, used only when the string is short (a client's
    100 kB literals must not be kept by the thousand)."""
    def decorate(fn):
        cached = lru_cache(maxsize=maxsize)(fn)

        @functools.wraps(fn)
        def call(text):
            return cached(text) if len(text) <= CACHED_TEXT else fn(text)
        call.cache_clear, call.cache_info = cached.cache_clear, cached.cache_info
        return call
    return decorate


def is_var(t: str) -> bool:
    """True for a variable term (``?x``)."""
    return t[0] == "?"


def is_literal(t: str) -> bool:
    """True for a literal term."""
    return t[0] == '"'


def is_resource(t: str) -> bool:
    """True for an IRI or blank node term (not a literal, not a variable)."""
    return t[0] not in '"?'


# ----------------------------------------------------------------- literals
def escape(text: str) -> str:
    """Escape a lexical form for the double-quoted syntax."""
    return (text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")
            .replace("\r", "\\r").replace("\t", "\\t"))


_UNESCAPES = {"n": "\n", "r": "\r", "t": "\t", "b": "\b", "f": "\f", '"': '"', "'": "'", "\\": "\\"}


def unescape(text: str) -> str:
    """Undo backslash escapes (including \\uXXXX) of a quoted lexical form."""
    if "\\" not in text:
        return text
    out, i = [], 0
    while i < len(text):
        c = text[i]
        if c == "\\" and i + 1 < len(text):
            n = text[i + 1]
            if n in _UNESCAPES:
                out.append(_UNESCAPES[n]); i += 2; continue
            if n in "uU":
                width = 4 if n == "u" else 8
                try:
                    out.append(chr(int(text[i + 2:i + 2 + width], 16))); i += 2 + width; continue
                except ValueError:
                    pass
            raise KbError(f"invalid escape sequence \\{n} in literal \"{text}\"")
        out.append(c); i += 1
    return "".join(out)


def make_literal(lexical: str, lang: str | None = None, datatype: str | None = None) -> str:
    """Build the canonical internal form of a literal (datatype as a short term)."""
    body = '"' + escape(lexical) + '"'
    if lang:
        return intern(body + "@" + lang.lower())
    if datatype and datatype != "xsd:string":
        return intern(body + "^^" + datatype)
    return intern(body)


@short_cache(65536)
def split_literal(t: str) -> tuple:
    """``'"3"^^xsd:integer'`` -> ``("3", None, "xsd:integer")`` (lexical unescaped)."""
    end = t.rindex('"')
    lexical = unescape(t[1:end])
    rest = t[end + 1:]
    if rest.startswith("@"):
        return lexical, rest[1:], None
    if rest.startswith("^^"):
        return lexical, None, rest[2:]
    return lexical, None, None


@short_cache(65536)
def literal_value(t: str):
    """Python value of a literal term (int, float, bool or str)."""
    lexical, _lang, dtype = split_literal(t)
    try:
        if dtype in _INT_TYPES:
            return int(lexical)
        if dtype in _FLOAT_TYPES:
            return float(lexical)
        if dtype == "xsd:boolean":
            return lexical.strip().lower() in ("true", "1")
    except ValueError:
        pass
    return lexical


def to_value(t: str):
    """Public form of a term: literal -> Python value, resource -> its short id."""
    return literal_value(t) if t[0] == '"' else t


def value_to_term(value) -> str:
    """Python value (bool/int/float) or statement-syntax string -> internal term."""
    if isinstance(value, bool):
        return make_literal("true" if value else "false", datatype="xsd:boolean")
    if isinstance(value, int):
        return make_literal(str(value), datatype=XSD_INTEGER)
    if isinstance(value, float):
        return make_literal(repr(value), datatype="xsd:double")
    if isinstance(value, str):
        return parse_term(value)
    raise KbError(f"invalid term {value!r}")


# --------------------------------------------------------------------- IRIs
@short_cache(65536)
def shorten_iri(iri: str) -> str:
    """Full IRI -> short term (bare name, prefix:name, or <iri>)."""
    if iri.startswith(DEFAULT_NAMESPACE):
        local = iri[len(DEFAULT_NAMESPACE):]
        if NAME_RE.match(local) and ":" not in local:
            return intern(local)
    else:
        for ns, prefix in _NS_ORDER:
            if iri.startswith(ns):
                local = iri[len(ns):]
                if _LOCAL_RE.match(local):
                    return intern(prefix + ":" + local)
                break
    return intern("<" + iri + ">")


@short_cache(65536)
def expand(t: str) -> str:
    """Short resource term -> full IRI (blank nodes and literals are not IRIs)."""
    if t[0] == "<":
        return t[1:-1]
    if ":" in t:
        prefix, _, local = t.partition(":")
        if prefix in PREFIXES:
            return PREFIXES[prefix] + local
        raise KbError(f"unknown prefix '{prefix}:' in {t}")
    return DEFAULT_NAMESPACE + t


# ------------------------------------------------------------------ parsing
def _token_to_term(kind: str, text: str, stmt: str) -> str:
    """Turn one lexical token into an internal term."""
    if kind in ("dq", "sq"):
        quote = text[0]
        end = text.rindex(quote)
        lexical = unescape(text[1:end])
        suffix = text[end + 1:]
        if suffix.startswith("@"):
            return make_literal(lexical, lang=suffix[1:])
        if suffix.startswith("^^"):
            dt = suffix[2:]
            dt = shorten_iri(dt[1:-1]) if dt.startswith("<") else _prefixed(dt, stmt)
            return make_literal(lexical, datatype=dt)
        return make_literal(lexical)
    if kind == "iri":
        iri = text[1:-1]
        if not iri:
            raise KbError(f"empty IRI <> in statement '{stmt}'")
        return shorten_iri(iri)
    if kind == "var":
        return intern(text)
    if kind == "star":
        return intern("?__%d" % next(_anon_counter))
    if kind == "bnode":
        return intern(text)
    if kind == "num":
        if re.fullmatch(r"[+-]?\d+", text):
            return make_literal(_canonical_integer(text), datatype=XSD_INTEGER)
        if "e" in text or "E" in text:
            return make_literal(text, datatype="xsd:double")
        return make_literal(text, datatype="xsd:decimal")
    # name
    if text == "_":
        return intern("?__%d" % next(_anon_counter))
    if text in ("true", "false"):
        return make_literal(text, datatype="xsd:boolean")
    if ":" in text:
        return _prefixed(text, stmt)
    return intern(text)


def _canonical_integer(text: str) -> str:
    """``"+007"`` -> ``"7"``, without int() (which refuses more than 4,300 digits)."""
    sign = "-" if text[0] == "-" else ""
    digits = text.lstrip("+-").lstrip("0") or "0"
    return ("" if digits == "0" else sign) + digits


def check_text(text: str, what: str = "text") -> str:
    """The text itself, or KbError if it is not valid Unicode (a lone surrogate, as JSON allows)."""
    if not text.isascii():
        try:
            text.encode("utf-8")
        except UnicodeEncodeError:
            raise KbError(f"invalid {what}: it holds a lone surrogate (not valid Unicode)") from None
    return text


def _prefixed(text: str, stmt: str) -> str:
    """``prefix:local`` -> short term, checking the prefix is known."""
    prefix, _, local = text.partition(":")
    if prefix not in PREFIXES:
        raise KbError(f"unknown prefix '{prefix}:' in statement '{stmt}' "
                      f"(known: {', '.join(sorted(PREFIXES))})")
    return shorten_iri(PREFIXES[prefix] + local)


def tokenize(text: str) -> list:
    """Split a statement into internal terms; raise KbError on anything unexpected."""
    if not isinstance(text, str):
        raise KbError(f"invalid statement {text!r}: expected a string")
    check_text(text, "statement")
    terms, pos, n = [], 0, len(text)
    while True:
        while pos < n and text[pos].isspace():
            pos += 1
        if pos >= n:
            break
        m = _TOKEN_RE.match(text, pos)
        if not m:
            snippet = text[pos:pos + 20]
            if text[pos] in "\"'":
                raise KbError(f"unbalanced quotes in statement '{text}'")
            raise KbError(f"unexpected '{snippet}' in statement '{text}'")
        end = m.end()
        if end < n and not text[end].isspace():
            raise KbError(f"unexpected '{text[end:end + 20]}' after '{m.group(0)}' in statement '{text}'")
        terms.append(_token_to_term(m.lastgroup, m.group(0), text))
        pos = end
    return terms


@short_cache(4096)
def _parse_cached(text: str) -> tuple:
    """Parse a statement once (statements repeat a lot); errors are not cached."""
    terms = tokenize(text)
    if len(terms) != 3:
        raise KbError(f"invalid statement '{text}': expected 3 terms (subject predicate object), "
                      f"got {len(terms)}")
    return tuple(terms)


def parse_pattern(text: str) -> tuple:
    """Parse ``"s p o"`` (variables allowed) into a triple of internal terms."""
    if isinstance(text, str) and ("*" in text or "_" in text.split()):
        terms = tokenize(text)  # anonymous variables must be fresh each time: no cache
        if len(terms) != 3:
            raise KbError(f"invalid statement '{text}': expected 3 terms (subject predicate object), "
                          f"got {len(terms)}")
        triple = tuple(terms)
    else:
        triple = _parse_cached(text) if isinstance(text, str) else tokenize(text)
    s, p, o = triple
    if s[0] == '"':
        raise KbError(f"invalid statement '{text}': the subject cannot be a literal")
    if p[0] == '"' or p.startswith("_:"):
        raise KbError(f"invalid statement '{text}': the predicate must be a resource")
    return triple


def parse_statement(text: str) -> tuple:
    """Parse a ground statement (no variables) into a triple."""
    triple = parse_pattern(text)
    if any(t[0] == "?" for t in triple):
        raise KbError(f"invalid statement '{text}': variables are not allowed here")
    return triple


def parse_term(text: str) -> str:
    """Parse a single term (an id, ``prefix:name``, ``<iri>`` or a literal)."""
    terms = tokenize(text.strip()) if isinstance(text, str) else None
    if not terms or len(terms) != 1:
        raise KbError(f"invalid term {text!r}")
    return terms[0]


def statement(triple: tuple) -> str:
    """Triple -> statement string in input syntax."""
    return "%s %s %s" % triple


# ------------------------------------------------------------------- rdflib
def from_rdflib(node, bnode_prefix: str = "") -> str:
    """rdflib node -> internal term."""
    from rdflib import BNode, Literal, URIRef
    if isinstance(node, URIRef):
        return shorten_iri(str(node))
    if isinstance(node, BNode):
        return intern("_:" + bnode_prefix + str(node))
    if isinstance(node, Literal):
        dt = shorten_iri(str(node.datatype)) if node.datatype is not None else None
        return make_literal(str(node), lang=node.language, datatype=dt)
    raise KbError(f"unsupported RDF node {node!r}")


def to_rdflib(t: str):
    """Internal term -> rdflib node."""
    from rdflib import BNode, Literal, URIRef
    if t[0] == '"':
        lexical, lang, dtype = split_literal(t)
        return Literal(lexical, lang=lang, datatype=URIRef(expand(dtype)) if dtype else None)
    if t.startswith("_:"):
        return BNode(t[2:])
    return URIRef(expand(t))


def to_sparql(t: str) -> str:
    """Internal term -> SPARQL/N-Triples syntax (full IRIs)."""
    if t[0] == '"':
        lexical, lang, dtype = split_literal(t)
        body = '"' + escape(lexical) + '"'
        if lang:
            return body + "@" + lang
        if dtype:
            return body + "^^<" + expand(dtype) + ">"
        return body
    if t.startswith("_:"):
        return t
    return "<" + expand(t) + ">"
