"""``dialogs xmpp``: answer XMPP chat messages as the robot, one dialogue session per allowed JID.

Heavy imports (slixmpp, spaCy, the KB) happen in ``run``, so ``--help`` is instant.
"""

from __future__ import annotations

import argparse
import logging
import os
import sys
from typing import Optional

from dialogs.modes import MODE_NAMES


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Declare the options of ``dialogs xmpp``."""
    parser.add_argument("--jid", required=True, metavar="ROBOT_JID", help="the robot's account, e.g. jido@example.org")
    parser.add_argument("--password-file", required=True, metavar="FILE",
                        help="file holding the account's password (a trailing newline is ignored)")
    parser.add_argument("--server", metavar="HOST[:PORT]",
                        help="connect here instead of the server found from the JID's domain (default port 5222)")
    parser.add_argument("--ca-file", metavar="FILE",
                        help="trust this CA/self-signed certificate for the server's TLS (default: $SSL_CERT_FILE "
                             "or the system's CAs)")
    parser.add_argument("--allow", nargs="+", action="extend", default=[], metavar="JID[=SPEAKER]",
                        help="JIDs whose messages are answered, each optionally with its speaker id in the scene "
                             "(default: the JID's local part); messages from others are ignored and logged")
    parser.add_argument("--kb", default="embedded", metavar="embedded|HOST:PORT",
                        help="the embedded KB (default) or a KB-API server (reset to the scenario)")
    parser.add_argument("--scenario", metavar="FILE",
                        help="scenario YAML (docs/spec/scenario-format.md); default: the built-in living room")
    parser.add_argument("--mode", default="chat", choices=MODE_NAMES,
                        help="the dialogue mode of every person's session (default chat, the plain dialogue); a "
                             "message /mode NAME switches the mode of that person's dialogue")
    parser.epilog = ("Exit status: 0 stopped by SIGINT/SIGTERM, 2 bad options, unreadable password file or a scene "
                     "that cannot be set up (the reason in one line on stderr).")


def parse_server(text: Optional[str]) -> Optional[tuple[str, int]]:
    """``HOST[:PORT]`` (``[v6]:PORT`` too) to ``(host, port)``; ValueError if malformed."""
    if not text:
        return None
    host, port = text, 5222
    if text.startswith("["):
        host, _, rest = text[1:].partition("]")
        if rest:
            port = int(rest.lstrip(":"))
    elif text.count(":") == 1:
        host, port_text = text.split(":")
        port = int(port_text)
    if not host or not 0 < port < 65536:
        raise ValueError(text)
    return host, port


def parse_allow(entries: list[str]) -> dict[str, str]:
    """``["tom@x=TOM", "jerry@x"]`` to ``{bare JID: speaker}``; ValueError naming the bad entry."""
    from slixmpp import JID
    from slixmpp.jid import InvalidJID

    from dialogs.scene import speaker_problem

    allowed: dict[str, str] = {}
    for entry in entries:
        jid_text, _, speaker = entry.partition("=")
        try:
            jid = JID(jid_text.strip())
        except InvalidJID as exc:
            raise ValueError(f"--allow {entry!r}: not a JID ({exc})") from None
        if not jid.bare:
            raise ValueError(f"--allow {entry!r}: not a JID")
        speaker = speaker.strip() or jid.user
        problem = speaker_problem(speaker)
        if problem:
            raise ValueError(f"--allow {entry!r}: {problem}; give a speaker id as JID=SPEAKER")
        allowed[jid.bare] = speaker
    return allowed


def read_password(path: str) -> str:
    """The password in ``path``, without its trailing newline; ValueError if empty."""
    with open(path, encoding="utf-8") as f:
        password = f.read().rstrip("\r\n")
    if not password:
        raise ValueError(f"the password file {path} is empty")
    return password


def run(args: argparse.Namespace) -> int:
    """Build the scene, log in, and answer until interrupted (SIGINT/SIGTERM)."""
    import asyncio
    import signal

    if args.log_level != "debug":
        logging.getLogger("slixmpp").setLevel(logging.WARNING)
    from slixmpp import JID
    from slixmpp.jid import InvalidJID

    try:
        jid = JID(args.jid)
        if not jid.user or not jid.domain:
            raise InvalidJID("expected user@domain")
        address = parse_server(args.server)
        allowed = parse_allow(args.allow)
        password = read_password(args.password_file)
        ca_file = args.ca_file or os.environ.get("SSL_CERT_FILE") or None
        if ca_file and not os.path.isfile(ca_file):
            raise ValueError(f"no such CA file: {ca_file}")
    except InvalidJID as exc:
        print(f"dialogs xmpp: --jid {args.jid!r} is not a JID: {exc}", file=sys.stderr)
        return 2
    except (OSError, ValueError) as exc:
        print(f"dialogs xmpp: {exc}", file=sys.stderr)
        return 2
    if not allowed:
        logging.getLogger(__name__).warning("no --allow given: every message will be ignored")

    from dialogs.scene import open_scene_for, warm_up
    from dialogs.xmpp.bot import DialogsBot

    scene = open_scene_for("dialogs xmpp", args.scenario, args.kb)
    if scene is None:
        return 2
    for jid_text, speaker in allowed.items():
        if speaker == scene.robot:
            print(f"dialogs xmpp: --allow {jid_text}: {speaker!r} is the robot of the scenario; "
                  "give a speaker id as JID=SPEAKER", file=sys.stderr)
            return 2
    for speaker in dict.fromkeys(allowed.values()):
        warning = scene.ensure_agent(speaker)
        if warning:
            logging.getLogger(__name__).warning("--allow: %s", warning)
    warm_up()

    loop = asyncio.new_event_loop()
    asyncio.set_event_loop(loop)
    stop = asyncio.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        loop.add_signal_handler(sig, stop.set)
    bot = DialogsBot(str(jid), password, scene.new_session, allowed, address=address, ca_file=ca_file,
                     mode=None if args.mode == "chat" else args.mode)
    bot.start()
    try:
        loop.run_until_complete(stop.wait())
        loop.run_until_complete(asyncio.wait_for(bot.stop(), timeout=5))
    except asyncio.TimeoutError:
        pass
    finally:
        loop.run_until_complete(_cancel_tasks())
        loop.close()
    return 0


async def _cancel_tasks() -> None:
    """Finish every task left on the loop (slixmpp's filters, pings), so the process exits cleanly."""
    import asyncio

    tasks = [t for t in asyncio.all_tasks() if t is not asyncio.current_task()]
    for task in tasks:
        task.cancel()
    await asyncio.gather(*tasks, return_exceptions=True)
