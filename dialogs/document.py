"""The turn document: one typed object per turn, annotated by the stages in order.

A ``TurnDoc`` is made by the session for each input and holds one ``Unit`` per
sentence. The stages fill the fields they own, in this order, and never go
back to an earlier one:

- the parser: ``TurnDoc.parse`` and each ``Unit.sentence``;
- resolution (``dialogs.resolution``): ``Unit.intent``, ``Unit.groundings`` (what each
  nominal group stands for, by its place in the sentence) and ``Unit.actions``
  (verbs as actions with thematic roles), or ``Unit.pending`` (an ambiguous group);
- interpretation (``dialogs.interpretation``): ``Unit.outcome``, as data: the
  statements to add and remove per model, the answer, what to say (a speech act);
- verbalisation (``dialogs.verbalisation``): ``Unit.text`` and, for a
  clarification, ``Unit.question``; the only stage that produces English;
- commit (``dialogs.dialogue.commit``): the KB writes, then ``Unit.committed``.

Everything here is plain data (no KB, no English), so each stage can be
tested by building its input by hand.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional, Union

from dialogs.parser.model import NominalGroup, ParseResult, Sentence
from dialogs.statements import Statement

# ====================================================================== why something failed
@dataclass(frozen=True)
class UnknownConcept:
    """The noun names no class the robot knows ("I don't know what a zorglub is.")."""
    noun: str


@dataclass(frozen=True)
class UnknownName:
    """A proper noun that names nothing the robot knows."""
    name: str


@dataclass(frozen=True)
class NotFound:
    """Nothing matches the group ("I don't know any red bottle.")."""
    noun: str
    adjectives: tuple[str, ...] = ()
    other: bool = False
    place: Optional[str] = None         # the anchor of a relational place the scene has no place at ("your left")


@dataclass(frozen=True)
class TooVague:
    """A generic group matching too many things to go through."""
    noun: str
    count: int


@dataclass(frozen=True)
class EmptyGroup:
    """A group that constrains nothing ("give me the"): the order is echoed ("Give you what?")."""
    verb: Optional[str] = None
    objects: tuple[str, ...] = ()       # the order's pronoun objects, as the speaker said them


@dataclass(frozen=True)
class UnclearReference:
    """A pronoun with nothing it could refer to."""
    word: str


@dataclass(frozen=True)
class TooFew:
    """"give me three cups" when the robot knows two."""
    noun: str
    known: int


@dataclass(frozen=True)
class MissingObject:
    """An action verb without the object it needs ("What do you want me to take?")."""
    verb: str


@dataclass(frozen=True)
class CannotAct:
    """A role filler the KB knows cannot fill the role ("I can't give you the table: tables are furniture...")."""
    verb: str
    thing: str
    kind: Optional[str]                 # the thing's most specific class
    clash: str                          # its class disjoint with the range
    range: str
    dative: bool = False


@dataclass(frozen=True)
class Clash:
    """Why a statement cannot hold in a model (``kind``: type, already, known, denied (said not to hold), plain)."""
    statement: Statement
    kind: str
    other: Optional[str] = None         # the class it is (type) or the value it has (already)


@dataclass(frozen=True)
class Refused:
    """A fact contradicting what the speaker is known to believe: nothing is added."""
    clash: Clash


@dataclass(frozen=True)
class TooMany:
    """"there are 100000 cups": more new things than one sentence may create."""
    count: int
    cap: int


@dataclass(frozen=True)
class NotAllowed:
    """A statement this speaker may not make: who is who, or what an agent is (``what``: identity, type)."""
    statement: Statement
    what: str


@dataclass(frozen=True)
class NotUnderstood:
    """The sentence could not be read ("Sorry, I didn't understand what you mean by ...")."""
    text: str = ""


@dataclass(frozen=True)
class NoContent:
    """A statement that says nothing the robot can record."""


@dataclass(frozen=True)
class Unanswerable:
    """A question the robot cannot deal with; ``what`` names the kind (see verbalisation/replies.py)."""
    what: str
    word: str = ""


@dataclass(frozen=True)
class GaveUp:
    """Too many clarification rounds: the group stays ambiguous."""
    noun: str


@dataclass(frozen=True)
class Unavailable:
    """The KB could not answer; nothing was written."""


Cause = Union[UnknownConcept, UnknownName, NotFound, TooVague, EmptyGroup, UnclearReference, TooFew,
              MissingObject, CannotAct, Refused, NotUnderstood, NoContent, Unanswerable, GaveUp, Unavailable,
              TooMany, NotAllowed]


# ====================================================================== what a group stands for
@dataclass(frozen=True)
class Description:
    """Partial statements about a variable (algorithm 5.2.2), for a group that is asked about or indefinite.

    ``excluded``: conjunctions that must not hold as well ("the cup that is not blue")."""
    var: str
    patterns: tuple[Statement, ...] = ()
    constraints: tuple[str, ...] = ()
    cls: Optional[str] = None
    generic: bool = False                 # "the things", "everything": individuals only
    excluded: tuple[tuple[Statement, ...], ...] = ()


@dataclass(frozen=True)
class Place:
    """A place named by a relational noun ("my left", "behind the box" as "the back of the box"): what stands
    in ``predicate`` to ``anchor`` (isLeftOf the speaker); ``ids``: the scene's place individuals there;
    ``implicit``: no anchor was said ("the left"), the speaker's is assumed."""
    predicate: str
    anchor: str
    ids: tuple[str, ...] = ()
    implicit: bool = False


@dataclass(frozen=True)
class Grounding:
    """What one nominal group of a sentence stands for.

    ``ids``: the individuals (a referent); ``cls``: the class (generic groups, or the referent's class);
    ``description``: for a questioned, indefinite or generic group; ``features``: (predicate, value) of an
    adjective-only group; ``cause``: why it failed; ``by``: how the referent was chosen when not by its
    words alone ("last mentioned", "pointed at", "visible", "clarified"); ``facts``: statements about
    individuals created while learning; ``place``: for a relational place, the relation it stands for and
    the scene's place individuals there ("at my left": ``ids`` are those places, maybe none; "behind the
    fridge": ``ids`` is the fridge).
    """
    group: NominalGroup
    ids: tuple[str, ...] = ()
    cls: Optional[str] = None
    description: Optional[Description] = None
    features: tuple[tuple[str, str], ...] = ()
    cause: Optional[Cause] = None
    by: Optional[str] = None
    plural: bool = False
    facts: tuple[Statement, ...] = ()
    among: tuple[str, ...] = ()         # the candidates its words matched, when the context chose among them
    place: Optional[Place] = None

    @property
    def ok(self) -> bool:
        return self.cause is None

    @property
    def id(self) -> str:
        return self.ids[0]


@dataclass(frozen=True)
class Filler:
    """One thematic role of an action and what fills it."""
    predicate: str
    grounding: Grounding
    slot: str
    prep: Optional[str] = None


@dataclass(frozen=True)
class Action:
    """A verb as an action the speaker talks about: its class, performer (None: left open) and roles
    (table 5.1)."""
    concept: str
    verb: str
    performer: Optional[str]
    fillers: tuple[Filler, ...] = ()
    negative: bool = False
    cause: Optional[Cause] = None       # a role that cannot be filled

    def statements(self, situation: str) -> list[Statement]:
        """The action as statements about ``situation`` (figure 5.5)."""
        out = [Statement(situation, "rdf:type", self.concept)]
        if self.performer:
            out.append(Statement(situation, "performedBy", self.performer))
        for f in self.fillers:
            out += [Statement(situation, f.predicate, i) for i in f.grounding.ids]
        return list(dict.fromkeys(out))

    def facts(self) -> list[Statement]:
        """Statements about individuals created while learning, among the fillers."""
        return [s for f in self.fillers for s in f.grounding.facts]


@dataclass(frozen=True)
class Ambiguity:
    """A group with several referents left: the clarification the unit waits for."""
    key: str                            # where the group is in the sentence
    group: NominalGroup                 # the ambiguous group (maybe nested in the one at ``key``)
    candidates: tuple[str, ...]
    cls: Optional[str]
    exclude: tuple[str, ...] = ()       # features the question may not use (the sentence asks about them)
    discriminants: tuple[dict, ...] = ()


# ====================================================================== what to say
@dataclass(frozen=True)
class SaidAction:
    """An action as the robot repeats it ("I'll give you the banana"; "you want the drill" when no
    performer is said)."""
    performer: Optional[str]
    verb: str
    will: bool
    parts: tuple[tuple[str, Optional[str], tuple[str, ...], NominalGroup, tuple], ...]  # (slot, prep, ids, group, among)
    desirer: Optional[str] = None
    wanted: tuple = ()                   # (ids, group, among) of what is wanted, when no performer is said


@dataclass(frozen=True)
class Speech:
    """What an outcome says, as data: ``act`` names the reply (see ``verbalisation/replies.py``),
    the other fields are what that reply needs."""
    act: str
    ids: tuple = ()                     # the main things spoken about
    group: Optional[NominalGroup] = None
    values: tuple = ()                  # answers, places, classes...
    predicate: Optional[str] = None
    actions: tuple[SaidAction, ...] = ()
    facts: tuple[tuple[Statement, bool], ...] = ()   # (statement, negative) clauses of a polar answer
    cause: Optional[Cause] = None
    clash: Optional[Clash] = None
    words: tuple[str, ...] = ()         # words of the speaker's to repeat
    count: int = 0
    each: tuple = ()                    # (id, values) pairs


@dataclass(frozen=True)
class Outcome:
    """What one sentence comes to: statements per model, the answer, what to say, what it talked about."""
    kind: str                                        # ack | answer | failure | social
    speech: Speech
    add: tuple[tuple[str, tuple[Statement, ...]], ...] = ()        # (model, statements) asserted as they are
    safe_add: tuple[tuple[str, tuple[Statement, ...]], ...] = ()   # (model, statements) kept consistent
    remove: tuple[tuple[str, tuple[Statement, ...]], ...] = ()
    answer: Union[list, str, None] = None
    mentions: tuple[str, ...] = ()                   # ids spoken about, topic first (for anaphora)
    topic_class: Optional[str] = None
    topic_noun: Optional[str] = None
    active: tuple[str, ...] = ()                     # ids to mark as ActiveConcept
    closing: bool = False


def failed(cause: Cause) -> Outcome:
    """An outcome saying the sentence could not be understood or grounded."""
    return Outcome("failure", Speech("failure", cause=cause))


# ====================================================================== the document
@dataclass(frozen=True)
class Option:
    """One answer to a closed clarification question and the candidates it selects."""
    text: str
    ids: tuple[str, ...]


@dataclass(frozen=True)
class Question:
    """A clarification question as said, with its options (none for an open question)."""
    text: str
    options: tuple[Option, ...]
    candidates: tuple[str, ...]
    property: Optional[str] = None


@dataclass
class Unit:
    """One sentence of a turn and what each stage made of it."""
    sentence: Sentence
    intent: Optional[str] = None
    form: Optional[str] = None                       # the kind of question (dialogs.forms.question_form)
    groundings: dict[str, Grounding] = field(default_factory=dict)
    actions: dict[str, Action] = field(default_factory=dict)
    choices: dict = field(default_factory=dict)      # group → ids settled by clarification answers
    learn: bool = False
    created: list = field(default_factory=list)     # individuals the outcome creates (mentioned first)
    pending: Optional[Ambiguity] = None
    outcome: Optional[Outcome] = None
    text: str = ""
    question: Optional[Question] = None
    committed: bool = False

    def grounding(self, key: str) -> Grounding:
        """The grounding resolution made for the group at ``key`` ("subject.0", "verbs.0.direct_objects.1")."""
        return self.groundings[key]


@dataclass
class TurnDoc:
    """One input of the speaker's and everything the stages made of it."""
    text: str
    speaker: str
    parse: Optional[ParseResult] = None
    units: list[Unit] = field(default_factory=list)
    kb_calls: int = 0
    notes: list[str] = field(default_factory=list)   # what the turn dropped or refused, said in the reply

    def committed(self) -> list[Unit]:
        return [u for u in self.units if u.committed]


Json = dict[str, Any]
