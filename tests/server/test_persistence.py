"""The journal (issue 12, point 6): ``connect("embedded", persist=DIR)`` and ``dialogs-kb --persist DIR``
restore every acknowledged change, and nothing half-applied, even after SIGKILL."""

import os
import signal
import threading
import time

import pytest

import kb_client
from kb_client import KbError

from kbserver_helpers import MINI, start_dialogs_kb

pytestmark = pytest.mark.timeout(300)


def open_kb(path, **options):
    return kb_client.connect("embedded", ontologies=[MINI], commonsense=False, persist=str(path), **options)


def crash(kb):
    """Stop a KB as a dying process would: no snapshot, the journal just closed."""
    kb._journal.close()
    kb._journal = None
    kb.close()


def journal_files(path):
    return sorted(f for f in os.listdir(path) if f.startswith("journal-"))


def test_everything_written_comes_back(tmp_path):
    kb = open_kb(tmp_path)
    kb.add(["cup1 rdf:type Bottle", "cup1 isOn table1", "cup2 rdf:type Bottle"])
    kb.add(["bob likes tea"], models=["bob"])
    kb.addrules("likes(?a, ?b) -> knows(?a, ?b)", models=["bob"])
    kb.remove(["cup2 rdf:type Bottle"])
    kb.update(["cup1 isOn shelf1"])
    kb.add(["steam isOn cup1"], lifespan=0.5)
    kb.add(["note isOn cup1"], lifespan=600)
    kb.create_model("empty_one")
    kb.safe_add(["cup1 rdf:type Bottle"])
    crash(kb)  # no clean close: as if the process died
    kb = open_kb(tmp_path)
    try:
        assert kb.exist(["cup1 rdf:type Container", "cup1 isOn table1", "cup1 isOn shelf1"])
        assert not kb.exist(["cup2 rdf:type Bottle"])
        assert kb.exist(["bob knows tea"], models=["bob"])
        assert {"bob", "empty_one"} <= set(kb.models())
        kb.add(["bob likes coffee"], models=["bob"])
        assert kb.exist(["bob knows coffee"], models=["bob"])  # the rule came back too
        assert kb.exist(["note isOn cup1"])
        deadline = time.monotonic() + 5
        while kb.exist(["steam isOn cup1"]) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert not kb.exist(["steam isOn cup1"])  # its lifespan still runs
    finally:
        kb.close()


def test_a_clean_stop_leaves_a_snapshot_and_reset_and_clear_replay(tmp_path):
    kb = open_kb(tmp_path)
    kb.add(["cup1 rdf:type Bottle"], models=["bob"])
    kb.close()
    assert "snapshot.pickle" in os.listdir(tmp_path)
    kb = open_kb(tmp_path)
    assert kb.exist(["cup1 rdf:type Container"], models=["bob"])
    kb.reset()
    kb.add(["cup3 rdf:type Bottle"])
    crash(kb)
    kb = open_kb(tmp_path)
    try:
        assert "bob" not in kb.models() and kb.exist(["cup3 rdf:type Bottle"])
        kb.clear()
        kb.add(["a b c"])
    finally:
        kb.close()
    kb = open_kb(tmp_path)
    try:
        assert kb.find(["?s ?p ?o"]) == [{"s": "a", "p": "b", "o": "c"}]  # no ontology after clear
    finally:
        kb.close()


def test_snapshots_are_taken_and_old_journals_dropped(tmp_path):
    kb = open_kb(tmp_path)
    kb._journal.snapshot_every = 50
    for i in range(120):
        kb.add([f"o{i} rdf:type Bottle"])
    assert "snapshot.pickle" in os.listdir(tmp_path) and len(journal_files(tmp_path)) == 1
    crash(kb)
    kb = open_kb(tmp_path)
    try:
        assert len(kb.find(["?x rdf:type Container"])) == 120
    finally:
        kb.close()


def test_a_torn_last_line_is_dropped_whole(tmp_path):
    kb = open_kb(tmp_path)
    kb.add(["cup1 rdf:type Bottle"])
    kb.add(["cup2 rdf:type Bottle", "cup2 isOn table1"])
    name = os.path.join(tmp_path, journal_files(tmp_path)[-1])
    crash(kb)
    with open(name, "rb+") as f:  # a crash in the middle of writing the last line
        data = f.read()
        f.seek(0)
        f.truncate()
        f.write(data[:-20])
    kb = open_kb(tmp_path)
    try:
        assert kb.exist(["cup1 rdf:type Bottle"])
        assert not kb.exist(["cup2 rdf:type Bottle"]) and not kb.exist(["cup2 isOn table1"])
    finally:
        kb.close()


def test_one_directory_one_kb(tmp_path):
    kb = open_kb(tmp_path)
    try:
        with pytest.raises(KbError, match="in use"):
            open_kb(tmp_path)
    finally:
        kb.close()
    open_kb(tmp_path).close()  # free again


@pytest.mark.slow
def test_sigkill_during_10000_acknowledged_writes_from_4_clients(tmp_path):
    """Each write is two statements; the server is killed after 10,000 acknowledged writes, in the
    middle of a stream of 16,000."""
    proc = start_dialogs_kb("--no-commonsense", "--persist", str(tmp_path), MINI)
    acked = [[] for _ in range(4)]
    killed = threading.Event()

    def writer(k):
        kb = kb_client.connect(proc.address, timeout=30)
        try:
            for i in range(4000):
                kb.add([f"w{k}_{i} rdf:type Bottle", f"w{k}_{i} hasIndex {i}"])
                acked[k].append(i)
        except KbError:
            assert killed.is_set()  # only the kill may stop a writer
        finally:
            kb._closed = True  # the server is gone: nothing to say goodbye to

    threads = [threading.Thread(target=writer, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    deadline = time.monotonic() + 120
    while sum(map(len, acked)) < 10000 and time.monotonic() < deadline:
        time.sleep(0.01)
    killed.set()
    proc.proc.send_signal(signal.SIGKILL)
    proc.proc.wait(30)
    for t in threads:
        t.join(60)
    total = sum(map(len, acked))
    assert 10000 <= total < 16000, total
    proc = start_dialogs_kb("--no-commonsense", "--persist", str(tmp_path), MINI)
    kb = kb_client.connect(proc.address, timeout=60)
    try:
        types = {r["x"] for r in kb.find(["?x rdf:type Bottle"])}
        indexes = {r["x"] for r in kb.find(["?x hasIndex ?i"])}
        for k in range(4):
            for i in acked[k]:
                assert f"w{k}_{i}" in types and f"w{k}_{i}" in indexes
        assert types == indexes  # nothing half-applied
        assert len(types) - total <= 4  # at most one write per client done but not yet acknowledged
    finally:
        kb.close()
        assert proc.stop() == 0
