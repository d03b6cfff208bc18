"""Horn rules: the OWL 2 RL rule set, SWRL rules (text and RDF) and the TBox compiler.

A rule is a conjunction of triple patterns (plus ``!=`` tests) implying triple
patterns. OWL RL rules are generic ("meta") rules over the TBox triples, so a
TBox change at run time is taken into account at once; list-based axioms
(intersectionOf, unionOf, oneOf, property chains, AllDisjoint..., SWRL) are
compiled from the store into concrete rules whenever those triples change.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Optional

from kb_client.api import KbError
from kb_client.terms import is_var, parse_pattern, parse_term, tokenize


@dataclass(frozen=True)
class Rule:
    """``body -> head``; atoms are (s, p, o) triples with ``?var`` terms."""
    name: str
    body: tuple
    head: tuple
    neq: tuple = ()          # pairs of terms that must differ (swrlb:notEqual)
    text: str = ""           # source text, for listing and errors

    def variables(self) -> set:
        """Variables of the body atoms."""
        return {t for a in self.body for t in a if is_var(t)}


def _meta(text: str) -> tuple:
    """Parse the compact ``name: atom ; atom -> atom ; atom`` rule table below."""
    rules = []
    for line in text.strip().splitlines():
        name, _, rest = line.partition(":")
        body, _, head = rest.partition("->")
        rules.append(Rule(
            name=name.strip(),
            body=tuple(parse_pattern(a.strip()) for a in body.split(";") if a.strip()),
            head=tuple(parse_pattern(a.strip()) for a in head.split(";") if a.strip()),
            text=rest.strip()))
    return tuple(rules)


#: The OWL 2 RL rules we materialise (names from the W3C OWL 2 Profiles tables).
#: prp-fp / prp-ifp / eq-diff / cax-dw ... are consistency checks (consistency.py).
OWL_RL_RULES = _meta("""
eq-sym: ?x owl:sameAs ?y -> ?y owl:sameAs ?x
eq-trans: ?x owl:sameAs ?y ; ?y owl:sameAs ?z -> ?x owl:sameAs ?z
eq-rep-s: ?s owl:sameAs ?s2 ; ?s ?p ?o -> ?s2 ?p ?o
eq-rep-p: ?p owl:sameAs ?p2 ; ?s ?p ?o -> ?s ?p2 ?o
eq-rep-o: ?o owl:sameAs ?o2 ; ?s ?p ?o -> ?s ?p ?o2
prp-dom: ?p rdfs:domain ?c ; ?x ?p ?y -> ?x rdf:type ?c
prp-rng: ?p rdfs:range ?c ; ?x ?p ?y -> ?y rdf:type ?c
prp-symp: ?p rdf:type owl:SymmetricProperty ; ?x ?p ?y -> ?y ?p ?x
prp-trp: ?p rdf:type owl:TransitiveProperty ; ?x ?p ?y ; ?y ?p ?z -> ?x ?p ?z
prp-spo1: ?p1 rdfs:subPropertyOf ?p2 ; ?x ?p1 ?y -> ?x ?p2 ?y
prp-eqp1: ?p1 owl:equivalentProperty ?p2 ; ?x ?p1 ?y -> ?x ?p2 ?y
prp-eqp2: ?p1 owl:equivalentProperty ?p2 ; ?x ?p2 ?y -> ?x ?p1 ?y
prp-inv1: ?p1 owl:inverseOf ?p2 ; ?x ?p1 ?y -> ?y ?p2 ?x
prp-inv2: ?p1 owl:inverseOf ?p2 ; ?x ?p2 ?y -> ?y ?p1 ?x
cls-svf1: ?r owl:someValuesFrom ?c ; ?r owl:onProperty ?p ; ?u ?p ?v ; ?v rdf:type ?c -> ?u rdf:type ?r
cls-svf2: ?r owl:someValuesFrom owl:Thing ; ?r owl:onProperty ?p ; ?u ?p ?v -> ?u rdf:type ?r
cls-hv1: ?r owl:hasValue ?v ; ?r owl:onProperty ?p ; ?u rdf:type ?r -> ?u ?p ?v
cls-hv2: ?r owl:hasValue ?v ; ?r owl:onProperty ?p ; ?u ?p ?v -> ?u rdf:type ?r
cls-avf: ?r owl:allValuesFrom ?c ; ?r owl:onProperty ?p ; ?u rdf:type ?r ; ?u ?p ?v -> ?v rdf:type ?c
cax-sco: ?c1 rdfs:subClassOf ?c2 ; ?x rdf:type ?c1 -> ?x rdf:type ?c2
cax-eqc1: ?c1 owl:equivalentClass ?c2 ; ?x rdf:type ?c1 -> ?x rdf:type ?c2
cax-eqc2: ?c1 owl:equivalentClass ?c2 ; ?x rdf:type ?c2 -> ?x rdf:type ?c1
scm-sco: ?c1 rdfs:subClassOf ?c2 ; ?c2 rdfs:subClassOf ?c3 -> ?c1 rdfs:subClassOf ?c3
scm-eqc1: ?c1 owl:equivalentClass ?c2 -> ?c1 rdfs:subClassOf ?c2 ; ?c2 rdfs:subClassOf ?c1
scm-eqc2: ?c1 rdfs:subClassOf ?c2 ; ?c2 rdfs:subClassOf ?c1 -> ?c1 owl:equivalentClass ?c2
scm-spo: ?p1 rdfs:subPropertyOf ?p2 ; ?p2 rdfs:subPropertyOf ?p3 -> ?p1 rdfs:subPropertyOf ?p3
scm-eqp1: ?p1 owl:equivalentProperty ?p2 -> ?p1 rdfs:subPropertyOf ?p2 ; ?p2 rdfs:subPropertyOf ?p1
scm-eqp2: ?p1 rdfs:subPropertyOf ?p2 ; ?p2 rdfs:subPropertyOf ?p1 -> ?p1 owl:equivalentProperty ?p2
scm-dom1: ?p rdfs:domain ?c1 ; ?c1 rdfs:subClassOf ?c2 -> ?p rdfs:domain ?c2
scm-dom2: ?p2 rdfs:domain ?c ; ?p1 rdfs:subPropertyOf ?p2 -> ?p1 rdfs:domain ?c
scm-rng1: ?p rdfs:range ?c1 ; ?c1 rdfs:subClassOf ?c2 -> ?p rdfs:range ?c2
scm-rng2: ?p2 rdfs:range ?c ; ?p1 rdfs:subPropertyOf ?p2 -> ?p1 rdfs:range ?c
""")

#: Triples whose addition/removal requires recompiling the list-based axioms.
COMPILE_PREDICATES = frozenset(tokenize(
    "owl:intersectionOf owl:unionOf owl:oneOf owl:propertyChainAxiom owl:members "
    "owl:distinctMembers owl:disjointUnionOf rdf:first rdf:rest swrl:body swrl:head "
    "swrl:classPredicate swrl:propertyPredicate swrl:argument1 swrl:argument2"))
COMPILE_TYPES = frozenset(tokenize("swrl:Imp owl:AllDisjointClasses owl:AllDifferent swrl:Variable"))


@dataclass
class Compiled:
    """Result of compiling a model's list-based axioms."""
    rules: tuple = ()
    disjoint: dict = field(default_factory=dict)   # class -> set of disjoint classes
    different: dict = field(default_factory=dict)  # individual -> set of different individuals
    warnings: tuple = ()


# ------------------------------------------------------------- TBox compiler
def read_list(store, head: str, limit: int = 10000) -> Optional[list]:
    """Members of an RDF collection, or None if it is malformed or incomplete."""
    out, node, seen = [], head, set()
    while node != "rdf:nil":
        if node in seen or len(out) > limit:
            return None
        seen.add(node)
        first = store.objects(node, "rdf:first")
        rest = store.objects(node, "rdf:rest")
        if len(first) != 1 or len(rest) != 1:
            return None
        out.append(next(iter(first)))
        node = next(iter(rest))
    return out


def compile_tbox(store) -> Compiled:
    """Turn the list-based axioms and SWRL rules found in ``store`` into rules and tables."""
    rules, warnings = [], []
    disjoint: dict = {}
    different: dict = {}
    for c, _, lst in store.match(None, "owl:intersectionOf", None):
        members = read_list(store, lst)
        if not members:
            continue
        rules.append(Rule("cls-int1[%s]" % c, tuple(("?x", "rdf:type", m) for m in members),
                          (("?x", "rdf:type", c),)))
        rules.append(Rule("scm-int[%s]" % c, (), tuple((c, "rdfs:subClassOf", m) for m in members)))
    for c, _, lst in store.match(None, "owl:unionOf", None):
        members = read_list(store, lst)
        if members:
            rules.append(Rule("scm-uni[%s]" % c, (), tuple((m, "rdfs:subClassOf", c) for m in members)))
    for c, _, lst in store.match(None, "owl:oneOf", None):
        members = read_list(store, lst)
        if members:
            rules.append(Rule("cls-oo[%s]" % c, (), tuple((m, "rdf:type", c) for m in members
                                                           if m[0] != '"')))
    for p, _, lst in store.match(None, "owl:propertyChainAxiom", None):
        chain = read_list(store, lst)
        if chain:
            body = tuple(("?u%d" % i, q, "?u%d" % (i + 1)) for i, q in enumerate(chain))
            rules.append(Rule("prp-spo2[%s]" % p, body, (("?u0", p, "?u%d" % len(chain)),)))
    for c, _, lst in store.match(None, "owl:disjointUnionOf", None):
        members = read_list(store, lst)
        if members:
            rules.append(Rule("scm-uni[%s]" % c, (), tuple((m, "rdfs:subClassOf", c) for m in members)))
            _pairwise(disjoint, members)
    for x in store.subjects("rdf:type", "owl:AllDisjointClasses"):
        for lst in store.objects(x, "owl:members"):
            members = read_list(store, lst)
            if members:
                _pairwise(disjoint, members)
    for x in store.subjects("rdf:type", "owl:AllDifferent"):
        for prop in ("owl:members", "owl:distinctMembers"):
            for lst in store.objects(x, prop):
                members = read_list(store, lst)
                if members:
                    _pairwise(different, members)
    for imp in sorted(store.subjects("rdf:type", "swrl:Imp")):
        try:
            rules.append(swrl_from_rdf(store, imp))
        except KbError as err:
            warnings.append(str(err))
    return Compiled(tuple(rules), disjoint, different, tuple(warnings))


def _pairwise(table: dict, members: list) -> None:
    """Record every ordered pair of distinct members in a symmetric table."""
    for a in members:
        for b in members:
            if a != b:
                table.setdefault(a, set()).add(b)


def swrl_from_rdf(store, imp: str) -> Rule:
    """Decode one swrl:Imp (standard SWRL RDF encoding) into a Rule."""
    variables = set(store.subjects("rdf:type", "swrl:Variable"))

    def arg_value(v):
        """SWRL variable resource -> ?name; other terms unchanged."""
        if v in variables:
            return "?" + re.sub(r"\W", "_", v.rstrip(">").split("#")[-1].split("/")[-1])
        return v

    def arg(atom, prop):
        """The single value of an atom argument."""
        vals = store.objects(atom, prop)
        if len(vals) != 1:
            raise KbError(f"SWRL rule {imp}: atom {atom} lacks {prop}")
        return arg_value(next(iter(vals)))

    def atoms(prop):
        """Decode the body or head atom list of the rule."""
        lists = store.objects(imp, prop)
        if len(lists) != 1:
            raise KbError(f"SWRL rule {imp}: missing {prop}")
        members = read_list(store, next(iter(lists)))
        if members is None:
            raise KbError(f"SWRL rule {imp}: malformed {prop} list")
        triples, neq = [], []
        for atom in members:
            kinds = store.objects(atom, "rdf:type")
            if "swrl:ClassAtom" in kinds:
                cls = next(iter(store.objects(atom, "swrl:classPredicate")), None)
                if cls is None:
                    raise KbError(f"SWRL rule {imp}: class atom without class")
                triples.append((arg(atom, "swrl:argument1"), "rdf:type", cls))
            elif kinds & {"swrl:IndividualPropertyAtom", "swrl:DatavaluedPropertyAtom"}:
                prop_ = next(iter(store.objects(atom, "swrl:propertyPredicate")), None)
                if prop_ is None:
                    raise KbError(f"SWRL rule {imp}: property atom without property")
                triples.append((arg(atom, "swrl:argument1"), prop_, arg(atom, "swrl:argument2")))
            elif "swrl:SameIndividualAtom" in kinds:
                triples.append((arg(atom, "swrl:argument1"), "owl:sameAs", arg(atom, "swrl:argument2")))
            elif "swrl:DifferentIndividualsAtom" in kinds:
                triples.append((arg(atom, "swrl:argument1"), "owl:differentFrom", arg(atom, "swrl:argument2")))
            elif "swrl:BuiltinAtom" in kinds and "swrlb:notEqual" in store.objects(atom, "swrl:builtin") \
                    and prop == "swrl:body":
                args = [arg_value(a) for a in read_list(store, next(iter(store.objects(atom, "swrl:arguments")),
                                                                     "rdf:nil")) or ()]
                if len(args) != 2:
                    raise KbError(f"SWRL rule {imp}: notEqual needs two arguments")
                neq.append(tuple(args))
            else:
                raise KbError(f"SWRL rule {imp}: unsupported atom type {sorted(kinds)}")
        return tuple(triples), tuple(neq)

    body, neq = atoms("swrl:body")
    head, _ = atoms("swrl:head")
    rule = Rule("swrl[%s]" % imp, body, head, neq, text=f"SWRL rule {imp}")
    _check_safe(rule, rule.text)
    return rule


# ------------------------------------------------------------ text rules
_ATOM_RE = re.compile(r"\s*([^\s(),]+)\s*\(([^()]*)\)\s*")
_BUILTINS_NEQ = {"swrlb:notEqual", "notEqual"}   # inequality of terms (unique names)


def parse_rule(text: str, name: str = "") -> Rule:
    """Parse ``"looksAt(?a, ?o), pointsAt(?a, ?o) -> focusesOn(?a, ?o)"`` (appendix C.2.3)."""
    if not isinstance(text, str) or not text.strip():
        raise KbError(f"invalid rule {text!r}: empty")
    src = text.replace("\u2192", "->").replace("\u2227", ",")
    if src.count("->") != 1:
        raise KbError(f"invalid rule '{text}': expected exactly one '->' between body and head")
    body_txt, head_txt = src.split("->")
    body, neq = _parse_atoms(body_txt, text, allow_builtins=True)
    head, _ = _parse_atoms(head_txt, text, allow_builtins=False)
    if not head:
        raise KbError(f"invalid rule '{text}': empty head")
    rule = Rule(name or "rule[%s]" % text.strip(), body, head, neq, text=text.strip())
    _check_safe(rule, text)
    return rule


def _parse_atoms(part: str, text: str, allow_builtins: bool):
    """Parse a comma/^-separated list of atoms into triples and notEqual pairs."""
    triples, neq = [], []
    pos = 0
    part = part.strip()
    while pos < len(part):
        m = _ATOM_RE.match(part, pos)
        if not m:
            raise KbError(f"invalid rule '{text}': cannot read an atom at '{part[pos:pos + 30]}'")
        pred, args_txt = m.group(1), m.group(2)
        args = [a.strip() for a in args_txt.split(",")]
        if any(not a for a in args):
            raise KbError(f"invalid rule '{text}': empty argument in {m.group(0).strip()}")
        terms = []
        for a in args:
            if a == "*" or a == "_":
                raise KbError(f"invalid rule '{text}': anonymous variables are not allowed in rules")
            terms.append(parse_term(a))
        if pred in _BUILTINS_NEQ:
            if len(terms) != 2:
                raise KbError(f"invalid rule '{text}': {pred} takes two arguments")
            if not allow_builtins:
                raise KbError(f"invalid rule '{text}': {pred} can only appear in the body")
            neq.append(tuple(terms))
        else:
            p = parse_term(pred)
            if p[0] in '"?':
                raise KbError(f"invalid rule '{text}': bad predicate {pred}")
            if pred in ("sameAs", "differentFrom"):
                p = "owl:" + pred
            if len(terms) == 1:
                triples.append((terms[0], "rdf:type", p))
            elif len(terms) == 2:
                triples.append((terms[0], p, terms[1]))
            else:
                raise KbError(f"invalid rule '{text}': {pred} has {len(terms)} arguments "
                              "(only unary and binary atoms exist in RDF)")
        pos = m.end()
        if pos < len(part):
            if part[pos] not in ",^":
                raise KbError(f"invalid rule '{text}': expected ',' or '^' at '{part[pos:pos + 20]}'")
            pos += 1
            if not part[pos:].strip():
                raise KbError(f"invalid rule '{text}': dangling '{part[pos - 1]}'")
    return tuple(triples), tuple(neq)


def _check_safe(rule: Rule, text: str) -> None:
    """DL-safety: every head (and != ) variable must appear in a body atom."""
    body_vars = rule.variables()
    for atom in rule.head:
        for t in atom:
            if is_var(t) and t not in body_vars:
                raise KbError(f"invalid rule '{text}': head variable {t} does not appear in the body")
        if atom[0][0] == '"':
            raise KbError(f"invalid rule '{text}': a literal cannot be a subject")
    for pair in rule.neq:
        for t in pair:
            if is_var(t) and t not in body_vars:
                raise KbError(f"invalid rule '{text}': variable {t} of notEqual is unbound")
