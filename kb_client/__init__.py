"""kb_client: the robot's knowledge base, embedded (in-process) or remote (KB-API socket).

``kb = kb_client.connect("embedded")`` or ``kb_client.connect("localhost:6969")``;
both return a :class:`KB` (see ``kb_client/api.py`` for the contract).
"""

from __future__ import annotations

import os
from typing import Optional, Sequence

from kb_client.api import KB, KbError, MEMORY_PROFILES, DEFAULT_NAMESPACE, ROBOT_MODEL

__all__ = ["connect", "KB", "KbError", "EmbeddedKB", "MEMORY_PROFILES",
           "DEFAULT_NAMESPACE", "ROBOT_MODEL"]


def connect(address: str = "embedded", ontologies: Optional[Sequence[str]] = None,
            commonsense: bool = True, **kwargs) -> KB:
    """Open a knowledge base.

    ``"embedded"``: an in-process :class:`EmbeddedKB` loaded with the shipped
    common-sense ontology (unless ``commonsense=False``) plus ``ontologies``
    (paths); ``persist=DIR`` journals every change there and restores it.
    ``"host:port"``: a ``RemoteKB`` talking the KB-API socket protocol
    (``ontologies``/``commonsense`` are then the server's business and ignored);
    ``token=`` is the server's shared secret, by default read from the file named
    by ``$DIALOGS_KB_TOKEN_FILE`` when that is set (so every front end can use it).
    """
    if address in ("embedded", "", None):
        from kb_client.embedded import EmbeddedKB
        return EmbeddedKB(ontologies=ontologies, commonsense=commonsense, **kwargs)
    if not isinstance(address, str) or ":" not in address:
        raise KbError(f"cannot connect to {address!r}: expected 'embedded' or 'host:port'")
    host, _, port = address.rpartition(":")
    try:
        port_number = int(port)
    except ValueError:
        raise KbError(f"cannot connect to {address!r}: port {port!r} is not a number") from None
    try:
        from kb_client.remote import RemoteKB
    except ImportError as err:
        raise KbError(f"remote knowledge bases are not available ({err}); "
                      "use connect('embedded')") from None
    if kwargs.get("token") is None and os.environ.get("DIALOGS_KB_TOKEN_FILE"):
        from kb_client.access import read_token
        kwargs["token"] = read_token(os.environ["DIALOGS_KB_TOKEN_FILE"])
    return RemoteKB(host or "127.0.0.1", port_number, **kwargs)


def __getattr__(name: str):
    """Import EmbeddedKB lazily, so importing kb_client stays cheap."""
    if name == "EmbeddedKB":
        from kb_client.embedded import EmbeddedKB
        return EmbeddedKB
    raise AttributeError(f"module 'kb_client' has no attribute {name!r}")
