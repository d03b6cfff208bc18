"""dialogs-kb as attack surface (issue 12, points 1, 3 and 5), on loopback only: files, network, HTTP,
token, read-only clients, connection limit, text and framing. Each test failed before its fix."""

import socket
import subprocess
import sys
import time

import pytest

import kb as kb_module  # pykb, a test dependency: missing, these tests fail rather than skip

import kb_client
from kb_client import KbError, protocol
from kb_client.access import Policy
from kb_client.server import ServerThread

from kbserver_helpers import MINI, Raw, raw, server, start_dialogs_kb  # noqa: F401 - fixtures


pytestmark = pytest.mark.timeout(120)
TOKEN = "s3cret-token-for-tests-only"


@pytest.fixture
def served():
    """``served(policy=..., **kb_options)`` -> a running ServerThread, stopped afterwards."""
    started = []

    def start(policy=None, max_connections=64, **options):
        kb = kb_client.connect("embedded", ontologies=[MINI], commonsense=False, **options)
        srv = ServerThread(kb, policy=policy, max_connections=max_connections).start()
        started.append(srv)
        return srv

    yield start
    for srv in started:
        srv.stop()


# ------------------------------------------------------------------ files
def test_without_data_dir_load_and_save_are_refused(raw, tmp_path):
    c = raw()
    target = tmp_path / "victim.txt"
    target.write_text("precious\n")
    for reply in (c.call("save", str(target)), c.call("save"), c.call("load", "/etc/passwd")):
        assert reply.status == "error" and "file access is disabled" in reply.message
    assert target.read_text() == "precious\n"


def test_files_stay_under_the_data_dir(served, tmp_path):
    data, outside = tmp_path / "data", tmp_path / "outside"
    data.mkdir(), outside.mkdir()
    secret = outside / "secret.ttl"
    secret.write_text("root:x:0:0:root:/root:/bin/bash\n")
    (data / "link.ttl").symlink_to(secret)
    srv = served(Policy(data_dirs=(str(data),)))
    c = Raw(srv.port)
    try:
        assert c.call("add", ["cup1 rdf:type Bottle"]).value is True
        assert c.call("save", "scene.ttl").value is True and (data / "scene.ttl").exists()
        assert c.call("load", "scene.ttl").value is True
        for path in (str(secret), "../outside/secret.ttl", "link.ttl", "/etc/passwd", str(data)):
            reply = c.call("load", path)
            assert reply.status == "error" and "outside the data directories" in reply.message, path
            assert c.call("save", path).status == "error"
        assert secret.read_text().startswith("root:")
        (data / "notrdf.ttl").write_text("root:x:0:0:root:/root:/bin/bash\n")
        reply = c.call("load", "notrdf.ttl")
        assert reply.status == "error" and "/bin/bash" not in reply.message  # contents never quoted
    finally:
        c.close()


# ------------------------------------------------------------------ network and HTTP
def test_sparql_service_sends_nothing(raw):
    listener = socket.create_server(("127.0.0.1", 0))
    listener.settimeout(0.5)
    port = listener.getsockname()[1]
    c = raw()
    try:
        for query in (f"SELECT * WHERE {{ SERVICE <http://127.0.0.1:{port}/q> {{ ?s ?p ?o }} }}",
                      f"SELECT * FROM <http://127.0.0.1:{port}/g.ttl> WHERE {{ ?s ?p ?o }}"):
            reply = c.call("sparql", query)
            assert reply.status == "error" and "not allowed" in reply.message
        with pytest.raises(socket.timeout):
            listener.accept()  # nobody called
    finally:
        listener.close()


def test_an_http_request_is_refused_and_not_executed(server):
    body = protocol.encode_request("add", ["web_page rdf:type Bottle"])
    request = (b"POST / HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: text/plain\r\n"
               b"Content-Length: %d\r\n\r\n" % len(body)) + body
    with socket.create_connection(("127.0.0.1", server.port), timeout=10) as s:
        s.sendall(request)
        answer = b""
        while True:
            chunk = s.recv(4096)
            if not chunk:
                break  # the server hung up
            answer += chunk
    assert answer.startswith(b"HTTP/1.1 400")
    assert not server.kb.exist(["web_page rdf:type Bottle"])


# ------------------------------------------------------------------ token and read-only
def test_off_loopback_needs_a_token_file(tmp_path):
    done = subprocess.run([sys.executable, "-m", "kb_client.server", "--host", "0.0.0.0", "--port", "0",
                           "--no-commonsense", MINI], capture_output=True, text=True, timeout=60)
    assert done.returncode == 2 and "--token-file" in done.stderr and "Traceback" not in done.stderr
    short = tmp_path / "short"
    short.write_text("abc\n")
    done = subprocess.run([sys.executable, "-m", "kb_client.server", "--token-file", str(short), "--port", "0",
                           "--no-commonsense", MINI], capture_output=True, text=True, timeout=60)
    assert done.returncode == 2 and "too short" in done.stderr


def test_token_first(served):
    srv = served(Policy(token=TOKEN))
    c = Raw(srv.port)
    assert c.call("methods").status == "ok"  # pykb asks for them when it connects
    refused = c.call("add", ["cup1 rdf:type Bottle"])
    assert refused.status == "error" and refused.error_type == "Refused"
    assert c.call("find", ["?x ?p ?o"]).status == "error"
    assert c.call("auth", TOKEN).value is True
    assert c.call("add", ["cup1 rdf:type Bottle"]).value is True
    c.close()
    wrong = Raw(srv.port)
    assert wrong.call("auth", "not-the-token").error_type == "AuthenticationFailed"
    with pytest.raises(ConnectionError):
        wrong.call("hello")  # hung up
    kb = kb_client.connect(srv.address, token=TOKEN)
    try:
        assert kb.exist(["cup1 rdf:type Container"])
    finally:
        kb.close()
    with pytest.raises(KbError, match="token"):
        kb_client.connect(srv.address).find(["?x ?p ?o"])


def test_the_token_file_from_the_environment(served, tmp_path, monkeypatch):
    srv = served(Policy(token=TOKEN))
    path = tmp_path / "token"
    path.write_text(TOKEN + "\n")
    monkeypatch.setenv("DIALOGS_KB_TOKEN_FILE", str(path))
    kb = kb_client.connect(srv.address)  # as `dialogs chat --kb HOST:PORT` does
    try:
        assert kb.add(["cup1 rdf:type Bottle"]) is True
    finally:
        kb.close()


def test_pykb_recipe_with_a_token(served):
    srv = served(Policy(token=TOKEN))
    client = kb_module.KB("127.0.0.1", srv.port)  # the recipe of kb_client/README.md
    try:
        client.auth(TOKEN)
        client += ["pk_cup rdf:type Bottle"]
        assert client.exist(["pk_cup rdf:type Container"])
    finally:
        client.close()


def test_read_only_clients(served):
    srv = served(Policy(token=TOKEN, allow_read_only=True))
    viewer, writer = Raw(srv.port), Raw(srv.port)
    writer.call("auth", TOKEN)
    writer.call("add", ["cup1 rdf:type Bottle"])
    assert viewer.call("find", ["?x rdf:type Container"]).value == [{"x": "cup1"}]
    assert viewer.call("subscribe", ["?x isOn t1"]).status == "ok"
    for method, args in (("add", (["x rdf:type Bottle"],)), ("clear", ()), ("remove", (["cup1 rdf:type Bottle"],)),
                         ("save", ("x.ttl",)), ("addForAgent", ("bob", ["a b c"]))):
        reply = viewer.call(method, *args)
        assert reply.status == "error" and reply.error_type == "Refused", method
    assert viewer.call("find", ["?x rdf:type Container"]).value == [{"x": "cup1"}]
    viewer.close(), writer.close()


# ------------------------------------------------------------------ connections
def test_connection_limit(served):
    srv = served(max_connections=3)
    clients = [Raw(srv.port) for _ in range(3)]
    for c in clients:
        assert c.call("hello").status == "ok"
    extra = Raw(srv.port)
    reply = extra.read()
    assert reply.status == "error" and reply.error_type == "TooManyConnections"
    clients.pop().close()
    time.sleep(0.3)
    again = Raw(srv.port)
    assert again.call("hello").status == "ok"
    for c in clients + [again]:
        c.close()


# ------------------------------------------------------------------ text and framing
def test_a_lone_surrogate_is_refused_and_harms_no_one(raw):
    c, other = raw(), raw()
    c.send(b'add\n["cup1 rdfs:label \\"bad \\ud800\\""]\n#end#')
    reply = c.read()
    assert reply.status == "error" and reply.error_type == "InvalidText"
    c.call("add", ['cup1 rdfs:label "good"'])
    assert other.call("find", ["cup1 rdfs:label ?l"]).value == [{"l": "good"}]


def test_the_delimiter_inside_a_literal_keeps_pykb_in_step(server):
    client = kb_module.KB("127.0.0.1", server.port)
    try:
        client += ['pk_note rdfs:label "before #end# after"']
        assert client.find(["pk_note rdfs:label ?l"]) == [{"l": "before #end# after"}]
        assert "dialogs-kb" in client.hello()  # the connection did not desynchronise
        assert client.exist(["pk_note rdfs:label ?l"])
    finally:
        client.close()


@pytest.mark.parametrize("request_bytes, kind", [
    (b"#end#", "ProtocolError"),                                        # empty frame: the client would hang
    (b"add\n[\"a b c\"]\nnull\n1" + b"0" * 400 + b"\n#end#", "KbError"),  # lifespan=10**400: InternalError before
    (b"add\n" + b"[" * 5000 + b"]" * 5000 + b"\n#end#", "InvalidJSON"),  # deep JSON: InternalError before
    (b"add\n[\"a b " + b"7" * 5000 + b"\"]\n#end#", None),              # a 5,000-digit number is fine
])
def test_odd_requests_get_a_client_error(raw, request_bytes, kind):
    c = raw()
    c.send(request_bytes)
    reply = c.read()
    if kind is None:
        assert reply.status == "ok"
    else:
        assert reply.status == "error" and reply.error_type == kind, reply
    assert c.call("hello").status == "ok"


# ------------------------------------------------------------------ the command line (issue 13)
def test_version_log_level_and_exit_codes():
    done = subprocess.run([sys.executable, "-m", "kb_client.server", "--version"], capture_output=True,
                          text=True, timeout=60)
    assert done.returncode == 0 and done.stdout.startswith("dialogs-kb ")
    done = subprocess.run([sys.executable, "-m", "kb_client.server", "--help"], capture_output=True,
                          text=True, timeout=60)
    assert "exit codes" in done.stdout and "port is busy" in done.stdout
    proc = start_dialogs_kb("--no-commonsense", "--log-level", "warning", MINI)
    try:
        start = time.monotonic()
        busy = subprocess.run([sys.executable, "-m", "kb_client.server", "--port", str(proc.port)],
                              capture_output=True, text=True, timeout=60)  # with the common-sense ontology
        assert busy.returncode == 1
        assert busy.stderr.strip().count("\n") == 0 and "cannot listen" in busy.stderr
        assert time.monotonic() - start < 20  # refused before loading anything
    finally:
        assert proc.stop() == 0


def test_a_sparql_cross_join_blocks_no_one(served):
    srv = served(query_timeout=1.0)
    writer = Raw(srv.port)
    writer.call("add", [f"o{i} rdf:type Bottle" for i in range(300)])
    slow, other = Raw(srv.port, timeout=30), Raw(srv.port)
    slow.send(protocol.encode_request(
        "sparql", "SELECT (COUNT(*) AS ?n) WHERE { ?a a :Bottle . ?b a :Bottle . ?c a :Bottle }"))
    time.sleep(0.2)
    start = time.monotonic()
    assert other.call("find", ["o1 rdf:type ?c"]).status == "ok"  # the single KB worker was free
    assert time.monotonic() - start < 0.5
    reply = slow.read()
    assert reply.status == "error" and "took too long" in reply.message
    for c in (writer, slow, other):
        c.close()
