"""``dialogs serve``: serve dialogue sessions over HTTP (REST API, OpenAPI at /docs, chat page at /).

Heavy imports (FastAPI, spaCy, the KB) happen in ``run``, so ``--help`` is instant.
"""

from __future__ import annotations

import argparse
import errno
import os
import socket
import sys

from kb_client.access import is_loopback


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Declare the options of ``dialogs serve``."""
    parser.add_argument("--host", default="127.0.0.1",
                        help="address to listen on (default 127.0.0.1; any other needs a token)")
    parser.add_argument("--port", type=int, default=8000, help="TCP port (default 8000)")
    parser.add_argument("--kb", default="embedded", metavar="embedded|HOST:PORT",
                        help="the embedded KB (default) or a KB-API server (reset to the scenario)")
    parser.add_argument("--scenario", metavar="FILE",
                        help="scenario YAML (docs/spec/scenario-format.md); default: the built-in living room")
    parser.add_argument("--token", default=None,
                        help="require 'Authorization: Bearer TOKEN' on every route but /healthz "
                             "(default: $DIALOGS_TOKEN)")
    parser.add_argument("--session-ttl", type=float, default=1800.0, metavar="SECONDS",
                        help="drop sessions idle for this long (default 1800; 0 = never)")
    parser.add_argument("--max-sessions", type=int, default=1000,
                        help="refuse new sessions (503) beyond this many live ones (default 1000)")
    parser.add_argument("--per-client", type=int, default=100, metavar="N",
                        help="live sessions one client address may hold (default 100; a 429 beyond)")
    parser.add_argument("--access-log", action="store_true", help="log every request")
    parser.add_argument("--record", metavar="FILE",
                        help="write every KB request and every dialogue turn to FILE as JSON Lines, for "
                             "'dialogs replay FILE' (FILE is overwritten)")
    parser.epilog = ("OpenAPI documentation at /docs, the chat page at /, the live KB view at /kb. Exit status: "
                     "0 stopped by a signal, 1 the server could not run, 2 bad options, port already in use, a "
                     "--record file that cannot be written, or a scene that cannot be set up (the reason in one "
                     "line on stderr).")


def run(args: argparse.Namespace) -> int:
    """Check the security options, build the scene, and serve until interrupted."""

    token = args.token or os.environ.get("DIALOGS_TOKEN") or None
    if not token and not is_loopback(args.host):
        print(f"dialogs serve: refusing to listen on {args.host!r} without a token: anyone who can reach it "
              "could talk to the robot and change its knowledge. Give --token TOKEN (or set DIALOGS_TOKEN), "
              "or listen on 127.0.0.1.", file=sys.stderr)
        return 2
    if not 0 < args.port < 65536:
        print(f"dialogs serve: invalid port {args.port}", file=sys.stderr)
        return 2
    busy = port_problem(args.host, args.port)
    if busy:   # said before spaCy and the KB load, not after
        print(f"dialogs serve: {busy}", file=sys.stderr)
        return 2

    import uvicorn

    from dialogs.rest.app import create_app
    from dialogs.scene import open_scene_for, warm_up

    recording = Recording(args.record, args.kb) if args.record else None
    if recording is not None and recording.problem:
        print(f"dialogs serve: cannot write --record {args.record}: {recording.problem}", file=sys.stderr)
        return 2
    scene = open_scene_for("dialogs serve", args.scenario, args.kb, wrap=recording.wrap if recording else None)
    if scene is None:
        return 2
    if recording is not None:
        scene.kb.client = "rest"   # from here on, the requests that are no dialogue step come from REST clients
    warm_up()
    app = create_app(scene, token=token, session_ttl=args.session_ttl, max_sessions=args.max_sessions,
                     per_client=args.per_client, recorder=recording.recorder if recording else None)
    # Live KB views stream for ever: past this, a stopping server closes them instead of waiting.
    config = uvicorn.Config(app, host=args.host, port=args.port, log_level=args.log_level,
                            access_log=args.access_log, server_header=False, timeout_graceful_shutdown=2)
    server = uvicorn.Server(config)
    try:
        server.run()
    finally:
        if recording is not None and recording.recorder is not None:
            recording.recorder.close()
    return 0 if server.started else 1


class Recording:
    """``--record FILE``: the file is checked at once; the recorder starts when the scene's KB exists."""

    def __init__(self, path: str, kb_address: str):
        self.path, self.kb_address = path, kb_address
        self.recorder = None
        try:
            open(path, "a").close()
            self.problem = ""
        except OSError as exc:
            self.problem = exc.strerror or str(exc)

    def wrap(self, kb, scenario):
        """The scene's KB, recorded; the header says how to make the same fresh KB again."""
        from dialogs.scenario import ALL
        from kb_client.record import Recorder, RecordingKB

        self.recorder = Recorder(self.path, "dialogs serve", {
            "ontology": scenario.ontology, "address": self.kb_address, "robot": scenario.robot,
            "speaker": scenario.speaker, "agents": scenario.agents(), "shared": list(scenario.kb.get(ALL, ())),
            "scenario": str(scenario.path) if scenario.path else None})
        return RecordingKB(kb, self.recorder, client="scene")


def port_problem(host: str, port: int) -> str:
    """Why the server could not listen on ``host:port`` (already in use, no such address...), or ""."""
    try:
        infos = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM, flags=socket.AI_PASSIVE)
    except OSError as exc:
        return f"cannot listen on {host!r}: {exc}"
    family, kind, proto, _, address = infos[0]
    with socket.socket(family, kind, proto) as probe:
        probe.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)   # as uvicorn does: TIME_WAIT is no obstacle
        try:
            probe.bind(address)
        except OSError as exc:
            if exc.errno == errno.EADDRINUSE:
                return f"port {port} on {host} is already in use (another dialogs serve?); choose one with --port"
            return f"cannot listen on {host}:{port}: {exc.strerror or exc}"
    return ""
