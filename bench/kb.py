"""Benchmark of the knowledge base (issue 2, section 5): prints one table row per scene size.

Workload: the common-sense ontology, a scene of N objects with 4 facts each
(type, isOn a table, colour, label) in the robot's model, and 3 humans whose
agent models each hold a third of the scene. Measures bulk load, add-one-fact
-> first find that sees its inferred consequence, a 2-pattern find needing
inference, lookup by label, event delivery latency and resident memory.

``run_workload(kb, n)`` takes any KB object (embedded or remote).

Then agent models (issue 12, point 3): the memory and time of 1,000 agent models each given
50 statements (as many speakers telling the robot about the scene), in a KB of their own.

Then the journal (``persist=DIR``): acknowledgement latency of one write (fsync'ed),
and start-up after 100,000 journaled statements (goal < 5 s), against pyoxigraph's
RocksDB store holding the same statements (``--no-journal`` skips this part).
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
import tempfile
import threading
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

import kb_client  # noqa: E402

CLASSES = ["Bottle", "Cup", "Book", "Box", "Plate", "Banana", "Apple", "Mug"]
COLORS = ["red", "green", "blue", "yellow", "black", "white", "orange", "grey"]
HUMANS = ["human_1", "human_2", "human_3"]


def scene(n: int, first: int = 0, stride: int = 1) -> list:
    """4 facts for each object i in range(first, n, stride)."""
    n_tables = max(1, n // 10)
    stmts = []
    for i in range(first, n, stride):
        o = f"obj_{i}"
        stmts += [f"{o} rdf:type {CLASSES[i % len(CLASSES)]}",
                  f"{o} isOn table_{i % n_tables}",
                  f"{o} hasColor {COLORS[i % len(COLORS)]}",
                  f'{o} rdfs:label "thing {i}"']
    return stmts


def rss_mib() -> float:
    """Resident memory of this process (MiB), from /proc or getrusage."""
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024
    except OSError:
        pass
    import resource
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def pct(values, q):
    values = sorted(values)
    return values[min(len(values) - 1, int(round(q * (len(values) - 1))))] * 1000


def run_workload(kb, n: int, repeats: int = 200) -> dict:
    """Run the section-5 workload on a fresh ``kb`` and return the metrics (ms, s for load, MiB)."""
    res = {"n": n}
    n_tables = max(1, n // 10)
    t0 = time.perf_counter()
    kb.add([f"{h} rdf:type Human" for h in HUMANS] + [f"table_{k} rdf:type Table" for k in range(n_tables)])
    kb.add(scene(n))
    for j, h in enumerate(HUMANS):
        kb.add(scene(n, j, 3), models=[h])
    res["load_s"] = time.perf_counter() - t0
    assert set(HUMANS) <= set(kb.models()), "agent models were not created"

    # add one fact -> first find that sees its inferred consequence (isOn => isAt, domain => Location)
    lat = []
    for i in range(repeats):
        table = f"table_{i % n_tables}"
        obj = f"new_{n}_{i}"
        t = time.perf_counter()
        kb.add([f"{obj} isOn {table}"])
        rows = kb.find([f"?x isAt {table}", "?x rdf:type Location"])
        lat.append(time.perf_counter() - t)
        assert {"x": obj} in rows, "inferred consequence not visible"
    res["add_p50"], res["add_p95"] = pct(lat, .5), pct(lat, .95)

    lat, total = [], 0
    for i in range(repeats):
        table = f"table_{(i * 7) % n_tables}"
        t = time.perf_counter()
        rows = kb.find(["?x rdf:type Container", f"?x isAt {table}"])
        lat.append(time.perf_counter() - t)
        total += len(rows)
    assert total, "the 2-pattern find found nothing"
    res["find_p50"], res["find_p95"] = pct(lat, .5), pct(lat, .95)

    lat = []
    for i in range(repeats):
        t = time.perf_counter()
        found = kb.lookup(f"thing {(i * 13) % n}")
        lat.append(time.perf_counter() - t)
        assert found, "lookup found nothing"
    res["lookup_p50"] = pct(lat, .5)

    got = threading.Event()
    stamp = {}

    def on_event(bindings):
        stamp["t"] = time.perf_counter()
        got.set()

    eid = kb.subscribe(["?x rdf:type Container", "?x isAt shelf_1"], on_event)
    lat = []
    for i in range(50):
        got.clear()
        t = time.perf_counter()
        kb.add([f"evt_{n}_{i} rdf:type Bottle", f"evt_{n}_{i} isOn shelf_1"])
        if not got.wait(2):
            raise RuntimeError("event not delivered within 2 s")
        lat.append(stamp["t"] - t)
    kb.unsubscribe(eid)
    res["event_p50"], res["event_p95"] = pct(lat, .5), pct(lat, .95)
    res["rss_mib"] = rss_mib()
    return res


HEADER = ("%8s %9s %10s %10s %10s %10s %10s %10s %10s %9s" %
          ("N", "load s", "add p50", "add p95", "find p50", "find p95", "lookup", "event p50",
           "event p95", "RSS MiB"))


def row(r: dict) -> str:
    return ("%8d %9.2f %10.3f %10.3f %10.3f %10.3f %10.3f %10.3f %10.3f %9.0f" %
            (r["n"], r["load_s"], r["add_p50"], r["add_p95"], r["find_p50"], r["find_p95"],
             r["lookup_p50"], r["event_p50"], r["event_p95"], r["rss_mib"]))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="1000,10000", help="comma-separated scene sizes")
    ap.add_argument("--repeats", type=int, default=200)
    ap.add_argument("--remote", action="store_true",
                    help="run the workload through RemoteKB against a dialogs-kb server it starts")
    ap.add_argument("--peer", action="store_true",
                    help="also run it against a knowledge_core 2.8.10 server and print the ratios")
    ap.add_argument("--peer-repeats", type=int, default=30, help="repeats for the (slow) peer")
    ap.add_argument("--peer-sizes", default="1000", help="scene sizes also run on the peer")
    ap.add_argument("--agents", type=int, default=1000, help="agent models for the memory row (0: skip it)")
    ap.add_argument("--no-journal", action="store_true", help="skip the journal / pyoxigraph measurements")
    ap.add_argument("--journal-statements", type=int, default=100_000)
    args = ap.parse_args(argv)
    if args.remote or args.peer:
        return remote_main(args)
    print("embedded KB (times in ms unless noted; goals at N=1000: add p50<=2, find p50<=1, "
          "lookup<=0.2, event<=20; N=10000: add p50<=10, RSS<=1024 MiB)")
    print(HEADER)
    for n in (int(x) for x in args.sizes.split(",")):
        kb = kb_client.connect("embedded")
        try:
            print(row(run_workload(kb, n, args.repeats)), flush=True)
        finally:
            kb.close()
    if args.agents:
        agents_main(args.agents)
    if not args.no_journal:
        journal_main(args.journal_statements)
    return 0


# ---------------------------------------------------------------- agent models (issue 12, point 3)
def agent_statements(agent: int, own_objects: bool, n: int = 50) -> list:
    """n statements an agent's model is given: about the scene's objects, or about objects of its own."""
    if not own_objects:
        return scene(n // 4 + 1)[:n]
    return [s.replace("obj_", f"obj_{agent}_") for s in scene(n // 4 + 1)[:n]]


def agent_models(n_models: int, own_objects: bool) -> dict:
    """Create ``n_models`` agent models (50 statements each) in a fresh KB: RSS growth (MiB), per model
    (KiB), time per model (ms); then RSS once they are all removed."""
    import gc
    kb = kb_client.connect("embedded")
    try:
        kb.add(scene(13) + [f"human_{i} rdf:type Human" for i in range(3)])   # the robot's scene
        kb.add(agent_statements(-1, own_objects), models=["warm_up"])
        gc.collect()
        before = rss_mib()
        t = time.perf_counter()
        for i in range(n_models):
            kb.add(agent_statements(i, own_objects), models=[f"agent_{i}"])
        elapsed = time.perf_counter() - t
        gc.collect()
        after = rss_mib()
        for i in range(n_models):
            kb.remove_model(f"agent_{i}")
        gc.collect()
        return {"growth": after - before, "per_model": (after - before) * 1024 / n_models,
                "ms": elapsed * 1000 / n_models, "removed": rss_mib() - before}
    finally:
        kb.close()


def agents_main(n_models: int) -> None:
    """Print the agent-model rows."""
    print(f"\n{n_models:,} agent models given 50 statements each (RSS of this process; "
          "each model is layered over the ontologies' closure, which they share)")
    print("%34s %11s %12s %10s %16s" % ("statements", "RSS MiB", "KiB / model", "ms / model",
                                        "MiB once removed"))
    for own, name in ((False, "about the scene's objects"), (True, "about objects of its own")):
        r = agent_models(n_models, own)
        print("%34s %11.1f %12.1f %10.2f %16.1f" % (name, r["growth"], r["per_model"], r["ms"], r["removed"]),
              flush=True)


# ---------------------------------------------------------------- the journal (issue 12, point 6)
def _ack_latency(write, repeats: int = 200) -> tuple:
    """p50 / p95 (ms) of ``write(i)``, one acknowledged 4-statement write each."""
    lat = []
    for i in range(repeats):
        t = time.perf_counter()
        write(i)
        lat.append(time.perf_counter() - t)
    return pct(lat, .5), pct(lat, .95)


def _timed(fn):
    t = time.perf_counter()
    value = fn()
    return time.perf_counter() - t, value


def journal_ours(n_statements: int, where: str) -> dict:
    """Our journal: fill, then restart as after a crash (no clean close) and after a clean stop."""
    path = tempfile.mkdtemp(prefix="journal-bench-", dir=where)
    try:
        kb = kb_client.connect("embedded", persist=path)
        res = {}
        res["ack_p50"], res["ack_p95"] = _ack_latency(lambda i: kb.add(scene(i + 1, i)))
        stmts = scene(n_statements // 4, 200)
        res["fill_s"], _ = _timed(lambda: [kb.add(stmts[i:i + 100]) for i in range(0, len(stmts), 100)])
        kb._journal.close()          # a crash: no snapshot at exit, the journal just stops
        kb._journal = None
        kb.close()
        res["restart_crash_s"], kb = _timed(lambda: kb_client.connect("embedded", persist=path))
        assert kb.exist([stmts[-1]]), "the last write did not come back"
        kb.close()
        res["restart_clean_s"], kb = _timed(lambda: kb_client.connect("embedded", persist=path))
        kb.close()
        res["disk_mib"] = sum(os.path.getsize(os.path.join(path, f)) for f in os.listdir(path)) / 2 ** 20
        return res
    finally:
        shutil.rmtree(path, ignore_errors=True)


def journal_oxigraph(n_statements: int, where: str) -> dict:
    """pyoxigraph's RocksDB store for the asserted triples: the same writes, and a start-up that reads
    them back and rebuilds the closure (the reasoner's work) into an embedded KB."""
    import pyoxigraph as ox
    from kb_client.terms import expand, parse_statement, shorten_iri
    path = tempfile.mkdtemp(prefix="journal-bench-", dir=where)

    def node(t):
        if t[0] == '"':
            from kb_client.terms import split_literal
            lexical, lang, dtype = split_literal(t)
            return ox.Literal(lexical, language=lang, datatype=ox.NamedNode(expand(dtype)) if dtype else None)
        return ox.NamedNode(expand(t))

    def quads(stmts):
        return [ox.Quad(*(node(x) for x in parse_statement(s)), ox.DefaultGraph()) for s in stmts]

    try:
        store = ox.Store(path)
        res = {}

        def write(i):
            store.extend(quads(scene(i + 1, i)))
            store.flush()
        res["ack_p50"], res["ack_p95"] = _ack_latency(write)
        stmts = scene(n_statements // 4, 200)
        res["fill_s"], _ = _timed(lambda: [(store.extend(quads(stmts[i:i + 100])), store.flush())
                                           for i in range(0, len(stmts), 100)])
        del store

        def restart():
            st = ox.Store(path)
            triples = []
            for q in st.quads_for_pattern(None, None, None, None):
                terms = []
                for x in (q.subject, q.predicate, q.object):
                    if isinstance(x, ox.Literal):
                        from kb_client.terms import make_literal
                        dt = shorten_iri(x.datatype.value) if x.datatype is not None else None
                        terms.append(make_literal(x.value, lang=x.language, datatype=dt))
                    else:
                        terms.append(shorten_iri(x.value))
                triples.append(tuple(terms))
            kb = kb_client.connect("embedded")
            kb._models["myself"].assert_triples(triples)   # the closure, rebuilt
            return kb
        res["restart_crash_s"], kb = _timed(restart)
        kb.close()
        res["restart_clean_s"] = res["restart_crash_s"]
        res["disk_mib"] = sum(os.path.getsize(os.path.join(dp, f)) for dp, _, fs in os.walk(path) for f in fs) / 2 ** 20
        return res
    finally:
        shutil.rmtree(path, ignore_errors=True)


def journal_main(n_statements: int) -> None:
    """Print the journal rows: ours and pyoxigraph's."""
    where = os.path.dirname(os.path.abspath(__file__))  # the project's disk, not a tmpfs
    print(f"\npersistence, {n_statements:,} statements (ms unless noted; goal: restart < 5 s)")
    print("%16s %9s %9s %9s %14s %14s %9s" % ("store", "ack p50", "ack p95", "fill s", "restart crash s",
                                             "restart clean s", "disk MiB"))
    rows = [("journal (ours)", journal_ours)]
    try:
        import pyoxigraph  # noqa: F401
        rows.append(("pyoxigraph", journal_oxigraph))
    except ImportError:
        print("(pyoxigraph is not installed: pip install pyoxigraph for the comparison)")
    for name, fn in rows:
        r = fn(n_statements, where)
        print("%16s %9.2f %9.2f %9.1f %14.2f %14.2f %9.1f" % (name, r["ack_p50"], r["ack_p95"], r["fill_s"],
                                                          r["restart_crash_s"], r["restart_clean_s"],
                                                          r["disk_mib"]), flush=True)


# ---------------------------------------------------------------- remote and peer (issue 3)
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def start_server(argv: list, marker: str):
    """Start a KB server subprocess; return (process, port) once it prints its ready line."""
    import subprocess
    proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, cwd=ROOT)
    for line in proc.stdout:
        if marker in line:
            return proc, int(line.split(marker, 1)[1].split()[0].rsplit(":", 1)[-1])
    raise RuntimeError(f"{argv[:3]} did not start")


def stop_server(proc) -> float:
    """Server's resident memory (MiB), then SIGTERM and wait."""
    try:
        with open(f"/proc/{proc.pid}/status") as f:
            rss = next(int(line.split()[1]) / 1024 for line in f if line.startswith("VmRSS:"))
    except (OSError, StopIteration):
        rss = float("nan")
    proc.terminate()
    proc.wait(30)
    return rss


class PeerKB:
    """knowledge_core cannot list its models: remember the ones the workload names (it creates
    them when named), everything else goes to RemoteKB unchanged."""

    def __init__(self, kb):
        self._kb, self._models = kb, {"myself"}

    def add(self, stmts, models=None, lifespan=0):
        self._models.update(models or ())
        return self._kb.add(stmts, models, lifespan)

    def models(self):
        return sorted(self._models)

    def __getattr__(self, name):
        return getattr(self._kb, name)


def remote_main(args) -> int:
    """--remote / --peer: the same workload over the socket, against dialogs-kb and knowledge_core."""
    from kb_client.embedded import COMMONSENSE
    servers = [("dialogs-kb", [sys.executable, "-m", "kb_client.server", "--port", "0"],
                "dialogs-kb ready on", args.repeats)]
    if args.peer:
        launcher = os.path.join(ROOT, "tests", "server", "knowledgecore_server.py")
        servers.append(("knowledge_core", [sys.executable, launcher, "0", COMMONSENSE], "READY", args.peer_repeats))
    print("remote KB through the socket (ms unless noted; RSS is the server's; "
          "goal: >= 10x lower add and find latency than knowledge_core at N=1000)")
    print(f"{'server':>15}  " + HEADER)
    for n in (int(x) for x in args.sizes.split(",")):
        results = {}
        for name, argv, marker, repeats in servers:
            if name == "knowledge_core" and str(n) not in args.peer_sizes.split(","):
                continue
            proc, port = start_server(argv, marker)
            kb = kb_client.connect(f"127.0.0.1:{port}", timeout=600)
            try:
                res = run_workload(PeerKB(kb) if name == "knowledge_core" else kb, n, repeats)
            finally:
                kb.close()
                rss = stop_server(proc)
            res["rss_mib"] = rss
            results[name] = res
            print(f"{name:>15}  " + row(res), flush=True)
        if len(results) == 2:
            ours, peer = results["dialogs-kb"], results["knowledge_core"]
            ratios = {k: peer[k] / ours[k] for k in ("load_s", "add_p50", "add_p95", "find_p50", "find_p95",
                                                      "lookup_p50", "event_p50") if ours[k] > 0}
            print(f"{'ratio kc/ours':>15}  " + "  ".join(f"{k} {v:.0f}x" for k, v in ratios.items()), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
