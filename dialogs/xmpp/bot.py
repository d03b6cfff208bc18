"""The XMPP bot: chat messages from allowed JIDs go to that JID's Session; replies go back as chat.

Clarification questions and their answers are ordinary messages (the session
knows that the next message answers its open question). With a dialogue mode
(``mode``: Point & Learn, Odd One Out, the Spy game), a person's first message
gets the robot's opening line first, then its reply; ``/mode NAME`` switches
the mode of that person's dialogue. Turns run in a worker
thread so the XMPP connection keeps being served while the pipeline works;
one turn at a time per JID. The bot reconnects whenever the connection drops.
"""

from __future__ import annotations

import asyncio
import logging
from pathlib import Path
from typing import Any, Callable, Optional

import slixmpp

log = logging.getLogger(__name__)

RECONNECT_DELAY = 1.0        # seconds before the first reconnection attempt
MAX_RECONNECT_DELAY = 10.0   # the backoff between attempts never grows past this


class DialogsBot(slixmpp.ClientXMPP):
    """The robot as a chat contact; ``allowed`` maps bare JIDs to speaker ids."""

    def __init__(self, jid: str, password: str, new_session: Callable[[str], Any], allowed: dict[str, str],
                 address: Optional[tuple[str, int]] = None, ca_file: Optional[str] = None, mode: Any = None):
        super().__init__(jid, password)
        self.new_session = new_session
        self.mode = mode                 # the dialogue mode of every new session (dialogs.modes), None: plain
        self.allowed = dict(allowed)
        self.address = address
        if ca_file:
            self.ca_certs = Path(ca_file)
        if address:
            # An explicit address is one port: direct TLS on the conventional 5223, else STARTTLS.
            self.enable_direct_tls = address[1] == 5223
            self.enable_starttls = not self.enable_direct_tls
        self.sessions: dict[str, Any] = {}
        self.turn_locks: dict[str, asyncio.Lock] = {}
        self.stopping = False
        self.register_plugin("xep_0030")   # service discovery
        self.register_plugin("xep_0199", {"keepalive": True, "interval": 60, "timeout": 20})   # ping: notice dead links
        self.add_event_handler("session_start", self.on_session_start)
        self.add_event_handler("message", self.on_message)
        self.add_event_handler("disconnected", self.on_disconnected)
        self.add_event_handler("failed_all_auth", self.on_failed_auth)
        self.add_event_handler("connection_failed", self.on_connection_failed)

    # ------------------------------------------------------------ connection
    def start(self) -> None:
        """Connect (to ``address`` if given, else to the server found from the JID's domain)."""
        self.stopping = False
        if self.address:
            self.connect(*self.address)
        else:
            self.connect()

    async def stop(self) -> None:
        """Leave the server for good (no reconnection)."""
        self.stopping = True
        self.cancel_connection_attempt()
        if self.transport is not None:
            await self.disconnect(wait=2.0, reason="shutting down")

    def reschedule_connection_attempt(self) -> Any:
        """Retry a failed connection, at most MAX_RECONNECT_DELAY seconds later."""
        # slixmpp doubles its wait after every failed attempt, up to 5 minutes; a robot should be back sooner.
        attempt = super().reschedule_connection_attempt()
        self._connect_loop_wait = min(self._connect_loop_wait, MAX_RECONNECT_DELAY)   # read when the attempt runs
        return attempt

    async def on_session_start(self, _event: Any) -> None:
        """Logged in: say we are available (so the server routes chats to us) and fetch the roster."""
        self.send_presence()
        try:
            await self.get_roster()
        except Exception as exc:   # the roster is a courtesy; chatting works without it
            log.warning("could not get the roster: %s", exc)
        log.info("online as %s, answering %s", self.boundjid.full, ", ".join(sorted(self.allowed)) or "nobody")

    def on_disconnected(self, reason: Any) -> None:
        """The connection dropped (server restart, network): connect again unless we are stopping."""
        if self.stopping:
            return
        log.warning("disconnected (%s); reconnecting", reason or "connection lost")
        self.loop.call_later(RECONNECT_DELAY, self._reconnect)

    def _reconnect(self) -> None:
        """Start a new connection attempt if no other one got us connected meanwhile."""
        if not self.stopping and self.transport is None:
            self.start()

    def on_connection_failed(self, error: Any) -> None:
        """One attempt failed; slixmpp schedules the next one."""
        log.warning("cannot reach the server (%s); trying again", error)

    def on_failed_auth(self, _event: Any) -> None:
        """The server refused our credentials: say so plainly in the log."""
        log.error("the server refused the login of %s: check the JID and the password file", self.boundjid.bare)

    # ------------------------------------------------------------ chat
    async def on_message(self, msg: Any) -> None:
        """One incoming message: ignored unless it is a chat from an allowed JID, else answered."""
        if msg["type"] not in ("chat", "normal"):
            return
        body = msg["body"]
        sender = msg["from"].bare
        if not body or sender == self.boundjid.bare:
            return   # chat-state notifications, receipts, our own echoes
        speaker = self.allowed.get(sender)
        if speaker is None:
            log.warning("ignored a message from %s (not in --allow)", sender)
            return
        lock = self.turn_locks.setdefault(sender, asyncio.Lock())
        async with lock:   # one turn at a time per person; other people are served in parallel
            texts = await self.loop.run_in_executor(None, self._turn, sender, speaker, body)
        for text in texts:
            self.send_message(mto=msg["from"], mbody=text, mtype="chat")

    def _turn(self, sender: str, speaker: str, body: str) -> list[str]:
        """Run one turn of ``sender``'s session (in a worker thread) and return the texts to send: the mode's
        opening line first for a new session, then the reply."""
        from dialogs.modes import ModeError, enter
        try:
            texts = []
            session = self.sessions.get(sender)
            if session is None:
                session = self.sessions[sender] = self.new_session(speaker)
                if self.mode is not None:
                    texts += self._opened(speaker, enter(session, self.mode))
            command, _, name = body.strip().partition(" ")
            if command == "/mode":
                try:
                    opened = self._opened(speaker, enter(session, name.strip() or "chat"))
                except ModeError as exc:
                    opened = [f"({exc})"]
                return texts + (opened or [f"(mode {session.mode_name})"])
            reply = session.handle(body)
            log.info("%s: %r -> %s %r", speaker, body[:200], reply.kind, reply.text[:200])
            return texts + [reply.text or "…"]
        except Exception:   # Session.handle never raises; this guards the bot against a broken scene
            log.exception("turn of %s failed", sender)
            return ["Sorry, something went wrong on my side."]

    @staticmethod
    def _opened(speaker: str, opening: Any) -> list[str]:
        """The opening line of a mode, to send (none when the mode opens silently)."""
        if opening is None:
            return []
        log.info("%s: mode opened -> %r", speaker, opening.text[:200])
        return [opening.text]
