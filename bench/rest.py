"""Benchmark of ``dialogs serve``: turns/s and latency at 1, 10 and 50 concurrent sessions, and HTTP's cost per turn.

Starts a real server (built-in living room, embedded KB) on a free port, plays
the same question in every session, and compares the HTTP round trip of a turn
with ``Session.handle`` called in-process on the same scene. What HTTP adds is
measured per turn as the round trip minus the server's own ``handle`` time (its
``Server-Timing`` header), which stays meaningful on a loaded machine; above one
session it also holds the wait for the CPU (one process, one GIL). Prints
numbers; the goal is that HTTP adds under 2 ms per turn at one session.

    .venv/bin/python bench/rest.py [--turns 200] [--concurrency 1 10 50] [--repeat 3]
"""

from __future__ import annotations

import argparse
import http.client
import json
import statistics
import sys
import threading
import time
from urllib.parse import urlsplit

from dialogs.rest.launcher import ServerProcess

UTTERANCE = "What is on the table?"


def server_timing(header: str | None) -> float | None:
    """The ``handle;dur=X`` milliseconds of a Server-Timing header: the turn's time inside the server."""
    for part in (header or "").split(","):
        name, _, params = part.strip().partition(";")
        if name == "handle" and params.startswith("dur="):
            return float(params[4:])
    return None


class Client:
    """A lean keep-alive JSON client (stdlib ``http.client``), so the numbers measure the server, not the client."""

    def __init__(self, url: str):
        parts = urlsplit(url)
        self.connection = http.client.HTTPConnection(parts.hostname, parts.port, timeout=120)

    def call(self, method: str, path: str, body: object = None) -> tuple[int, object]:
        data = json.dumps(body).encode() if body is not None else None
        self.connection.request(method, path, body=data, headers={"Content-Type": "application/json"})
        response = self.connection.getresponse()
        raw = response.read()
        self.handle_ms = server_timing(response.getheader("Server-Timing"))
        return response.status, (json.loads(raw) if raw else None)

    def close(self) -> None:
        self.connection.close()


def percentile(values: list[float], p: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(p / 100 * (len(ordered) - 1))))]


def in_process(turns: int) -> list[float]:
    """Latencies (ms) of ``Session.handle`` on the same scene in this process, no HTTP."""
    from dialogs.scene import open_scene, warm_up

    scene = open_scene(None)
    warm_up()
    session = scene.new_session(None)
    session.handle(UTTERANCE)   # first turn: caches
    out = []
    for _ in range(turns):
        t = time.perf_counter()
        reply = session.handle(UTTERANCE)
        out.append((time.perf_counter() - t) * 1000)
        assert reply.kind == "answer", reply
    return out


def over_http(url: str, sessions: int, turns: int) -> tuple[list[float], list[float], float]:
    """Per-turn round trips (ms), the server's own ``handle`` time of each (ms, from Server-Timing) and the
    wall time (s) of ``sessions`` clients taking ``turns`` turns each at once."""
    latencies: list[float] = []
    inside: list[float] = []
    lock = threading.Lock()
    start = threading.Barrier(sessions + 1)
    errors: list[str] = []

    def client() -> None:
        c = Client(url)
        sid = c.call("POST", "/v1/sessions", {})[1]["session_id"]
        c.call("POST", f"/v1/sessions/{sid}/messages", {"text": UTTERANCE})   # warm-up turn
        mine, handled = [], []
        start.wait(timeout=120)
        for _ in range(turns):
            t = time.perf_counter()
            status, reply = c.call("POST", f"/v1/sessions/{sid}/messages", {"text": UTTERANCE})
            mine.append((time.perf_counter() - t) * 1000)
            handled.append(c.handle_ms)
            if status != 200 or reply["kind"] != "answer":
                errors.append(str(reply)[:200])
        c.call("DELETE", f"/v1/sessions/{sid}")
        c.close()
        with lock:
            latencies.extend(mine)
            inside.extend(handled)

    threads = [threading.Thread(target=client) for _ in range(sessions)]
    for th in threads:
        th.start()
    start.wait(timeout=120)
    t0 = time.perf_counter()
    for th in threads:
        th.join(timeout=600)
    wall = time.perf_counter() - t0
    if errors:
        raise SystemExit(f"{len(errors)} failed turns, e.g. {errors[0]}")
    return latencies, inside, wall


def http_floor(url: str, n: int = 300) -> list[float]:
    """Round trips (ms) of GET /healthz: the cost of HTTP alone, for reference."""
    c = Client(url)
    c.call("GET", "/healthz")
    out = []
    for _ in range(n):
        t = time.perf_counter()
        c.call("GET", "/healthz")
        out.append((time.perf_counter() - t) * 1000)
    c.close()
    return out


def rss_mib(pid: int) -> float:
    """Resident memory of a process, MiB (Linux /proc)."""
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    return float("nan")


def sessions_rss(server: "ServerProcess", n: int, idle_wait: float) -> tuple[float, float, float]:
    """RSS of the server (MiB) before, right after and ``idle_wait`` s after ``n`` sessions with distinct
    speakers were each created, given one turn and closed (ended sessions' models are let go by the KB)."""
    pid = server.process.pid
    client = Client(server.url)

    def one(i: int) -> None:
        status, body = client.call("POST", "/v1/sessions", {"speaker": f"visitor_{i}"})
        assert status == 201, body
        sid = body["session_id"]
        client.call("POST", f"/v1/sessions/{sid}/messages", {"text": "hello, what is on the table?"})
        client.call("DELETE", f"/v1/sessions/{sid}")

    for i in range(50):          # warm-up: allocator pools, caches of the first turns
        one(-1 - i)
    client.close()
    time.sleep(idle_wait)
    before = rss_mib(pid)
    client = Client(server.url)  # a new connection: the server closes idle keep-alive ones
    for i in range(n):
        one(i)
    client.close()
    right_after = rss_mib(pid)
    time.sleep(idle_wait)        # the KB drops a released model once idle (60 s by default)
    return before, right_after, rss_mib(pid)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--turns", type=int, default=200, help="turns at one session (fewer per session above)")
    parser.add_argument("--concurrency", type=int, nargs="+", default=[1, 10, 50])
    parser.add_argument("--repeat", type=int, default=3, help="runs of the one-session row (best one kept)")
    parser.add_argument("--speakers", type=int, default=2000,
                        help="sessions with distinct speakers for the memory row (0: skip it)")
    parser.add_argument("--idle-wait", type=float, default=65.0,
                        help="seconds to wait for the KB to drop released models (its idle time is 60 s)")
    args = parser.parse_args(argv)

    print(f"{args.turns} turns of {UTTERANCE!r} per row (fewer per session above one session)")
    local_p50s = []
    for _ in range(args.repeat):
        local = in_process(args.turns)
        local_p50s.append(statistics.median(local))
        print(f"in-process Session.handle: p50 {local_p50s[-1]:.2f} ms, p95 {percentile(local, 95):.2f} ms")
    local_p50 = min(local_p50s)
    with ServerProcess() as server:
        floor = http_floor(server.url)
        print(f"HTTP floor (GET /healthz round trip): p50 {statistics.median(floor):.2f} ms, "
              f"p95 {percentile(floor, 95):.2f} ms")
        print(f"{'sessions':>8} {'turns':>6} {'turns/s':>8} {'p50 ms':>8} {'p95 ms':>8} {'outside handle p50/p95 ms':>26}")
        ones = []
        for n in args.concurrency:
            for _ in range(args.repeat if n == 1 else 1):
                lat, inside, wall = over_http(server.url, n, max(5, args.turns // n))
                added = [r - i for r, i in zip(lat, inside)]   # round trip minus the turn's time in the server
                print(f"{n:>8} {len(lat):>6} {len(lat) / wall:>8.1f} {statistics.median(lat):>8.2f} "
                      f"{percentile(lat, 95):>8.2f} {statistics.median(added):>15.2f} / {percentile(added, 95):.2f}")
                if n == 1:
                    same_turn = statistics.median(r / i for r, i in zip(lat, inside))
                    ones.append((statistics.median(added), statistics.median(lat), same_turn))
        if args.speakers:
            before, right_after, after = sessions_rss(server, args.speakers, args.idle_wait)
            print(f"{args.speakers} sessions with distinct speakers created, used and closed: server RSS "
                  f"{before:.0f} → {right_after:.0f} MiB, {after:.0f} MiB once idle; growth {after - before:.1f} MiB "
                  f"(goal < 50 MiB: {'met' if after - before < 50 else 'NOT met'})")
    if ones:
        added, p50, same_turn = min(ones)   # the least disturbed run: the machine is shared
        print(f"one session (best of {len(ones)} runs): HTTP turn p50 / in-process p50 = {p50 / local_p50:.2f} "
              f"(same turn, round trip / Server-Timing: {same_turn:.2f}); "
              f"HTTP adds {added:.2f} ms per turn (round trip minus Server-Timing; "
              f"goal < 2 ms: {'met' if added < 2 else 'NOT met'}); all runs: "
              + ", ".join(f"{a:.2f}" for a, *_ in ones) + " ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
