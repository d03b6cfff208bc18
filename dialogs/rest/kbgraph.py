"""What the live KB view (``GET /kb``) draws: each model of the KB as a graph, a class tree and statements.

``snapshot(kb)`` reads the KB through its public API (a few ``find``/``about``
calls per model) and returns plain JSON: per model, the individuals of the
scene (nodes: label, direct classes, agent/action/object), the spatial,
ownership, attention and action relations between them (edges, one per
relation as a person would state it: ``isOn`` rather than the inferred
``isAt``, ``isAbove`` and ``supports`` it implies), the class tree of those
individuals, and the statements about them. Everything is bounded: a model
shows at most ``MAX_NODES`` nodes, ``MAX_EDGES`` edges and ``MAX_STATEMENTS``
statements (the snapshot says when it cut), and at most ``MAX_MODELS`` models.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from typing import Any, Iterable, Optional

log = logging.getLogger(__name__)

MAX_MODELS = 20
MAX_NODES = 300
MAX_EDGES = 1500
MAX_STATEMENTS = 4000
ACTIVE = "ActiveConcept"

#: Edge families and their root properties; every sub-property of a root belongs to its family.
FAMILIES: dict[str, tuple[str, ...]] = {
    "spatial": ("isAt", "isAbove", "isBelow", "contains", "supports", "isTouching", "isConnectedTo", "covers",
                "isCoveredBy", "hasRelativePosition", "near", "farFrom"),
    "ownership": ("isRelatedTo", "owns"),
    "attention": ("looksAt", "seesWithHeadMovement", "pointsAt", "focusesOn", "isFocusOf", "reaches"),
    "action": ("desires", "involves"),
}
#: Classes (and their subclasses) that say what kind of node an individual is, checked in this order.
KINDS = (("agent", "Agent"), ("action", "Situation"))
#: Types that make a term part of the vocabulary (a class, a property...), not an individual of the scene.
VOCABULARY = frozenset({"owl:Class", "rdfs:Class", "owl:ObjectProperty", "owl:DatatypeProperty",
                        "owl:AnnotationProperty", "owl:FunctionalProperty", "owl:InverseFunctionalProperty",
                        "owl:TransitiveProperty", "owl:SymmetricProperty", "owl:AsymmetricProperty",
                        "owl:ReflexiveProperty", "owl:IrreflexiveProperty", "rdf:Property", "owl:Ontology",
                        "owl:Restriction", "owl:AllDifferent", "rdfs:Datatype", "owl:AllDisjointClasses"})
NAMED = "owl:NamedIndividual"   # the ontology's own values (colours, sizes): not nodes, unless agents


@dataclass
class Properties:
    """What the view needs to know of the relations: families, sub-properties, inverses, symmetry."""

    family: dict[str, str] = field(default_factory=dict)        # property -> family
    supers: dict[str, set] = field(default_factory=dict)        # property -> its strict super-properties
    inverse: dict[str, set] = field(default_factory=dict)
    symmetric: set = field(default_factory=set)

    def depth(self, prop: str) -> int:
        return len(self.supers.get(prop, ()))


def _column(rows: Iterable[dict], name: str) -> list:
    return [r[name] for r in rows if isinstance(r.get(name), str)]


def read_properties(kb: Any, model: str) -> Properties:
    """The relation vocabulary of a model, in four ``find`` calls."""
    props = Properties()
    for row in kb.find(["?p rdfs:subPropertyOf ?q"], models=[model]):
        if row["p"] != row["q"]:
            props.supers.setdefault(row["p"], set()).add(row["q"])
    for name, roots in FAMILIES.items():
        for root in roots:
            props.family.setdefault(root, name)
    for prop, supers in props.supers.items():
        for name, roots in FAMILIES.items():
            if prop not in props.family and supers & set(roots):
                props.family[prop] = name
    for row in kb.find(["?p owl:inverseOf ?q"], models=[model]):
        props.inverse.setdefault(row["p"], set()).add(row["q"])
        props.inverse.setdefault(row["q"], set()).add(row["p"])
    props.symmetric = set(_column(kb.find(["?p rdf:type owl:SymmetricProperty"], models=[model]), "p"))
    return props


def _is_term(value: Any) -> bool:
    """A resource id a node can stand for (not a literal, blank node or full URI)."""
    return isinstance(value, str) and bool(value) and not value.startswith(("_:", "<", '"')) and ":" not in value


def individuals(kb: Any, model: str) -> tuple[dict[str, set], set]:
    """``({individual: {its classes}}, {vocabulary terms})`` of a model, from one ``find``."""
    types: dict[str, set] = {}
    vocabulary, named = set(), set()
    for row in kb.find(["?x rdf:type ?c"], models=[model]):
        x, c = row["x"], row["c"]
        if c in VOCABULARY:
            vocabulary.add(x)
        elif c == NAMED:
            named.add(x)
        elif _is_term(x):
            types.setdefault(x, set()).add(c)
    agents = {x for x, classes in types.items() if "Agent" in classes}
    scene = {x: c for x, c in types.items() if x not in vocabulary and (x not in named or x in agents)}
    return scene, vocabulary


def kind_of(classes: set) -> str:
    """agent, action or object."""
    for kind, cls in KINDS:
        if cls in classes:
            return kind
    return "object"


def visible_edges(candidates: Iterable[tuple[str, str, str]], props: Properties) -> list[tuple[str, str, str]]:
    """The relations a person would state, among what holds: per pair of individuals, drop the symmetric
    copy, a relation implied by a more specific one (isAt by isOn) and the inverse of a kept one."""
    by_pair: dict[frozenset, set] = {}
    for s, p, o in candidates:
        if s != o:
            by_pair.setdefault(frozenset((s, o)), set()).add((s, p, o))
    def rank(p: str) -> tuple:   # the more specific relation wins, then the first by name
        return (-props.depth(p), p)

    kept = []
    for edges in by_pair.values():
        preds = {p for _, p, _ in edges}
        chosen = []
        for s, p, o in sorted(edges, key=lambda e: (rank(e[1]), e[0])):
            if any(q != p and p in props.supers.get(q, ()) for q in preds):
                continue   # implied by a more specific relation between the two
            if any((o, q, s) in edges and rank(q) < rank(p) for q in props.inverse.get(p, ())):
                continue   # the inverse of a relation that is shown
            if p in props.symmetric and (o, p, s) in chosen:
                continue
            chosen.append((s, p, o))
        kept.extend(chosen)
    return sorted(kept)


def class_tree(kb: Any, model: str, classes: Iterable[str], limit: int = 400) -> dict[str, list]:
    """``{class: [direct superclasses]}`` for the given classes and all their ancestors (bounded)."""
    tree: dict[str, list] = {}
    todo = list(dict.fromkeys(classes))
    while todo and len(tree) < limit:
        cls = todo.pop()
        if cls in tree:
            continue
        try:
            parents = [p for p in kb.superclassesof(cls, direct=True, models=[model]) if _is_term(p)]
        except Exception:   # a class the KB cannot describe stays a root
            parents = []
        tree[cls] = parents
        todo.extend(p for p in parents if p not in tree)
    return tree


def model_view(kb: Any, model: str, props: Properties) -> dict[str, Any]:
    """One model: its nodes, edges, class tree, statements and active concepts."""
    scene, vocabulary = individuals(kb, model)
    names = sorted(scene)
    truncated = len(names) > MAX_NODES
    names = names[:MAX_NODES]
    shown = set(names)
    statements: dict[str, None] = {}
    candidates = set()
    for name in names:
        for stmt in kb.about(name, models=[model]):
            s, p, o = (stmt.split(" ", 2) + ["", ""])[:3]
            if s.startswith("_:") or o.startswith("_:"):
                continue   # the inside of a rule or a class expression, not knowledge about the scene
            if len(statements) < MAX_STATEMENTS:
                statements[stmt] = None
            if p in props.family and _is_term(s) and _is_term(o) and o not in vocabulary:
                candidates.add((s, p, o))
    edges = visible_edges(candidates, props)
    truncated = truncated or len(edges) > MAX_EDGES or len(statements) >= MAX_STATEMENTS
    edges = edges[:MAX_EDGES]
    shown |= {e[0] for e in edges} | {e[2] for e in edges}
    direct = {name: _direct(kb, model, name) for name in sorted(shown)}
    nodes = [{"id": name, "label": _label(kb, model, name), "classes": direct[name],
              "kind": kind_of(scene.get(name, set())), "active": ACTIVE in scene.get(name, set())}
             for name in sorted(shown)]
    tree_classes = {c for cs in direct.values() for c in cs if c != ACTIVE}
    return {"nodes": nodes,
            "edges": [{"source": s, "predicate": p, "target": o, "family": props.family[p]} for s, p, o in edges],
            "classes": class_tree(kb, model, tree_classes),
            "statements": sorted(statements), "truncated": truncated}


def _direct(kb: Any, model: str, name: str) -> list[str]:
    try:
        return [c for c in kb.classesof(name, direct=True, models=[model]) if _is_term(c) and c != ACTIVE]
    except Exception:
        return []


def _label(kb: Any, model: str, name: str) -> str:
    try:
        return str(kb.label(name, models=[model]).get("default", name))
    except Exception:
        return name


def snapshot(kb: Any, robot_model: str = "myself", models: Optional[list[str]] = None) -> dict[str, Any]:
    """Every model (the robot's first, at most ``MAX_MODELS``) as ``model_view`` draws it."""
    names = list(models if models is not None else kb.models())
    if robot_model in names:
        names.remove(robot_model)
    names = [robot_model] + sorted(names)
    shown = names[:MAX_MODELS]
    props = read_properties(kb, robot_model)
    views = {}
    for name in shown:
        try:
            views[name] = model_view(kb, name, props)
        except Exception as exc:   # a model dropped meanwhile, a KB that went away: said, not fatal
            log.debug("cannot draw model %s: %s", name, exc)
    return {"robot": robot_model, "models": views, "more_models": len(names) - len(shown)}
