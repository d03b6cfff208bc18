"""Typed request and response bodies of the REST API (they are also its OpenAPI documentation).

Requests forbid unknown fields, so a typo ("txt") gets a 422 naming the field
instead of being silently ignored.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal, Optional, Union

from pydantic import AfterValidator, BaseModel, ConfigDict, Field, StringConstraints

from dialogs.dialogue.reply import ReplyKind
from dialogs.modes import MODE_NAMES
from dialogs.scene import ID_PATTERN

MAX_STATEMENTS = 1000        # per request
MAX_STATEMENT_LENGTH = 2000  # characters

ModelId = Annotated[str, StringConstraints(pattern=ID_PATTERN, max_length=64)]
StatementText = Annotated[str, StringConstraints(min_length=1, max_length=MAX_STATEMENT_LENGTH)]


class Request(BaseModel):
    """Base of every request body: unknown fields are an error."""

    model_config = ConfigDict(extra="forbid")


# ---------------------------------------------------------------- sessions

ModeName = Literal[MODE_NAMES]


class ModeIn(Request):
    """A dialogue mode with its options (each mode takes only its own)."""

    name: ModeName
    secret: Optional[str] = Field(default=None, pattern=ID_PATTERN, max_length=64,
                                  description="spy-answer: the object the robot thinks of (default: a random one)")
    seed: Optional[int] = Field(default=None, description="spy-answer: seed of the robot's random choices")
    expected: Optional[list[ModelId]] = Field(default=None, max_length=20, description="odd-one-out: classes every "
                                              "object should belong to (thesis: Tableware, Food)")


class SessionCreate(Request):
    """Open a dialogue; ``speaker`` is the id of the person talking (default: the scenario's speaker)."""

    speaker: Optional[str] = Field(default=None, pattern=ID_PATTERN, max_length=64,
                                   examples=["ACHILLE"])
    mode: Union[ModeName, ModeIn, None] = Field(
        default=None, examples=["spy-guess"],
        description="the dialogue mode: chat (the plain dialogue, default), point-and-learn, odd-one-out, spy-guess "
                    "(the robot guesses what the speaker thinks of), spy-answer (the robot thinks of something and "
                    "answers the speaker's questions); a name, or an object with the mode's options")


class SessionCreated(BaseModel):
    """The new session's id (use it in the other session routes), its speaker and mode."""

    session_id: str
    speaker: str
    warning: Optional[str] = Field(default=None, description="set when the scene does not know the speaker: "
                                   "a model was made for them from what everybody knows")
    mode: str = Field("chat", description="the session's dialogue mode")
    opening: Optional["ReplyOut"] = Field(default=None, description="what the robot says to open the mode (a "
                                          "clarification when it asks: the next message answers it)")


def _valid_unicode(text: str) -> str:
    """Text that can be written out again: no lone surrogate ("\\ud800" in JSON)."""
    try:
        text.encode("utf-8")
    except UnicodeEncodeError:
        raise ValueError("the text holds a lone surrogate (not valid Unicode)") from None
    return text


class MessageIn(Request):
    """One utterance, or the answer to the pending clarification question."""

    text: Annotated[str, AfterValidator(_valid_unicode)] = Field(examples=["What is in the box?"])


class Candidate(BaseModel):
    """One referent the robot hesitates about."""

    id: str
    text: str = Field(description="a valid answer to the question, e.g. 'the green one'")


class Clarification(BaseModel):
    """A question back to the speaker; the next message of the session answers it."""

    question: str
    candidates: list[Candidate]


class ReplyOut(BaseModel):
    """The robot's reply to one message, with what the turn changed in the KB (model → statements)."""

    text: str
    kind: ReplyKind
    added: dict[str, list[str]]
    removed: dict[str, list[str]]
    answer: Union[list[str], str, None] = Field(
        description="KB ids for a w-question, yes/no/unknown for a polar one, else null")
    clarification: Optional[Clarification]
    closing: bool = Field(False, description="true when the speaker ended the dialogue (\"bye\")")


class Exchange(BaseModel):
    """One turn of the history: what was said, what the robot replied."""

    utterance: str
    reply: str


class SessionInfo(BaseModel):
    """A session's speaker, open question and history."""

    session_id: str
    speaker: str
    mode: str = Field("chat", description="the session's dialogue mode")
    pending: Optional[Clarification] = Field(description="the open clarification question, if any")
    history: list[Exchange]


# ---------------------------------------------------------------- knowledge base

class StatementsIn(Request):
    """Change the scene as perception would: statements removed, then added, then updated."""

    add: Optional[list[StatementText]] = Field(default=None, max_length=MAX_STATEMENTS,
                                     examples=[["jerry pointsAt cardBoardBox"]])
    remove: Optional[list[StatementText]] = Field(default=None, max_length=MAX_STATEMENTS)
    update: Optional[list[StatementText]] = Field(default=None, max_length=MAX_STATEMENTS)
    models: Optional[list[ModelId]] = Field(default=None, max_length=100,
                                        description="model ids; null is the robot's own model, ['all'] every model")


class StatementsOut(BaseModel):
    """How many statements each step applied."""

    removed: int
    added: int
    updated: int


class FindIn(Request):
    """A conjunctive query: ``patterns`` like ``?obj isIn cardBoardBox``."""

    patterns: list[StatementText] = Field(min_length=1, max_length=100, examples=[["?obj isIn cardBoardBox"]])
    vars: Optional[list[Annotated[str, StringConstraints(pattern=r"^\??[A-Za-z_][A-Za-z0-9_]{0,63}$")]]] = \
        Field(default=None, max_length=100)
    models: Optional[list[ModelId]] = Field(default=None, max_length=100)
    constraints: Optional[list[StatementText]] = Field(
        default=None, max_length=100, description="SPARQL FILTER expressions, e.g. '?x != :toolbox'")
    create: bool = Field(default=False, description="make the models the KB does not have yet (else 404)")


class FindOut(BaseModel):
    results: list[dict[str, Any]] = Field(description="one {variable: value} mapping per solution")


class Health(BaseModel):
    """The server is up; how many sessions are live, how many KB views are open."""

    status: Literal["ok"] = "ok"
    sessions: int
    viewers: int = 0


# ---------------------------------------------------------------- the live KB view

class ViewNode(BaseModel):
    """An individual of the scene."""

    id: str
    label: str
    classes: list[str] = Field(description="its most specific classes")
    kind: Literal["agent", "action", "object"]
    active: bool = Field(description="marked ActiveConcept (talked about in the last seconds)")


class ViewEdge(BaseModel):
    """A relation between two individuals, as a person would state it (isOn, not the isAt it implies)."""

    source: str
    predicate: str
    target: str
    family: Literal["spatial", "ownership", "attention", "action"]


class ModelView(BaseModel):
    """One model of the KB (the robot's, or the robot's idea of an agent's)."""

    nodes: list[ViewNode]
    edges: list[ViewEdge]
    classes: dict[str, list[str]] = Field(description="class -> its direct superclasses, for the classes of the "
                                          "nodes and their ancestors")
    statements: list[str] = Field(description="what holds about the nodes, asserted and inferred")
    truncated: bool = Field(description="true when the model had more than the view shows")


class KbViewOut(BaseModel):
    """What ``GET /kb`` draws: every model (the robot's first)."""

    robot: str
    models: dict[str, ModelView]
    more_models: int = Field(description="models left out (the view shows 20 at most)")
    active: dict[str, float] = Field(description="active concept -> when it was marked (seconds since the epoch)")
    active_lifespan: float = Field(description="seconds an ActiveConcept mark lasts")
    time: float = Field(description="the server's clock when this was drawn (seconds since the epoch)")


class Error(BaseModel):
    """Every 4xx/5xx body: the reason in words (or, for 422, the list of invalid fields)."""

    detail: Any


SessionCreated.model_rebuild()   # its ``opening`` is a ReplyOut, defined after it
