"""One dialogue with one speaker: text in, grounded reply out.

The session owns all dialogue state — the history, the anaphora context, the
pending clarification — and runs the stages on a turn document, one sentence
at a time and always in the same order: parse ▸ resolve ▸ interpret ▸
verbalise ▸ commit. A sentence with an ambiguous group stops there and waits,
uncommitted, for the answer; the answer settles that group, and the sentence
goes on from resolution (what was grounded before it is kept). The session is
transport-agnostic (REPL, REST, XMPP and the evaluation harness drive it), and
``handle`` never raises.

A session may be in a dialogue mode (``mode``: Point & Learn, Odd One Out, the
Spy game; see ``dialogs.modes``): an object consulted before the pipeline for
each input, and after each sentence is interpreted, whose own questions and
answers are outcomes committed and said here like any other.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field, replace
from typing import Any, Optional

from dialogs.dialogue.answers import Chooser, answer_group, is_new_request
from dialogs.dialogue.commit import Changes, commit
from dialogs.dialogue.corrections import correction_group, retarget
from dialogs.dialogue.reply import Candidate, Clarification, Reply, ReplyKind
from dialogs.document import Ambiguity, GaveUp, Question, TurnDoc, Unavailable, Unit, failed
from dialogs.gateway import Gateway, KbUnavailable
from dialogs.interpretation import Interpreter, interpret
from dialogs.language import Language, load_language
from dialogs.parser import parse
from dialogs.parser.model import NominalGroup, Sentence
from dialogs.resolution import DialogueContext, resolve, widen
from dialogs.resolution.nominal import Choice
from dialogs.statements import Statement, kb_name
from dialogs.verbalisation import Describer, English, verbalise
from dialogs.verbalisation.replies import failure
from kb_client.api import KbError

log = logging.getLogger(__name__)

MAX_INPUT = 20_000          # characters; longer inputs are refused, not truncated
MAX_ROUNDS = 3              # clarification questions about one group before giving up
HISTORY = 200               # exchanges kept in ``history``


@dataclass
class Pending:
    """A turn waiting for the answer to a clarification question about one of its sentences."""

    doc: TurnDoc
    index: int                                   # the unit that waits
    question: Question
    base: NominalGroup                           # the group as completed by the answers so far
    rounds: int = 1


@dataclass
class DialogueState:
    """Everything the dialogue remembers between inputs."""

    context: DialogueContext = field(default_factory=DialogueContext)
    history: list[tuple[str, str]] = field(default_factory=list)
    pending: Optional[Pending] = None
    last: Optional[tuple[TurnDoc, Changes]] = None   # the last turn and what it changed, for corrections


class Session:
    """A dialogue between the robot and one speaker, over one knowledge base.

    ``speaker`` and ``robot`` are KB ids (characters a KB name cannot hold, as in a JID, become "_").
    ``language``: the language data (loaded when not given; front ends load it once and share it).
    ``trusted``: the speaker may say who is who and what agents are ("I am Tom", "you are a teacher").
    """

    def __init__(self, kb: Any, speaker: str = "human", robot: str = "myself", language: Optional[Language] = None,
                 trusted: bool = False):
        self.kb = kb
        self.speaker = kb_name(speaker)
        self.robot = kb_name(robot)
        if self.speaker != speaker:
            log.warning("speaker id %r used as %r in the knowledge base", speaker, self.speaker)
        self.language = language or load_language()
        self.state = DialogueState()
        self.k = Gateway(kb, self.speaker, self.robot)
        vocab = self.language.vocab
        self.describer = Describer(self.k, English(self.language.phrases),
                                   substitutes=vocab.pronouns["substitute"] | vocab.pronouns["indefinite"],
                                   demonstratives=vocab.demonstrative_determiners,
                                   location_predicates=vocab.location_predicates)
        self.interpreter = Interpreter(self.k, self.language, trusted=trusted)
        self.chooser = Chooser(self.k, self.state.context, vocab)
        self.last_doc: Optional[TurnDoc] = None     # the last turn document, for --debug views
        self.mode: Any = None                       # the dialogue mode (dialogs.modes), None: the plain dialogue
        self._mode_question: Optional[str] = None   # the question of the mode the robot waits an answer to
        self._ensure_model()

    def _ensure_model(self) -> None:
        """The speaker of a live session gets a model (the robot's beliefs about what they know)."""
        try:
            if self.speaker != self.robot and self.speaker not in self.kb.models():
                self.kb.create_model(self.speaker)
        except Exception:  # noqa: BLE001 - a session is made even when the KB is down; the turns will say so
            log.exception("could not create the model of %r", self.speaker)

    # ------------------------------------------------------------ the contract
    @property
    def history(self) -> list[tuple[str, str]]:
        return self.state.history

    @property
    def pending(self) -> Optional[Clarification]:
        """The open clarification question, or the mode's (the next ``handle`` is its answer), or None."""
        p = self.state.pending
        if p is None and self._mode_question:
            return Clarification(question=self._mode_question)
        return self._clarification(p.question) if p else None

    @property
    def mode_name(self) -> str:
        """The name of the dialogue mode (``chat``: the plain dialogue)."""
        return getattr(self.mode, "name", "chat")

    def start_mode(self, mode: Any) -> Optional[Reply]:
        """Enter a dialogue mode (a ``dialogs.modes.Mode``; None: the plain dialogue) and return what the
        robot says to open it, or None. Never raises."""
        self.mode, self.state.pending, self._mode_question = mode, None, None
        if mode is None:
            return None
        try:
            self.k.new_turn()
            said = mode.opening(self)
            reply = self._asked(self._say(said)) if said else None
        except Exception:  # the contract: never raise
            log.exception("failed to open the mode %r", getattr(mode, "name", mode))
            self.mode = None
            reply = Reply(self.language.phrases.internal_error, kind=ReplyKind.FAILURE)
        if reply is not None:
            self.state.history.append(("", reply.text))
        return reply

    def understand(self, unit: Unit) -> Unit:
        """Resolve and interpret one sentence without saying or writing anything (the modes read inputs so)."""
        resolve(unit, self.k, self.state.context, self.language)
        if unit.pending is None:
            unit.outcome = interpret(unit, self.interpreter)
        return unit

    def handle(self, text: Any) -> Reply:
        """Process one input (one or several sentences, or the answer to a pending question).

        An input refused before any work (not text, empty, too long, not valid Unicode) is answered but not
        kept in the history."""
        refused = self._refused(text)
        if refused is not None:
            return refused
        calls = self.k.calls
        try:
            reply = self._handle(text)
        except Exception:  # the contract: never raise; a bug is logged with its traceback and said
            log.exception("failed to handle %r", text)
            self.state.pending = None
            reply = Reply(self.language.phrases.internal_error, kind=ReplyKind.FAILURE)
        if self.last_doc is not None:
            self.last_doc.kb_calls = self.k.calls - calls
        self.state.history.append((text if isinstance(text, str) else repr(text), reply.text))
        del self.state.history[:-HISTORY]
        return reply

    def _refused(self, text: Any) -> Optional[Reply]:
        """The reply to an input the stages never see, or None."""
        if not isinstance(text, str):
            return Reply("I can only understand text.", kind=ReplyKind.FAILURE)
        try:
            text.encode("utf-8")
        except UnicodeEncodeError:
            return Reply("I can only read valid text (that held a broken character).", kind=ReplyKind.FAILURE)
        text = text.strip()
        if not text:
            if self.pending:
                return Reply(self.pending.question, kind=ReplyKind.CLARIFICATION, clarification=self.pending)
            return Reply("I didn't get anything. Could you say it again?", kind=ReplyKind.FAILURE)
        if len(text) > MAX_INPUT:
            self.state.pending = None
            return Reply(f"That is too long for me ({len(text)} characters). Could you say it in shorter sentences?",
                         kind=ReplyKind.FAILURE)
        return None

    def _handle(self, text: str) -> Reply:
        """Run the stages on one (valid) input."""
        text = text.strip()
        self.k.new_turn()
        if self.state.pending is not None:
            return self._asked(self._answer(text))
        parsed = parse(text, self.language.lexicon)
        before = getattr(self.mode, "asked", None)
        if self.mode is not None:
            said = self.mode.consult(text, list(parsed.sentences), self)
            if said is not None:
                return self._asked(self._say(said, text))
        reply = self._start(text, parsed)
        if self.mode is not None and self.state.pending is None:
            more = self.mode.follow_up(self, before)
            if more and self.last_doc is not None:
                reply = _joined(reply, self._say(more, doc=self.last_doc))
        return self._asked(reply)

    # ------------------------------------------------------------ running the stages
    def _start(self, text: str, parsed: Any = None) -> Reply:
        """A new turn: parse it, then run its sentences (or correct the last turn with it)."""
        doc = TurnDoc(text=text, speaker=self.speaker)
        doc.parse = parsed or parse(text, self.language.lexicon)
        correction = correction_group(list(doc.parse.sentences), self.language.vocab) if self.state.last else None
        if correction is not None:
            reply = self._correct(correction)
            if reply is not None:
                return reply
        doc.units = [Unit(s) for s in doc.parse.sentences]
        if self.mode is not None:
            for unit in doc.units:       # what the mode says some groups stand for ("it": the thing thought of)
                unit.choices.update(self.mode.settle(unit.sentence, self))
        if doc.parse.truncated:
            doc.notes.append(self.language.phrases.truncated_input)
        self.last_doc = doc
        return self._run(doc, 0, Changes())

    def _run(self, doc: TurnDoc, start: int, changes: Changes, resuming: bool = False) -> Reply:
        """Run the sentences from ``start`` on; stop at the first that needs a clarification."""
        for index in range(start, len(doc.units)):
            unit = doc.units[index]
            try:
                self._stages(doc, unit, changes, resuming=resuming and index == start)
            except (KbUnavailable, KbError, OSError):
                log.exception("the KB failed during %r", unit.sentence.text)
                unit.outcome = failed(Unavailable())
                verbalise(unit, self.describer, self._pronoun)
            if unit.pending is not None:
                self.state.pending = Pending(doc, index, unit.question, unit.pending.group)
                return self._reply(doc, start, changes, question=unit.question)
        self.state.pending = None
        self.state.last = (doc, changes) if any(u.committed for u in doc.units) else None
        return self._reply(doc, start, changes)

    def _correct(self, correction: NominalGroup) -> Optional[Reply]:
        """"No, the other one": undo the last turn's statements, run its sentence again with the referent the
        correction means; None when the correction fits no group of the last turn."""
        doc, done = self.state.last
        agents = (self.speaker, self.robot)
        target = retarget(doc, correction, self.chooser, self.language.vocab, agents)
        if target is None:
            return None
        index, was, group, referent = target
        changes = Changes()
        for model, stmts in done.added.items():
            parsed = [Statement.parse(x) for x in stmts]
            changes.note(changes.removed, model, self.k.remove(parsed, models=[model]))
        unit = doc.units[index]
        redo = Unit(unit.sentence)
        choice = Choice((referent,), group)
        # what a clarification had settled for that group now means the corrected referent
        redo.choices = {g: (choice if was.id in c.ids else c) for g, c in unit.choices.items()}
        redo.choices[was.group] = choice
        doc.units = doc.units[:index] + [redo]
        self.last_doc = doc
        return self._run(doc, index, changes)

    def _stages(self, doc: TurnDoc, unit: Unit, changes: Changes, resuming: bool = False) -> None:
        """resolve ▸ interpret ▸ verbalise ▸ commit, for one sentence."""
        said = doc.text if len(doc.text) < 200 else ""
        resolve(unit, self.k, self.state.context, self.language, said=said, resuming=resuming)
        if unit.pending is None:
            unit.outcome = interpret(unit, self.interpreter)
            if self.mode is not None:
                unit.outcome = self.mode.review(unit, self) or unit.outcome
        verbalise(unit, self.describer, self._pronoun)
        if unit.pending is not None or unit.outcome.kind == "failure":
            return
        refused = commit(unit, self.k, self.state.context, changes, self._topic(unit))
        if refused is not None:
            unit.outcome = failed(refused)
            verbalise(unit, self.describer, self._pronoun)

    def _topic(self, unit: Unit) -> tuple:
        """(class, noun) of the first thing the unit spoke about, for "the green one" later."""
        first = next((m for m in unit.outcome.mentions if m not in (self.speaker, self.robot)), None)
        cls = self.describer.most_specific_class(first) if first else None
        return (cls, self.describer.class_name(cls)) if cls else (None, None)

    def _clarification(self, question: Question) -> Clarification:
        """A question as the session's Clarification, with one Candidate per candidate id (named, never an id)."""
        texts: dict[str, str] = {}
        for opt in question.options:
            for i in opt.ids:
                texts.setdefault(i, opt.text)
        return Clarification(question=question.text, candidates=tuple(
            Candidate(id=c, text=texts.get(c) or self.describer.name(c)) for c in question.candidates))

    def _pronoun(self, noun: Optional[str]) -> bool:
        return bool(self.language.vocab.pronoun_class(noun))

    # ------------------------------------------------------------ clarification answers
    def _answer(self, text: str) -> Reply:
        """Settle the pending group with the speaker's answer, then go on with its sentence."""
        p = self.state.pending
        parsed = list(parse(text, self.language.lexicon).sentences)
        if parsed and is_new_request(parsed[0]):
            self.state.pending = None              # the speaker moved on: drop the question
            return self._start(text)
        unit = p.doc.units[p.index]
        amb = unit.pending
        chosen, merged, problem = self.chooser.choose(amb, p.base, p.question, text, parsed)
        if not chosen:
            return self._again(p, failure(problem, self.describer) if problem else
                               self.language.phrases.answer_not_understood)
        if len(chosen) > 1:
            p.rounds += 1
            if p.rounds > MAX_ROUNDS:
                return self._give_up(p)
            narrowed = replace(amb, candidates=tuple(chosen),
                               discriminants=tuple(self.k.discriminate(chosen, exclude=widen(amb.exclude,
                                                                                           self.language.vocab))))
            unit.pending = narrowed
            verbalise(unit, self.describer, self._pronoun)
            p.question, p.base = unit.question, merged
            return self._reply(p.doc, p.index, Changes(), question=unit.question, said_before=True)
        unit.choices[amb.group] = Choice(tuple(chosen), merged)
        unit.pending, unit.question = None, None
        self.last_doc = p.doc
        return self._run(p.doc, p.index, Changes(), resuming=True)

    def _again(self, p: Pending, prefix: str) -> Reply:
        """Ask the pending question again (or give up after too many rounds)."""
        p.rounds += 1
        if p.rounds > MAX_ROUNDS:
            return self._give_up(p)
        question = replace(p.question, text=f"{prefix} {p.question.text}")
        return Reply(question.text, kind=ReplyKind.CLARIFICATION, clarification=self._clarification(question))

    def _give_up(self, p: Pending) -> Reply:
        """Stop asking: say which group stayed ambiguous; the sentence is dropped."""
        self.state.pending = None
        unit = p.doc.units[p.index]
        noun = unit.pending.group.noun if unit.pending.group.noun and not self._pronoun(unit.pending.group.noun) \
            else "one"
        unit.pending = None
        unit.outcome = failed(GaveUp(noun))
        verbalise(unit, self.describer, self._pronoun)
        return self._reply(p.doc, p.index, Changes(), stop=p.index + 1)

    # ------------------------------------------------------------ what a mode says
    def _say(self, outcomes, text: str = "", doc: Optional[TurnDoc] = None) -> Reply:
        """Say and commit outcomes a mode made (its questions, answers, lessons) as the pipeline's are;
        ``doc``: the turn document they go on (a new one by default). An item may be a function of the
        session giving more outcomes once the ones before it are in the KB (what the mode does next)."""
        doc = doc if doc is not None else TurnDoc(text=text, speaker=self.speaker)
        start = len(doc.units)
        changes = Changes()
        todo = list(outcomes)
        while todo:
            outcome = todo.pop(0)
            if callable(outcome):
                todo[:0] = list(outcome(self) or ())
                continue
            unit = Unit(Sentence(text=text), outcome=outcome)
            doc.units.append(unit)
            verbalise(unit, self.describer, self._pronoun)
            if outcome.kind == "failure":
                continue
            refused = commit(unit, self.k, self.state.context, changes, self._topic(unit))
            if refused is not None:
                unit.outcome = failed(refused)
                verbalise(unit, self.describer, self._pronoun)
        self.last_doc = doc
        return self._reply(doc, start, changes)

    def _asked(self, reply: Reply) -> Reply:
        """A reply ending with the mode's question is a clarification (the next input answers it)."""
        self._mode_question = None
        asked = getattr(self.mode, "asked", None)
        if asked is None or self.state.pending is not None or reply.kind == ReplyKind.CLARIFICATION:
            return reply
        units = self.last_doc.units if self.last_doc is not None else []
        question = next((u.text for u in units if u.outcome is asked and u.text), None) or reply.text
        self._mode_question = question
        return replace(reply, kind=ReplyKind.CLARIFICATION, clarification=Clarification(question=question))

    # ------------------------------------------------------------ the reply
    def _reply(self, doc: TurnDoc, start: int, changes: Changes, question: Optional[Question] = None,
               said_before: bool = False, stop: Optional[int] = None) -> Reply:
        """The Reply for the sentences said from ``start`` (earlier ones were said in an earlier reply)."""
        units = doc.units[:stop] if stop is not None else doc.units
        spoken = [u for u in units[start:] if u.outcome is not None and u.text]
        texts = [u.text for u in spoken] + list(doc.notes if start == 0 else [])
        outcomes = [u.outcome for u in units if u.outcome is not None]
        answer = next((o.answer for o in reversed(outcomes) if o.answer is not None), None)
        closing = any(o.closing for o in outcomes[start:])
        if question is not None:
            texts = texts if not said_before else []
            return Reply(" ".join(texts + [question.text]), kind=ReplyKind.CLARIFICATION,
                         added=changes.added, removed=changes.removed, answer=answer,
                         clarification=self._clarification(question))
        kinds = [o.kind for o in outcomes]
        kind = next((ReplyKind(k) for k in ("answer", "ack", "failure", "social") if k in kinds), ReplyKind.FAILURE)
        if kind != ReplyKind.FAILURE and "failure" in kinds and not changes.added and answer is None:
            kind = ReplyKind.FAILURE
        if not outcomes:
            texts = texts or [self.language.phrases.answer_not_understood]
        return Reply(text=" ".join(t for t in texts if t) or "Alright.", kind=kind, added=changes.added,
                     removed=changes.removed, answer=answer, closing=closing)


def _joined(first: Reply, then: Reply) -> Reply:
    """One reply saying ``first`` then ``then`` (a mode's question asked again after the pipeline's reply)."""
    added = {m: list(dict.fromkeys(first.added.get(m, []) + then.added.get(m, []))) for m in {**first.added, **then.added}}
    removed = {m: list(dict.fromkeys(first.removed.get(m, []) + then.removed.get(m, [])))
               for m in {**first.removed, **then.removed}}
    return replace(first, text=f"{first.text} {then.text}".strip(), added=added, removed=removed,
                   closing=first.closing or then.closing)


__all__ = ["Session", "Reply", "ReplyKind", "Clarification", "Candidate", "Ambiguity", "answer_group"]
