"""Run ``dialogs serve`` as a child process on a free port, for tests, benchmarks and demos.

The process is always stopped (terminate, then kill) when the context ends, and
every wait has a deadline, so a failing server never hangs its caller.
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from pathlib import Path
from typing import Optional, Sequence

DIALOGS = Path(sys.executable).with_name("dialogs")


def free_port() -> int:
    """A TCP port that was free on 127.0.0.1 a moment ago."""
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


class ServerProcess:
    """``with ServerProcess(scenario=...) as server: httpx.get(server.url + "/healthz")``."""

    def __init__(self, scenario: Optional[str] = None, token: Optional[str] = None,
                 extra: Sequence[str] = (), startup_timeout: float = 120.0, log_file: Optional[Path] = None,
                 env: Optional[dict] = None):
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.command = [str(DIALOGS), "serve", "--host", "127.0.0.1", "--port", str(self.port),
                        "--log-level", "warning"]
        if scenario:
            self.command += ["--scenario", str(scenario)]
        if token:
            self.command += ["--token", token]
        self.command += list(extra)
        self.startup_timeout = startup_timeout
        self.log_file = log_file
        self.env = env
        self.process: Optional[subprocess.Popen] = None
        self._log = None

    def start(self) -> "ServerProcess":
        """Start the server and wait until /healthz answers (RuntimeError with its output if it never does)."""
        if self.log_file is not None:
            self._log = open(self.log_file, "wb")
        else:
            import tempfile
            self._log = tempfile.TemporaryFile()
        env = dict(os.environ if self.env is None else self.env)
        self.process = subprocess.Popen(self.command, stdout=self._log, stderr=subprocess.STDOUT,
                                        stdin=subprocess.DEVNULL, env=env, start_new_session=True)
        deadline = time.monotonic() + self.startup_timeout
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise RuntimeError(f"dialogs serve exited with {self.process.returncode}:\n{self.output()}")
            try:
                with urllib.request.urlopen(self.url + "/healthz", timeout=2) as response:
                    if response.status == 200:
                        return self
            except (urllib.error.URLError, OSError):
                time.sleep(0.1)
        self.stop()
        raise RuntimeError(f"dialogs serve did not answer within {self.startup_timeout:.0f} s:\n{self.output()}")

    def output(self) -> str:
        """What the server printed so far."""
        if self._log is None:
            return ""
        fd = self._log.fileno()   # pread: the child shares the file offset, which must not move
        return os.pread(fd, os.fstat(fd).st_size, 0).decode(errors="replace")

    def stop(self, timeout: float = 10.0) -> None:
        """SIGTERM the server's process group, SIGKILL it after ``timeout`` seconds."""
        if self.process is None or self.process.poll() is not None:
            return
        for sig in (signal.SIGTERM, signal.SIGKILL):
            try:
                os.killpg(self.process.pid, sig)
            except ProcessLookupError:
                return
            try:
                self.process.wait(timeout=timeout)
                return
            except subprocess.TimeoutExpired:
                continue

    def __enter__(self) -> "ServerProcess":
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()
        if self._log is not None:
            self._log.close()
