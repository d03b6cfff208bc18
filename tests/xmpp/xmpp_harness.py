"""Harness of the XMPP tests: a private prosody on loopback, and a slixmpp user client in a thread.

Prosody runs with a generated config (own data dir, pid file, free port,
``run_as_root`` for CI), a throwaway self-signed certificate made with
openssl, and accounts registered with prosodyctl. Every wait has a deadline
and every process started here is stopped, whatever the test outcome.
"""

from __future__ import annotations

import asyncio
import os
import queue
import shutil
import signal
import socket
import subprocess
import threading
import time
from pathlib import Path
from typing import Optional

DOMAIN = "localhost"
PROSODY = shutil.which("prosody")
PROSODYCTL = shutil.which("prosodyctl")
OPENSSL = shutil.which("openssl")

CONFIG = """\
-- Generated for one test run: loopback only, no s2s, no HTTP, TLS with a throwaway certificate.
pidfile = "{dir}/prosody.pid"
data_path = "{dir}/data"
certificates = "{dir}/certs"
run_as_root = true
interfaces = {{ "127.0.0.1" }}
c2s_ports = {{ {port} }}
c2s_direct_tls_ports = {{ }}
legacy_ssl_ports = {{ }}
s2s_ports = {{ }}
http_ports = {{ }}
https_ports = {{ }}
modules_enabled = {{ "roster", "saslauth", "tls", "disco", "ping", "posix" }}
modules_disabled = {{ "s2s", "offline" }}
authentication = "internal_plain"
storage = "internal"
c2s_require_encryption = true
allow_registration = false
log = {{ info = "{dir}/prosody.log" }}
VirtualHost "{domain}"
  ssl = {{ key = "{dir}/certs/{domain}.key", certificate = "{dir}/certs/{domain}.crt" }}
"""


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def wait_until(predicate, timeout: float, what: str, interval: float = 0.1):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(interval)
    raise TimeoutError(f"timed out after {timeout} s waiting for {what}")


class Prosody:
    """A private prosody server; ``start``/``stop``/``restart`` keep the same port and accounts."""

    def __init__(self, root: Path):
        self.dir = root
        self.port = free_port()
        self.config = root / "prosody.cfg.lua"
        self.ca_file = root / "certs" / f"{DOMAIN}.crt"
        self.process: Optional[subprocess.Popen] = None
        (root / "data").mkdir(parents=True)
        (root / "certs").mkdir()
        subprocess.run([OPENSSL, "req", "-x509", "-newkey", "rsa:2048", "-nodes", "-days", "2",
                        "-keyout", str(root / "certs" / f"{DOMAIN}.key"), "-out", str(self.ca_file),
                        "-subj", f"/CN={DOMAIN}", "-addext", f"subjectAltName=DNS:{DOMAIN}"],
                       check=True, capture_output=True, timeout=60)
        self.config.write_text(CONFIG.format(dir=root, port=self.port, domain=DOMAIN))

    def register(self, user: str, password: str) -> str:
        subprocess.run([PROSODYCTL, "--config", str(self.config), "register", user, DOMAIN, password],
                       check=True, capture_output=True, timeout=60, stdin=subprocess.DEVNULL)
        return f"{user}@{DOMAIN}"

    def start(self) -> None:
        with open(self.dir / "stdout.log", "ab") as out:   # the child keeps its own copy of the descriptor
            self.process = subprocess.Popen([PROSODY, "--config", str(self.config), "-F"],
                                            stdin=subprocess.DEVNULL, stdout=out, stderr=subprocess.STDOUT,
                                            start_new_session=True)

        def listening() -> bool:
            if self.process.poll() is not None:
                raise RuntimeError(f"prosody exited with {self.process.returncode}: {self.log()}")
            with socket.socket() as sock:
                sock.settimeout(1)
                return sock.connect_ex(("127.0.0.1", self.port)) == 0

        wait_until(listening, 30, "prosody to listen")

    def stop(self) -> None:
        if self.process is None or self.process.poll() is not None:
            return
        for sig in (signal.SIGTERM, signal.SIGKILL):
            try:
                os.killpg(self.process.pid, sig)
                self.process.wait(timeout=10)
                return
            except ProcessLookupError:
                return
            except subprocess.TimeoutExpired:
                continue

    def restart(self) -> None:
        self.stop()
        self.start()

    def log(self) -> str:
        parts = [p.read_text(errors="replace") for p in (self.dir / "prosody.log", self.dir / "stdout.log")
                 if p.exists()]
        return "\n".join(parts)[-4000:]


class ChatClient:
    """A person's XMPP client (slixmpp) running in its own thread; ``say`` sends, ``next_reply`` receives."""

    def __init__(self, jid: str, password: str, port: int, ca_file: Path):
        import slixmpp

        self.replies: "queue.Queue[tuple[str, str]]" = queue.Queue()
        self.online = threading.Event()
        self.loop = asyncio.new_event_loop()
        self.client = slixmpp.ClientXMPP(jid, password, loop=self.loop)
        self.client.ca_certs = ca_file
        self.client.add_event_handler("session_start", self._started)
        self.client.add_event_handler("message", self._message)
        self.thread = threading.Thread(target=self.loop.run_forever, daemon=True)
        self.thread.start()
        self.loop.call_soon_threadsafe(self.client.connect, "127.0.0.1", port)
        if not self.online.wait(30):
            self.close()
            raise TimeoutError(f"{jid} could not log in within 30 s")

    async def _started(self, _event) -> None:
        self.client.send_presence()
        self.online.set()

    def _message(self, msg) -> None:
        if msg["type"] in ("chat", "normal") and msg["body"]:
            self.replies.put((msg["from"].bare, msg["body"]))

    def say(self, to: str, text: str) -> None:
        self.loop.call_soon_threadsafe(lambda: self.client.send_message(mto=to, mbody=text, mtype="chat"))

    def next_reply(self, timeout: float = 60) -> tuple[str, str]:
        try:
            return self.replies.get(timeout=timeout)
        except queue.Empty:
            raise TimeoutError(f"no reply within {timeout} s") from None

    def ask(self, to: str, text: str, timeout: float = 60) -> str:
        """Send a message and return the text of the next reply from ``to``."""
        self.say(to, text)
        sender, body = self.next_reply(timeout)
        assert sender == to, (sender, body)
        return body

    def close(self) -> None:
        """Log out, finish every task of the client's loop, and stop its thread."""
        async def leave():
            try:
                await asyncio.wait_for(self.client.disconnect(wait=1.0), 5)
            except Exception:
                pass
            tasks = [t for t in asyncio.all_tasks() if t is not asyncio.current_task()]
            for task in tasks:
                task.cancel()
            await asyncio.gather(*tasks, return_exceptions=True)
        if self.loop.is_closed():
            return
        try:
            asyncio.run_coroutine_threadsafe(leave(), self.loop).result(15)
        except Exception:
            pass
        self.loop.call_soon_threadsafe(self.loop.stop)
        self.thread.join(10)
        if not self.thread.is_alive():
            self.loop.close()
