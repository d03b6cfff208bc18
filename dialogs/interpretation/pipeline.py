"""The grounding pipeline of one dialogue: parse ▸ resolve ▸ interpret ▸ verbalise, with clarifications.

Each sentence is analysed (information, desire, question, social), its groups
are resolved in the speaker's model and its content committed or answered.
When a group stays ambiguous, the sentence is parked with a clarification
question; the answer narrows the candidates ("the green one" merged into "the
banana") and the parked sentence runs again, until one referent remains or the
robot gives up (thesis 5.3.3, figure 5.6).
"""

from __future__ import annotations

import logging
import re
from dataclasses import dataclass, replace
from typing import Any, Optional

from action_library import ActionLibrary, default_library
from dialogs.interpretation.analysis import analyse
from dialogs.interpretation.desires import interpret_desire
from dialogs.interpretation.information import interpret_information
from dialogs.interpretation.outcome import Outcome, failure
from dialogs.interpretation.questions import interpret_polar, interpret_question
from dialogs.interpretation.turn import Turn
from dialogs.parser.model import NominalGroup, Sentence
from dialogs.resolution.context import DialogueContext
from dialogs.resolution.knowledge import Knowledge
from dialogs.resolution.nominal import Ambiguous, Choice, EmptyGroup, Resolver, ResolutionError, merge_answer
from dialogs.resolution.vocabulary import vocabulary
from dialogs.verbalisation.clarification import Question, ask
from dialogs.verbalisation.phrases import Describer

log = logging.getLogger(__name__)

MAX_ROUNDS = 3
ACTIVE_LIFESPAN = "short_term"
MAX_ACTIVE = 10          # concepts marked ActiveConcept per turn (the referents, not whole query results)


@dataclass
class Pending:
    """A sentence waiting for the answer to a clarification question."""

    sentence: Sentence
    rest: list                      # sentences of the same input still to process
    group: NominalGroup             # the ambiguous group, as written in the sentence
    question: Question
    choices: dict                   # groups already clarified
    said: list                      # replies already produced in this input
    exclude: tuple = ()
    cls: Optional[str] = None
    group_answer: Optional[NominalGroup] = None    # the group as completed by the answers so far
    rounds: int = 1


class Pipeline:
    """Stateful grounding for one speaker: history for anaphora, pending clarification, KB writes log."""

    def __init__(self, kb: Any, speaker: str = "human", robot: str = "myself",
                 library: Optional[ActionLibrary] = None):
        self.k = Knowledge(kb, kb_name(speaker), kb_name(robot))
        self.context = DialogueContext()
        self.vocab = vocabulary()
        self.library = library or default_library()
        self.describer = Describer(self.k)
        self.pending: Optional[Pending] = None
        self._said = ""                     # the current input as typed
        self._ensure_model()

    def _ensure_model(self) -> None:
        """The speaker's model is created explicitly (the KB creates none for a read)."""
        try:
            self.k.kb.create_model(self.k.speaker)
        except Exception:
            log.debug("could not create the speaker's model", exc_info=True)

    # ------------------------------------------------------------ session contract
    @property
    def pending_clarification(self):
        """The open question as the session's Clarification, or None."""
        if not self.pending:
            return None
        return _clarification(self.pending.question)

    def forget_pending(self) -> None:
        """Drop the open clarification."""
        self.pending = None

    def drain_added(self) -> dict:
        """What was added since the last reply, per model."""
        added, self.k.added = self.k.added, {}
        return added

    def drain_removed(self) -> dict:
        """What was removed since the last reply, per model."""
        removed, self.k.removed = self.k.removed, {}
        return removed

    def handle(self, text: str):
        """Process one input and build the session's Reply."""
        if self.pending is not None:
            return self._answer(text)
        from dialogs.parser import parse
        sentences = list(parse(text).sentences)
        if not sentences:
            return self._reply([failure("Sorry, I didn't understand that.")])
        self._said = text
        return self._run(sentences, {}, [])

    # ------------------------------------------------------------ sentences
    def _run(self, sentences: list, choices: dict, said: list):
        """Interpret sentences in order; park the input at the first ambiguity."""
        outcomes = list(said)
        for i, sentence in enumerate(sentences):
            try:
                outcome = self._interpret(sentence, choices)
            except Ambiguous as amb:
                question = self._question(self._noun(amb), amb.candidates, amb.exclude, amb.cls)
                # what was already said is not repeated after the answer (only its kind and answer count)
                self.pending = Pending(sentence=sentence, rest=sentences[i + 1:], group=amb.group,
                                       question=question, choices=dict(choices),
                                       said=[replace(o, text="") for o in outcomes],
                                       exclude=amb.exclude, cls=amb.cls)
                return self._reply(outcomes, question=question)
            outcomes.append(outcome)
            choices = {}
        return self._reply(outcomes)

    def _noun(self, amb: Ambiguous) -> str:
        """The noun to ask about ("Which box, ...?")."""
        noun = amb.group.noun
        if not noun or self.vocab.pronoun_class(noun):
            return self.describer.class_name(amb.cls) if amb.cls else "one"
        return noun

    def _interpret(self, sentence: Sentence, choices: dict) -> Outcome:
        """One sentence: content analysis then the matching interpretation; resolution failures are said."""
        kind = analyse(sentence, self.vocab, self._said if len(self._said) < 200 else "")
        turn = Turn(self.k, self.context, self.describer, self.vocab, self.library, choices=choices)
        try:
            if kind == "social":
                return Outcome("social", self.vocab.social_replies.get(sentence.type, "Alright."),
                               closing=sentence.type == "farewell")
            if not sentence.verbs and sentence.subject and all(self._addresses_robot(g) for g in sentence.subject):
                return Outcome("social", "")     # "hello jido": the name alone only says who is addressed
            if kind == "learn":
                # "learn that ...", "remember that I want ...": each subordinate, new concepts allowed
                turn.learn = True
                outcomes = [interpret_desire(sub, turn) if analyse(sub, self.vocab) == "desire"
                            else interpret_information(sub, turn) for sub in sentence.verbs[0].subordinates]
                outcome = outcomes[-1] if all(o.kind != "failure" for o in outcomes) else \
                    next(o for o in outcomes if o.kind == "failure")
                if outcome.kind == "ack":
                    outcome = Outcome("ack", "Alright, I've learnt it.", mentions=outcome.mentions,
                                      active=outcome.active)
            elif kind == "information" and self._topicalised_order(sentence, turn):
                # "the toolbox, give it to me": the subject is the topic of an order, not its performer
                outcome = interpret_desire(replace(sentence, type="imperative", subject=()), turn)
            elif kind == "information":
                outcome = interpret_information(sentence, turn)
            elif kind == "desire":
                outcome = interpret_desire(sentence, turn)
            elif kind == "question":
                outcome = interpret_question(sentence, turn)
            elif kind == "polar":
                outcome = interpret_polar(sentence, turn)
            else:
                return failure("Sorry, I didn't understand what you mean" +
                               (f" by \"{sentence.text.strip()}\"." if sentence.text.strip() else "."))
        except Ambiguous:
            raise
        except EmptyGroup:
            return failure(_what_do_you_mean(sentence))
        except ResolutionError as err:
            return failure(str(err))
        if outcome.kind != "failure":
            self._remember(outcome)
        return outcome

    def _topicalised_order(self, sentence: Sentence, turn: Turn) -> bool:
        """An action verb whose subject cannot act ("the cup, put it there"); the subject becomes the topic."""
        vg = sentence.verbs[0] if sentence.verbs else None
        if vg is None or vg.tense not in ("present simple", "past simple") or len(sentence.subject) != 1 \
                or not self.library.lookup(vg.verb or ""):
            return False
        try:
            topic = turn.resolve(sentence.subject[0])
        except (ResolutionError, Ambiguous):
            return False
        if any(self.k.is_instance_of(i, "Agent") for i in topic.ids):
            return False
        # the KB says it cannot act, or "it" points back at it ("the cup, put it on the table")
        groups = list(vg.direct_objects) + [g for ic in vg.indirect for g in ic.groups]
        resumed = any(self.vocab.pronoun_class(g.noun) == "anaphoric" for g in groups)
        return resumed or all(self.k.disjoint_classes(i, "Agent") for i in topic.ids)

    def _addresses_robot(self, group: NominalGroup) -> bool:
        """Does the group name the robot ("Jido", "robot")?"""
        try:
            ref = Resolver(self.k, self.context, vocab=self.vocab).resolve(group)
        except (ResolutionError, Ambiguous):
            return False
        return ref.ids == (self.k.robot,)

    def _remember(self, outcome: Outcome) -> None:
        """Anaphora history and active concepts (short-term memory, thesis 3.2.3)."""
        mentions = [m for m in outcome.mentions if isinstance(m, str)]
        self.context.note(mentions, outcome.topic_class, outcome.topic_noun)
        if outcome.topic_class is None and mentions:
            first = next((m for m in mentions if m not in (self.k.speaker, self.k.robot)), None)
            if first:
                cls = self.describer.most_specific_class(first)
                if cls:
                    self.context.last_class = cls
                    self.context.last_noun = self.describer.class_name(cls)
        active = self._active(outcome.active)
        if active:
            try:
                self.k.add([f"{a} rdf:type ActiveConcept" for a in active], models=[self.k.robot],
                           lifespan=ACTIVE_LIFESPAN)
            except Exception:
                log.debug("could not mark active concepts", exc_info=True)

    def _active(self, referents) -> list[str]:
        """The individuals a turn talked about, at most MAX_ACTIVE of them: never classes or the ontology."""
        active: list[str] = []
        for a in dict.fromkeys(referents):
            if len(active) >= MAX_ACTIVE:
                break
            if isinstance(a, str) and _is_name(a) and not self.k.exist([f"{a} rdf:type owl:Class"]) \
                    and not self.k.exist([f"{a} rdf:type owl:Class"], models=[self.k.robot]):
                active.append(a)
        return active

    # ------------------------------------------------------------ clarification answers
    def _answer(self, text: str):
        """Merge the speaker's answer into the pending sentence and run it again."""
        from dialogs.parser import parse
        p = self.pending
        parsed = list(parse(text).sentences)
        first = parsed[0] if parsed else None
        if first is not None and _is_new_request(first):
            self.pending = None                    # the speaker moved on: drop the question
            self._said = text
            return self._run(parsed, {}, [])
        chosen, merged, problem = self._choose(p, text, parsed)
        if not chosen:
            return self._retry(p, problem or "Sorry, I didn't understand.")
        if len(chosen) > 1:
            p.rounds += 1
            if p.rounds > MAX_ROUNDS:
                return self._give_up(p)
            p.question = self._question(self._noun_of(p), list(chosen), p.exclude, p.cls)
            p.group_answer = merged
            return self._reply(p.said, question=p.question)
        self.pending = None
        choices = dict(p.choices)
        choices[p.group] = Choice(tuple(chosen), merged)
        return self._run([p.sentence] + p.rest, choices, p.said)

    def _choose(self, p: Pending, text: str, parsed: list):
        """(candidates the answer designates, the group completed by the answer, what went wrong)."""
        candidates = list(p.question.candidates)
        base = p.group_answer or p.group
        first = parsed[0] if parsed else None
        # "no, not the yellow one": the group may come after a disagreement
        group = next((g for g in map(_answer_group, parsed) if g is not None), None)
        said = _normalise(text)
        for opt in p.question.options:
            if _normalise(opt.text) == said:
                return list(opt.ids), merge_answer(base, group, self.vocab) if group else base, None
        raw = text.strip().strip(".!?").lower()
        named = [c for c in candidates if raw in (c.lower(), (self.k.label(c) or "").lower())]
        if named:
            return named, base, None               # the answer is a candidate's id or name
        polar = {o.text: o for o in p.question.options if o.text in ("yes", "no")}
        if polar and first is not None:
            # "Do you mean the one on the table?" answered "yeah" / "no, not that one"
            if first.type == "agreement" or said in self.vocab.yes_words:
                return list(polar["yes"].ids), base, None
            if first.type == "disagreement" or said in self.vocab.no_words:
                return list(polar["no"].ids), base, None
        if group is None:
            return [], base, None
        if group.negative:
            # "not the yellow one": every candidate but the ones it designates
            excluded, problem = self._among(merge_answer(base, replace(group, negative=False), self.vocab),
                                            candidates)
            rest = [c for c in candidates if c not in excluded]
            return (rest, base, None) if excluded and rest else ([], base, problem)
        if group.ordinal and p.question.options and group.ordinal <= len(p.question.options) \
                and (group.noun or "one") in ("one", p.group.noun):
            opt = p.question.options[group.ordinal - 1]
            return list(opt.ids), base, None
        merged = merge_answer(base, group, self.vocab)
        chosen, problem = self._among(merged, candidates)
        if not chosen and group.noun and not group.pronoun and not group.adjectives:
            # "orange" for "the juice": the answer's noun qualifies the group ("orange juice")
            as_adjective = merge_answer(base, replace(group, noun="one", pronoun=True,
                                                      adjectives=((group.noun.lower(), ()),)), self.vocab)
            again, _ = self._among(as_adjective, candidates)
            if again:
                return again, as_adjective, None
        return chosen, merged, problem

    def _among(self, group: NominalGroup, candidates: list):
        """The candidates a (merged) group designates, and why none when none."""
        resolver = Resolver(self.k, self.context, choices={group: Choice(tuple(candidates))}, vocab=self.vocab)
        try:
            ref = resolver.resolve(group)
        except Ambiguous as amb:
            return [c for c in amb.candidates if c in candidates], None
        except ResolutionError as err:
            return [], str(err)
        return [i for i in ref.ids if i in candidates], None

    def _question(self, noun: str, candidates: list, exclude: tuple, cls: Optional[str]) -> Question:
        """The clarification question for these candidates (deterministic)."""
        return ask(self.describer, noun, candidates, self.k.discriminate(candidates, exclude=_widen(exclude)),
                   _widen(exclude), cls)

    def _noun_of(self, p: Pending) -> str:
        """The noun of the pending group, for the questions."""
        noun = p.group.noun
        if not noun or self.vocab.pronoun_class(noun):
            return "one"
        return noun

    def _retry(self, p: Pending, prefix: Optional[str]):
        """Ask the pending question again (or give up after too many rounds)."""
        p.rounds += 1
        if p.rounds > MAX_ROUNDS:
            return self._give_up(p)
        question = p.question
        if prefix:
            question = Question(f"{prefix} {question.text}", question.options, question.candidates, question.property)
        return self._reply(p.said, question=question)

    def _give_up(self, p: Pending):
        """Stop asking: say which group stayed ambiguous."""
        self.pending = None
        out = list(p.said) + [failure(f"Sorry, I still don't know which {self._noun_of(p)} you mean, "
                                      "so I'll leave it.")]
        return self._reply(out)

    # ------------------------------------------------------------ replies
    def _reply(self, outcomes: list, question: Optional[Question] = None):
        """Combine the outcomes of an input into the session's Reply."""
        from dialogs.session import Reply
        texts = [o.text for o in outcomes if o.text]
        kinds = [o.kind for o in outcomes]
        answer = next((o.answer for o in reversed(outcomes) if o.answer is not None), None)
        added, removed = self.drain_added(), self.drain_removed()
        closing = any(o.closing for o in outcomes)
        if question is not None:
            return Reply(text=" ".join(texts + [question.text]), kind="clarification", added=added,
                         removed=removed, answer=answer, clarification=_clarification(question))
        for k in ("answer", "ack", "failure", "social"):
            if k in kinds:
                kind = k
                break
        else:
            kind = "failure"
        if kind != "failure" and "failure" in kinds and not added and answer is None:
            kind = "failure"
        return Reply(text=" ".join(texts) or "Alright.", kind=kind, added=added, removed=removed, answer=answer,
                     closing=closing)


def kb_name(ident: str) -> str:
    """An agent id usable as a bare KB name ("tom@jabber.org/phone" → "tom_jabber.org_phone")."""
    name = re.sub(r"[^\w\-.]", "_", str(ident or "human").strip()) or "human"
    if name != ident:
        log.warning("agent id %r used as %r in the knowledge base", ident, name)
    return name if not name[0].isdigit() else f"agent_{name}"


def _widen(exclude: tuple) -> tuple:
    """Asking about a feature excludes its super-property too (hasColor ⊂ hasFeature)."""
    features = ("hasColor", "hasSize", "hasShape")
    return tuple(exclude) + (("hasFeature",) if any(e in features for e in exclude) else ())


def _clarification(question: Question):
    """A question as the session's Clarification, with one Candidate per candidate id."""
    from dialogs.session import Candidate, Clarification
    texts = {}
    for opt in question.options:
        for i in opt.ids:
            texts.setdefault(i, opt.text)
    return Clarification(question=question.text,
                         candidates=tuple(Candidate(id=c, text=texts.get(c, c)) for c in question.candidates))


def _answer_group(sentence: Sentence) -> Optional[NominalGroup]:
    """The group an elliptic answer gives: "the green one", "this box", "on the table" → "the one on the table"."""
    for vg in sentence.verbs:
        if vg.verb == "mean" and vg.direct_objects:
            return vg.direct_objects[0]            # "I mean the green one"
    if sentence.subject:
        return sentence.subject[0]
    for vg in sentence.verbs:
        if vg.direct_objects:
            return vg.direct_objects[0]
        for ic in vg.indirect:
            if ic.groups and ic.prep:
                rel = Sentence(type="statement", verbs=(
                    type(vg)(verb="be", indirect=(ic,)),))
                return NominalGroup(det="the", noun="one", pronoun=True, relatives=(rel,), negative=vg.negative)
    return None


def _is_new_request(sentence: Sentence) -> bool:
    """An answer that is a new sentence (a question, an order, a statement) rather than a fragment."""
    if sentence.type in ("w_question", "yes_no_question", "greeting", "farewell"):
        return True
    verbs = [vg for vg in sentence.verbs if vg.verb and vg.verb not in ("be", "mean")]
    if sentence.type == "imperative":
        return bool(verbs)
    return sentence.type == "statement" and bool(verbs) and bool(sentence.subject) \
        and any(vg.direct_objects or vg.indirect for vg in verbs)


def _normalise(text: str) -> str:
    """Lower case, letters, digits, spaces and hyphens only (to compare answers)."""
    return re.sub(r"[^a-z0-9 \-]", "", (text or "").lower()).strip()


def _is_name(term: str) -> bool:
    """Is the term a bare KB name?"""
    return bool(re.fullmatch(r"[A-Za-z_][\w\-]*", term))


def _what_do_you_mean(sentence: Sentence) -> str:
    """"give me the" -> "Give you what?": the order echoed from the robot's side, asking for the missing thing."""
    from dialogs.verbalisation.phrases import phrases
    data = phrases()
    vg = sentence.verbs[0] if sentence.verbs else None
    if vg is None or sentence.type != "imperative" or not vg.verb:
        return data["empty_group_plain"]
    swap = data["perspective_swap"]
    objects = [swap.get((g.noun or "").lower(), g.noun) for ic in vg.indirect if ic.prep is None
               for g in ic.groups if g.pronoun and g.noun]
    order = " ".join([vg.verb.capitalize(), *objects])
    return data["empty_group"].format(order=order)
