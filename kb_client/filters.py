"""A small native evaluator for SPARQL FILTER expressions over ``find`` bindings.

Covers what constraints need in practice (comparisons, arithmetic, ``&& || !``,
``regex``, ``str``, ``isLiteral``/``isURI``/``isBlank``, ``bound``, ``lang``,
``langMatches``, ``contains``, ``strstarts``, ``strends``, ``lcase``, ``ucase``,
``strlen``, ``sameTerm``, ``abs``) with SPARQL's semantics (an error makes the
filter false). Anything else raises :class:`Unsupported` and the caller falls
back to rdflib's (much slower) SPARQL engine.
"""

from __future__ import annotations

import re
from functools import lru_cache

import re2

from kb_client.api import DEFAULT_NAMESPACE, KbError
from kb_client.terms import (PREFIXES, expand, literal_value, make_literal, shorten_iri, short_cache,
                             split_literal, unescape)


class Unsupported(Exception):
    """The expression uses a construct this evaluator does not implement."""


class EvalError(Exception):
    """A SPARQL evaluation error (unbound variable, type error): the filter is false."""


_TOKEN = re.compile(r"""\s*(?:
    (?P<var>[?$][A-Za-z_]\w*)
  | (?P<str>"(?:[^"\\]|\\.)*"|'(?:[^'\\]|\\.)*')(?P<suffix>@[A-Za-z]+(?:-[A-Za-z0-9]+)*|\^\^(?:<[^>\s]*>|[A-Za-z]\w*:\w+))?
  | (?P<num>\d+\.\d*(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?|\d+(?:[eE][+-]?\d+)?)
  | (?P<iri><[^<>"{}|^`\\\s]*>)
  | (?P<pname>(?:[A-Za-z][\w\-]*)?:[\w\-]*)
  | (?P<name>[A-Za-z_]\w*)
  | (?P<op>\|\||&&|!=|<=|>=|[!=<>+\-*/(),])
)""", re.VERBOSE)

_FUNCS = {"regex", "str", "isliteral", "isuri", "isiri", "isblank", "bound", "lang", "langmatches",
          "contains", "strstarts", "strends", "lcase", "ucase", "strlen", "sameterm", "abs"}


def _tokens(text: str) -> list:
    """Split a FILTER expression into (kind, value) tokens."""
    out, pos = [], 0
    text = text.rstrip()
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if not m or m.end() == pos:
            raise Unsupported(text[pos:])
        kind = m.lastgroup if m.lastgroup != "suffix" else "str"
        if m.group("str") is not None:
            kind = "str"
        out.append((kind, m.group(kind) if kind != "str" else (m.group("str"), m.group("suffix"))))
        pos = m.end()
    return out


class _Parser:
    """Recursive-descent parser producing nested tuples."""

    def __init__(self, tokens):
        self.t, self.i = tokens, 0

    def peek(self):
        return self.t[self.i] if self.i < len(self.t) else (None, None)

    def take(self, value=None):
        tok = self.peek()
        if tok[0] is None or (value is not None and tok[1] != value):
            raise Unsupported(f"expected {value}")
        self.i += 1
        return tok

    def parse(self):
        node = self.or_()
        if self.i != len(self.t):
            raise Unsupported("trailing tokens")
        return node

    def or_(self):
        node = self.and_()
        while self.peek() == ("op", "||"):
            self.take()
            node = ("or", node, self.and_())
        return node

    def and_(self):
        node = self.rel()
        while self.peek() == ("op", "&&"):
            self.take()
            node = ("and", node, self.rel())
        return node

    def rel(self):
        node = self.add()
        tok = self.peek()
        if tok[0] == "op" and tok[1] in ("=", "!=", "<", ">", "<=", ">="):
            self.take()
            node = ("cmp", tok[1], node, self.add())
        return node

    def add(self):
        node = self.mul()
        while self.peek() in (("op", "+"), ("op", "-")):
            op = self.take()[1]
            node = ("arith", op, node, self.mul())
        return node

    def mul(self):
        node = self.unary()
        while self.peek() in (("op", "*"), ("op", "/")):
            op = self.take()[1]
            node = ("arith", op, node, self.unary())
        return node

    def unary(self):
        tok = self.peek()
        if tok == ("op", "!"):
            self.take()
            return ("not", self.unary())
        if tok == ("op", "-"):
            self.take()
            return ("neg", self.unary())
        if tok == ("op", "+"):
            self.take()
            return self.unary()
        return self.primary()

    def primary(self):
        kind, value = self.take()
        if kind == "op" and value == "(":
            node = self.or_()
            self.take(")")
            return node
        if kind == "var":
            return ("var", "?" + value[1:])
        if kind == "num":
            if re.fullmatch(r"\d+", value):
                return ("const", make_literal(value, datatype="xsd:integer"))
            dt = "xsd:double" if "e" in value.lower() else "xsd:decimal"
            return ("const", make_literal(value, datatype=dt))
        if kind == "str":
            body, suffix = value
            lexical = unescape(body[1:-1])
            if suffix and suffix.startswith("@"):
                return ("const", make_literal(lexical, lang=suffix[1:]))
            if suffix:
                dt = suffix[2:]
                dt = shorten_iri(dt[1:-1]) if dt.startswith("<") else _pname(dt)
                return ("const", make_literal(lexical, datatype=dt))
            return ("const", make_literal(lexical))
        if kind == "iri":
            return ("const", shorten_iri(value[1:-1]))
        if kind == "pname":
            return ("const", _pname(value))
        if kind == "name":
            low = value.lower()
            if low in ("true", "false"):
                return ("const", make_literal(low, datatype="xsd:boolean"))
            if low not in _FUNCS:
                raise Unsupported(value)
            self.take("(")
            args = []
            if self.peek() != ("op", ")"):
                args.append(self.or_())
                while self.peek() == ("op", ","):
                    self.take()
                    args.append(self.or_())
            self.take(")")
            return ("call", low, tuple(args))
        raise Unsupported(str(value))


def _pname(text: str) -> str:
    """Prefixed name (``:x`` is the default namespace) -> internal term."""
    prefix, _, local = text.partition(":")
    if prefix == "":
        return shorten_iri(DEFAULT_NAMESPACE + local)
    if prefix not in PREFIXES:
        raise Unsupported(f"prefix {prefix}")
    return shorten_iri(PREFIXES[prefix] + local)


@short_cache(1024)
def compile_filter(text: str):
    """Parse one FILTER expression (cached); raises Unsupported."""
    return _Parser(_tokens(text)).parse()


# ------------------------------------------------------------- evaluation
_TRUE = make_literal("true", datatype="xsd:boolean")
_FALSE = make_literal("false", datatype="xsd:boolean")


def _bool(b: bool) -> str:
    """Python bool -> xsd:boolean literal term."""
    return _TRUE if b else _FALSE


def _num(t: str):
    """Numeric value of a literal, or EvalError."""
    if t[0] != '"':
        raise EvalError("not a number")
    _, _, dt = split_literal(t)
    v = literal_value(t)
    if isinstance(v, bool) or not isinstance(v, (int, float)) or dt is None:
        raise EvalError("not a number")
    return v


def _is_num(t: str) -> bool:
    """True for a numeric literal."""
    try:
        _num(t)
        return True
    except EvalError:
        return False


def _string(t: str) -> str:
    """Lexical form of a string-like literal (error for IRIs and non-strings)."""
    if t[0] != '"':
        raise EvalError("not a literal")
    lexical, _, dt = split_literal(t)
    if dt not in (None, "xsd:string"):
        raise EvalError("not a string")
    return lexical


def ebv(t: str) -> bool:
    """SPARQL effective boolean value."""
    if t[0] != '"':
        raise EvalError("no boolean value for an IRI")
    lexical, _, dt = split_literal(t)
    if dt == "xsd:boolean":
        return literal_value(t) is True
    if _is_num(t):
        return _num(t) != 0
    if dt in (None, "xsd:string"):
        return lexical != ""
    raise EvalError("no boolean value")


def _compare(op: str, a: str, b: str) -> bool:
    """SPARQL comparison of two terms (EvalError if incomparable)."""
    if _is_num(a) and _is_num(b):
        x, y = _num(a), _num(b)
    elif a[0] == '"' and b[0] == '"':
        la, langa, dta = split_literal(a)
        lb, langb, dtb = split_literal(b)
        if op in ("=", "!="):
            same = (la, langa, dta or "xsd:string") == (lb, langb, dtb or "xsd:string") or (
                dta == dtb == "xsd:boolean" and literal_value(a) == literal_value(b))
            return same if op == "=" else not same
        if (dta or "xsd:string") != (dtb or "xsd:string"):
            raise EvalError("incomparable literals")
        x, y = la, lb
    else:
        if op not in ("=", "!="):
            raise EvalError("IRIs are not ordered")
        return (a == b) if op == "=" else (a != b)
    return {"=": x == y, "!=": x != y, "<": x < y, ">": x > y, "<=": x <= y, ">=": x >= y}[op]


def _eval(node, row: dict) -> str:
    """Evaluate an expression node to a term."""
    kind = node[0]
    if kind == "const":
        return node[1]
    if kind == "var":
        v = row.get(node[1])
        if v is None:
            raise EvalError("unbound variable")
        return v
    if kind == "or":
        try:
            left = ebv(_eval(node[1], row))
        except EvalError:
            left = None
        if left:
            return _TRUE
        right = ebv(_eval(node[2], row))
        if right:
            return _TRUE
        if left is None:
            raise EvalError("error in ||")
        return _FALSE
    if kind == "and":
        try:
            left = ebv(_eval(node[1], row))
        except EvalError:
            left = None
        if left is False:
            return _FALSE
        right = ebv(_eval(node[2], row))
        if left is None:
            if right is False:
                return _FALSE
            raise EvalError("error in &&")
        return _bool(right)
    if kind == "not":
        return _bool(not ebv(_eval(node[1], row)))
    if kind == "neg":
        v = _num(_eval(node[1], row))
        return _number(-v)
    if kind == "cmp":
        return _bool(_compare(node[1], _eval(node[2], row), _eval(node[3], row)))
    if kind == "arith":
        x, y = _num(_eval(node[2], row)), _num(_eval(node[3], row))
        op = node[1]
        if op == "/":
            if y == 0:
                raise EvalError("division by zero")
            return _number(x / y)
        return _number(x + y if op == "+" else x - y if op == "-" else x * y)
    if kind == "call":
        return _call(node[1], node[2], row)
    raise EvalError(kind)


def _number(v) -> str:
    """Python number -> typed literal term."""
    if isinstance(v, int):
        return make_literal(str(v), datatype="xsd:integer")
    return make_literal(repr(float(v)), datatype="xsd:double")


def _call(name: str, args: tuple, row: dict) -> str:
    """Evaluate a built-in function call."""
    if name == "bound":
        if len(args) != 1 or args[0][0] != "var":
            raise EvalError("bound() takes a variable")
        return _bool(row.get(args[0][1]) is not None)
    vals = [_eval(a, row) for a in args]
    n = len(vals)
    if name == "str" and n == 1:
        v = vals[0]
        if v[0] == '"':
            return make_literal(split_literal(v)[0])
        if v.startswith("_:"):
            raise EvalError("str of a blank node")
        return make_literal(expand(v))
    if name == "regex" and n in (2, 3):
        flags = 0
        for f in (_string(vals[2]) if n == 3 else ""):
            flags |= {"i": re.IGNORECASE, "s": re.DOTALL, "m": re.MULTILINE, "x": re.VERBOSE}.get(f, 0)
        return _bool(_regex(_string(vals[1]), flags).search(_lex(vals[0])) is not None)
    if name in ("isliteral",) and n == 1:
        return _bool(vals[0][0] == '"')
    if name in ("isuri", "isiri") and n == 1:
        return _bool(vals[0][0] != '"' and not vals[0].startswith("_:"))
    if name == "isblank" and n == 1:
        return _bool(vals[0].startswith("_:"))
    if name == "lang" and n == 1:
        if vals[0][0] != '"':
            raise EvalError("lang of an IRI")
        return make_literal(split_literal(vals[0])[1] or "")
    if name == "langmatches" and n == 2:
        tag, rng = _string(vals[0]).lower(), _string(vals[1]).lower()
        return _bool(bool(tag) if rng == "*" else tag == rng or tag.startswith(rng + "-"))
    if name == "contains" and n == 2:
        return _bool(_lex(vals[1]) in _lex(vals[0]))
    if name == "strstarts" and n == 2:
        return _bool(_lex(vals[0]).startswith(_lex(vals[1])))
    if name == "strends" and n == 2:
        return _bool(_lex(vals[0]).endswith(_lex(vals[1])))
    if name in ("lcase", "ucase") and n == 1:
        lexical, lang, _ = split_literal(vals[0]) if vals[0][0] == '"' else (None, None, None)
        if lexical is None:
            raise EvalError("not a string")
        return make_literal(lexical.lower() if name == "lcase" else lexical.upper(), lang=lang)
    if name == "strlen" and n == 1:
        return _number(len(_lex(vals[0])))
    if name == "sameterm" and n == 2:
        return _bool(vals[0] == vals[1])
    if name == "abs" and n == 1:
        return _number(abs(_num(vals[0])))
    raise EvalError(f"bad call to {name}")


@lru_cache(maxsize=256)
def _regex(pattern: str, flags: int):
    """A compiled regex in a linear-time engine (RE2), so no pattern can take exponential time.

    RE2 refuses backtracking constructs (backreferences, look-around): a clear KbError."""
    if len(pattern) > 1000:
        raise KbError("regex longer than 1000 characters")
    options = re2.Options()
    options.case_sensitive = not flags & re.IGNORECASE
    options.dot_nl = bool(flags & re.DOTALL)
    options.never_nl = False
    options.log_errors = False
    if flags & re.MULTILINE:
        pattern = "(?m)" + pattern
    try:
        return re2.compile(pattern, options)
    except re2.error as err:
        raise KbError(f"regex '{pattern[:80]}' is not supported (no backreferences or look-around): {err}") \
            from None


def _lex(t: str) -> str:
    """Lexical form of a plain or language-tagged literal (string functions)."""
    if t[0] != '"':
        raise EvalError("not a literal")
    lexical, _, dt = split_literal(t)
    if dt not in (None, "xsd:string"):
        raise EvalError("not a string")
    return lexical


def holds(node, row: dict) -> bool:
    """True if the compiled filter holds for a binding (errors count as false)."""
    try:
        return ebv(_eval(node, row))
    except EvalError:
        return False
    except (ValueError, TypeError, OverflowError):
        return False


def native_filter(rows: list, variables: list, exprs: list, budget=None):
    """Filter rows natively (within the query's budget); None if an expression is not supported."""
    try:
        nodes = [compile_filter(e) for e in exprs]
    except Unsupported:
        return None
    except RecursionError:
        raise KbError("constraint too deeply nested") from None
    out = []
    for row in rows:
        if budget is not None:
            budget.left -= 1
            if not budget.left:
                budget.tick()
        binding = dict(zip(variables, row))
        if all(holds(n, binding) for n in nodes):
            out.append(row)
    return out
