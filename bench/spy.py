"""Spy game benchmark: how many questions the robot asks to find what the speaker thinks of.

Usage: ``python bench/spy.py [CORPUS_PATH...]`` (default ``corpus/``).

For the scene of every corpus file (its header's ``kb``: what the speaker can
see), one game per thing the speaker can see: a session in the ``spy-guess``
mode, the real pipeline and the embedded KB; the speaker gives no hint ("I'm
thinking of something"), so every visible thing is a candidate, and answers
each question truthfully from the KB, in the words the robot offered ("a
bottle", "blue", "on the table", "yes"; "I don't know" when the KB does not
say). Printed per scene: candidates, games, questions per game (max / mean),
the bound, games found. Scenes where the speaker sees fewer than two things
have no game.

Goal: at most ⌈log2(candidates)⌉ + 1 questions per game (issue 14); a game
whose candidates nothing tells apart ends in a tie and is counted apart.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

START = "I'm thinking of something."
MAX_TURNS = 20       # a game that goes on longer is stopped (and over the bound)


def bound(candidates: int) -> int:
    return math.ceil(math.log2(candidates)) + 1 if candidates > 1 else 0


def truthful(mode, session, secret: str) -> str:
    """What a speaker thinking of ``secret`` answers to the robot's question (the robot's own words)."""
    from dialogs.verbalisation.modes import option

    from dialogs.modes.probes import IDENTITY

    probe = mode.probe
    member = mode._member(session)
    if probe.prop == IDENTITY:
        return "yes" if probe.values[0] == secret else "no"
    if probe.polar:
        return "yes" if member(secret, probe.prop, probe.values[0]) else "no"
    fits = [v for v in probe.values if member(secret, probe.prop, v)]
    if not fits:
        return "I don't know"
    best = min(fits, key=lambda v: len(probe.left(v)))
    return option(session.describer, probe.prop, best)


def play(session, secret: str) -> tuple[int, bool, bool]:
    """One game: (questions asked, found, tie)."""
    from dialogs.modes import enter

    enter(session, "spy-guess")
    mode = session.mode
    reply = session.handle(START)
    turns = 0
    while str(reply.kind) == "clarification" and mode.probe is not None and turns < MAX_TURNS:
        reply = session.handle(truthful(mode, session, secret))
        turns += 1
    found = reply.answer == [secret]
    last = session.last_doc.units[-1].outcome.speech.act if session.last_doc and session.last_doc.units else None
    return mode.questions, found, last == "guess_tie"


def scenes(paths):
    """(name, scenario) of every corpus file."""
    from dialogs.evaluation.corpus import find_corpus_files, load_suite

    for f in find_corpus_files(paths):
        suite = load_suite(f)
        yield suite.name, suite.scenario


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("paths", nargs="*", default=[str(ROOT / "corpus")])
    args = parser.parse_args()

    from dialogs.language import load_language
    from dialogs.modes.spy import candidates
    from dialogs.scenario import build_kb
    from dialogs.session import Session

    language = load_language()
    started = time.perf_counter()
    rows, over, ties, games, found_all, every = [], [], 0, 0, 0, []
    for name, scenario in scenes(args.paths):
        kb = build_kb(scenario)
        try:
            probe = Session(kb, scenario.speaker, scenario.robot, language=language)
            things = candidates(probe)
            if len(things) < 2:
                continue
            asked = []
            for secret in things:
                session = Session(kb, scenario.speaker, scenario.robot, language=language)
                questions, found, tie = play(session, secret)
                asked.append(questions)
                every.append(questions)
                games += 1
                found_all += found
                ties += tie
                if questions > bound(len(things)):
                    over.append((name, secret, questions))
            rows.append((name, len(things), len(asked), max(asked), sum(asked) / len(asked), bound(len(things))))
        finally:
            kb.close()
    print(f"{'scene':28} {'candidates':>10} {'games':>6} {'max q':>6} {'mean q':>7} {'bound':>6}")
    for name, n, g, most, mean, b in rows:
        print(f"{name:28} {n:10d} {g:6d} {most:6d} {mean:7.2f} {b:6d}")
    print(f"spy-guess: {games} games over {len(rows)} scenes in {time.perf_counter() - started:.1f} s; "
          f"found {found_all}, ties {ties} (candidates nothing tells apart); questions per game: max "
          f"{max(every, default=0)}, mean {sum(every) / max(len(every), 1):.2f}")
    print(f"questions per game within ⌈log2(candidates)⌉ + 1: {games - len(over)} of {games}"
          + ("" if not over else " — over: " + ", ".join(f"{n}/{s} ({q})" for n, s, q in over)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
