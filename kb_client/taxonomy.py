"""Taxonomy walking and categorisation (thesis 3.2.3) over a materialised store.

Because the store holds the subClassOf closure and every inferred type, these
are set operations: common ancestors (alg. 3.2.1), first different ancestors
(3.2.2), discriminants (3.2.4), differences and similarities.
"""

from __future__ import annotations

from kb_client.terms import RDF_TYPE, to_value

SCO = "rdfs:subClassOf"
SPO = "rdfs:subPropertyOf"
META_CLASSES = frozenset({"owl:Class", "rdfs:Class", "owl:Restriction", "owl:NamedIndividual",
                          "rdfs:Datatype", "owl:ObjectProperty", "owl:DatatypeProperty",
                          "owl:AnnotationProperty", "rdf:Property", "owl:Ontology"})
#: Properties that say nothing about what a thing is like (never discriminants).
NON_DESCRIPTIVE = frozenset({"rdf:type", "owl:sameAs", "owl:differentFrom", "rdfs:label",
                             "rdfs:comment", "rdfs:seeAlso", "rdfs:isDefinedBy",
                             "owl:topObjectProperty", "owl:topDataProperty"})


def value_key(v):
    """Sort key for mixed Python values (deterministic)."""
    return (type(v).__name__, str(v))


def equivalents(store, c: str) -> set:
    """c and the classes equivalent to it (mutual subClassOf)."""
    return {x for x in store.objects(c, SCO) if c in store.objects(x, SCO)} | {c}


def superclasses(store, c: str) -> set:
    """Named strict superclasses (anonymous class expressions left out)."""
    return {x for x in store.objects(c, SCO) if not x.startswith("_:")} - equivalents(store, c)


def subclasses(store, c: str) -> set:
    """Named strict subclasses (anonymous class expressions left out)."""
    return {x for x in store.subjects(SCO, c) if not x.startswith("_:")} - equivalents(store, c)


def _strictly_below(store, d: str, c: str) -> bool:
    """True if d is a strict subclass of c."""
    return c in store.objects(d, SCO) and d not in store.objects(c, SCO)


def most_specific(store, classes) -> set:
    """Classes of the set with no strict subclass in the set."""
    classes = set(classes)
    return {c for c in classes if not any(d != c and _strictly_below(store, d, c) for d in classes)}


def most_general(store, classes) -> set:
    """Classes of the set with no strict superclass in the set."""
    classes = set(classes)
    return {c for c in classes if not any(d != c and _strictly_below(store, c, d) for d in classes)}


def direct_superclasses(store, c: str) -> set:
    """Immediate named superclasses."""
    return most_specific(store, superclasses(store, c))


def direct_subclasses(store, c: str) -> set:
    """Immediate named subclasses."""
    return most_general(store, subclasses(store, c))


def types(store, x: str) -> set:
    """Named classes of x (anonymous restrictions and owl:NamedIndividual left out)."""
    return {c for c in store.objects(x, RDF_TYPE) if not c.startswith("_:")} - {"owl:NamedIndividual"}


def direct_types(store, x: str) -> set:
    """Most specific named classes of an individual."""
    return most_specific(store, types(store, x) - {"owl:Thing"}) or (types(store, x) & {"owl:Thing"})


def instances(store, c: str) -> set:
    """Instances (asserted and inferred) of a class."""
    return set(store.subjects(RDF_TYPE, c))


def direct_instances(store, c: str) -> set:
    """Instances for which c is a most specific class."""
    return {x for x in instances(store, c) if c in direct_types(store, x)}


def is_class(store, x: str) -> bool:
    """True if the term is used as a class (declared, in subClassOf, or has instances)."""
    t = store.objects(x, RDF_TYPE)
    return ("owl:Class" in t or "rdfs:Class" in t or store.exists(x, SCO, None)
            or store.exists(None, SCO, x) or store.exists(None, RDF_TYPE, x))


def _named(classes) -> set:
    """Leave out anonymous class expressions (blank nodes)."""
    return {c for c in classes if not c.startswith("_:")}


def ancestors(store, x: str) -> set:
    """Named classes above a concept: an instance's types, or a class and its superclasses."""
    t = _named(types(store, x)) - META_CLASSES
    if t:
        return t
    if is_class(store, x):
        return _named(superclasses(store, x)) | {x}
    return set()


def common_ancestors(store, a: str, b: str) -> set:
    """Algorithm 3.2.1."""
    common = ancestors(store, a) & ancestors(store, b)
    return most_specific(store, common)


def first_different_ancestors(store, a: str, b: str) -> list:
    """Algorithm 3.2.2, as [class_on_a's_side, class_on_b's_side] pairs."""
    sa, sb = ancestors(store, a), ancestors(store, b)
    pairs = set()
    for c in common_ancestors(store, a, b):
        subs = direct_subclasses(store, c)
        xa = sorted(subs & (sa - sb)) or [c]
        xb = sorted(subs & (sb - sa)) or [c]
        for x in xa:
            for y in xb:
                if x != y:
                    pairs.add((x, y))
    return [list(p) for p in sorted(pairs)]


def direct_properties(store, x: str, exclude=()) -> dict:
    """Predicate -> set of values of x, without super-properties explained by a sub-property."""
    preds = {p: set(os) for p, os in store.properties(x).items()
             if p not in NON_DESCRIPTIVE and p not in exclude}
    out = {}
    for p, vals in preds.items():
        explained = set()
        for q, qvals in preds.items():
            if q != p and _strictly_below_prop(store, q, p):
                explained |= qvals
        if not vals <= explained:
            out[p] = vals
    return out


def _strictly_below_prop(store, q: str, p: str) -> bool:
    """True if q is a strict sub-property of p."""
    return p in store.objects(q, SPO) and q not in store.objects(p, SPO)


def describe(store, x: str, exclude=()) -> dict:
    """Descriptors of an individual: its most specific types and direct properties."""
    props = direct_properties(store, x, exclude)
    if "rdf:type" not in exclude:
        dt = most_specific(store, _named(types(store, x)) - {"owl:Thing"})
        if dt:
            props["rdf:type"] = dt
    return props


def discriminate(store, individuals, exclude=()) -> list:
    """Algorithm 3.2.4: ranked discriminant descriptors of a set of individuals."""
    descr = {x: describe(store, x, exclude) for x in individuals}
    by_prop: dict = {}
    for x in individuals:
        for p, vals in descr[x].items():
            by_prop.setdefault(p, {})[x] = vals
    ranked = []
    for p, per_ind in by_prop.items():
        values = set().union(*per_ind.values())
        if len(values) <= 1:
            continue
        complete = len(per_ind) == len(individuals) and all(
            vals - set().union(*(v for y, v in per_ind.items() if y != x))
            for x, vals in per_ind.items())
        ranked.append({
            "property": p,
            "complete": bool(complete),
            "n_individuals": len(per_ind),
            "n_values": len(values),
            "values": {x: sorted((to_value(v) for v in per_ind[x]), key=value_key)
                       for x in individuals if x in per_ind},
        })
    ranked.sort(key=lambda e: (not e["complete"], -e["n_individuals"], -e["n_values"], e["property"]))
    return ranked


def differences(store, a: str, b: str) -> list:
    """What tells a and b apart (see KB.differences)."""
    out = []
    fda = first_different_ancestors(store, a, b)
    if fda:
        out.append({"property": "rdf:type", "a": sorted({x for x, _ in fda}), "b": sorted({y for _, y in fda})})
    pa, pb = direct_properties(store, a), direct_properties(store, b)
    for p in sorted(set(pa) & set(pb)):
        if pa[p] != pb[p]:
            out.append({"property": p, "a": sorted(map(to_value, pa[p]), key=value_key),
                        "b": sorted(map(to_value, pb[p]), key=value_key)})
    return out


def similarities(store, a: str, b: str) -> list:
    """What a and b share (see KB.similarities)."""
    out = []
    ca = common_ancestors(store, a, b)
    if ca:
        out.append({"property": "rdf:type", "values": sorted(ca)})
    pa, pb = direct_properties(store, a), direct_properties(store, b)
    for p in sorted(set(pa) & set(pb)):
        shared = pa[p] & pb[p]
        if shared:
            out.append({"property": p, "values": sorted(map(to_value, shared), key=value_key)})
    return out
