"""Persistence: an append-only journal of acknowledged changes, plus snapshots, restored on start.

``DIR/journal-<gen>.log`` holds one line per KB call that changed something:
``<crc32> <json list of ops>``; the line is written and fsync'ed before the call is
acknowledged (``sync``; dialogs-kb batches the fsyncs of concurrent clients). A line
cut by a crash fails its checksum and is dropped whole, with what follows: a call
is restored entirely or not at all. Every ``snapshot_every`` lines the models
(asserted triples, their expiry, rules and the materialised closure) are pickled
to ``DIR/snapshot.pickle`` (write, fsync, rename), which says which journal
generations it covers, so a restart loads the snapshot and replays only the
journal written since, without re-running the reasoner over everything.

Ops (internal terms, JSON): ``["a", model, [[s, p, o], ...], expiry]`` assert,
``["d", model, triples]`` retract, ``["r", model, [rule text, ...]]`` rules,
``["c", model]`` create, ``["x", model]`` drop, ``["R", [models] or null]`` reset,
``["C"]`` clear. The snapshot is the KB's own file: only the operator's ``--persist``
directory is ever read, never a path a client gives.
"""

from __future__ import annotations

import fcntl
import json
import logging
import os
import pickle
import sys
import threading
import zlib
from typing import Iterator, Optional

from kb_client.api import KbError

log = logging.getLogger("kb_client")

SNAPSHOT = "snapshot.pickle"
SNAPSHOT_EVERY = 10_000  # journaled triples (or lines) between two snapshots: bounds the replay


def _journal_name(gen: int) -> str:
    return "journal-%08d.log" % gen


def _encode(ops: list) -> bytes:
    """One journal line: checksum, space, JSON, newline."""
    body = json.dumps(ops, ensure_ascii=False, separators=(",", ":")).encode("utf-8")
    return b"%08x " % zlib.crc32(body) + body + b"\n"


def _decode(line: bytes) -> Optional[list]:
    """The ops of a journal line, or None if it is torn or corrupt."""
    if len(line) < 10 or not line.endswith(b"\n") or line[8:9] != b" ":
        return None
    body = line[9:-1]
    try:
        if int(line[:8], 16) != zlib.crc32(body):
            return None
        return json.loads(body)
    except ValueError:
        return None


def triples_json(triples) -> list:
    """Triples as JSON lists."""
    return [list(t) for t in triples]


def triples_of(items) -> list:
    """JSON lists back to triples of interned terms."""
    intern = sys.intern
    return [(intern(s), intern(p), intern(o)) for s, p, o in items]


class Journal:
    """The persistence directory: the current journal file, its snapshot, and group commit."""

    def __init__(self, directory: str, snapshot_every: int = SNAPSHOT_EVERY):
        try:
            os.makedirs(directory, exist_ok=True)
        except OSError as err:
            raise KbError(f"cannot use '{directory}' to persist the KB: {err.strerror or err}") from None
        if not os.access(directory, os.W_OK):
            raise KbError(f"cannot use '{directory}' to persist the KB: not writable")
        self._lockfile = open(os.path.join(directory, "lock"), "w")
        try:  # two KBs appending to one journal would corrupt it
            fcntl.flock(self._lockfile, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            self._lockfile.close()
            raise KbError(f"'{directory}' is in use by another KB (dialogs-kb --persist)") from None
        self.dir = directory
        self.snapshot_every = snapshot_every
        self.paused = False
        self._ops: list = []
        self._fd: Optional[int] = None
        self._gen = 0
        self._lines = 0                       # journaled triples (and lines) since the last snapshot
        self._written = self._synced = 0      # sequence numbers of lines written / fsync'ed
        self._sync_lock = threading.Lock()

    # ------------------------------------------------------------ restore
    def snapshot_state(self):
        """The pickled state of the last snapshot and the generation it covers, or (None, -1)."""
        path = os.path.join(self.dir, SNAPSHOT)
        if not os.path.exists(path):
            return None, -1
        try:
            with open(path, "rb") as f:
                covers, state = pickle.load(f)
        except (OSError, pickle.UnpicklingError, EOFError, ValueError) as err:
            raise KbError(f"cannot restore the KB from '{path}': {err}") from None
        return state, covers

    def generations(self) -> list:
        """Journal generations present on disk, in order."""
        gens = []
        for name in os.listdir(self.dir):
            if name.startswith("journal-") and name.endswith(".log"):
                try:
                    gens.append(int(name[8:-4]))
                except ValueError:
                    continue
        return sorted(gens)

    def replay(self, covers: int) -> Iterator[list]:
        """The ops of every complete journal line after the snapshot, oldest first.

        A torn or corrupt line ends the replay: it and what follows were never acknowledged."""
        for gen in self.generations():
            if gen <= covers:
                continue
            path = os.path.join(self.dir, _journal_name(gen))
            with open(path, "rb") as f:
                good = 0
                for line in f:
                    ops = _decode(line)
                    if ops is None:
                        log.warning("journal %s: dropping a torn line and what follows (%d bytes)",
                                    path, os.path.getsize(path) - good)
                        self._truncate(path, good)
                        return
                    good += len(line)
                    yield ops

    @staticmethod
    def _truncate(path: str, size: int) -> None:
        with open(path, "r+b") as f:
            f.truncate(size)
            f.flush()
            os.fsync(f.fileno())

    def start(self, covers: int) -> None:
        """Open a new journal generation after the restore (appends go there)."""
        self._gen = max(self.generations() + [covers]) + 1
        self._open()

    def _open(self) -> None:
        path = os.path.join(self.dir, _journal_name(self._gen))
        self._fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o600)
        self._lines = 0
        self._fsync_dir()

    def _fsync_dir(self) -> None:
        fd = os.open(self.dir, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)

    # ------------------------------------------------------------ writing
    def record(self, *op) -> None:
        """Note one op of the call being made (nothing is written yet)."""
        if not self.paused:
            self._ops.append(list(op))
            if len(op) > 2 and isinstance(op[2], list):
                self._lines += len(op[2])

    def commit(self) -> int:
        """Write the call's ops as one line (not yet fsync'ed); its sequence number, 0 if none."""
        if not self._ops or self._fd is None:
            self._ops = []
            return 0
        line, self._ops = _encode(self._ops), []
        os.write(self._fd, line)
        self._written += 1
        self._lines += 1
        return self._written

    def sync(self, seq: int) -> None:
        """Return once line ``seq`` is on disk; one fsync covers every line written so far."""
        if seq <= self._synced:
            return
        with self._sync_lock:
            if seq <= self._synced:
                return
            target, fd = self._written, self._fd
            os.fsync(fd)
            self._synced = max(self._synced, target)

    def due(self) -> bool:
        """Time for a snapshot?"""
        return self._lines >= self.snapshot_every

    def snapshot(self, state) -> None:
        """Write ``state`` as the new snapshot (covering every journal line so far), then start a new
        generation and delete the old ones. Called with the KB's lock held."""
        with self._sync_lock:
            self._rotate(state)

    def _rotate(self, state) -> None:
        old_gen, old_fd = self._gen, self._fd
        os.fsync(old_fd)
        self._synced = self._written
        tmp = os.path.join(self.dir, SNAPSHOT + ".tmp")
        with open(tmp, "wb") as f:
            pickle.dump((old_gen, state), f, protocol=pickle.HIGHEST_PROTOCOL)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, os.path.join(self.dir, SNAPSHOT))
        self._gen = old_gen + 1
        self._open()
        os.close(old_fd)
        for gen in self.generations():
            if gen <= old_gen:
                os.remove(os.path.join(self.dir, _journal_name(gen)))
        self._fsync_dir()

    def close(self) -> None:
        """fsync and close the journal file, and let another KB use the directory."""
        if self._fd is not None:
            os.fsync(self._fd)
            os.close(self._fd)
            self._fd = None
        self._lockfile.close()
