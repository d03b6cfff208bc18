"""The wire format: framing, (de)serialisation, escaping, size limit, both servers' reply styles."""

import pytest

from kb_client import protocol
from kb_client.protocol import FrameBuffer, ProtocolError


def test_request_round_trip_is_pykb_format():
    raw = protocol.encode_request("find", ["?x rdf:type Banana"], ["?x"], models=["human"])
    assert raw == b'find\n["?x rdf:type Banana"]\n["?x"]\n{"kwargs": {"models": ["human"]}}\n#end#'
    req = protocol.decode_request(raw[: -len(protocol.TERMINATOR)])
    assert req == protocol.Request("find", (["?x rdf:type Banana"], ["?x"]), {"models": ["human"]})


def test_decode_request_as_pykb_sends_it():
    # pykb: "\n".join([method] + json args + ["#end#"]) -> no newline after the last argument
    req = protocol.decode_request(b'add\n["a b c"]\nnull\n')
    assert req.method == "add" and req.args == (["a b c"], None) and req.kwargs == {}
    assert protocol.decode_request(b"hello\n").args == ()


@pytest.mark.parametrize("raw, kind", [
    (b"", "ProtocolError"), (b"  \n \n", "ProtocolError"),
    (b'add\n["a b c"\n', "InvalidJSON"), (b"add\n{'unbalanced': \n", "InvalidJSON"), (b"add\n[1,,2]\n", "InvalidJSON"),
    (b"bad method name\n[]\n", "ProtocolError"), (b"\xff\xfe\n", "ProtocolError"),
    (b'add\n{"kwargs": 3}\n', "ProtocolError"),
])
def test_bad_requests_raise_protocol_errors(raw, kind):
    with pytest.raises(ProtocolError) as err:
        protocol.decode_request(raw)
    assert err.value.kind == kind


def test_terminator_inside_a_string_is_escaped_and_survives():
    text = 'label "ends with #end# here"'
    raw = protocol.encode_request("add", [text])
    assert raw.count(protocol.TERMINATOR) == 1
    frames = FrameBuffer().feed(raw)
    assert protocol.decode_request(frames[0]).args == ([text],)
    reply = protocol.encode_ok({"k": "#end#"})
    assert protocol.decode_reply(FrameBuffer().feed(reply)[0]).value == {"k": "#end#"}


def one(raw: bytes):
    """The single message in ``raw``, decoded."""
    frames = FrameBuffer().feed(raw)
    assert len(frames) == 1
    return protocol.decode_reply(frames[0])


def test_replies_ours_and_knowledge_cores():
    assert protocol.encode_ok(1).endswith(b"#end#\n")  # newline after the terminator, as knowledge_core
    assert one(protocol.encode_ok([1, "a"])) == protocol.Reply("ok", [1, "a"])
    assert protocol.decode_reply(b"ok\n").value is None  # knowledge_core's reply to a None result
    err = one(protocol.encode_error("KbError", "bad\nstatement #end# x"))
    assert (err.status, err.error_type) == ("error", "KbError") and "\n" not in err.message
    assert protocol.decode_reply(b"error\nkberror\n'oops'\n").message == "'oops'"
    evt = one(protocol.encode_event("evt_1", [{"x": "a"}]))
    assert (evt.status, evt.event_id, evt.value) == ("event", "evt_1", [{"x": "a"}])
    with pytest.raises(ProtocolError):
        protocol.decode_reply(b"maybe\n[]")


def test_pyoro_style_arguments():
    # pyoro 1.0 sends str(arg): bare strings and Python list reprs
    req = protocol.decode_request(b"findForAgent\nmyself\n?x\n['?x rdf:type Human', \"?x hasName 'Bob'\"]\n")
    assert req.args == ("myself", "?x", ["?x rdf:type Human", "?x hasName 'Bob'"])


def test_encode_ok_handles_non_json_values():
    assert one(protocol.encode_ok({"s": {"b", "a"}})).value == {"s": ["a", "b"]}


def test_frames_split_across_reads_and_trailing_newlines():
    fb = FrameBuffer()
    data = protocol.encode_request("hello") + b"\n" + protocol.encode_request("methods")
    out = []
    for i in range(len(data)):  # one byte at a time, terminator split everywhere
        out += fb.feed(data[i:i + 1])
    assert [protocol.decode_request(f).method for f in out] == ["hello", "methods"]
    assert fb.pending == 0


def test_oversized_frame_is_reported_once_and_skipped():
    fb = FrameBuffer(limit=100)
    out = fb.feed(b"add\n" + b"x" * 150)
    assert out == [FrameBuffer.OVERSIZED]
    assert fb.pending < 10  # not kept in memory
    out = fb.feed(b"y" * 1000 + b"#en")
    assert out == []
    out = fb.feed(b"d#" + protocol.encode_request("hello"))
    assert len(out) == 1 and protocol.decode_request(out[0]).method == "hello"
    # a complete frame over the limit arriving in one read
    assert FrameBuffer(limit=10).feed(b"x" * 20 + b"#end#hello\n#end#") == [FrameBuffer.OVERSIZED, b"hello\n"]
