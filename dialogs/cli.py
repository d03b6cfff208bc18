"""The ``dialogs`` command: one sub-command per job.

Each sub-command lives in its own module, which exposes
``add_arguments(parser)`` and ``run(args) -> int``; the module is imported only
when its command runs (or its --help is asked), so that ``dialogs --help`` is
instant and never loads spaCy.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import sys

from dialogs import __version__
from dialogs.datafiles import DataFileError

# name -> (module, one-line help)
COMMANDS: dict[str, tuple[str, str]] = {
    "chat": ("dialogs.repl", "talk to the robot in an interactive prompt (built-in demo scene by default)"),
    "parse": ("dialogs.parser.cli", "print the grammatical structure of English text"),
    "eval": ("dialogs.evaluation.cli", "run dialogue corpus files against the real pipeline"),
    "check": ("dialogs.check", "validate action libraries, corpus files and scenario files without running them"),
    "serve": ("dialogs.rest.cli", "serve dialogue sessions over HTTP (REST + web chat page)"),
    "xmpp": ("dialogs.xmpp.cli", "answer XMPP chat messages as the robot"),
    "replay": ("dialogs.replay.cli", "replay a recording of dialogs serve or dialogs-kb --record and report the "
                                     "first divergence"),
}
#: Said under a command's --help when its module does not say it (the parser's CLI lives with the parser).
EPILOGS = {
    "parse": "The --json output is specified in docs/spec/parse-format.md. "
             "Exit status: 0, 1 when no spaCy model is installed, 2 bad arguments.",
}
LOG_LEVELS = ("debug", "info", "warning", "error", "critical")
#: Default --log-level per command: servers tell what they do; a chat only shows replies.
DEFAULT_LOG_LEVEL = {"serve": "info", "xmpp": "info", "chat": "critical"}
LOG_FORMAT = {"chat": "  log: %(levelname)s %(name)s: %(message)s"}
EXIT_CODES = ("Exit status: 0 success; 1 the job failed (a case failed, a file is invalid, the server stopped on "
              "an error); 2 bad arguments or unusable input (named on stderr); 130 interrupted.")


def build_parser(argv: list[str]) -> argparse.ArgumentParser:
    """The argument parser; only the module of the command being run (or helped) is imported."""
    parser = argparse.ArgumentParser(
        prog="dialogs",
        description="Dialogs: situated natural-language grounding for robots.",
        epilog="Run 'dialogs COMMAND --help' for a command's options. Formats: docs/spec/. " + EXIT_CODES,
    )
    parser.add_argument("--version", action="version", version=f"dialogs {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    wanted = next((a for a in argv if not a.startswith("-")), None)
    for name, (module, help_text) in COMMANDS.items():
        p = sub.add_parser(name, help=help_text, description=help_text)
        if name == wanted:
            mod = importlib.import_module(module)
            mod.add_arguments(p)
            p.epilog = p.epilog or EPILOGS.get(name)
            for action in p._actions:   # the parser's CLI still names ../shared/spec (lead: to change there)
                action.help = action.help and action.help.replace("shared/spec/", "docs/spec/")
            _common_options(p, name)
            p.set_defaults(_run=mod.run)
    return parser


def _common_options(p: argparse.ArgumentParser, name: str) -> None:
    """--version and --log-level on every command."""
    p.add_argument("--version", action="version", version=f"dialogs {__version__}")
    p.add_argument("--log-level", choices=LOG_LEVELS, default=None,
                   help=f"how much to log on stderr (default: {DEFAULT_LOG_LEVEL.get(name, 'warning')})")


def main(argv: list[str] | None = None) -> int:
    """Run one command; its exit status (2 without a command: the help goes to stderr)."""
    argv = sys.argv[1:] if argv is None else argv
    parser = build_parser(argv)
    args = parser.parse_args(argv)
    if not getattr(args, "_run", None):
        parser.print_help(sys.stderr)
        return 2
    if args.log_level is None and getattr(args, "debug", False):
        args.log_level = "warning"         # chat --debug shows the pipeline's warnings and errors
    args.log_level = args.log_level or DEFAULT_LOG_LEVEL.get(args.command, "warning")
    level = args.log_level
    logging.basicConfig(level=level.upper(), format=LOG_FORMAT.get(args.command, "%(asctime)s %(levelname)s "
                                                                                  "%(name)s: %(message)s"))
    try:
        return int(args._run(args) or 0)
    except DataFileError as exc:      # a data file read late (e.g. a language file): one line, no traceback
        print(f"dialogs {args.command}: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
