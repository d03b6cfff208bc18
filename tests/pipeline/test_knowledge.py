"""The pipeline's KB gateway: speaker-model queries, class lookup by label/plural/compound, counted requests."""

from dialogs.gateway import Gateway
from dialogs.statements import Statement as S


def test_queries_default_to_the_speakers_model(kb):
    kb.add(["cup_1 rdf:type Cup"], models=["tom"])
    k = Gateway(kb, "tom")
    assert k.find([S("?x", "rdf:type", "Cup")], "?x") == ["cup_1"]
    assert k.find([S("?x", "rdf:type", "Cup")], "?x", models=[k.robot]) == []


def test_find_class_by_label_plural_and_compound(kb):
    kb.create_model("human")
    k = Gateway(kb, "human")
    assert k.find_class("video tapes") == "VideoTape"
    assert k.find_class("Boxes") == "Box"
    assert k.find_class("cardboard box") == "CardBoardBox"
    assert k.find_class("zorglub") is None


def test_class_used_only_in_axioms_is_found_by_id(kb):
    kb.add(["Teacup rdfs:subClassOf Tableware"], models=["human"])
    assert Gateway(kb, "human").find_class("teacups") == "Teacup"


def test_writes_and_the_turn_memory(kb):
    kb.create_model("human")
    k = Gateway(kb, "human")
    cup = S("cup_1", "rdf:type", "Cup")
    assert not k.exist([cup])
    k.add([cup], models=["human", "myself"])
    assert k.exist([cup]), "a write forgets what the turn read"
    assert k.safe_add([S("cup_1", "hasColor", "red")], models=["human"]) == []
    rejected = k.safe_add([S("cup_1", "hasColor", "blue")], models=["human"])
    assert rejected and rejected[0][0] == "cup_1 hasColor blue"
    red, green = S("cup_1", "hasColor", "red"), S("cup_1", "hasColor", "green")
    assert k.remove([red, green], models=["human"]) == [red]


def test_requests_are_counted_and_repeated_reads_cost_nothing(kb):
    kb.create_model("human")
    kb.add(["t1 rdf:type Table"], models=["human"])
    k = Gateway(kb, "human")
    k.find_class("table")
    before = k.calls
    assert k.find_class("table") == "Table" and k.calls == before
    k.new_turn()
    k.find_class("table")
    assert k.calls > before


def test_labels_and_disjointness(kb):
    kb.add(["t1 rdf:type Table", 't2 rdfs:label "Jido-E"'], models=["human"])
    k = Gateway(kb, "human")
    assert k.label("t2") == "Jido-E" and k.label("t1") is None
    assert "Furniture" in k.disjoint_classes("t1", "GraspableObject")
    assert k.disjoint_classes("t2", "GraspableObject") == []


def test_a_turn_asking_about_many_classes_reads_the_taxonomy_once_with_the_same_answers(kb):
    """After TAXONOMY_AFTER single requests, super-classes come from one read of the taxonomy: the answers
    are those of ``superclassesof`` (named classes only, not the class itself), and the requests stop."""
    from dialogs.gateway import TAXONOMY_AFTER

    kb.add(["Samovar rdfs:subClassOf Tableware", "Zorglub rdfs:subClassOf Samovar"], models=["human"])
    classes = sorted({r["c"] for r in kb.find(["?c rdfs:subClassOf ?s"], vars=["?c", "?s"], models=["human"])
                      if not r["c"].startswith("_:")})
    k = Gateway(kb, "human")
    for c in classes:
        assert sorted(k.superclasses(c)) == sorted(kb.superclassesof(c, direct=False, models=["human"])), c
    assert k.calls == TAXONOMY_AFTER + 1
    assert "Tableware" in k.superclasses("Zorglub") and "Zorglub" not in k.superclasses("Zorglub")


def test_a_refused_taxonomy_read_falls_back_to_single_requests(kb):
    """A server may refuse the whole-taxonomy read (a result cap): super-classes are then asked one by one."""
    from dialogs.gateway import TAXONOMY_AFTER
    from kb_client.api import KbError

    class Capped:
        def __init__(self, inner):
            self.inner = inner

        def __getattr__(self, name):
            return getattr(self.inner, name)

        def find(self, patterns, **kw):
            if patterns == ["?c rdfs:subClassOf ?s"]:
                raise KbError("too many results")
            return self.inner.find(patterns, **kw)

    kb.add(["Teacup rdfs:subClassOf Cup"], models=["human"])
    k = Gateway(Capped(kb), "human")
    classes = ["Teacup", "Cup", "Plate", "Table", "Bottle", "Mug", "Box"][:TAXONOMY_AFTER + 2]
    for c in classes:
        assert sorted(k.superclasses(c)) == sorted(kb.superclassesof(c, direct=False, models=["human"])), c
