"""A bounded fuzz test of the KB protocol (issue 12, point 7): random frames, from garbage to
well-formed calls of every method with odd arguments, sent to a real dialogs-kb on loopback.

Checked after every frame: exactly one reply (never an InternalError), and the connection still
in step (``hello`` answers). At the end: the robot's model is what its asserted statements and
rules imply (its closure recomputed from scratch is the same), and the server still answers.
"""

import json

import pytest

from hypothesis import HealthCheck, given, settings, strategies as st  # noqa: E402 - a test dependency

import kb_client  # noqa: E402
from kb_client import protocol  # noqa: E402
from kb_client.server import ServerThread, build_table  # noqa: E402

from kbserver_helpers import MINI, Raw  # noqa: E402

pytestmark = pytest.mark.timeout(300)

METHODS = sorted(set(build_table()) - {"close"})  # close hangs up by design
SUBJECTS = ["cup1", "table1", "bob", "myself", "Bottle", "?x", "*", "_:b1"]
PREDICATES = ["rdf:type", "isOn", "hasColor", "rdfs:subClassOf", "owl:sameAs", "rdfs:label", "?p", "sees"]
OBJECTS = ["Bottle", "Container", "table1", "red", '"x #end# y"', "3", '"\\ud800"', "?o", "Agent", "10" * 30]

statements = st.builds(lambda s, p, o: f"{s} {p} {o}", st.sampled_from(SUBJECTS), st.sampled_from(PREDICATES),
                       st.sampled_from(OBJECTS))
odd_text = st.one_of(st.text(max_size=20), st.text(st.characters(min_codepoint=0xD800, max_codepoint=0xDFFF),
                                                   min_size=1, max_size=2))
leaves = st.one_of(st.none(), st.booleans(), st.integers(-10 ** 30, 10 ** 30), st.floats(), odd_text, statements,
                   st.sampled_from(["myself", "all", "bob", "human_model", "default_model", "EPISODIC",
                                    "?x", "NEW_INSTANCE", "ON_TRUE"]))
values = st.recursive(leaves, lambda inner: st.one_of(st.lists(inner, max_size=4),
                                                      st.dictionaries(st.sampled_from(
                                                          ["method", "models", "lifespan", "kwargs", "x"]),
                                                          inner, max_size=3)), max_leaves=8)


def _line(value, ascii_only):
    return json.dumps(value, ensure_ascii=ascii_only, allow_nan=True).encode("utf-8", "surrogatepass")


frames = st.one_of(
    st.builds(lambda m, args, a: m.encode() + b"\n" + b"\n".join(_line(v, a) for v in args),
              st.sampled_from(METHODS), st.lists(values, max_size=4), st.booleans()),
    st.binary(max_size=60).map(lambda b: b.replace(b"#end#", b"")),
    st.builds(lambda m: m.encode("utf-8", "surrogatepass"), odd_text),
)


@pytest.fixture(scope="module")
def fuzzed():
    kb = kb_client.connect("embedded", ontologies=[MINI], commonsense=False, query_timeout=0.5)
    with ServerThread(kb) as srv:
        yield srv


def _one_reply(client):
    """The next reply that is not an event."""
    while True:
        reply = client.read()
        if reply.status != "event":
            return reply


@settings(max_examples=600, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(batch=st.lists(frames, min_size=1, max_size=5))
def test_random_frames(fuzzed, batch):
    client = Raw(fuzzed.port)
    try:
        for frame in batch:
            client.send(frame + b"\n#end#")
            try:
                reply = _one_reply(client)
            except ConnectionError:  # an HTTP-looking frame or a wrong token: hung up, by design
                client.close()
                client = Raw(fuzzed.port)
                continue
            assert reply.status in ("ok", "error")
            assert reply.error_type != "InternalError", (frame, reply.message)
        assert _one_reply_after(client, "hello").status == "ok"
    finally:
        client.close()


def _one_reply_after(client, method):
    client.send(protocol.encode_request(method))
    return _one_reply(client)


def test_after_the_fuzz_the_model_is_what_its_statements_imply(fuzzed):
    """Runs after test_random_frames (pytest keeps a module's order) on the same server."""
    kb = fuzzed.kb
    with kb._lock:  # the invariant of the reasoner, checked from the inside
        robot = kb._models["myself"]
        fresh = kb._base.clone("check")
        fresh.add_rules(list(robot.user_rules))
        fresh.assert_triples(list(robot.store.asserted))
        assert set(fresh.store) == set(robot.store)
    client = Raw(fuzzed.port)
    try:
        assert client.call("hello").status == "ok"
        assert client.call("check_consistency").status == "ok"
    finally:
        client.close()
