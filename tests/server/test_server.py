"""dialogs-kb over real sockets: both method dialects, events, every error case, concurrency, faults."""

import json
import signal
import socket
import subprocess
import sys
import threading
import time

import pytest

import kb_client
from kb_client import protocol

from kbserver_helpers import server, raw  # noqa: F401 - fixtures
from kbserver_helpers import MINI, Raw, start_dialogs_kb

pytestmark = pytest.mark.timeout(120)


def snapshot(raw):
    """Everything the robot's model holds about the scene (to prove a failed request changed nothing)."""
    reply = raw.call("find", ["?s ?p ?o"], None, ["all"])
    assert reply.status == "ok"
    return reply.value


# ------------------------------------------------------------------ dialects
def test_knowledge_core_names_and_shapes(raw):
    c = raw()
    assert "dialogs-kb" in c.call("hello").value
    names = {m.split("(")[0] for m in c.call("methods").value}
    for name in ("add", "remove", "update", "revise", "find", "exist", "lookup", "about", "label", "details",
                 "classesof", "subscribe", "clear", "load", "save", "sparql", "discriminate", "check",
                 "check_consistency", "models", "findForAgent", "getDirectClassesOf", "registerEvent"):
        assert name in names
    assert c.call("add", ["cup1 rdf:type Bottle", "cup1 isOn table1"]).value is True
    assert c.call("find", ["?x rdf:type Container"], ["?x"]).value == [{"x": "cup1"}]
    assert c.call("find", ["?x isAt ?y"]).value == [{"x": "cup1", "y": "table1"}]
    assert c.call("exist", ["cup1 isAt table1"]).value is True
    assert c.call("lookup", "cup1").value == [["cup1", "instance"]]
    assert "cup1 isOn table1" in c.call("about", "cup1").value
    assert c.call("label", "cup1").value["default"] == "cup1"
    assert "Bottle" in c.call("classesof", "cup1", True).value
    assert c.call("revise", ["cup2 rdf:type Bottle"], {"method": "add", "models": ["bob"]}).value["added"]
    assert c.call("find", ["?x rdf:type Bottle"], None, ["bob"]).value == [{"x": "cup2"}]
    assert c.call("models").value == ["myself", "bob"]


def test_pykb_star_variables_follow_knowledge_core(raw):
    c = raw()
    c.call("add", ["a1 isOn t", "a2 isOn t"])
    # pykb sends `*` as ?__xyz and lists it in vars: renamed var1 when alone, dropped next to named ones
    assert c.call("find", ["?__abc isOn t"], ["?__abc"], None).value == [{"var1": "a1"}, {"var1": "a2"}]
    assert c.call("find", ["?x isOn ?__abc"], ["?x", "?__abc"], None).value == [{"x": "a1"}, {"x": "a2"}]


def test_oro_server_names_and_shapes(raw):
    c = raw()
    assert c.call("safeAdd", ["b1 rdf:type Bottle", "b1 hasColor red"]).value is True
    assert c.call("find", "?x", ["?x rdf:type Container"]).value == ["b1"]  # oro: values, not dicts
    assert c.call("find", ["?x"], ["?x rdf:type Container"]).value == ["b1"]  # old KB-API order
    assert c.call("find", "?x", ["?x rdf:type ?c"], ["?c = :Bottle"]).value == ["b1"]
    assert c.call("check", ["b1 rdf:type Container"]).value is True  # oro check: does it hold?
    assert c.call("check", ["b1 rdf:type Table"]).value is False
    assert c.call("checkConsistency").value is True
    assert c.call("getLabel", "red").value == "red"
    assert c.call("lookup", "b1", "instance").value == ["b1"]
    classes = c.call("getDirectClassesOf", "b1").value
    assert isinstance(classes, dict) and "Bottle" in classes
    assert "Container" in c.call("getClassesOf", "b1").value
    assert "b1" in c.call("getInstancesOf", "Container").value
    assert "Bottle" in c.call("getSubclassesOf", "Container").value
    assert "Container" in c.call("getSuperclassesOf", "Bottle").value
    assert "Container" in c.call("getDirectSuperclassesOf", "Bottle").value
    assert "b1" in c.call("getDirectInstancesOf", "Bottle").value
    # per-agent models
    assert c.call("addForAgent", "bob", ["b2 rdf:type Bottle", "b2 hasColor blue"]).value is True
    assert c.call("findForAgent", "bob", "?x", ["?x rdf:type Bottle"]).value == ["b2"]
    assert c.call("lookupForAgent", "bob", "b2").value == [["b2", "instance"]]
    assert "bob" in c.call("listAgents").value
    assert c.call("updateForAgent", "bob", ["b2 hasColor green"]).value is True
    assert c.call("safeAddForAgent", "bob", ["b3 rdf:type Bottle"]).value is True
    assert c.call("removeForAgent", "bob", ["b3 rdf:type Bottle"]).value is True
    assert c.call("clearForAgent", "bob", ["b2 hasColor blue"]).value is True
    assert c.call("findForAgent", "bob", "?c", ["b2 hasColor ?c"]).value == ["green"]
    assert c.call("findForAgent", "bob", "?x", ["?x rdf:type Bottle"]).value == ["b2"]
    # discrimination: [complete, partial] as oro-server
    c.call("add", ["b4 rdf:type Bottle", "b4 hasColor blue"])
    complete, partial = c.call("discriminateForAgent", "myself", ["b1", "b4"]).value
    assert "hasColor" in complete
    assert c.call("discriminate", ["b1", "b4"]).value[0] == complete
    ranked = c.call("discriminate", ["b1", "b4"], models=None).value  # our API: ranked dicts
    assert ranked[0]["property"] in complete and ranked[0]["complete"] is True
    diffs = c.call("getDifferences", "b1", "b4").value
    assert [["b1 hasColor red"], ["b4 hasColor blue"]] in diffs
    assert "?concept rdf:type Bottle" in c.call("getSimilarities", "b1", "b4").value
    assert c.call("stats").value["server"] == "dialogs-kb"
    assert "findForAgent" in c.call("help").value and "findForAgent" in c.call("listSimpleMethods").value
    assert any(k.startswith("safeAdd(") for k in c.call("listMethods").value)
    assert c.call("reset").value is True
    assert c.call("find", "?x", ["?x rdf:type Bottle"]).value == []


def test_safe_add_rejects_inconsistent_statements(raw):
    c = raw()
    c.call("add", ["t1 rdf:type Table"])
    before = snapshot(c)
    # in the mini ontology (tests/kb/data/mini.ttl) a Table is a SpatialThing, disjoint from Event
    assert c.call("safeAdd", ["t1 rdf:type Event"]).value is False
    assert c.call("check", ["t1 rdf:type Event"], models=None).value is False  # our check: consistency
    assert c.call("check", ["t1 rdf:type Event"]).value is False  # oro check: does it hold? no either
    assert c.call("checkConsistency", ["t1 rdf:type Event"]).value is False
    assert c.call("checkConsistency", ["t1 isOn t2"]).value is True
    assert snapshot(c) == before


def test_memory_profile_for_add(raw):
    c = raw()
    assert c.call("add", ["x1 isOn t"], "SHORTTERM").value is True  # oro: add(stmts, profile)
    assert c.call("exist", ["x1 isOn t"]).value is True


# ------------------------------------------------------------------ events
def test_events_go_to_the_subscriber_only(raw):
    sub, other, writer = raw(), raw(), raw()
    evt = sub.call("subscribe", ["?x rdf:type Bottle"], False, None).value
    other.call("hello")
    writer.call("add", ["e1 rdf:type Bottle"])
    event = sub.read()
    assert (event.status, event.event_id, event.value) == ("event", evt, [{"x": "e1"}])
    # the other connection got nothing: its next message is the reply to its own request
    assert other.call("hello").status == "ok" and not other.pending
    other.sock.settimeout(0.3)
    with pytest.raises(socket.timeout):
        other.read()


def test_legacy_register_event_new_instance(raw):
    c, writer = raw(), raw()
    evt = c.call("registerEvent", "NEW_INSTANCE", "ON_TRUE_ONE_SHOT", "?x", ["?x isOn table9"]).value
    writer.call("add", ["o1 isOn table9"])
    event = c.read()
    assert event.event_id == evt and event.value == ["o1"]
    writer.call("add", ["o2 isOn table9"])  # one shot: nothing more
    assert c.call("hello").status == "ok" and not c.pending
    evt2 = c.call("registerEventForAgent", "bob", "FACT_CHECKING", "ON_TRUE", ["?y isOn table9"]).value
    writer.call("addForAgent", "bob", ["o3 isOn table9"])
    assert c.read().value == [{"y": "o3"}]
    assert c.call("clearEvent", evt2).value is True
    bad = c.call("registerEvent", "NEW_INSTANCE", "ON_FALSE", "?x", ["?x isOn t"])
    assert bad.status == "error" and "ON_FALSE" in bad.message


def test_unsubscribe_and_disconnect_end_subscriptions(server, raw):
    c, writer = raw(), raw()
    evt = c.call("subscribe", ["?x isOn t5"], False, None).value
    assert writer.call("unsubscribe", evt).value is False  # not the writer's subscription
    assert c.call("unsubscribe", evt).value is True
    c.call("subscribe", ["?x isOn t6"], False, None)
    assert server.server.service.owner
    c.close()
    deadline = time.time() + 5
    while server.server.service.owner and time.time() < deadline:
        time.sleep(0.02)
    assert not server.server.service.owner  # the closed connection's subscription is gone
    assert writer.call("add", ["z isOn t6"]).status == "ok"


# ------------------------------------------------------------------ errors
@pytest.mark.parametrize("request_bytes, kind", [
    (b"noSuchMethod\n[]\n#end#", "UnknownMethod"),
    (b'add\n["a b c"\n#end#', "InvalidJSON"),
    (b"find\n#end#", "WrongArguments"),
    (b'label\n"a"\nnull\n"too many"\n#end#', "WrongArguments"),
    (b'add\n["a b c"]\n{"kwargs": {"nonsense": 1}}\n#end#', "WrongArguments"),
    (b'add\n["cup1 isOn"]\n#end#', "KbError"),
    (b'add\n["a b \\"c\\" } . <x> <y> <z>"]\n#end#', "KbError"),
    (b'add\n[42]\n#end#', "KbError"),
    (b'find\n["?x isOn ?y"]\n["?x"]\n["no such model with spaces"]\n#end#', "KbError"),
    (b"\n\n#end#", "ProtocolError"),  # empty frame: an error reply, not silence (the client would hang)
    (b"bad method!\n#end#", "ProtocolError"),
])
def test_each_bad_request_gets_an_error_and_changes_nothing(raw, request_bytes, kind):
    c = raw()
    c.call("add", ["cup1 rdf:type Bottle"])
    before = snapshot(c)
    c.send(request_bytes)
    if kind is not None:
        reply = c.read()
        assert reply.status == "error" and reply.error_type == kind, reply
        assert reply.message and "\n" not in reply.message
    assert c.call("hello").status == "ok"  # the same connection goes on
    assert snapshot(c) == before


def test_request_over_one_mebibyte(raw):
    c, other = raw(), raw()
    c.call("add", ["cup1 rdf:type Bottle"])
    before = snapshot(c)
    huge = json.dumps(["big%d isOn t" % i for i in range(80000)]).encode()
    assert len(huge) > protocol.MAX_MESSAGE_BYTES
    c.send(b"add\n" + huge + b"\n#end#")
    reply = c.read()
    assert reply.status == "error" and reply.error_type == "RequestTooLarge"
    assert c.call("hello").status == "ok"  # connection survives, the rest of the frame was skipped
    assert other.call("hello").status == "ok"
    assert snapshot(c) == before


def test_internal_errors_are_replied_not_fatal(server, raw, monkeypatch):
    c = raw()

    def broken(*args, **kwargs):
        raise RuntimeError("boom")

    monkeypatch.setattr(server.kb, "about", broken)
    reply = c.call("about", "x")
    assert reply.status == "error" and reply.error_type == "InternalError" and "boom" in reply.message
    assert c.call("hello").status == "ok"


def test_client_leaving_mid_request(server, raw):
    c, other = raw(), raw()
    before = snapshot(other)
    c.send(b'add\n["half isOn t", "other isOn')  # never terminated
    c.close()
    assert other.call("hello").status == "ok"
    assert snapshot(other) == before


def test_client_killed_mid_request(server):
    """A separate client process is SIGKILLed while sending a large request."""
    other = Raw(server.port)
    before = snapshot(other)
    code = ("import socket,sys,time\n"
            "s=socket.create_connection(('127.0.0.1',%d))\n"
            "s.sendall(b'add\\n[' + b'\"k%%d isOn t\", ' * 5 %% (1,2,3,4,5))\n"
            "print('sent', flush=True)\n"
            "time.sleep(60)\n" % server.port)
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    try:
        assert proc.stdout.readline().strip() == "sent"
        proc.kill()
    finally:
        proc.wait()
    assert other.call("hello").status == "ok"
    assert snapshot(other) == before
    other.close()


# ------------------------------------------------------------------ concurrency
def test_twenty_concurrent_clients_lose_and_duplicate_nothing(server):
    n_clients, duration = 20, 3.0
    errors, added = [], [[] for _ in range(n_clients)]

    def client(i):
        try:
            kb = kb_client.connect(server.address, timeout=30)
            deadline, j = time.time() + duration, 0
            while time.time() < deadline:
                stmt = f"obj_{i}_{j} isOn table_{i}"
                kb.add([stmt])
                added[i].append(f"obj_{i}_{j}")
                rows = kb.find([f"?x isOn table_{i}"])  # read-your-writes, per client
                if len(rows) != len(added[i]):
                    errors.append(f"client {i}: {len(rows)} rows after {len(added[i])} adds")
                j += 1
            kb.close()
        except Exception as e:  # noqa: BLE001 - reported below
            errors.append(f"client {i}: {e!r}")

    threads = [threading.Thread(target=client, args=(i,)) for i in range(n_clients)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(60)
    assert not errors, errors[:5]
    check = kb_client.connect(server.address)
    rows = check.find(["?x isOn ?t"])
    expected = sorted(o for objs in added for o in objs)
    found = sorted(r["x"] for r in rows if r["t"].startswith("table_"))
    assert found == expected and len(set(found)) == len(found)
    assert sum(map(len, added)) > n_clients  # they did work
    check.close()


# ------------------------------------------------------------------ the process
def test_dialogs_kb_process_binds_localhost_logs_and_stops_cleanly():
    proc = start_dialogs_kb("--no-commonsense", "-v", MINI)
    try:
        listening = [c for c in _listening_sockets() if c[1] == proc.port]
        assert listening and all(addr == "127.0.0.1" for addr, _port in listening)  # local only
        c = Raw(proc.port)
        for method in ("hello", "models", "noSuchMethod"):
            c.call(method)
        c.close()
        time.sleep(0.2)
    finally:
        code = proc.stop(signal.SIGTERM)
    assert code == 0
    log = "".join(proc.stderr_lines)
    request_lines = [l for l in log.splitlines() if " -> " in l and "DEBUG" in l]
    assert len(request_lines) == 3 and "noSuchMethod -> UnknownMethod" in request_lines[-1]
    assert "Traceback" not in log


def test_dialogs_kb_stops_on_sigint_and_reports_port_in_use():
    proc = start_dialogs_kb("--no-commonsense", MINI)
    try:
        busy = subprocess.run([sys.executable, "-m", "kb_client.server", "--no-commonsense", "--port",
                               str(proc.port), MINI], capture_output=True, text=True, timeout=60)
        assert busy.returncode != 0 and "cannot listen" in busy.stderr and "Traceback" not in busy.stderr
    finally:
        assert proc.stop(signal.SIGINT) == 0


def _listening_sockets():
    """(address, port) of listening IPv4 TCP sockets, from /proc/net/tcp."""
    out = []
    with open("/proc/net/tcp") as f:
        next(f)
        for line in f:
            fields = line.split()
            local, state = fields[1], fields[3]
            if state == "0A":  # LISTEN
                hex_ip, hex_port = local.split(":")
                ip = socket.inet_ntoa(bytes.fromhex(hex_ip)[::-1])
                out.append((ip, int(hex_port, 16)))
    return out


def test_close_ends_the_connection_without_a_reply(raw):
    c, other = raw(), raw()
    c.send(protocol.encode_request("close"))
    with pytest.raises(ConnectionError):
        c.read()  # as knowledge_core: the server hangs up (pykb waits for exactly that)
    assert other.call("hello").status == "ok"


def test_clear_cancels_subscriptions_and_reset_restores_the_ontology(server, raw):
    c = raw()
    c.call("subscribe", ["?x isOn t"], False, None)
    assert c.call("clear").value is True
    assert not server.server.service.owner
    assert c.call("lookup", "Bottle").value == []  # clear() drops the ontologies...
    assert c.call("reset").value is True
    assert c.call("lookup", "Bottle").value == [["Bottle", "class"]]  # ...reset() brings them back


def pyoro_call(sock_file, method, *args):
    """A request exactly as pyoro 1.0 (oro-server's client) writes it, read back as it reads replies:
    ``str(arg)`` per line, ``#end#\\n``; then line by line until ``#end#``, values through ``eval``.
    (pyoro itself cannot run on Python 3: it select()s on a makefile('rw') object, which has no
    fileno, and uses ``basestring``.)"""
    sock_file.write("\n".join([method] + [str(a) for a in args]) + "\n#end#\n")
    sock_file.flush()
    status, values = sock_file.readline().rstrip("\n"), []
    while True:
        line = sock_file.readline().rstrip("\n")
        if line == "#end#":
            return status, values
        if line.lower() in ("true", "false"):
            values.append(line.lower() == "true")
        elif line:
            try:
                values.append(eval(line))  # noqa: S307 - pyoro's own decoding, on our test server
            except (SyntaxError, NameError):
                values.append(line)


def test_pyoro_wire_style(server):
    sock = socket.create_connection(("127.0.0.1", server.port), timeout=10)
    f = sock.makefile("rw")
    try:
        status, [names] = pyoro_call(f, "listSimpleMethods")
        assert status == "ok" and "findForAgent" in names
        assert pyoro_call(f, "add", ["po_cup rdf:type Bottle", "po_cup isOn po_table"]) == ("ok", [True])
        assert pyoro_call(f, "findForAgent", "myself", "?x", ["?x isAt po_table"]) == ("ok", [["po_cup"]])
        assert pyoro_call(f, "check", ["po_cup rdf:type Container"]) == ("ok", [True])
        assert pyoro_call(f, "lookupForAgent", "myself", "po_cup") == ("ok", [[["po_cup", "instance"]]])
        status, values = pyoro_call(f, "add", ["only two"])
        assert status == "error" and values[0] == "KbError" and "only two" in values[1]
    finally:
        f.close()
        sock.close()


def test_legacy_model_names_map_as_dialogs_1_names_them(raw):
    """Dialogs 1.0's get_model_mapping: 'default' -> default_model (the robot's), agent -> <agent>_model."""
    c = raw()
    c.call("add", ["cup1 rdf:type Bottle"])
    assert c.call("findForAgent", "default_model", "?x", ["?x rdf:type Bottle"]).value == ["cup1"]
    assert c.call("addForAgent", "human_model", ["cup2 rdf:type Bottle"]).value is True
    assert c.call("find", ["?x rdf:type Bottle"], None, ["human"]).value == [{"x": "cup2"}]
    assert c.call("revise", ["cup3 rdf:type Bottle"], {"method": "add", "models": ["human_model"]}).status == "ok"
    assert c.call("findForAgent", "human_model", "?x", ["?x rdf:type Bottle"]).value == ["cup2", "cup3"]
    assert c.call("discriminateForAgent", "human_model", ["cup2", "cup3"]).value == [[], []]
    assert "human" in c.call("listAgents").value
    assert c.call("findForAgent", "nobody_model", "?x", ["?x rdf:type Bottle"]).status == "error"
