"""The shipped common-sense ontology: structure, labels, and OWL 2 RL behaviour.

The reference semantics is owlrl's OWL-RL closure: the ontology plus a realistic
scene must be consistent and yield the expected inferences; known clashes (one
object with two colours, a graspable table...) must be reported by owlrl.
"""

from __future__ import annotations

import collections
from pathlib import Path

import owlrl
import pytest
import rdflib
from rdflib import OWL, RDF, RDFS, Literal, Namespace, URIRef

ROOT = Path(__file__).resolve().parents[2]
ONTOLOGY = ROOT / "kb_client" / "ontologies" / "commonsense.ttl"
ORO = Namespace("http://kb.openrobots.org#")
SWRL = Namespace("http://www.w3.org/2003/11/swrl#")
OWLRL_ERROR = Namespace("http://www.daml.org/2002/03/agents/agent-ont#")

PREFIXES = ("@prefix : <http://kb.openrobots.org#> .\n"
            "@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .\n")

# Thesis table 6.3 ("Moving to London"), plus the rest of that living room
# (toolbox, Jerry pointing at the box) and a few facts of chapter 5.
LIVING_ROOM_COMMON = """
:table a :Table .
:cardBoardBox a :CardBoardBox .
:toolbox a :Toolbox .
:videoTape1 a :VideoTape ; :isOn :table ; :isNextTo :toolbox .
:videoTape2 a :VideoTape ; :isIn :cardBoardBox .
:toolbox :isOn :table .
:tom a :Human ; :hasPosture :standing ; :looksAt :myself ; :hasInRightHand :cardBoardBox .
:jerry a :Human ; :pointsAt :cardBoardBox ; :looksAt :cardBoardBox .
:myself :sees :tom , :jerry , :videoTape1 ; :looksAt :tom .
:tom :sees :myself .
:livingRoom a :LivingRoom .
:table :isIn :livingRoom .
:banana_01 a :Banana ; :hasColor :yellow ; :hasSize :big ; :isOn :table .
:banana_02 a :Banana ; :hasColor :green ; :hasSize :long , :small .
:blueBottle a :Container , :Tableware ; :hasShape :cylinderShape ; :hasColor :blue ;
    :hasCharacteristicDimension 0.25 .
:human_01 a :Human ; :desires :sit_a3 .
:sit_a3 a :Give ; :performedBy :myself ; :actsOnObject :banana_01 ; :receivedBy :human_01 .
:rosies_mug a :Mug ; :hasColor :white ; :belongsTo :tom .
:my_laptop a :Laptop ; :hasColor :black .
:book1 a :Book . :tom :knows :book1 , :jerry ; :likes :banana_01 .
:shelf1 a :Shelf . :bottle2 a :WaterBottle ; :isSittingOn :shelf1 ; :isFilledWith :water1 .
:water1 a :Water .
:london a :City . :tom :livesIn :london . :cat1 a :Cat ; :livesIn :cardBoardBox .
:myself :pointsAt :jerry ; :reaches :tom .
:rosies_mug :hasShape :cylinderShape .
:human_01 a :ActiveConcept . :sit_a3 a :ActiveConcept . :banana_01 a :ActiveConcept .
"""
ROBOT_MODEL = LIVING_ROOM_COMMON + """
:videoTape1 :isVisible true .
:videoTape2 :isVisible true .
"""
TOM_MODEL = LIVING_ROOM_COMMON + """
:videoTape1 :isVisible true .
:videoTape2 :isVisible false .
"""

# Independent clashes, one subject each, closed together (owlrl reports all).
CLASHES = """
:odd_blob a :GraspableObject ; :hasColor :red , :blue .
:kitchen_table a :Table , :GraspableObject .
:tom_bis a :Human , :GraspableObject .
:box_bis a :Box ; :hasSize :big , :small .
:jerry_bis a :Human ; :hasPosture :standing , :sitting .
:party a :Event ; :isIn :kitchen .
:robi a :Robot , :Human .
"""


def ours(term) -> bool:
    return isinstance(term, URIRef) and str(term).startswith(str(ORO))


def local(term) -> str:
    return str(term).split("#")[-1]


@pytest.fixture(scope="module")
def onto() -> rdflib.Graph:
    g = rdflib.Graph()
    g.parse(ONTOLOGY, format="turtle")
    return g


def closure(onto: rdflib.Graph, scene: str) -> rdflib.Graph:
    """OWL-RL closure (owlrl) of the ontology plus a Turtle scene."""
    g = rdflib.Graph()
    for t in onto:
        g.add(t)
    g.parse(data=PREFIXES + scene, format="turtle")
    owlrl.DeductiveClosure(owlrl.OWLRL_Semantics).expand(g)
    return g


def errors(g: rdflib.Graph) -> list:
    """owlrl's inconsistency messages, plus any owl:Nothing member."""
    msgs = [str(m) for m in g.objects(None, OWLRL_ERROR.error)]
    msgs += [f"{x} is owl:Nothing" for x in g.subjects(RDF.type, OWL.Nothing)]
    return msgs


@pytest.fixture(scope="module")
def clash_closure(onto):
    return closure(onto, CLASHES)


def declared(g, kind) -> set:
    return {s for s in g.subjects(RDF.type, kind) if ours(s)}


# ------------------------------------------------------------------ structure

def test_parses_and_uses_the_oro_namespace(onto):
    assert len(onto) > 1000
    assert (None, RDF.type, OWL.Ontology) in onto
    # every declared class / property / individual is ours: nothing borrowed
    for kind in (OWL.Class, OWL.ObjectProperty, OWL.DatatypeProperty, OWL.NamedIndividual):
        for s in onto.subjects(RDF.type, kind):
            if isinstance(s, URIRef):
                assert ours(s), f"{s} declared outside http://kb.openrobots.org#"


def test_scale_of_thesis_table_3_2(onto):
    assert len(declared(onto, OWL.Class)) >= 100
    assert len(declared(onto, OWL.ObjectProperty)) >= 70
    assert len(declared(onto, OWL.DatatypeProperty)) >= 10
    assert len(declared(onto, OWL.FunctionalProperty)) >= 10
    assert len(declared(onto, OWL.TransitiveProperty)) >= 4
    assert len(declared(onto, OWL.SymmetricProperty)) >= 3
    assert len(list(onto.triples((None, OWL.inverseOf, None)))) >= 9


def test_opencyc_upper_taxonomy(onto):
    sub = lambda a, b: (ORO[a], RDFS.subClassOf, ORO[b]) in onto
    assert (ORO.SpatialThing, OWL.disjointWith, ORO.TemporalThing) in onto
    assert sub("Location", "SpatialThing") and sub("PartiallyTangible", "Location")
    assert sub("Artifact", "PartiallyTangible") and sub("Agent", "PartiallyTangible")
    for c in ("Human", "Robot", "Animal"):
        assert sub(c, "Agent")
    assert sub("Situation", "TemporalThing") and sub("Event", "Situation")
    assert sub("Action", "Event") and sub("PurposefulAction", "Action")
    cyc = Namespace("http://sw.opencyc.org/concept/")
    assert (ORO.Location, ORO.openCycConcept, cyc["SpatialThing-Localized"]) in onto


def test_spark_and_dialogs_properties_are_declared(onto):
    objects = {local(p) for p in declared(onto, OWL.ObjectProperty)}
    data = {local(p) for p in declared(onto, OWL.DatatypeProperty)}
    assert {"isAt", "isOn", "isIn", "isNextTo", "isAbove", "isBelow", "hasRelativePosition",
            "behind", "inFrontOf", "leftOf", "rightOf", "near", "farFrom", "looksAt", "sees",
            "pointsAt", "focusesOn", "seesWithHeadMovement", "reaches", "hasInHand",
            "hasInLeftHand", "hasInRightHand", "hasPosture", "currentlyBodilyDoes"} <= objects
    assert {"hasFeature", "hasColor", "hasSize", "hasShape", "belongsTo", "isRelatedTo",
            "desires", "performedBy", "actsOnObject", "receivedBy", "hasGoal", "involves"} <= objects
    assert {"isVisible", "isReachable", "isMoving", "isInFieldOfView"} <= data
    for p in ("isVisible", "isReachable", "isMoving", "isInFieldOfView"):
        assert (ORO[p], RDF.type, OWL.FunctionalProperty) in onto
        assert (ORO[p], RDFS.range, rdflib.XSD.boolean) in onto
    for c in ("ActiveConcept", "PurposefulAction", "Situation", "GraspableObject", "Bottle"):
        assert (ORO[c], RDF.type, OWL.Class) in onto


def test_colours_are_pairwise_different_and_hascolor_functional(onto):
    assert (ORO.hasColor, RDF.type, OWL.FunctionalProperty) in onto
    assert (ORO.hasColor, RDFS.subPropertyOf, ORO.hasFeature) in onto
    colours = set(onto.subjects(RDF.type, ORO.Color))
    assert len(colours) >= 10
    different = set()
    for alldiff in onto.subjects(RDF.type, OWL.AllDifferent):
        for lst in onto.objects(alldiff, OWL.members):
            different |= set(rdflib.collection.Collection(onto, lst))
    assert colours <= different


def test_myself_is_a_robot_with_a_label(onto):
    assert (ORO.myself, RDF.type, ORO.Robot) in onto
    assert list(onto.objects(ORO.myself, RDFS.label))


def test_graspable_object_is_disjoint_with_furniture_and_agents(onto):
    assert (ORO.GraspableObject, OWL.disjointWith, ORO.Furniture) in onto
    assert (ORO.GraspableObject, OWL.disjointWith, ORO.Agent) in onto


def test_bottle_definition_of_section_3_3(onto):
    eq = list(onto.objects(ORO.Bottle, OWL.equivalentClass))
    assert len(eq) == 1
    members = list(rdflib.collection.Collection(onto, onto.value(eq[0], OWL.intersectionOf)))
    assert ORO.Container in members and ORO.Tableware in members
    restriction = [m for m in members if onto.value(m, OWL.onProperty) == ORO.hasShape]
    assert restriction and onto.value(restriction[0], OWL.hasValue) == ORO.cylinderShape


# -------------------------------------------------------------------- labels

def test_every_term_has_one_lower_case_english_label(onto):
    terms = {t for t in set(onto.subjects()) | set(onto.objects()) if ours(t)}
    problems = []
    for t in sorted(terms):
        labels = list(onto.objects(t, RDFS.label))
        default = [l for l in labels if l.language is None]
        french = [l for l in labels if l.language == "fr"]
        if len(default) != 1 or str(default[0]) != str(default[0]).lower():
            problems.append(f"{local(t)}: untagged labels {default}")
        if len(french) > 1:
            problems.append(f"{local(t)}: several French labels {french}")
    assert not problems, "\n".join(problems)


def test_labels_as_people_say_them(onto):
    def labels(name):
        return {str(l) for l in onto.objects(ORO[name], RDFS.label)}
    assert "video tape" in labels("VideoTape") and "tape" in labels("VideoTape")
    assert "cardboard box" in labels("CardBoardBox")
    assert "toolbox" in labels("Toolbox")
    assert "trash bin" in labels("TrashBin")
    assert "box" in labels("Box")
    assert Literal("bleu", lang="fr") in set(onto.objects(ORO.blue, RDFS.label))
    french = [l for l in onto.objects(None, RDFS.label) if l.language == "fr"]
    assert len(french) >= 100


def test_no_label_names_two_different_english_terms(onto):
    """A noun must lead lookup to one concept (the known exception: orange)."""
    index = collections.defaultdict(set)
    for t, label in onto.subject_objects(RDFS.label):
        if ours(t) and label.language in (None, "en"):
            index[str(label).lower()].add(local(t))
    shared = {k: v for k, v in index.items() if len(v) > 1}
    assert shared == {"orange": {"Orange", "orange"}}


# ---------------------------------------------------------------------- rules

def _rules(onto):
    """Decode the swrl:Imp rules into (body, head) lists of (pred, arg1, arg2)."""
    def atoms(lst):
        out = []
        while lst != RDF.nil:
            a = onto.value(lst, RDF.first)
            out.append((onto.value(a, SWRL.propertyPredicate),
                        onto.value(a, SWRL.argument1), onto.value(a, SWRL.argument2)))
            lst = onto.value(lst, RDF.rest)
        return out
    return [(atoms(onto.value(r, SWRL.body)), atoms(onto.value(r, SWRL.head)))
            for r in onto.subjects(RDF.type, SWRL.Imp)]


def test_focuses_on_rule_in_swrl_rdf(onto):
    variables = set(onto.subjects(RDF.type, SWRL.Variable))
    for body, head in _rules(onto):
        if [h[0] for h in head] == [ORO.focusesOn]:
            assert {b[0] for b in body} == {ORO.looksAt, ORO.pointsAt}
            a, o = head[0][1], head[0][2]
            assert {a, o} <= variables and a != o
            assert all((b[1], b[2]) == (a, o) for b in body)
            return
    pytest.fail("no swrl:Imp concluding focusesOn")


def test_field_of_view_rule_in_swrl_rdf(onto):
    rules = _rules(onto)
    assert any(body == [(ORO.sees, ORO.myself, head[0][1])]
               and head[0][0] == ORO.isInFieldOfView and head[0][2] == Literal(True)
               for body, head in rules)


# ------------------------------------------------------- OWL RL (owlrl) closure

_CLOSURES: dict = {}


def scene_closure(onto, scene):
    """Closure of a scene, computed once per test session (owlrl takes seconds)."""
    if scene not in _CLOSURES:
        _CLOSURES[scene] = closure(onto, scene)
    return _CLOSURES[scene]


@pytest.mark.parametrize("scene", [ROBOT_MODEL, TOM_MODEL], ids=["robot-model", "tom-model"])
def test_living_room_scene_is_consistent(onto, scene):
    assert errors(scene_closure(onto, scene)) == []


@pytest.mark.parametrize("s, p, o", [
    ("videoTape1", "rdf:type", "GraspableObject"),
    ("videoTape1", "rdf:type", "Artifact"),
    ("videoTape1", "rdf:type", "SpatialThing"),
    ("videoTape1", "isAt", "table"),
    ("videoTape1", "isAbove", "table"),
    ("table", "isBelow", "videoTape1"),
    ("table", "supports", "videoTape1"),
    ("toolbox", "isNextTo", "videoTape1"),
    ("cardBoardBox", "contains", "videoTape2"),
    ("cardBoardBox", "rdf:type", "Box"),
    ("videoTape1", "isIn", "livingRoom"),          # isOn o isIn chain
    ("banana_01", "isIn", "livingRoom"),
    ("blueBottle", "rdf:type", "Bottle"),           # by definition
    ("blueBottle", "rdf:type", "GraspableObject"),
    ("tom", "rdf:type", "Agent"),
    ("tom", "hasInHand", "cardBoardBox"),
    ("cardBoardBox", "isRelatedTo", "tom"),
    ("rosies_mug", "isRelatedTo", "tom"),
    ("tom", "owns", "rosies_mug"),
    ("myself", "seesWithHeadMovement", "videoTape1"),
    ("myself", "rdf:type", "Agent"),
    ("banana_01", "hasFeature", "yellow"),
    ("banana_01", "rdf:type", "BigThing"),
    ("sit_a3", "rdf:type", "PurposefulAction"),
    ("sit_a3", "rdf:type", "Situation"),
    ("sit_a3", "involves", "banana_01"),
    ("myself", "performs", "sit_a3"),
    ("rosies_mug", "rdf:type", "Tableware"),
    ("my_laptop", "rdf:type", "Artifact"),
])
def test_expected_inferences(onto, s, p, o):
    g = scene_closure(onto, ROBOT_MODEL)
    pred = RDF.type if p == "rdf:type" else ORO[p]
    assert (ORO[s], pred, ORO[o]) in g


@pytest.mark.parametrize("s, p, o", [
    ("videoTape1", "rdf:type", "Furniture"),
    ("table", "rdf:type", "GraspableObject"),
    ("rosies_mug", "rdf:type", "Bottle"),      # a mug is not a Container here
    ("tom", "rdf:type", "GraspableObject"),
    ("videoTape1", "isOn", "livingRoom"),
])
def test_no_spurious_inferences(onto, s, p, o):
    g = scene_closure(onto, ROBOT_MODEL)
    pred = RDF.type if p == "rdf:type" else ORO[p]
    assert (ORO[s], pred, ORO[o]) not in g


def test_one_object_with_two_colours_is_inconsistent(clash_closure):
    assert any("sameAs" in m and "AllDifferent" in m and str(ORO.red) in m and str(ORO.blue) in m
               for m in errors(clash_closure))


@pytest.mark.parametrize("individual, first, second", [
    ("kitchen_table", "GraspableObject", "Furniture"),   # "give me the table"
    ("tom_bis", "GraspableObject", "Agent"),
    ("box_bis", "BigThing", "SmallThing"),
    ("party", "SpatialThing", "TemporalThing"),          # isIn is for spatial things
    ("robi", "Human", "Robot"),
])
def test_disjointness_clashes(clash_closure, individual, first, second):
    assert any("Disjoint classes" in m and str(ORO[individual]) in m
               and str(ORO[first]) in m and str(ORO[second]) in m
               for m in errors(clash_closure)), errors(clash_closure)


def test_two_postures_at_once_are_inconsistent(clash_closure):
    assert any(str(ORO.standing) in m and str(ORO.sitting) in m for m in errors(clash_closure))


@pytest.mark.needs(file=ROOT.parent / "shared" / "ontologies" / "oro.owl")
def test_oro_owl_loads_alongside(onto):
    """Interoperability: ours and the public oro.owl parse into one graph."""
    oro_owl = ROOT.parent / "shared" / "ontologies" / "oro.owl"
    g = rdflib.Graph()
    for t in onto:
        g.add(t)
    g.parse(oro_owl, format="xml")
    # the same bare names denote the same classes in both
    assert (ORO.Human, RDF.type, OWL.Class) in g and (ORO.GraspableObject, RDF.type, OWL.Class) in g
