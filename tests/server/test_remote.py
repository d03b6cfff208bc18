"""RemoteKB's own duties: clear connection errors, timeouts, reconnection, event thread, thread safety."""

import socket
import threading
import time

import pytest

import kb_client
from kb_client import KbError
from kb_client.remote import RemoteKB

from kbserver_helpers import server, remote  # noqa: F401 - fixtures
from kbserver_helpers import MINI, start_dialogs_kb

pytestmark = pytest.mark.timeout(120)


def test_connect_returns_a_remote_kb(server):
    kb = kb_client.connect(server.address)
    assert isinstance(kb, RemoteKB) and isinstance(kb, kb_client.KB)
    assert "dialogs-kb" in kb.hello()
    embedded = kb_client.connect("embedded", commonsense=False)
    assert kb.methods() == embedded.methods()  # exactly the same Python API
    embedded.close()
    kb.close()


def test_connection_refused_is_a_clear_error():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]  # nobody listens there once closed
    started = time.time()
    with pytest.raises(KbError, match=rf"cannot connect to the knowledge base at 127.0.0.1:{port}.*running"):
        kb_client.connect(f"127.0.0.1:{port}")
    assert time.time() - started < 5


def test_silent_server_gives_a_read_timeout():
    with socket.socket() as listener:
        listener.bind(("127.0.0.1", 0))
        listener.listen(1)
        port = listener.getsockname()[1]
        with pytest.raises(KbError, match=r"no reply .* within 0.5 s"):
            RemoteKB("127.0.0.1", port, timeout=0.5)


def test_connect_timeout():
    listener = socket.socket()
    listener.bind(("127.0.0.1", 0))
    listener.listen(0)
    port = listener.getsockname()[1]
    fillers = []
    try:
        for _ in range(8):  # fill the accept backlog: further connection attempts hang
            f = socket.socket()
            f.setblocking(False)
            f.connect_ex(("127.0.0.1", port))
            fillers.append(f)
        time.sleep(0.2)
        started = time.time()
        with pytest.raises(KbError, match=r"cannot connect|no reply"):
            RemoteKB("127.0.0.1", port, connect_timeout=0.5, timeout=0.5)
        assert time.time() - started < 5
    finally:
        for f in fillers:
            f.close()
        listener.close()


def test_server_vanishing_during_a_request():
    with socket.socket() as listener:
        listener.bind(("127.0.0.1", 0))
        listener.listen(1)
        port = listener.getsockname()[1]

        def fake_server():
            conn, _ = listener.accept()
            conn.recv(100)
            conn.sendall(b'ok\n"fake dialogs-kb"\n#end#')
            conn.recv(100)  # the next request... and then nothing but a hang-up
            conn.close()

        t = threading.Thread(target=fake_server)
        t.start()
        kb = RemoteKB("127.0.0.1", port, timeout=10)
        with pytest.raises(KbError, match="lost during <find>"):
            kb.find(["?x isOn t"])
        t.join()
        kb.close()


def test_events_arrive_on_the_clients_own_thread(remote):
    got = []
    done = threading.Event()

    def callback(bindings):
        got.append((threading.current_thread().name, bindings))
        done.set()

    remote.subscribe(["?x isOn table1"], callback)
    remote.add(["cup1 isOn table1"])
    assert done.wait(5)
    name, bindings = got[0]
    assert bindings == [{"x": "cup1"}] and name != threading.main_thread().name


def test_one_shot_and_polled_events(remote):
    evt = remote.subscribe(["?x isOn table2"], one_shot=True)
    remote.add(["a isOn table2"])
    assert remote.events.get(timeout=5) == (evt, [{"x": "a"}])
    remote.add(["b isOn table2"])
    time.sleep(0.3)
    assert remote.events.empty()
    assert remote.unsubscribe(evt) is False  # ended by its first delivery


def test_callbacks_may_call_the_kb(remote):
    seen = []
    done = threading.Event()

    def callback(bindings):
        seen.append(remote.find(["?x isAt table3"]))  # re-entrant use from the event thread
        done.set()

    remote.subscribe(["?x isOn table3"], callback)
    remote.add(["cup9 isOn table3"])
    assert done.wait(5) and seen == [[{"x": "cup9"}]]


def test_shared_between_threads(remote):
    errors = []

    def worker(i):
        try:
            for j in range(40):
                remote.add([f"t{i}_{j} isOn table_{i}"])
                assert len(remote.find([f"?x isOn table_{i}"])) == j + 1
        except Exception as e:  # noqa: BLE001
            errors.append(repr(e))

    threads = [threading.Thread(target=worker, args=(i,)) for i in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(60)
    assert not errors, errors[:3]
    assert len(remote.find(["?x isOn ?t"])) == 8 * 40


def test_reconnects_and_resubscribes_after_a_server_restart():
    first = start_dialogs_kb("--no-commonsense", MINI)
    port = first.port
    kb = kb_client.connect(f"127.0.0.1:{port}", timeout=30)
    got = []
    try:
        kb.subscribe(["?x isOn table1"], got.append)
        kb.add(["before isOn table1"])
        deadline = time.time() + 5
        while not got and time.time() < deadline:
            time.sleep(0.02)
        assert got == [[{"x": "before"}]]
        assert first.stop() == 0
        with pytest.raises(KbError):
            kb.find(["?x isOn ?y"])  # server down: a clear error, not a hang
        second = start_dialogs_kb("--no-commonsense", MINI, port=port)
        try:
            assert kb.find(["?x isOn ?y"]) == []  # reconnected to the fresh server
            kb.add(["after isOn table1"])
            deadline = time.time() + 5
            while len(got) < 2 and time.time() < deadline:
                time.sleep(0.02)
            assert got[1:] == [[{"x": "after"}]]  # the subscription was re-registered
        finally:
            kb.close()
            assert second.stop() == 0
    finally:
        first.stop()


def test_closed_client_refuses_calls(server):
    kb = kb_client.connect(server.address)
    kb.close()
    kb.close()
    with pytest.raises(KbError, match="closed"):
        kb.add(["a isOn b"])


def test_large_writes_are_chunked_but_stay_all_or_nothing(remote):
    stmts = [f"bulk_{i} isOn bulk_table" for i in range(36000)]  # about 1.1 MB: over one request
    assert remote.add(stmts) is True
    assert len(remote.find(["?x isOn bulk_table"])) == 36000
    bad = [f"bad_{i} isOn bulk_shelf" for i in range(36000)] + ["only two"]
    with pytest.raises(KbError, match="only two"):
        remote.add(bad)
    assert remote.find(["?x isOn bulk_shelf"]) == []  # nothing of the failed call was applied
