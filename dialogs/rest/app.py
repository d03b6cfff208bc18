"""The FastAPI application of ``dialogs serve``: thin routes over a store of Sessions and the scene's KB.

Every route only checks its input, finds the session and calls the domain
layer (``Session.handle``, the KB's ``add/remove/update/find``); bad client
input becomes a 4xx with the reason, never a 500.
"""

from __future__ import annotations

import contextlib
import logging
import time
from pathlib import Path
from typing import Any, Callable, Optional

from fastapi import FastAPI, HTTPException, Request, Response
from fastapi.exceptions import RequestValidationError
from fastapi.openapi.docs import get_swagger_ui_html
from fastapi.responses import FileResponse, JSONResponse, StreamingResponse
from fastapi.staticfiles import StaticFiles
from swagger_ui_bundle import swagger_ui_path

from dialogs.modes import PLAIN, ModeError, enter, mode_spec
from dialogs.rest import models as m
from dialogs.scene import speaker_problem
from dialogs.rest.guards import MAX_BODY, BearerAuth, BodyLimit
from dialogs.rest.kbview import KbView, TooManyViewers
from dialogs.rest.store import Entry, QuotaExceeded, SessionStore, StoreFull

log = logging.getLogger(__name__)

STATIC = Path(__file__).parent / "static"
TURN_WAIT = 120.0   # seconds a message waits for the session's previous turn before 409
KNOWN_MODELS = frozenset({"all", "default", "myself"})   # model names the KB always has


def create_app(scene: Any, token: Optional[str] = None, session_ttl: float = 1800.0,
               max_sessions: int = 1000, max_body: int = MAX_BODY, per_client: int = 100,
               session_factory: Optional[Callable[[str], Any]] = None, recorder: Any = None) -> FastAPI:
    """Build the ASGI app serving ``scene`` (a :class:`dialogs.scene.Scene`).

    ``token``: required as ``Authorization: Bearer`` on every route but /healthz.
    ``session_ttl``: seconds of idleness after which a session is dropped (0: never).
    ``per_client``: live sessions one client address may hold (one client cannot fill every slot).
    ``recorder``: a ``kb_client.record.Recorder`` that ``scene.kb`` writes to (``--record``): sessions and
    turns are written there too, and the KB view reads the KB beside it (its reads are not requests to replay).
    """
    store = SessionStore(session_factory or scene.new_session, ttl=session_ttl, max_sessions=max_sessions,
                         per_client=per_client, on_end=lambda entry: scene.end_session(entry.speaker, store))
    view = KbView(scene.kb.inner if recorder is not None else scene.kb, robot_model="myself")
    api = FastAPI(
        title="Dialogs",
        version="1",
        summary="Situated dialogue with a robot: sessions of grounded natural-language turns over a shared KB.",
        description="Create a session, post messages, read the replies. A clarification question is answered "
                    "by the next message of the same session. `/v1/kb/*` lets a perception module change the scene.",
        docs_url=None, redoc_url=None,   # /docs is served from local assets below (robots are often offline)
    )
    api.state.store = store
    api.state.view = view

    @api.exception_handler(RequestValidationError)
    async def invalid_request(request: Request, exc: RequestValidationError) -> JSONResponse:
        # FastAPI's own 422 echoes the input, which may be NaN or a lone surrogate: JSON cannot carry those
        errors = [{"loc": list(e.get("loc", ())), "msg": str(e.get("msg", "")), "type": str(e.get("type", ""))}
                  for e in exc.errors()[:20]]
        return JSONResponse({"detail": errors}, status_code=422)

    @api.exception_handler(Exception)
    async def internal_error(request: Request, exc: Exception) -> JSONResponse:
        # A bug of ours, not of the client: logged with its traceback, answered as JSON.
        log.exception("internal error on %s %s", request.method, request.url.path)
        return JSONResponse({"detail": f"internal error: {type(exc).__name__}"}, status_code=500)

    _session_routes(api, scene, store, view, recorder)
    _kb_routes(api, scene.kb, view)
    _view_routes(api, view)
    _page_routes(api, store, view)
    # The last added runs first: authentication, then the size limit, then the routes.
    api.add_middleware(BodyLimit, limit=max_body)
    api.add_middleware(BearerAuth, token=token)
    return api


def _no_session(session_id: str) -> HTTPException:
    """The 404 of an unknown session id (shown shortened)."""
    shown = session_id if len(session_id) <= 40 else session_id[:40] + "…"
    return HTTPException(404, f"no session {shown!r} (unknown, deleted or expired)")


def _step(recorder: Any, kind: str) -> Any:
    """``with _step(recorder, "turn") as line``: a dialogue step written to the recording (a dict to fill)."""
    return recorder.step(kind) if recorder is not None else contextlib.nullcontext({})


def _requested_mode(body: Optional[m.SessionCreate]) -> Any:
    """The dialogue mode a session creation asks for (the plain chat by default); 422 when unknown."""
    asked = body.mode if body else None
    try:
        return mode_spec(asked.model_dump(exclude_none=True) if isinstance(asked, m.ModeIn) else asked)
    except ModeError as exc:
        raise HTTPException(422, f"mode: {exc}") from None


def _session_routes(api: FastAPI, scene: Any, store: SessionStore, view: KbView, recorder: Any) -> None:
    """``/v1/sessions``: open a dialogue, post messages, read its state, end it."""

    def entry_or_404(session_id: str) -> Entry:
        entry = store.get(session_id)
        if entry is None:
            raise _no_session(session_id)
        return entry

    @api.post("/v1/sessions", status_code=201, response_model=m.SessionCreated, tags=["sessions"],
              responses={422: {"model": m.Error}, 429: {"model": m.Error}, 503: {"model": m.Error}})
    def create_session(request: Request, body: Optional[m.SessionCreate] = None) -> m.SessionCreated:
        """Open a dialogue session for a speaker (one the scene does not know gets a warning), in a dialogue
        mode if asked (``opening`` is then what the robot says first)."""
        speaker = (body.speaker if body else None) or scene.speaker
        problem = speaker_problem(speaker, scene.robot)
        if problem:
            raise HTTPException(422, f"speaker: {problem}")
        mode, opening = _requested_mode(body), None
        with _step(recorder, "session") as line:
            line.update(speaker=speaker, mode=mode.to_json())
            warning = scene.ensure_agent(speaker)
            try:
                entry = store.create(speaker, client=request.client.host if request.client else "")
            except QuotaExceeded as exc:
                line.update(refused=str(exc))
                raise HTTPException(429, str(exc)) from None
            except StoreFull as exc:
                line.update(refused=str(exc))
                raise HTTPException(503, str(exc)) from None
            line.update(session=entry.id)
            if mode.name != PLAIN:
                with entry.lock:
                    opening = enter(entry.session, mode)
                line.update(opening=opening.text)
        return m.SessionCreated(session_id=entry.id, speaker=entry.speaker, warning=warning, mode=mode.name,
                                opening=m.ReplyOut(**opening.to_json()) if opening is not None else None)

    @api.post("/v1/sessions/{session_id}/messages", response_model=m.ReplyOut, tags=["sessions"],
              responses={404: {"model": m.Error}, 409: {"model": m.Error}})
    def post_message(session_id: str, body: m.MessageIn) -> Response:
        """Say something to the robot (or answer its pending question); one turn at a time per session."""
        entry = entry_or_404(session_id)
        if not entry.lock.acquire(timeout=TURN_WAIT):
            raise HTTPException(409, "the session is still busy with an earlier message")
        try:
            with _step(recorder, "turn") as line:
                started = time.perf_counter()
                reply = entry.session.handle(body.text)
                spent = (time.perf_counter() - started) * 1000
                line.update(session=entry.id, speaker=entry.speaker, text=body.text, reply=reply.to_json())
        finally:
            store.touch(entry)
            entry.lock.release()
        view.after_turn(reply.added)
        # Validated once against the model, serialised by pydantic's (fast) JSON encoder. Server-Timing
        # tells clients (and bench/rest.py) how much of the round trip was the turn itself.
        return Response(m.ReplyOut(**reply.to_json()).model_dump_json(), media_type="application/json",
                        headers={"Server-Timing": f"handle;dur={spent:.3f}"})

    @api.get("/v1/sessions/{session_id}", response_model=m.SessionInfo, tags=["sessions"],
             responses={404: {"model": m.Error}})
    def get_session(session_id: str) -> m.SessionInfo:
        """The session's speaker, its open question and its history (utterances and replies)."""
        entry = entry_or_404(session_id)
        # No turn lock: reading never waits for a long turn (copying a list is atomic in CPython).
        history = [m.Exchange(utterance=u, reply=r) for u, r in list(entry.session.history)]
        pending = entry.session.pending
        return m.SessionInfo(session_id=entry.id, speaker=entry.speaker, history=history,
                             mode=getattr(entry.session, "mode_name", "chat"),
                             pending=pending.to_json() if pending is not None else None)

    @api.delete("/v1/sessions/{session_id}", status_code=204, tags=["sessions"],
                responses={404: {"model": m.Error}})
    def delete_session(session_id: str) -> Response:
        """End a session (what it taught the robot stays in the KB)."""
        if not store.delete(session_id):
            raise _no_session(session_id)
        return Response(status_code=204)


def _kb_routes(api: FastAPI, kb: Any, view: KbView) -> None:
    """``/v1/kb/*``: change the scene as perception would, and query it."""

    @api.post("/v1/kb/statements", response_model=m.StatementsOut, tags=["kb"],
              responses={400: {"model": m.Error}})
    def change_statements(body: m.StatementsIn) -> m.StatementsOut:
        """Remove, then add, then update statements in the given models (as perception would)."""
        import kb_client

        steps = [(name, stmts) for name, stmts in
                 (("remove", body.remove), ("add", body.add), ("update", body.update)) if stmts]
        if not steps:
            raise HTTPException(422, "give at least one non-empty list among 'add', 'remove', 'update'")
        done = {"removed": 0, "added": 0, "updated": 0}
        try:
            for name, stmts in steps:
                try:
                    getattr(kb, name)(list(stmts), models=body.models)
                except kb_client.KbError as exc:
                    applied = [k for k, v in done.items() if v]
                    raise HTTPException(400, f"{name} refused by the KB: {exc}"
                                        + (f" (already applied: {', '.join(applied)})" if applied else "")) from None
                done[{"remove": "removed", "add": "added", "update": "updated"}[name]] = len(stmts)
        finally:
            view.changed()
        return m.StatementsOut(**done)

    @api.post("/v1/kb/find", response_model=m.FindOut, tags=["kb"],
              responses={400: {"model": m.Error}, 404: {"model": m.Error}})
    def find(body: m.FindIn) -> m.FindOut:
        """Solve a conjunction of patterns in the given models (default: the robot's own).

        A model the KB does not have is a 404, unless ``create`` is true (it is then made, empty)."""
        import kb_client

        unknown = [name for name in body.models or [] if name not in KNOWN_MODELS and name not in kb.models()]
        if unknown and not body.create:
            raise HTTPException(404, f"no model {', '.join(map(repr, unknown))} in the KB (known: "
                                f"{', '.join(kb.models())}); give \"create\": true to make it")
        try:
            for name in unknown:
                kb.create_model(name)        # asked for: reads never create a model themselves
            results = kb.find(list(body.patterns), vars=body.vars, models=body.models,
                              constraints=list(body.constraints) if body.constraints else None)
        except kb_client.KbError as exc:
            raise HTTPException(400, f"find refused by the KB: {exc}") from None
        return m.FindOut(results=results)


def _view_routes(api: FastAPI, view: KbView) -> None:
    """``/kb``: the live view of the KB (a page), its snapshot and its stream of snapshots."""

    @api.get("/kb", include_in_schema=False)
    def kb_page() -> FileResponse:
        """The live KB view (static HTML/JS; the graph library is served from /static/vendor, no CDN)."""
        return FileResponse(STATIC / "kb.html", media_type="text/html")

    @api.get("/v1/kb/view", response_model=m.KbViewOut, tags=["kb"])
    def kb_view() -> dict:
        """Every model of the KB as the live view draws it: nodes, edges, class tree, statements, active concepts."""
        return view.current()

    @api.get("/v1/kb/view/events", tags=["kb"], response_class=StreamingResponse,
             responses={200: {"content": {"text/event-stream": {}},
                              "description": "server-sent events: `snapshot` (data: a KbViewOut with a `version`)"},
                        503: {"model": m.Error}})
    async def kb_view_events() -> StreamingResponse:
        """The view's snapshots as server-sent events, sent when the KB changes (a slow client gets the latest)."""
        try:
            viewer = view.join()
        except TooManyViewers as exc:
            raise HTTPException(503, str(exc)) from None
        return StreamingResponse(view.stream(viewer), media_type="text/event-stream",
                                 headers={"Cache-Control": "no-cache", "X-Accel-Buffering": "no"})


def _page_routes(api: FastAPI, store: SessionStore, view: KbView) -> None:
    """Health, the chat page, and the API documentation served from local files (no CDN)."""

    @api.get("/healthz", response_model=m.Health, tags=["service"])
    def healthz() -> m.Health:
        """Liveness: always open, even with a token."""
        return m.Health(sessions=len(store), viewers=view.viewers)

    @api.get("/", include_in_schema=False)
    def chat_page() -> FileResponse:
        """The web chat (static HTML/JS over this API)."""
        return FileResponse(STATIC / "index.html", media_type="text/html")

    @api.get("/docs", include_in_schema=False)
    def docs() -> Response:
        """The OpenAPI documentation (Swagger UI), its script and style from the swagger-ui-bundle package."""
        return get_swagger_ui_html(openapi_url=api.openapi_url, title="Dialogs API",
                                   swagger_js_url="/docs-assets/swagger-ui-bundle.js",
                                   swagger_css_url="/docs-assets/swagger-ui.css",
                                   swagger_favicon_url="/docs-assets/favicon-32x32.png")

    api.mount("/static", StaticFiles(directory=STATIC), name="static")
    api.mount("/docs-assets", StaticFiles(directory=swagger_ui_path), name="docs-assets")
