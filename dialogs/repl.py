"""``dialogs chat``: talk to the robot in a terminal, in a scene loaded from a scenario file.

With no option the built-in living room of the thesis (``dialogs/data/living_room.yaml``)
is loaded, so "what is in the box?" works at once. Interactive use has line
editing and history (readline); piped stdin prints only the replies (no prompt,
no banner), one line per reply, so the REPL can be scripted. ``--debug`` also
shows the parse, the KB calls the pipeline made, and the statements it changed.
"""

from __future__ import annotations

import argparse
import io
import json
import logging
import os
import sys
from pathlib import Path
from typing import Any, Optional, TextIO

QUIT_WORDS = frozenset({"quit", "exit", ":q", "/quit", "/exit"})
HISTORY_FILE = Path(os.environ.get("DIALOGS_HISTORY", Path.home() / ".dialogs_history"))
DEBUG_LIMIT = 240   # characters per debug line


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Declare the command-line options of ``dialogs chat``."""
    parser.add_argument("--speaker", metavar="NAME", help="who you are in the scene (default: the scenario's speaker)")
    parser.add_argument("--kb", default="embedded", metavar="embedded|HOST:PORT",
                        help="the embedded KB (default) or a KB-API server (it is reset to the scenario)")
    parser.add_argument("--scenario", metavar="FILE",
                        help="scenario YAML (ontology, robot, speaker, kb); default: the built-in living room")
    parser.add_argument("--debug", action="store_true",
                        help="show the parse, the KB calls and the statements added/removed for each input")


def _print(out: TextIO, text: str) -> None:
    """Write one line and flush (replies must show at once when piped)."""
    out.write(text + "\n")
    out.flush()


def _cut(text: str, limit: int = DEBUG_LIMIT) -> str:
    """One line of at most ``limit`` characters."""
    text = " ".join(text.split())
    return text if len(text) <= limit else text[: limit - 1] + "…"


class Chat:
    """One chat: a session over a (recording) KB, and how its replies are shown."""

    def __init__(self, session: Any, kb: Any, out: TextIO, debug: bool = False):
        self.session, self.kb, self.out, self.debug = session, kb, out, debug

    def say(self, text: str) -> None:
        """Handle one input line and print the reply (and the debug view)."""
        if self.debug:
            self._show_parse(text)
            self.kb.take_calls()
        try:
            reply = self.session.handle(text)
        except Exception as exc:   # Session.handle never raises; belt and braces for a live demo
            _print(self.out, f"(internal error: {type(exc).__name__}: {exc})")
            return
        if self.debug:
            for call in self.kb.take_calls():
                _print(self.out, "  kb: " + call.describe(DEBUG_LIMIT))
            for sign, changes in (("+", reply.added), ("-", reply.removed)):
                for model, stmts in (changes or {}).items():
                    for stmt in stmts:
                        _print(self.out, f"  {sign} [{model}] {stmt}")
            extra = f" answer={reply.answer!r}" if reply.answer is not None else ""
            _print(self.out, f"  ({reply.kind}{extra})")
        _print(self.out, reply.text)

    def _show_parse(self, text: str) -> None:
        """Print the parse of the input, one compact JSON line per sentence."""
        if self.session.pending:
            _print(self.out, "  parse: (answer to the pending question)")
        try:
            from dialogs.parser import parse
            result = parse(text)
            data = result.to_json() if hasattr(result, "to_json") else result
            for sentence in data.get("sentences", []):
                _print(self.out, "  parse: " + _cut(json.dumps(_compact(sentence), ensure_ascii=False)))
        except Exception as exc:
            _print(self.out, f"  parse: (failed: {type(exc).__name__}: {exc})")


def _compact(value: Any) -> Any:
    """The parse JSON without empty/default fields, so that one sentence fits on a line."""
    if isinstance(value, dict):
        return {k: _compact(v) for k, v in value.items() if v not in (None, [], False, {}, "one")}
    if isinstance(value, list):
        return [_compact(v) for v in value]
    return value


def _setup_readline() -> None:
    """Line editing and a persistent history, when readline exists."""
    try:
        import atexit
        import readline
    except ImportError:   # no readline on this platform: plain input() still works
        return
    try:
        readline.read_history_file(HISTORY_FILE)
    except (OSError, ValueError):
        pass
    readline.set_history_length(1000)

    def save() -> None:
        try:
            readline.write_history_file(HISTORY_FILE)
        except OSError:
            pass
    atexit.register(save)


def run(args: argparse.Namespace, stdin: Optional[TextIO] = None, out: Optional[TextIO] = None) -> int:
    """Run the chat until Ctrl-D, "quit" or the end of piped input."""
    from dialogs.scenario import BUILTIN_SCENARIO, ScenarioError, check_id
    from dialogs.scene import open_scene_for, warm_up

    # The pipeline logs its internal errors; in a chat they are noise unless debugging.
    logging.basicConfig(level=logging.WARNING if args.debug else logging.CRITICAL + 1,
                        format="  log: %(levelname)s %(name)s: %(message)s")
    stdin = stdin or sys.stdin
    out = out or sys.stdout
    if isinstance(stdin, io.TextIOWrapper):
        stdin.reconfigure(errors="replace")   # a stray byte must not end the chat
    interactive = stdin.isatty()
    if args.speaker is not None:
        try:
            check_id(args.speaker, "--speaker", "--speaker")
        except ScenarioError as exc:
            print(f"dialogs chat: {exc}", file=sys.stderr)
            return 2
    scene = open_scene_for("dialogs chat", args.scenario, args.kb)
    if scene is None:
        return 2
    scenario, kb = scene.scenario, scene.kb
    speaker = args.speaker or scene.speaker
    scene.ensure_agent(speaker)

    from dialogs.evaluation.instrument import RecordingKB
    from dialogs.session import Session

    warm_up()   # load the language model now, so that the first reply comes as fast as the others
    recorder = RecordingKB(kb, record=args.debug)
    session = Session(recorder, speaker, scenario.robot)
    chat = Chat(session, recorder, out, debug=args.debug)
    if interactive:
        _setup_readline()
        where = scenario.path.name if scenario.path else "scenario"
        _print(out, f"Dialogs chat — scene {where}, you are {speaker!r}, the robot is {scenario.robot!r}.")
        hint = 'Try "what is in the box?". ' if scenario.path == BUILTIN_SCENARIO else ""
        _print(out, f'{hint}Type "quit" or press Ctrl-D to leave.')
    prompt = f"{speaker}> "
    try:
        while True:
            try:
                line = input(prompt) if interactive else stdin.readline()
                if not interactive and line == "":
                    break   # end of piped input
                text = line.strip()
                if text.lower() in QUIT_WORDS:
                    break
                if text:
                    chat.say(text)
            except EOFError:   # Ctrl-D
                break
            except KeyboardInterrupt:   # Ctrl-C: drop the current line (or reply), keep the chat
                _print(out, "")
    finally:
        if interactive:
            _print(out, "")
        try:
            kb.close()
        except Exception:
            pass
    return 0
