"""The ``dialogs`` command: one sub-command per job.

Each sub-command lives in its own module, which exposes
``add_arguments(parser)`` and ``run(args) -> int``; the module is imported only
when its command runs (or its --help is asked), so that ``dialogs --help`` is
instant and never loads spaCy.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from dialogs import __version__

# name -> (module, one-line help)
COMMANDS: dict[str, tuple[str, str]] = {
    "chat": ("dialogs.repl", "talk to the robot in an interactive prompt (built-in demo scene by default)"),
    "parse": ("dialogs.parser.cli", "print the grammatical structure of English text"),
    "eval": ("dialogs.evaluation.cli", "run dialogue corpus files against the real pipeline"),
    "serve": ("dialogs.rest.cli", "serve dialogue sessions over HTTP (REST + web chat page)"),
    "xmpp": ("dialogs.xmpp.cli", "answer XMPP chat messages as the robot"),
}


def build_parser(argv: list[str]) -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="dialogs",
        description="Dialogs: situated natural-language grounding for robots.",
    )
    parser.add_argument("--version", action="version", version=f"dialogs {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    # Only the module of the command being run is imported.
    wanted = next((a for a in argv if not a.startswith("-")), None)
    for name, (module, help_text) in COMMANDS.items():
        p = sub.add_parser(name, help=help_text, description=help_text)
        if name == wanted:
            mod = importlib.import_module(module)
            mod.add_arguments(p)
            p.set_defaults(_run=mod.run)
    return parser


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    parser = build_parser(argv)
    args = parser.parse_args(argv)
    if not getattr(args, "_run", None):
        parser.print_help()
        return 0 if not argv else 2
    try:
        return int(args._run(args) or 0)
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
