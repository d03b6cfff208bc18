"""The scene a transport talks about: the scenario, its KB, and a Session per speaker.

Shared by ``dialogs serve`` and ``dialogs xmpp`` so both set up a scene the same
way as ``dialogs chat`` and the evaluation harness (``dialogs.scenario``).
"""

from __future__ import annotations

import ipaddress
import logging
import re
import socket
import threading
from dataclasses import dataclass, field
from typing import Any, Optional

log = logging.getLogger(__name__)

#: A speaker or model id: a word usable as a KB term (same rule as the scenario loader).
ID_PATTERN = r"^[A-Za-z_][A-Za-z0-9_.\-]{0,63}$"
_ID = re.compile(ID_PATTERN)


@dataclass
class Scene:
    """One KB shared by every session, in the initial state of a scenario."""

    kb: Any
    robot: str
    speaker: str                     # the scenario's default speaker
    shared: tuple[str, ...] = ()     # the scenario's ``all`` statements, for speakers it does not name
    _models_lock: threading.Lock = field(default_factory=threading.Lock, repr=False)

    def new_session(self, speaker: Optional[str] = None) -> Any:
        """A fresh Session for ``speaker`` (default: the scenario's speaker)."""
        from dialogs.session import Session

        speaker = speaker or self.speaker
        self.ensure_agent(speaker)
        return Session(self.kb, speaker, self.robot)

    def ensure_agent(self, speaker: str) -> None:
        """Give a speaker the scenario does not name a model holding what everybody knows (``all``)."""
        if speaker == self.robot:
            return
        with self._models_lock:
            try:
                if speaker in self.kb.models():
                    return
                self.kb.create_model(speaker)
                if self.shared:
                    self.kb.add(list(self.shared), models=[speaker])
            except Exception:   # the session still works, with what the KB gives the new model
                log.exception("could not prepare the model of %r", speaker)


def open_scene(scenario_path: Optional[str], kb_address: str = "embedded") -> Scene:
    """Load a scenario (default: the built-in living room) and build its KB (embedded, or reset a remote one)."""
    from dialogs.scenario import ALL, build_kb, load_scenario

    scenario = load_scenario(scenario_path)
    kb = build_kb(scenario, kb_address or "embedded")
    return Scene(kb=kb, robot=scenario.robot, speaker=scenario.speaker,
                 shared=tuple(scenario.kb.get(ALL, ())))


def warm_up() -> None:
    """Load the parser's spaCy model now, so the first turn is not several seconds slow."""
    try:
        from dialogs.parser import parse
        parse("Hello.")
    except Exception:
        log.exception("parser warm-up failed (the first turn will tell more)")


#: Model names with a meaning of their own in the KB: no speaker may take them.
RESERVED_MODELS = frozenset({"all", "default", "myself"})


def valid_id(text: str) -> bool:
    """True for a speaker/model id usable as a KB term."""
    return bool(_ID.match(text))


def speaker_problem(speaker: str, robot: str = "myself") -> Optional[str]:
    """Why ``speaker`` cannot be a speaker id (None if it can): a KB term, and not a model with a meaning."""
    if not valid_id(speaker):
        return f"{speaker!r} is not an id (letters, digits, _ . -; starting with a letter or _)"
    if speaker in RESERVED_MODELS or speaker == robot:
        return f"{speaker!r} names the robot or a special KB model, not a person"
    return None


def is_loopback(host: str) -> bool:
    """True if ``host`` (a name or an address) only listens on the loopback interface."""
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
