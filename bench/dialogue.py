"""Dialogue benchmark: turn latency over the corpus, where the time goes, and start-up time.

Usage: ``python bench/dialogue.py [CORPUS_PATH...] [--repeat N]`` (default ``corpus/``).

* Turn latency p50/p95: every turn of every corpus case, played through the
  real ``Session`` on the embedded KB, from the utterance to the final reply
  (clarification answers included, ``before`` changes and KB set-up excluded),
  after the spaCy model is loaded and warmed up.
* Share of the turn time spent in spaCy, in our parser rules (parser time
  minus spaCy), in KB calls and in the rest of the pipeline. Measured at the
  boundaries only: a timing proxy around the KB handed to the session, and
  timing wrappers around the spaCy ``Language`` and ``dialogs.parser.parse_many``.
* Start-up: wall time from launching ``dialogs chat`` (piped stdin) to its
  first reply, i.e. imports, spaCy model, ontology and scene included.

* Turn latency over ``RemoteKB``: the same corpus against a ``dialogs-kb`` server on loopback.

Goals: p50 ≤ 15 ms, p95 ≤ 50 ms, over RemoteKB p50 ≤ 25 ms, start-up ≤ 3 s on the 2-core machines.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

GOALS = {"p50": 15.0, "p95": 50.0, "startup": 3.0, "remote_p50": 25.0}


class Meter:
    """Seconds spent in spaCy, in the parser (spaCy included) and in KB calls."""

    spacy = 0.0
    spacy_in_parser = 0.0
    parser = 0.0
    in_parser = False


class TimedLanguage:
    """Wraps a spaCy ``Language``: ``__call__`` and ``pipe`` are timed, everything else forwarded."""

    def __init__(self, nlp):
        self._nlp = nlp

    def _account(self, seconds: float) -> None:
        Meter.spacy += seconds
        if Meter.in_parser:
            Meter.spacy_in_parser += seconds

    def __call__(self, *args, **kwargs):
        start = time.perf_counter()
        try:
            return self._nlp(*args, **kwargs)
        finally:
            self._account(time.perf_counter() - start)

    def pipe(self, *args, **kwargs):
        start = time.perf_counter()
        try:
            docs = list(self._nlp.pipe(*args, **kwargs))   # pipe is lazy: do the work inside the timer
        finally:
            self._account(time.perf_counter() - start)
        return iter(docs)

    def __getattr__(self, name):
        return getattr(self._nlp, name)


def instrument() -> None:
    """Install the spaCy and parser timers (after loading the model, which is excluded)."""
    import dialogs.nlp
    import dialogs.parser

    real_nlp = dialogs.nlp.load_nlp()
    dialogs.nlp._nlp = TimedLanguage(real_nlp)
    real_parse_many = dialogs.parser.parse_many

    def timed_parse_many(texts, *args, **kwargs):
        start = time.perf_counter()
        Meter.in_parser = True
        try:
            return real_parse_many(texts, *args, **kwargs)
        finally:
            Meter.in_parser = False
            Meter.parser += time.perf_counter() - start

    dialogs.parser.parse_many = timed_parse_many


def percentile(values, q):
    """Nearest-rank percentile (the same as the eval report)."""
    from dialogs.evaluation.report import percentile as p
    return p(values, q)


def play_corpus(paths, repeat: int, kb_address: str = "embedded"):
    """Play every case; return (turn latencies and CPU times in ms, seconds in spaCy, parser rules, KB,
    total, cases, the five slowest turns). ``kb_address``: the embedded KB, or a KB-API server."""
    from dialogs.evaluation.corpus import find_corpus_files, load_suite
    from dialogs.evaluation.instrument import RecordingKB
    from dialogs.language import load_language
    from dialogs.scenario import apply_kb, new_kb, prepare, reset_kb
    from dialogs.session import Session

    language = load_language()
    remote = None if kb_address == "embedded" else new_kb("commonsense", kb_address)

    suites = [load_suite(f) for f in find_corpus_files(paths)]
    latencies: list[float] = []
    slowest: list[tuple[float, str]] = []
    cpu: list[float] = []   # CPU time per turn: less sensitive than wall time to other jobs on the machine
    kb_seconds = total = 0.0
    spacy0, parser0, spacy_parser0 = Meter.spacy, Meter.parser, Meter.spacy_in_parser
    n_cases = 0
    for _ in range(repeat):
        for suite in suites:
            for case in suite.cases:
                n_cases += 1
                if remote is None:
                    kb = new_kb(suite.scenario.ontology)
                else:
                    kb = remote
                    reset_kb(kb, suite.scenario.ontology, case.agents)
                prepare(kb, [suite.scenario.kb, case.kb], suite.scenario.robot, case.agents)
                proxy = RecordingKB(kb, record=False)
                sessions = {}
                for turn in case.turns:
                    for action in ("remove", "add", "update"):
                        if action in turn.before:
                            apply_kb(kb, turn.before[action], suite.scenario.robot, case.agents, action)
                    if turn.speaker not in sessions:
                        sessions[turn.speaker] = Session(proxy, turn.speaker, suite.scenario.robot, language=language)
                    session = sessions[turn.speaker]
                    proxy.reset_timing()
                    answers = [c.answer for c in turn.clarify]
                    start, cpu_start = time.perf_counter(), time.process_time()
                    reply = session.handle(turn.say)
                    while (reply.kind == "clarification" or reply.clarification) and answers:
                        reply = session.handle(answers.pop(0))
                    spent = time.perf_counter() - start
                    cpu.append((time.process_time() - cpu_start) * 1000)
                    latencies.append(spent * 1000)
                    slowest.append((spent * 1000, f"{suite.name}/{case.id}: {turn.say[:50]!r}"))
                    total += spent
                    kb_seconds += proxy.seconds
                if remote is None:
                    kb.close()
    if remote is not None:
        remote.close()
    spacy = Meter.spacy - spacy0
    rules = (Meter.parser - parser0) - (Meter.spacy_in_parser - spacy_parser0)
    slowest.sort(reverse=True)
    return latencies, cpu, spacy, rules, kb_seconds, total, n_cases, slowest[:5]


def remote_latency(paths) -> tuple[float, float, int]:
    """Turn latency p50/p95 over ``RemoteKB``: a ``dialogs-kb`` server on a free loopback port."""
    import socket
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]
    exe = Path(sys.executable).with_name("dialogs-kb")
    cmd = [str(exe)] if exe.exists() else [sys.executable, "-m", "kb_client.server"]
    server = subprocess.Popen(cmd + ["--host", "127.0.0.1", "--port", str(port)], stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL, cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT)})
    try:
        deadline = time.time() + 60
        while time.time() < deadline:
            try:
                socket.create_connection(("127.0.0.1", port), timeout=1).close()
                break
            except OSError:
                time.sleep(0.2)
        latencies = play_corpus(paths, 1, f"127.0.0.1:{port}")[0]
    finally:
        server.terminate()
        server.wait(timeout=30)
    return percentile(latencies, 50), percentile(latencies, 95), len(latencies)


def startup_seconds() -> float:
    """Launch ``dialogs chat`` with one piped line; seconds until its first reply line."""
    exe = Path(sys.executable).with_name("dialogs")
    cmd = [str(exe), "chat"] if exe.exists() else [sys.executable, "-m", "dialogs.cli", "chat"]
    start = time.perf_counter()
    proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                            text=True, cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT)})
    proc.stdin.write("what is in the box?\n")
    proc.stdin.flush()
    first = proc.stdout.readline()
    elapsed = time.perf_counter() - start
    proc.stdin.close()
    proc.wait(timeout=60)
    if not first:
        raise RuntimeError("dialogs chat printed nothing")
    return elapsed


def main() -> int:
    """Run the benchmark and print the numbers."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("paths", nargs="*", default=[str(ROOT / "corpus")])
    parser.add_argument("--repeat", type=int, default=1, help="play the corpus N times (default 1)")
    parser.add_argument("--no-startup", action="store_true", help="skip the start-up measurement")
    parser.add_argument("--no-remote", action="store_true", help="skip the run over RemoteKB")
    args = parser.parse_args()

    start = time.perf_counter()
    instrument()
    from dialogs.parser import parse
    parse("Warm up the parser, please.")
    print(f"model loading (excluded): {time.perf_counter() - start:.2f} s")

    from dialogs.evaluation.corpus import find_corpus_files
    files = find_corpus_files(args.paths)
    if files:
        play_corpus(files[:1], 1)   # warm-up: first calls of every stage, caches
    latencies, cpu, spacy, rules, kb, total, n_cases, slowest = play_corpus(args.paths, args.repeat)
    if not latencies:
        print("no turns found")
        return 1
    p50, p95 = percentile(latencies, 50), percentile(latencies, 95)
    rest = max(0.0, total - spacy - rules - kb)
    print(f"turns: {len(latencies)} in {n_cases} cases")
    print(f"turn latency: p50 {p50:.1f} ms (goal ≤ {GOALS['p50']:.0f}), p95 {p95:.1f} ms (goal ≤ {GOALS['p95']:.0f}), "
          f"max {max(latencies):.1f} ms, mean {1000 * total / len(latencies):.1f} ms")
    print(f"turn CPU time: p50 {percentile(cpu, 50):.1f} ms, p95 {percentile(cpu, 95):.1f} ms "
          f"(load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores)")
    for name, seconds in (("spaCy", spacy), ("parser rules", rules), ("KB calls", kb), ("rest", rest)):
        print(f"  {name:<13} {100 * seconds / total:5.1f} %  ({1000 * seconds / len(latencies):.2f} ms/turn)")
    print("slowest turns:")
    for ms, where in slowest:
        print(f"  {ms:6.1f} ms  {where}")
    if not args.no_remote:
        rp50, rp95, n = remote_latency(args.paths)
        print(f"turn latency over RemoteKB (dialogs-kb on loopback, {n} turns): p50 {rp50:.1f} ms "
              f"(goal ≤ {GOALS['remote_p50']:.0f}), p95 {rp95:.1f} ms")
    if not args.no_startup:
        s = startup_seconds()
        print(f"start-up to first reply (dialogs chat): {s:.2f} s (goal ≤ {GOALS['startup']:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
