"""``dialogs replay FILE``: replay a recording of ``dialogs serve --record`` or ``dialogs-kb --record``.

Heavy imports (the KB, spaCy for the turns) happen in ``run``, so ``--help`` is instant.
"""

from __future__ import annotations

import argparse
import sys
import time
from typing import Callable

EPILOG = """Every KB request a client made is sent again and every dialogue turn is taken again on a fresh KB (made
as the recording's first line says); the first result or reply that differs is reported with its line number.
Ids that the pipeline or the KB makes up (give_39e68b, evt_3) differ between runs: they match one to one (once
the recording's give_39e68b met the replay's give_a0c4e1, it must stay that id), timestamps match any
timestamp, and a sorted list whose order depends on such ids is compared as a multiset. Exit status: 0 the replay matches the recording (up to --until); 1 a
divergence (its line on stdout); 2 bad arguments, a file that is not a recording or has a malformed line (named),
or a KB that cannot be reached."""


def _number(what: str, check: Callable[[float], bool]) -> Callable[[str], float]:
    """An argparse type: a number that ``check`` accepts, else the error says ``what`` is wanted."""
    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            value = float("nan")
        if not check(value):
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}")
        return value
    return parse


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Declare the options of ``dialogs replay``."""
    parser.add_argument("file", metavar="FILE", help="a recording (JSON Lines) of dialogs serve or dialogs-kb --record")
    parser.add_argument("--kb", default="embedded", metavar="embedded|HOST:PORT",
                        help="replay on a new embedded KB (default) or on a KB-API server, which is reset first")
    pace = parser.add_mutually_exclusive_group()
    pace.add_argument("--speed", type=_number("a speed > 0 (1 = as recorded, 2 = twice as fast)", lambda v: 0 < v <= 1e6), default=1.0, metavar="X",
                      help="X times the recorded pace (default 1: as recorded, lifespans expire as they did)")
    pace.add_argument("--fast", action="store_true", help="do not wait between requests")
    parser.add_argument("--until", type=_number("seconds since the recording started (>= 0)", lambda v: v >= 0), default=None, metavar="T",
                        help="stop at T seconds after the recording started")
    parser.add_argument("-v", "--verbose", action="store_true", help="print each dialogue step as it is replayed")
    parser.formatter_class = argparse.RawDescriptionHelpFormatter
    parser.epilog = EPILOG


def run(args: argparse.Namespace) -> int:
    """Replay, print what happened, and return the exit status."""
    from dialogs.replay.runner import Replayer, ReplayError

    started = time.monotonic()
    try:
        replayer = Replayer(args.file, args.kb, speed=None if args.fast else args.speed, until=args.until,
                            say=(lambda text: print(text, flush=True)) if args.verbose else (lambda text: None))
        summary = replayer.run()
    except ReplayError as exc:
        print(f"dialogs replay: {exc}", file=sys.stderr)
        return 2
    for note in summary.notes:
        print(f"note: {note}")
    done = (f"{summary.requests} client request(s) and {summary.steps} dialogue step(s) replayed in "
            f"{time.monotonic() - started:.1f} s")
    if summary.divergence is not None:
        print(f"{args.file}:{summary.divergence.line}: divergence: {summary.divergence.message}")
        print(f"{done}, up to the divergence")
        return 1
    until = f" up to {summary.stopped_at:g} s" if summary.stopped_at is not None else ""
    print(f"{done}: no divergence{until}")
    return 0
