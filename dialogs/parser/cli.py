"""``dialogs parse``: print the grammatical structure of English text (tree or the spec's JSON)."""

from __future__ import annotations

import argparse
import json
import sys


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``dialogs parse``."""
    parser.add_argument("text", nargs="*", help="text to parse (read from standard input when omitted)")
    parser.add_argument("--json", action="store_true", help="print the JSON of shared/spec/parse-format.md")
    parser.add_argument("--lines", action="store_true",
                        help="treat each standard-input line as a separate input (JSON Lines with --json)")


def run(args: argparse.Namespace) -> int:
    """Parse and print; returns the exit code (1 when no spaCy model is installed)."""
    from dialogs.language import LanguageDataError, load_language
    from dialogs.nlp import ModelNotFound, load_nlp
    from dialogs.parser import parse_many
    from dialogs.parser.render import render

    try:
        load_nlp()
    except ModelNotFound as exc:
        print(f"dialogs parse: {exc}", file=sys.stderr)
        return 1
    try:
        lexicon = load_language().lexicon
    except LanguageDataError as exc:
        print(f"dialogs parse: {exc}", file=sys.stderr)
        return 2
    # Any bytes in, UTF-8 out: undecodable input becomes U+FFFD instead of a traceback (or, in the
    # C locale, of invalid UTF-8 echoed into the JSON).
    for stream in (sys.stdin, sys.stdout):
        if hasattr(stream, "reconfigure"):
            stream.reconfigure(encoding="utf-8", errors="replace")
    if args.text:
        inputs = [" ".join(args.text)]
    elif args.lines:
        inputs = [line.rstrip("\r\n") for line in sys.stdin]
    else:
        inputs = [sys.stdin.read()]
    out = sys.stdout
    # Parse in batches so that a long --lines input streams and memory stays bounded.
    batch = 64
    for start in range(0, len(inputs), batch):
        for result in parse_many(inputs[start:start + batch], lexicon):
            if args.json:
                indent = None if args.lines else 2
                out.write(json.dumps(result.to_json(), ensure_ascii=False, indent=indent) + "\n")
            else:
                out.write(render(result) + "\n")
                if args.lines:
                    out.write("\n")
        out.flush()
    return 0
