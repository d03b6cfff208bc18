"""``dialogs chat``: talk to the robot in a terminal, in a scene loaded from a scenario file.

With no option the built-in living room of the thesis (``dialogs/data/living_room.yaml``)
is loaded, so "what is in the box?" works at once. Interactive use has line
editing and history (readline); piped stdin prints only the replies (no prompt,
no banner), one line per reply, so the REPL can be scripted. Lines starting with
``:`` (and ``help`` / ``?``) are commands of the REPL, never said to the robot:
see ``HELP``. ``--debug`` also shows the parse, the KB calls the pipeline made,
and the statements it changed. A farewell ("bye") is answered, then the chat ends.
``--mode`` (or ``:mode NAME`` in the chat) starts a dialogue mode of the thesis
(Point & Learn, Odd One Out, the Spy game: ``dialogs.modes``); the robot's
opening line is printed like a reply.
"""

from __future__ import annotations

import argparse
import io
import json
import logging
import os
import re
import sys
from pathlib import Path
from typing import Any, Optional, TextIO

from kb_client.api import KbError

from dialogs.modes import MODE_NAMES

log = logging.getLogger(__name__)
QUIT_WORDS = frozenset({"quit", "exit", ":q", ":quit", "/quit", "/exit"})
HELP_WORDS = frozenset({"help", "?", ":help", ":h"})
HISTORY_FILE = Path(os.environ.get("DIALOGS_HISTORY", Path.home() / ".dialogs_history"))
DEBUG_LIMIT = 240   # characters per KB-call line of --debug (the parse is shown whole)
KB_SHOWN = 50       # statements shown by :kb

HELP = """\
Say something to the robot in plain English, for example:
  what is in the box?          where is the other tape?       is the toolbox on the table?
  give me the video tape       put the tape in the box        the banana is good
  Jido-E is a video tape       what do you see?               bye
When the robot asks "which one?", answer with what tells them apart ("the green one").
Commands (not said to the robot):
  help, ?        this text
  :debug         show / stop showing the parse, the KB calls and the statements of each turn
  :kb PATTERN    statements of the robot's and your model matching PATTERN (e.g. :kb ?x isIn cardBoardBox,
                 :kb * isOn table); * is anything, ?x a variable
  :mode [NAME]   show the dialogue mode, or start one: chat (the plain dialogue), point-and-learn,
                 odd-one-out, spy-guess (you think of something, the robot guesses), spy-answer (the robot
                 thinks of something, you ask "is it red?")
  :quit          leave (also quit, exit, Ctrl-D)"""


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Declare the command-line options of ``dialogs chat``."""
    parser.add_argument("--speaker", metavar="NAME", help="who you are in the scene (default: the scenario's speaker)")
    parser.add_argument("--kb", default="embedded", metavar="embedded|HOST:PORT",
                        help="the embedded KB (default) or a KB-API server (it is reset to the scenario)")
    parser.add_argument("--scenario", metavar="FILE",
                        help="scenario YAML (docs/spec/scenario-format.md); default: the built-in living room")
    parser.add_argument("--debug", action="store_true",
                        help="show the parse, the KB calls and the statements added/removed for each input")
    parser.add_argument("--mode", default="chat", choices=MODE_NAMES,
                        help="the dialogue mode (default chat, the plain dialogue): point-and-learn, odd-one-out, "
                             "spy-guess (the robot guesses what you think of), spy-answer (the robot thinks of "
                             "something, you ask)")
    parser.epilog = "In the chat, type help for what you can say and the commands. Exit status: 0, or 2 when the " \
                    "scene cannot be set up (bad --speaker, --scenario or action library)."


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
        self.closed = False          # the speaker said goodbye, or asked to quit

    def line(self, text: str) -> None:
        """One input line: a REPL command, or something said to the robot."""
        text = text.strip()
        command, _, rest = text.partition(" ")
        if not text:
            return
        if text.lower() in QUIT_WORDS:
            self.closed = True
        elif text.lower() in HELP_WORDS:
            _print(self.out, HELP)
        elif command == ":debug":
            self.debug = not self.debug
            self.kb.set_recording(self.debug)
            _print(self.out, f"(debug {'on' if self.debug else 'off'})")
        elif command == ":kb":
            self.show_kb(rest)
        elif command == ":mode":
            self.mode(rest.strip())
        elif text.startswith(":"):
            _print(self.out, f"(unknown command {command!r}: type help for the commands)")
        else:
            self.say(text)

    def say(self, text: str) -> None:
        """Handle one utterance and print the reply (and the debug view); a farewell closes the chat."""
        if self.debug:
            self._show_parse(text)
            self.kb.take_calls()
        try:
            reply = self.session.handle(text)
        except Exception as exc:   # Session.handle never raises; belt and braces for a live demo
            log.exception("the session raised on %r", text)
            _print(self.out, f"(internal error: {type(exc).__name__}: {exc})")
            return
        if self.debug:
            self._show_turn(reply)
        _print(self.out, reply.text)
        self.closed = bool(getattr(reply, "closing", False))

    def mode(self, name: str) -> None:
        """``:mode``: say the mode; ``:mode NAME``: start it and print the robot's opening line."""
        from dialogs.modes import ModeError, enter
        if not name:
            _print(self.out, f"(mode {self.session.mode_name})")
            return
        try:
            opening = enter(self.session, name)
        except ModeError as exc:
            _print(self.out, f"({exc})")
            return
        _print(self.out, f"(mode {self.session.mode_name})")
        if opening is not None:
            _print(self.out, opening.text)

    def _show_turn(self, reply: Any) -> None:
        """One line per referent the turn grounded, then the KB calls, the statements it changed, the kind."""
        doc = getattr(self.session, "last_doc", None)
        for line in referent_lines(doc):
            _print(self.out, "  " + line)
        for call in self.kb.take_calls():
            _print(self.out, "  kb: " + call.describe(DEBUG_LIMIT))
        for sign, changes in (("+", reply.added), ("-", reply.removed)):
            for model, stmts in (changes or {}).items():
                for stmt in stmts:
                    _print(self.out, f"  {sign} [{model}] {stmt}")
        extra = f" answer={reply.answer!r}" if reply.answer is not None else ""
        _print(self.out, f"  ({reply.kind}{extra})")

    def _show_parse(self, text: str) -> None:
        """Print the parse of the input, one compact JSON line per sentence (whole, not cut)."""
        if self.session.pending:
            _print(self.out, "  parse: (answer to the pending question)")
        try:
            from dialogs.parser import parse
            language = getattr(self.session, "language", None)
            result = parse(text, language.lexicon if language is not None else None)
            data = result.to_json() if hasattr(result, "to_json") else result
            for sentence in data.get("sentences", []):
                _print(self.out, "  parse: " + json.dumps(_compact(sentence), ensure_ascii=False))
        except Exception as exc:   # the debug view must not stop the chat; the parser logs its own bugs
            log.exception("the debug parse failed on %r", text)
            _print(self.out, f"  parse: (failed: {type(exc).__name__}: {exc})")

    def show_kb(self, pattern: str) -> None:
        """``:kb PATTERN``: the statements of the robot's and the speaker's models that match."""
        import kb_client

        terms = pattern.split()
        if len(terms) < 3:
            _print(self.out, "(give a pattern of three terms, e.g. :kb ?x isIn cardBoardBox, or :kb * isOn table)")
            return
        self.kb.set_recording(False)
        try:
            for model in dict.fromkeys([self.session.robot, self.session.speaker]):
                found = matching(self.kb, pattern, model)
                for stmt in found[:KB_SHOWN]:
                    _print(self.out, f"  [{model}] {stmt}")
                if len(found) > KB_SHOWN:
                    _print(self.out, f"  [{model}] … {len(found) - KB_SHOWN} more")
                if not found:
                    _print(self.out, f"  [{model}] (nothing matches)")
        except kb_client.KbError as exc:
            _print(self.out, f"(the KB refused the pattern: {exc})")
        finally:
            self.kb.set_recording(self.debug)


def matching(kb: Any, pattern: str, model: str) -> list[str]:
    """The statements of ``model`` matching ``pattern`` (``*`` is anything, ``?x`` a variable), sorted."""
    import kb_client
    from kb_client.terms import tokenize

    terms = tokenize(pattern)
    if len(terms) != 3:
        raise kb_client.KbError(f"{pattern!r} is not three terms")
    terms = [f"?any{i}" if t.startswith("?__") else t for i, t in enumerate(terms)]   # `*`: a variable we show
    found = {" ".join(_shown(b.get(t[1:], t)) if t.startswith("?") else t for t in terms)
             for b in kb.find([" ".join(terms)], models=[model])}
    return sorted(found)


def referent_lines(doc: Any) -> list[str]:
    """"resolved 'the box' → cardBoardBox (by: last mentioned)": what each group of the turn stood for."""
    if doc is None:
        return []
    lines = []
    for unit in doc.units:
        for key, g in unit.groundings.items():
            words = g.group.text or " ".join(w for w in [g.group.det] + [a for a, _ in g.group.adjectives]
                                             + [g.group.noun] if w)
            if g.ids:
                got = ", ".join(g.ids)
            elif g.cls:
                got = f"the class {g.cls}" if g.description is None else f"a description of {g.cls}"
            elif g.description is not None:
                got = "a description"
            elif g.features:
                got = ", ".join(f"{p} {v}" for p, v in g.features)
            else:
                got = f"nothing ({type(g.cause).__name__})"
            how = f" (by: {g.by})" if g.by else ""
            lines.append(f"resolved {words!r} → {got}{how}   [{key}]")
        for key, action in unit.actions.items():
            roles = ", ".join(f"{f.predicate} {' '.join(f.grounding.ids)}" for f in action.fillers)
            lines.append(f"action {action.verb!r} → {action.concept}({roles})   [{key}]")
        if unit.pending is not None:
            lines.append(f"ambiguous {unit.pending.group.noun!r}: {', '.join(unit.pending.candidates)}")
    if doc.kb_calls:
        lines.append(f"kb calls: {doc.kb_calls}")
    return lines


def _shown(value: Any) -> str:
    """A KB value as a term of a statement: ids as they are, text quoted, numbers and booleans bare."""
    from kb_client.terms import value_to_term

    if isinstance(value, str):
        return value if re.fullmatch(r"[A-Za-z_][\w.\-]*(:[\w.\-]+)?|<[^>]*>", value) else json.dumps(value, ensure_ascii=False)
    return value_to_term(value)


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


def _open_chat(args: argparse.Namespace, out: TextIO) -> Optional[tuple[Chat, Any, str]]:
    """Check the options, set up the scene and the session; None (after saying why on stderr) if it cannot."""
    from dialogs.scenario import ScenarioError, check_id
    from dialogs.scene import open_scene_for, warm_up

    if args.speaker is not None:
        try:
            check_id(args.speaker, "--speaker", "--speaker")
        except ScenarioError as exc:
            print(f"dialogs chat: {exc}", file=sys.stderr)
            return None
    scene = open_scene_for("dialogs chat", args.scenario, args.kb)
    if scene is None:
        return None
    speaker = args.speaker or scene.speaker
    warning = scene.ensure_agent(speaker)
    if warning:
        print(f"dialogs chat: warning: {warning}", file=sys.stderr)

    from dialogs.evaluation.instrument import RecordingKB
    from dialogs.session import Session

    warm_up()   # load the language model now, so that the first reply comes as fast as the others
    recorder = RecordingKB(scene.kb, record=args.debug)
    chat = Chat(Session(recorder, speaker, scene.robot), recorder, out, debug=args.debug)
    return chat, scene, speaker


def run(args: argparse.Namespace, stdin: Optional[TextIO] = None, out: Optional[TextIO] = None) -> int:
    """Run the chat until Ctrl-D, "quit", a farewell, or the end of piped input."""
    from dialogs.scenario import BUILTIN_SCENARIO

    stdin = stdin or sys.stdin
    out = out or sys.stdout
    if isinstance(stdin, io.TextIOWrapper):
        stdin.reconfigure(errors="replace")   # a stray byte must not end the chat
    interactive = stdin.isatty()
    opened = _open_chat(args, out)
    if opened is None:
        return 2
    chat, scene, speaker = opened
    if interactive:
        _setup_readline()
        where = scene.scenario.path.name if scene.scenario.path else "scenario"
        mode = f", mode {args.mode}" if args.mode != "chat" else ""
        _print(out, f"Dialogs chat — scene {where}{mode}, you are {speaker!r}, the robot is {scene.robot!r}.")
        hint = 'Try "what is in the box?". ' if scene.scenario.path == BUILTIN_SCENARIO and not mode else ""
        _print(out, f'{hint}Type "help" for more, "quit" or Ctrl-D to leave.')
    if args.mode != "chat":
        from dialogs.modes import enter
        opening = enter(chat.session, args.mode)
        if opening is not None:
            _print(out, opening.text)
    try:
        _loop(chat, stdin, interactive, f"{speaker}> ")
    finally:
        if interactive:
            _print(out, "")
        try:
            scene.kb.close()
        except (OSError, KbError):     # the chat is over: a KB that cannot close cleanly changes nothing
            log.debug("closing the KB failed", exc_info=True)
    return 0


def _loop(chat: Chat, stdin: TextIO, interactive: bool, prompt: str) -> None:
    """Read lines until the chat is closed or the input ends."""
    while not chat.closed:
        try:
            line = input(prompt) if interactive else stdin.readline()
            if not interactive and line == "":
                break   # end of piped input
            chat.line(line)
        except EOFError:   # Ctrl-D
            break
        except KeyboardInterrupt:   # Ctrl-C: drop the current line (or reply), keep the chat
            _print(chat.out, "")
