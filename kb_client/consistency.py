"""Consistency checking: find clashes in a model and explain them in words.

Clashes are the OWL 2 RL "false" rules (cax-dw, cax-adc, cls-com, cls-nothing2,
eq-diff1-3, prp-irp, prp-asyp, prp-pdw) plus functional and inverse-functional
properties under the unique name assumption: a robot names every perceived
thing once, so two different ids as values of a functional property are a
contradiction, not a hint that they are the same thing (see README).
"""

from __future__ import annotations

from dataclasses import dataclass

from kb_client.terms import RDF_TYPE, literal_value, statement

FUNCTIONAL = "owl:FunctionalProperty"
INV_FUNCTIONAL = "owl:InverseFunctionalProperty"
IRREFLEXIVE = "owl:IrreflexiveProperty"
ASYMMETRIC = "owl:AsymmetricProperty"

#: TBox triples after which the whole model must be re-checked.
_TBOX_CHECK_PREDS = frozenset({"owl:disjointWith", "owl:complementOf", "owl:propertyDisjointWith",
                               "owl:members", "owl:distinctMembers", "rdf:first", "rdf:rest"})
_TBOX_CHECK_TYPES = frozenset({FUNCTIONAL, INV_FUNCTIONAL, IRREFLEXIVE, ASYMMETRIC,
                               "owl:AllDisjointClasses", "owl:AllDifferent"})


@dataclass(frozen=True)
class Clash:
    """A contradiction: the statements involved and why they cannot all hold."""
    statements: tuple
    reason: str

    def explain(self, model) -> str:
        """The clash in words, marking inferred statements and where they come from."""
        parts = []
        for t in self.statements:
            txt = "'%s'" % statement(t)
            if not model.is_asserted(t):
                txt += " (inferred%s)" % _support(model, t)
            parts.append(txt)
        return "%s contradict each other: %s" % (" and ".join(parts), self.reason)


def _support(model, t) -> str:
    """For an inferred type, name an asserted type it follows from."""
    s, p, o = t
    if p != RDF_TYPE:
        return ""
    for c in sorted(model.store.objects(s, RDF_TYPE)):
        if model.is_asserted((s, RDF_TYPE, c)) and (c, "rdfs:subClassOf", o) in model.store:
            return " from '%s'" % statement((s, RDF_TYPE, c))
    return ""


def _same(store, a: str, b: str) -> bool:
    """True if two values denote the same thing (same id, sameAs, equal literal values)."""
    if a == b or b in store.objects(a, "owl:sameAs"):
        return True
    if a[0] == '"' and b[0] == '"':
        return literal_value(a) == literal_value(b)
    return False


def disjoint_classes(model, c: str) -> set:
    """Classes declared disjoint with (or complement of) class c."""
    store = model.store
    out = set(store.objects(c, "owl:disjointWith")) | set(store.subjects("owl:disjointWith", c))
    out |= set(store.objects(c, "owl:complementOf")) | set(store.subjects("owl:complementOf", c))
    out |= model.compiled.disjoint.get(c, set())
    return out


def clashes_for(model, t: tuple, tbox: bool = True) -> list:
    """Clashes in which the (present) triple ``t`` takes part (a TBox triple: all clashes)."""
    store = model.store
    s, p, o = t
    out = []
    if tbox and (p in _TBOX_CHECK_PREDS or (p == RDF_TYPE and o in _TBOX_CHECK_TYPES)):
        return all_clashes(model)
    if p == RDF_TYPE:
        if o == "owl:Nothing":
            out.append(Clash((t,), f"nothing can be an instance of owl:Nothing"))
        for d in sorted(disjoint_classes(model, o)):
            if (s, RDF_TYPE, d) in store:
                out.append(Clash(tuple(sorted([t, (s, RDF_TYPE, d)])),
                                 f"{o} and {d} are disjoint classes, so {s} cannot be both"))
    elif p == "owl:sameAs":
        if s != o and (o in store.objects(s, "owl:differentFrom") or s in store.objects(o, "owl:differentFrom")
                       or o in model.compiled.different.get(s, ())):
            diff = (s, "owl:differentFrom", o) if (s, "owl:differentFrom", o) in store else (o, "owl:differentFrom", s)
            stmts = (t, diff) if diff in store else (t,)
            out.append(Clash(stmts, f"{s} and {o} cannot be both the same and different individuals"))
    elif p == "owl:differentFrom":
        if s == o:
            out.append(Clash((t,), f"{s} cannot be different from itself"))
        elif o in store.objects(s, "owl:sameAs"):
            out.append(Clash((t, (s, "owl:sameAs", o)),
                             f"{s} and {o} cannot be both the same and different individuals"))
    ptypes = store.objects(p, RDF_TYPE)
    if ptypes:
        if FUNCTIONAL in ptypes:
            for o2 in sorted(store.objects(s, p)):
                if o2 != o and not _same(store, o, o2):
                    out.append(Clash(tuple(sorted([t, (s, p, o2)])),
                                     f"{p} is functional: {s} can have only one {p} value"))
        if INV_FUNCTIONAL in ptypes and o[0] != '"':
            for s2 in sorted(store.subjects(p, o)):
                if s2 != s and not _same(store, s, s2):
                    out.append(Clash(tuple(sorted([t, (s2, p, o)])),
                                     f"{p} is inverse-functional: only one thing can {p} {o}"))
        if IRREFLEXIVE in ptypes and s == o:
            out.append(Clash((t,), f"{p} is irreflexive: nothing can {p} itself"))
        if ASYMMETRIC in ptypes and (o, p, s) in store:
            out.append(Clash(tuple(sorted([t, (o, p, s)])),
                             f"{p} is asymmetric: {s} and {o} cannot {p} each other"))
    for q in set(store.objects(p, "owl:propertyDisjointWith")) | set(store.subjects("owl:propertyDisjointWith", p)):
        if (s, q, o) in store:
            out.append(Clash(tuple(sorted([t, (s, q, o)])), f"{p} and {q} are disjoint properties"))
    return out


def all_clashes(model) -> list:
    """Every clash in the model, deduplicated and sorted."""
    store = model.store
    found = {}

    def note(clashes):
        for c in clashes:
            found.setdefault(frozenset(c.statements), c)

    classes = set()
    for s, _, o in store.match(None, "owl:disjointWith", None):
        classes.update((s, o))
    for s, _, o in store.match(None, "owl:complementOf", None):
        classes.update((s, o))
    classes.update(model.compiled.disjoint)
    classes.add("owl:Nothing")
    for c in classes:
        for x in list(store.subjects(RDF_TYPE, c)):
            note(clashes_for(model, (x, RDF_TYPE, c), tbox=False))
    props = set()
    for kind in (FUNCTIONAL, INV_FUNCTIONAL, IRREFLEXIVE, ASYMMETRIC):
        props.update(store.subjects(RDF_TYPE, kind))
    for s, _, o in store.match(None, "owl:propertyDisjointWith", None):
        props.update((s, o))
    props.update(("owl:sameAs", "owl:differentFrom"))
    for p in props:
        for t in store.match(None, p, None):
            note(clashes_for(model, t, tbox=False))
    for a, others in model.compiled.different.items():
        for b in others:
            if b in store.objects(a, "owl:sameAs"):
                note([Clash(((a, "owl:sameAs", b),),
                            f"{a} and {b} are declared all different, so they cannot be the same")])
    return sorted(found.values(), key=lambda c: [statement(t) for t in c.statements])


def is_tbox_check(t: tuple) -> bool:
    """True for a TBox triple after which the whole model must be re-checked."""
    return t[1] in _TBOX_CHECK_PREDS or (t[1] == RDF_TYPE and t[2] in _TBOX_CHECK_TYPES)


def clash_keys(model) -> set:
    """Identities of the current clashes (to tell new clashes from old ones)."""
    return {frozenset(c.statements) for c in all_clashes(model)}


def delta_clashes(model, triples, before: set = frozenset()) -> list:
    """Clashes involving any of the given (new) triples, minus the ``before`` ones."""
    found = {}
    for t in triples:
        if t in model.store:
            for c in clashes_for(model, t):
                key = frozenset(c.statements)
                if key not in before:
                    found.setdefault(key, c)
    return sorted(found.values(), key=lambda c: [statement(t) for t in c.statements])
