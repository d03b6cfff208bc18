"""A command run in a pseudo-terminal, for tests of what a person at a terminal sees.

The child is started by ``subprocess`` (no Python code runs between fork and
exec, so a lock held by another thread of the test process cannot hang it), in
its own session with the terminal as its controlling terminal (``setsid -c``),
so that Ctrl-C sends SIGINT as at a real terminal. Every wait has a deadline.
"""

from __future__ import annotations

import os
import pty
import select
import subprocess
import time
from typing import Optional, Sequence


class Terminal:
    """``with Terminal([exe, "chat"]) as term: term.expect(b"tom> "); term.write(b"hello\\r")``."""

    def __init__(self, command: Sequence[str], env: Optional[dict] = None):
        self.fd, child = pty.openpty()
        self.seen = b""
        try:
            self.process = subprocess.Popen(["setsid", "-c", *command], stdin=child, stdout=child, stderr=child,
                                            env={**os.environ, "TERM": "xterm", **(env or {})}, close_fds=True)
        finally:
            os.close(child)

    def expect(self, text: bytes, timeout: float = 120) -> bytes:
        """Read until ``text`` has been shown (AssertionError with what was shown, after ``timeout`` s)."""
        deadline = time.monotonic() + timeout
        while text not in self.seen:
            assert time.monotonic() < deadline, f"{text!r} never came; got {self.seen!r}"
            ready, _, _ = select.select([self.fd], [], [], 0.5)
            if ready:
                try:
                    chunk = os.read(self.fd, 4096)
                except OSError:      # the child closed the terminal
                    chunk = b""
                if not chunk:
                    assert text in self.seen, f"{text!r} never came; the program ended after {self.seen!r}"
                self.seen += chunk
        return self.seen

    def wait_until_reading(self, timeout: float = 30) -> None:
        """Wait until the program sleeps waiting for input (Linux: its kernel wait channel).

        A Ctrl-C sent after the prompt is drawn but before the program waits for input is only
        seen at the next key (CPython's readline checks signals around its select): send keys
        that must interrupt a wait only once the program waits."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            with open(f"/proc/{self.process.pid}/wchan") as f:
                if any(w in f.read() for w in ("poll", "select", "tty_read", "wait_woken")):
                    return
            time.sleep(0.05)
        raise AssertionError(f"the program never waited for input; it showed {self.seen!r}")

    def forget(self) -> None:
        """Forget what was shown so far (the next expect looks at new output only)."""
        self.seen = b""

    def write(self, data: bytes) -> None:
        os.write(self.fd, data)

    def wait(self, timeout: float = 60) -> int:
        """The exit status of the program."""
        return self.process.wait(timeout=timeout)

    def __enter__(self) -> "Terminal":
        return self

    def __exit__(self, *exc) -> None:
        if self.process.poll() is None:
            self.process.kill()
            self.process.wait(timeout=10)
        os.close(self.fd)
