"""ASGI middlewares that guard every route: bearer-token authentication and the request-size limit.

They sit below FastAPI, so they also cover ``/docs``, static files and unknown
paths, and they answer before any route code or body parsing runs.
"""

from __future__ import annotations

import json
import secrets
from urllib.parse import unquote_to_bytes
from typing import Any, Awaitable, Callable, Iterable, Optional

MAX_BODY = 64 * 1024   # bytes

Scope = dict[str, Any]
Receive = Callable[[], Awaitable[dict[str, Any]]]
Send = Callable[[dict[str, Any]], Awaitable[None]]
ASGIApp = Callable[[Scope, Receive, Send], Awaitable[None]]


async def send_json(send: Send, status: int, body: dict[str, Any], headers: Iterable[tuple[bytes, bytes]] = ()) -> None:
    """Answer a request with a small JSON body, without going through the app."""
    data = json.dumps(body).encode()
    await send({"type": "http.response.start", "status": status,
                "headers": [(b"content-type", b"application/json"), (b"content-length", str(len(data)).encode()),
                            *headers]})
    await send({"type": "http.response.body", "body": data})


class BearerAuth:
    """With a token: every request but the ``public`` paths needs the token (else 401).

    API clients send ``Authorization: Bearer TOKEN``. A browser cannot add that
    header when it opens the chat page, so read-only GET/HEAD requests may also
    carry it as ``?token=TOKEN`` (the page's address) or in the ``dialogs_token``
    cookie that such a request sets; state-changing requests need the header.
    """

    COOKIE = b"dialogs_token"

    def __init__(self, app: ASGIApp, token: Optional[str], public: Iterable[str] = ("/healthz",)):
        self.app = app
        self.token = token.encode() if token else None
        self.public = frozenset(public)

    def _browser_token(self, scope: Scope, headers: dict[bytes, bytes]) -> tuple[bytes, bool]:
        """The token a GET request carries in its query or cookie, and whether it came from the query."""
        if scope.get("method") not in ("GET", "HEAD"):
            return b"", False
        for part in (scope.get("query_string") or b"").split(b"&"):
            key, _, value = part.partition(b"=")
            if key == b"token":
                return unquote_to_bytes(value), True
        for crumb in headers.get(b"cookie", b"").split(b";"):
            key, _, value = crumb.strip().partition(b"=")
            if key == self.COOKIE:
                return value, False
        return b"", False

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if self.token is None or scope["type"] != "http" or scope.get("path") in self.public:
            return await self.app(scope, receive, send)
        headers = dict(scope.get("headers") or [])
        given = headers.get(b"authorization", b"")
        if secrets.compare_digest(given, b"Bearer " + self.token):
            return await self.app(scope, receive, send)
        browser, from_query = self._browser_token(scope, headers)
        if browser and secrets.compare_digest(browser, self.token):
            if not from_query:
                return await self.app(scope, receive, send)
            cookie = self.COOKIE + b"=" + self.token + b"; Path=/; HttpOnly; SameSite=Strict"

            async def send_with_cookie(message: dict[str, Any]) -> None:
                if message["type"] == "http.response.start":
                    message = {**message, "headers": [*message.get("headers", []), (b"set-cookie", cookie)]}
                await send(message)

            return await self.app(scope, receive, send_with_cookie)
        reason = "missing Authorization header" if not given else "wrong token"
        await send_json(send, 401, {"detail": f"{reason}: send 'Authorization: Bearer TOKEN'"},
                        [(b"www-authenticate", b"Bearer")])


class BodyLimit:
    """Refuse request bodies over ``limit`` bytes with 413, whether announced by Content-Length or streamed."""

    def __init__(self, app: ASGIApp, limit: int = MAX_BODY):
        self.app = app
        self.limit = limit

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        too_big = {"detail": f"request body over {self.limit // 1024} kB ({self.limit} bytes)"}
        length = dict(scope.get("headers") or []).get(b"content-length")
        if length is not None:
            try:
                if int(length) > self.limit:
                    return await send_json(send, 413, too_big)
            except ValueError:
                return await send_json(send, 400, {"detail": "invalid Content-Length header"})
        # Read the whole (small) body first, so a streamed one cannot grow past the limit.
        chunks, size, more = [], 0, True
        while more:
            message = await receive()
            if message["type"] == "http.disconnect":
                return
            chunk = message.get("body", b"")
            size += len(chunk)
            if size > self.limit:
                return await send_json(send, 413, too_big)
            chunks.append(chunk)
            more = message.get("more_body", False)
        body, replayed = b"".join(chunks), False

        async def replay() -> dict[str, Any]:
            nonlocal replayed
            if not replayed:
                replayed = True
                return {"type": "http.request", "body": body, "more_body": False}
            return await receive()   # after the body: wait for the disconnect, as the server would say

        await self.app(scope, replay, send)
