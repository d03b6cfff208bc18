"""Bounded work, bounded memory and clean refusals of bad text (issue 12, points 2, 3 and 5), on the
embedded KB and through a dialogs-kb server: every test here failed before the fix it guards."""

import threading
import time

import pytest

import kb_client
from kb_client import KbError

from kb_helpers import MINI


def scene(kb, n):
    kb.add([f"o{i} rdf:type Bottle" for i in range(n)])


# ------------------------------------------------------------------ bounded work
def test_a_catastrophic_regex_is_safe(kb):
    kb.add([f'o{i} rdfs:label "{"a" * 40}!"' for i in range(20)])
    start = time.monotonic()
    rows = kb.find(["?x rdfs:label ?l"], constraints=["regex(?l, '^(a+)+$')"])
    assert rows == [] and time.monotonic() - start < 5  # python's re needed minutes here


def test_backtracking_regex_constructs_are_refused(kb):
    kb.add('o1 rdfs:label "abab"')
    with pytest.raises(KbError, match="not supported"):
        kb.find(["?x rdfs:label ?l"], constraints=["regex(?l, '(ab)\\\\1')"])
    assert kb.find(["?x rdfs:label ?l"], constraints=["regex(?l, '^(ab)+$')"]) == [{"x": "o1", "l": "abab"}]


def test_a_cross_join_is_stopped_by_the_result_cap():
    kb = kb_client.connect("embedded", ontologies=[MINI], commonsense=False, max_rows=10_000)
    try:
        scene(kb, 300)
        with pytest.raises(KbError, match="more than 10,000 results"):
            kb.find(["?a rdf:type Bottle", "?b rdf:type Bottle", "?c rdf:type Bottle"])
        assert len(kb.find(["?a rdf:type Bottle"])) == 300  # the KB goes on
    finally:
        kb.close()


def test_a_long_query_is_stopped_by_the_deadline():
    kb = kb_client.connect("embedded", ontologies=[MINI], commonsense=False, query_timeout=0.3,
                           max_rows=10 ** 9)
    try:
        scene(kb, 400)
        start = time.monotonic()
        with pytest.raises(KbError, match="took too long"):  # 64 M solutions
            kb.find(["?a rdf:type Bottle", "?b rdf:type Bottle", "?c rdf:type Bottle"])
        assert time.monotonic() - start < 5
    finally:
        kb.close()


def test_sparql_deadline_and_no_lock_held():
    kb = kb_client.connect("embedded", ontologies=[MINI], commonsense=False, query_timeout=0.5)
    try:
        scene(kb, 300)
        errors = []

        def cross_join():
            try:
                kb.sparql("SELECT (COUNT(*) AS ?n) WHERE { ?a a :Bottle . ?b a :Bottle . ?c a :Bottle }")
            except KbError as err:
                errors.append(str(err))

        worker = threading.Thread(target=cross_join)
        worker.start()
        time.sleep(0.1)
        start = time.monotonic()
        assert kb.exist(["o1 rdf:type Bottle"])  # answered while the SPARQL query runs
        assert time.monotonic() - start < 0.4
        worker.join(20)
        assert errors and "took too long" in errors[0]
    finally:
        kb.close()


def test_sparql_never_reaches_outside(kb):
    for query in ("SELECT * WHERE { SERVICE <http://127.0.0.1:9/sparql> { ?s ?p ?o } }",
                  "SELECT * FROM <http://127.0.0.1:9/x.ttl> WHERE { ?s ?p ?o }",
                  "SELECT * FROM NAMED <file:///etc/passwd> WHERE { GRAPH ?g { ?s ?p ?o } }"):
        with pytest.raises(KbError, match="not allowed"):
            kb.sparql(query)
    with pytest.raises(KbError):
        kb.sparql("LOAD <http://127.0.0.1:9/x.ttl>")


def test_a_rule_or_statement_that_would_infer_too_much_is_undone():
    kb = kb_client.connect("embedded", ontologies=[MINI], commonsense=False, max_inferred=5000)
    try:
        scene(kb, 100)
        before = kb.find(["?s ?p ?o"], models=["myself"])
        with pytest.raises(KbError, match="would infer more than 5,000"):  # 100 x 100 'near' pairs
            kb.addrules("Bottle(?a), Bottle(?b) -> near(?a, ?b)")
        with pytest.raises(KbError, match="would infer more than 5,000"):
            kb.add([f"o{i} owl:sameAs o{i + 1}" for i in range(99)])  # one clique of 100
        assert kb.find(["?s ?p ?o"], models=["myself"]) == before  # exactly as it was
        kb.add(["o1 owl:sameAs o2"])  # a small change still goes through
        assert kb.exist(["o2 owl:sameAs o1"])
        kb.addrules("Bottle(?a), likes(?a, ?b) -> near(?a, ?b)")
        kb.add(["o1 likes o3"])
        assert kb.exist(["o1 near o3"])
    finally:
        kb.close()


def test_a_too_broad_subscription_is_refused_or_cancelled(caplog):
    kb = kb_client.connect("embedded", ontologies=[MINI], commonsense=False, max_rows=1000)
    try:
        scene(kb, 100)
        with pytest.raises(KbError, match="too broad"):
            kb.subscribe(["?a rdf:type Bottle", "?b rdf:type Bottle"], lambda rows: None)
        got = []
        kb.subscribe(["?a rdf:type Cup", "?b rdf:type Cup"], got.append)  # nothing matches yet
        kb.add([f"c{i} rdf:type Cup" for i in range(40)])  # 1,600 bindings: past the limit
        assert "cancelled" in caplog.text
        kb.add(["c99 rdf:type Cup"])
        time.sleep(0.2)
        assert got == []
    finally:
        kb.close()


# ------------------------------------------------------------------ bounded memory
def test_a_read_never_creates_a_model(kb):
    for read in (lambda: kb.find(["?x ?p ?o"], models=["nobody"]), lambda: kb.exist(["a b c"], models=["nobody"]),
                 lambda: kb.lookup("cup", models=["nobody"]), lambda: kb.about("x", models=["nobody"]),
                 lambda: kb.classesof("x", models=["nobody"]), lambda: kb.check(["a b c"], models=["nobody"])):
        with pytest.raises(KbError, match="unknown model 'nobody'"):
            read()
    assert kb.remove(["a b c"], models=["nobody"]) is True  # nothing to remove: no error, no model
    assert "nobody" not in kb.models()
    assert kb.create_model("nobody") and kb.find(["?x rdf:type Bottle"], models=["nobody"]) == []


def test_a_write_creates_the_model_it_names(kb):
    kb.add(["cup1 rdf:type Bottle"], models=["tom"])
    assert "tom" in kb.models() and kb.exist(["cup1 rdf:type Bottle"], models=["tom"])


def test_released_models_are_dropped_when_idle_unless_in_the_scene():
    kb = kb_client.connect("embedded", ontologies=[MINI], commonsense=False, idle_timeout=0.3)
    try:
        kb.add(["visitor_1 likes tea"], models=["visitor_1"])
        kb.add(["tom rdf:type Agent"])           # tom is in the scene: the robot knows him
        kb.add(["tom likes tea"], models=["tom"])
        kb.create_model("kept")                  # never released
        for m in ("visitor_1", "tom"):
            assert kb.release_model(m)
        deadline = time.monotonic() + 5
        while "visitor_1" in kb.models() and time.monotonic() < deadline:
            time.sleep(0.05)
        assert "visitor_1" not in kb.models()
        assert {"tom", "kept"} <= set(kb.models())
        kb.release_model("kept")
        kb.create_model("kept")                  # named again by a new session: released no more
        time.sleep(1.5)
        assert "kept" in kb.models()
        with pytest.raises(KbError):
            kb.release_model("myself")
    finally:
        kb.close()


# ------------------------------------------------------------------ text and numbers
def test_lone_surrogates_are_refused(kb):
    with pytest.raises(KbError, match="surrogate"):
        kb.add('cup1 rdfs:label "bad \ud800 text"')
    with pytest.raises(KbError, match="surrogate"):
        kb.lookup("\udfff")
    with pytest.raises(KbError):
        kb.add(["cup1 rdf:type Bottle"], models=["bad\ud800"])
    kb.add('cup1 rdfs:label "good"')
    assert kb.find(["cup1 rdfs:label ?l"]) == [{"l": "good"}]  # the KB goes on


@pytest.mark.parametrize("lifespan", [10 ** 400, float("inf"), float("nan"), -1, "1e999"])
def test_absurd_lifespans_are_refused(kb, lifespan):
    with pytest.raises(KbError, match="lifespan"):
        kb.add("cup1 rdf:type Bottle", lifespan=lifespan)
    assert not kb.exist(["cup1 rdf:type Bottle"])


def test_numbers_of_any_length(kb):
    big = "9" * 5000
    kb.add(f"cup1 hasCount {big}")  # int() refuses over 4,300 digits: this used to raise ValueError
    assert str(kb.find(["cup1 hasCount ?n"])[0]["n"]) == big
    kb.add("cup1 hasAge -007")
    assert kb.find(["cup1 hasAge ?n"]) == [{"n": -7}]


def test_caches_keep_no_long_text(kb):
    from kb_client import terms
    before = terms._parse_cached.cache_info().currsize
    for i in range(50):
        kb.add(f'cup1 rdfs:comment "{i} {"x" * 100_000}"')  # 5 MB of statements
    assert terms._parse_cached.cache_info().currsize - before <= 1  # (the find pattern below, at most)
    assert len(kb.find(["cup1 rdfs:comment ?c"])) == 50
    assert terms.literal_value.cache_info().currsize < 65536
