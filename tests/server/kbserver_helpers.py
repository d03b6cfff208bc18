"""Fixtures and helpers of the KB-server suite: real servers on 127.0.0.1 and a raw socket client.

Servers are threads (``ServerThread``) or subprocesses (dialogs-kb, knowledge_core) on a port
the kernel picks (``--port 0``), always stopped at teardown; pytest-timeout bounds every test.
This is a uniquely named module, imported by the test modules, rather than a ``conftest.py``:
other test folders do ``from conftest import ...``, which breaks when two conftests meet.
"""

import os
import queue
import signal
import socket
import subprocess
import sys
import threading
import time

import pytest

import kb_client
from kb_client import protocol
from kb_client.server import ServerThread

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
MINI = os.path.join(ROOT, "tests", "kb", "data", "mini.ttl")


class Process:
    """A server subprocess that prints a ready line with its port; stopped with SIGTERM."""

    def __init__(self, argv, ready_marker, timeout=60.0, env=None):
        self.argv = argv
        self.proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                     cwd=ROOT, env=env)
        self.stderr_lines = []
        lines = queue.Queue()
        threading.Thread(target=self._pump, args=(self.proc.stdout, lines), daemon=True).start()
        threading.Thread(target=self._pump_err, daemon=True).start()
        deadline = time.time() + timeout
        self.port, self.ready_line = None, ""
        while time.time() < deadline:
            try:
                line = lines.get(timeout=0.2)
            except queue.Empty:
                if self.proc.poll() is not None:
                    break
                continue
            if line is None:
                break
            if ready_marker in line:  # "dialogs-kb ready on 127.0.0.1:PORT" or "READY PORT reasoner=..."
                self.ready_line = line.strip()
                after = line.split(ready_marker, 1)[1].split()[0]
                self.port = int(after.rsplit(":", 1)[-1])
                break
        if self.port is None:
            self.proc.kill()
            self.proc.wait()
            raise RuntimeError(f"{argv} did not start: {''.join(self.stderr_lines)[-2000:]}")

    @staticmethod
    def _pump(stream, lines):
        for line in stream:
            lines.put(line)
        lines.put(None)

    def _pump_err(self):
        for line in self.proc.stderr:
            self.stderr_lines.append(line)

    @property
    def address(self):
        return f"127.0.0.1:{self.port}"

    def stop(self, sig=signal.SIGTERM, timeout=15):
        """Signal the server and wait; returns its exit code."""
        if self.proc.poll() is None:
            self.proc.send_signal(sig)
            try:
                self.proc.wait(timeout)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        return self.proc.returncode


def start_dialogs_kb(*args, port=0):
    """``dialogs-kb`` as a subprocess (``python -m kb_client.server``)."""
    return Process([sys.executable, "-m", "kb_client.server", "--port", str(port), *args], "dialogs-kb ready on")


def start_knowledgecore(*ontologies, port=0):
    """A real knowledge_core 2.8.10 server (our launcher, see knowledgecore_server.py)."""
    return Process([sys.executable, os.path.join(HERE, "knowledgecore_server.py"), str(port), *ontologies],
                   "READY")


class Raw:
    """A bare socket client: send any bytes, read framed messages."""

    def __init__(self, port, timeout=10.0):
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=timeout)
        self.frames = protocol.FrameBuffer(limit=1 << 30)
        self.pending = []

    def send(self, data: bytes):
        self.sock.sendall(data)

    def read(self):
        while not self.pending:
            data = self.sock.recv(1 << 16)
            if not data:
                raise ConnectionError("server closed the connection")
            self.pending.extend(self.frames.feed(data))
        return protocol.decode_reply(self.pending.pop(0))

    def call(self, method, *args, **kwargs):
        self.send(protocol.encode_request(method, *args, **kwargs))
        while True:
            reply = self.read()
            if reply.status != protocol.EVENT:
                return reply

    def close(self):
        self.sock.close()


# ------------------------------------------------------------------ fixtures
@pytest.fixture
def server():
    """In-process dialogs-kb (thread) over a fresh EmbeddedKB holding the mini test ontology."""
    kb = kb_client.connect("embedded", ontologies=[MINI], commonsense=False)
    with ServerThread(kb) as srv:
        yield srv


@pytest.fixture(scope="module")
def commonsense_server():
    """dialogs-kb subprocess with the shipped common-sense ontology (shared by a module)."""
    proc = start_dialogs_kb()
    yield proc
    assert proc.stop() == 0


@pytest.fixture
def remote(server):
    kb = kb_client.connect(server.address, timeout=30)
    yield kb
    kb.close()


@pytest.fixture
def raw(server):
    clients = []

    def connect():
        c = Raw(server.port)
        clients.append(c)
        return c

    yield connect
    for c in clients:
        c.close()
