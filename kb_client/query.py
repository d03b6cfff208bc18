"""Conjunctive pattern matching over a TripleStore: the join engine of rules and ``find``.

Patterns are joined one at a time (index nested loops), most selective first;
SPARQL FILTER constraints are evaluated by rdflib's SPARQL engine on the bindings.
"""

from __future__ import annotations

import time
from typing import Iterator, Optional

from kb_client.api import DEFAULT_NAMESPACE, KbError
from kb_client.terms import PREFIXES, to_sparql


class TooLong(Exception):
    """A query's deadline passed (turned into KbError("query took too long") by the caller)."""


class Budget:
    """A query's allowance of time: the deadline is checked every 1,024 triples scanned."""

    __slots__ = ("timeout", "end", "left")

    def __init__(self, timeout: float):
        self.timeout = timeout
        self.end = time.monotonic() + timeout
        self.left = 1024

    def tick(self) -> None:
        """Called when ``left`` reaches 0: raise TooLong past the deadline, else refill."""
        self.left = 1024
        if time.monotonic() > self.end:
            raise TooLong()

    def error(self) -> KbError:
        """The error a client gets when its query is stopped."""
        return KbError(f"query took too long (over {self.timeout:g} s): stopped; "
                       "add patterns that bind its variables, or constraints")


def extend(binding: dict, atom: tuple, triple: tuple):
    """Bind the variables of ``atom`` to ``triple``; None if a variable clashes."""
    b = None
    for var, val in zip(atom, triple):
        if var[0] == "?":
            cur = (b if b is not None else binding).get(var)
            if cur is None:
                if b is None:
                    b = dict(binding)
                b[var] = val
            elif cur != val:
                return None
    return b if b is not None else binding


def _resolve(t: str, binding: dict):
    """Value of a term under a binding (None for an unbound variable)."""
    if t[0] == "?":
        return binding.get(t)
    return t


def join(store, atoms: tuple, binding: dict, budget: Optional[Budget] = None) -> Iterator[dict]:
    """All extensions of ``binding`` satisfying every atom, in the given order (within the budget)."""
    if not atoms:
        yield binding
        return
    atom = atoms[0]
    s, p, o = atom
    rs = binding.get(s) if s[0] == "?" else s
    rp = binding.get(p) if p[0] == "?" else p
    ro = binding.get(o) if o[0] == "?" else o
    rest = atoms[1:]
    if rs is not None and rp is not None and ro is not None:
        if (rs, rp, ro) in store:
            yield from join(store, rest, binding, budget)
        return
    for triple in store.match(rs, rp, ro):
        if budget is not None:
            budget.left -= 1
            if not budget.left:
                budget.tick()
        b = extend(binding, atom, triple)
        if b is not None:
            if rest:
                yield from join(store, rest, b, budget)
            else:
                yield b


def order_atoms(atoms, bound: set, store=None) -> tuple:
    """Greedy join order: next is the atom with the smallest estimated match count.

    With a store, estimates come from the index sizes (constants only; each
    bound variable divides the estimate); without, by number of bound positions.
    """
    remaining = list(atoms)
    bound = set(bound)
    ordered = []
    while remaining:
        best, best_score = None, None
        for a in remaining:
            nb = sum(1 for t in a if t[0] != "?" or t in bound)
            if store is not None:
                est = store.estimate(*(t if t[0] != "?" else None for t in a))
                nvar_bound = sum(1 for t in a if t[0] == "?" and t in bound)
                score = (est / (50.0 ** nvar_bound), -nb)
            else:
                score = (-nb, 0 if a[1][0] != "?" else 1)
            if best_score is None or score < best_score:
                best, best_score = a, score
        ordered.append(best)
        remaining.remove(best)
        bound.update(t for t in best if t[0] == "?")
    return tuple(ordered)


def solve(store, atoms, binding=None, budget: Optional[Budget] = None) -> Iterator[dict]:
    """Solutions of a conjunction of patterns (planned against the store's statistics)."""
    binding = binding or {}
    return join(store, order_atoms(atoms, set(binding), store), binding, budget)


# ---------------------------------------------------------------- FILTERs
SPARQL_PROLOGUE = "".join("PREFIX %s: <%s>\n" % kv for kv in sorted(PREFIXES.items())) + \
    "PREFIX : <%s>\n" % DEFAULT_NAMESPACE


def check_constraint(c: str) -> str:
    """Reject constraints that could escape the FILTER clause."""
    if not isinstance(c, str) or not c.strip():
        raise KbError(f"invalid constraint {c!r}: expected a SPARQL FILTER expression")
    if any(ch in c for ch in "{}") or c.count("(") != c.count(")"):
        raise KbError(f"invalid constraint '{c}': braces or unbalanced parentheses")
    text = c.strip()
    if text.lower().startswith("filter"):
        text = text[6:].strip()
    return text


#: Rows at most handed to rdflib's (slow, uninterruptible) FILTER engine.
MAX_FALLBACK_ROWS = 20000


def apply_filters(rows: list, variables: list, constraints: list, budget: Optional[Budget] = None) -> list:
    """Keep the binding tuples (over ``variables``) that satisfy every FILTER."""
    if not rows:
        return rows
    exprs = [check_constraint(c) for c in constraints]
    from kb_client.filters import native_filter
    fast = native_filter(rows, variables, exprs, budget)
    if fast is not None:
        return fast
    if any("regex" in e.lower() for e in exprs):
        raise KbError(f"constraints {constraints!r}: regex can only be combined with the functions "
                      "the KB evaluates itself (see kb_client/filters.py)")
    if len(rows) > MAX_FALLBACK_ROWS:
        raise KbError(f"constraints {constraints!r} need rdflib's engine, which takes at most "
                      f"{MAX_FALLBACK_ROWS} rows (this query has {len(rows)}): add patterns")
    from rdflib import Graph  # fallback: full SPARQL engine, slow on many rows
    header = " ".join(variables)
    values = "\n".join("(%d " % i + " ".join(to_sparql(t) if t is not None else "UNDEF" for t in row) + ")"
                       for i, row in enumerate(rows))
    filters = "\n".join("FILTER (%s)" % e for e in exprs)
    query = "%sSELECT ?__row WHERE {\nVALUES (?__row %s) {\n%s\n}\n%s\n}" % (
        SPARQL_PROLOGUE, header, values, filters)
    try:
        result = Graph().query(query)
        keep = {int(r[0]) for r in result}
    except Exception as err:  # rdflib raises pyparsing errors and others
        raise KbError(f"invalid constraints {constraints!r}: {err}") from None
    return [row for i, row in enumerate(rows) if i in keep]
