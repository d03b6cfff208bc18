"""What a dialogs-kb client may do: files under the data directories, a shared token, read-only clients.

A KB server is attack surface: a client must not read or write the machine's
files (``load``/``save`` only under ``--data-dir``), reach the network (SPARQL
``SERVICE``: see ``sparql.py``), or drive the server from a web page (requests
that look like HTTP are refused and the connection closed). Off loopback, a
client must first send the shared token (``auth``/``hello``); with
``--allow-read-only`` a client without it may still read.
"""

from __future__ import annotations

import hmac
import ipaddress
import os
import re
import socket
from dataclasses import dataclass, field
from typing import Optional

from kb_client.api import KbError

#: Wire methods that change the KB or the machine (refused to read-only clients).
WRITE_METHODS = frozenset({
    "add", "remove", "update", "revise", "safe_add", "addrules", "create_model", "remove_model",
    "release_model", "reset", "clear", "load", "save", "retract", "addmodel", "removemodel", "safeAdd",
    "addForAgent", "safeAddForAgent", "removeForAgent", "clearForAgent", "updateForAgent"})
#: Wire methods allowed before the token was given (pykb calls ``methods`` when it connects).
OPEN_METHODS = frozenset({"auth", "hello", "methods", "version", "close", "help", "listSimpleMethods"})

_HTTP_REQUEST = re.compile(rb"^\s*[A-Z]{3,10} \S+ HTTP/\d(\.\d)?\s*$")
_HTTP_HEADER = re.compile(rb"^[A-Za-z][A-Za-z0-9-]{1,40}: ")


def looks_like_http(frame: bytes) -> bool:
    """True for the start of an HTTP request (a request line, or a header line first)."""
    first = frame.lstrip().split(b"\n", 1)[0].rstrip(b"\r")
    return bool(_HTTP_REQUEST.match(first) or _HTTP_HEADER.match(first))


def is_loopback(host: str) -> bool:
    """True if ``host`` (a name or an address) is only on the loopback interface."""
    if host in ("localhost", "localhost.localdomain"):
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        pass
    try:
        addresses = {info[4][0] for info in socket.getaddrinfo(host, None)}
    except OSError:
        return False
    return bool(addresses) and all(ipaddress.ip_address(a.split("%")[0]).is_loopback for a in addresses)


def read_token(path: str) -> str:
    """The shared secret in a file (first line, stripped); KbError if missing or too short."""
    try:
        with open(path, encoding="utf-8") as f:
            token = f.readline().strip()
    except (OSError, UnicodeDecodeError) as err:
        raise KbError(f"cannot read the token file '{path}': {getattr(err, 'strerror', None) or err}") from None
    if len(token) < 16:
        raise KbError(f"the token in '{path}' is too short: use at least 16 characters")
    return token


@dataclass
class Policy:
    """The server's rules: where files may be, the token, whether token-less clients may read."""

    data_dirs: tuple = ()
    token: Optional[str] = None
    allow_read_only: bool = False
    _real_dirs: tuple = field(default=(), repr=False)

    def __post_init__(self) -> None:
        self._real_dirs = tuple(os.path.realpath(d) for d in self.data_dirs)

    def check_token(self, given) -> bool:
        """Constant-time comparison with the server's token."""
        return (self.token is not None and isinstance(given, str)
                and hmac.compare_digest(given.encode("utf-8", "replace"), self.token.encode("utf-8")))

    def may_call(self, method: str, authenticated: bool) -> Optional[str]:
        """None if the call is allowed, else the reason it is refused."""
        if self.token is None or authenticated or method in OPEN_METHODS:
            return None
        if self.allow_read_only and method not in WRITE_METHODS:
            return None
        if self.allow_read_only:
            return f"'{method}' changes the KB: send the token first (auth)"
        return "this server needs the token first: call auth(token)"

    def file(self, path, for_writing: bool) -> str:
        """The real path of a file a client names, if it lies under a data directory; else KbError."""
        if not self._real_dirs:
            raise KbError("file access is disabled on this server (start dialogs-kb with --data-dir DIR)")
        if not isinstance(path, str) or not path or "\x00" in path:
            raise KbError(f"invalid path {str(path)[:80]!r}")
        base = self._real_dirs[0]
        real = os.path.realpath(os.path.join(base, path))
        for d in self._real_dirs:
            if os.path.commonpath([d, real]) == d and real != d:
                if not for_writing and not os.path.isfile(real):
                    raise KbError(f"cannot load '{path}': no such file in the data directories")
                return real
        raise KbError(f"'{path}' is outside the data directories of this server")
