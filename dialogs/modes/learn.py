"""Point & Learn (thesis 6.2.2, figure 6.4): the speaker shows an object and says what it is.

"this is a teapot" goes through the pipeline as usual (the gesture grounds
"this"). When the class is unknown the robot learns the object as an instance
of a new class and asks what that class is ("What is a zorglub?"); the answer
("a kind of container") places it in the taxonomy, and "give me the zorglub"
works from then on. An answer naming another unknown class is asked about in
turn, until a known one is reached (figure 6.6). "what is this?" about an
object the robot cannot classify gets "I don't know. What is it?".
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any, Optional, Sequence

from dialogs.dialogue.answers import is_new_request
from dialogs.document import Outcome, Speech, Unit, UnknownConcept
from dialogs.interpretation.information import commit_facts
from dialogs.modes import reading, scene
from dialogs.modes.base import Mode, Outcomes, line
from dialogs.parser.model import Sentence
from dialogs.statements import Statement

CLASS = Statement("?c", "rdf:type", "owl:Class")


def created_class(outcome: Outcome) -> Optional[str]:
    """The class an outcome declares (``X rdf:type owl:Class``) without placing it (no ``X rdfs:subClassOf``)."""
    stmts = [st for _, part in outcome.add + outcome.safe_add for st in part]
    placed = {st.s for st in stmts if st.p == "rdfs:subClassOf"}
    return next((st.s for st in stmts if st.p == CLASS.p and st.o == CLASS.o and st.s not in placed), None)


def lesson(s: Any, stmts: list[Statement], speech: Speech, mentions: tuple = ()) -> Outcome:
    """Learnt statements for the speaker's and the robot's models (refused as any fact would be)."""
    facts = commit_facts(s.interpreter, stmts, mentions)
    return facts if facts.kind == "failure" else replace(facts, speech=speech)


class PointAndLearn(Mode):
    """Point & Learn: unknown classes and objects are asked about and learnt."""

    name = "point-and-learn"

    def __init__(self, spec: Any = None):
        super().__init__(spec)
        self.concept: Optional[str] = None    # the class asked about ("What is a zorglub?")
        self.object: Optional[str] = None     # the object asked about ("What is it?")
        self.rounds = 0

    def opening(self, s: Any) -> Outcomes:
        return (line("mode_line", words=("learn_opening",)),)

    # ------------------------------------------------------------ after the pipeline
    def review(self, unit: Unit, s: Any) -> Optional[Outcome]:
        """An unknown class in "this is a X": learn the object as a new X, ask what X is. "what is this?"
        about an object the robot cannot classify: ask what it is."""
        out = unit.outcome
        learnt = out if out.kind == "ack" else None         # "learn that this is a samovar": a new class
        if unit.intent == "information" and out.kind == "failure" and isinstance(out.speech.cause, UnknownConcept):
            learnt = s.understand(Unit(unit.sentence, learn=True)).outcome
        cls = created_class(learnt) if learnt is not None and learnt.kind == "ack" else None
        if cls is not None:
            self.concept, self.object, self.rounds = cls, None, 1
            return self.ask(replace(learnt, speech=Speech("ask_concept", values=(cls,))))[0]
        subject = unit.groundings.get("subject.0")
        if unit.intent == "question" and unit.form == "identity" and subject is not None and len(subject.ids) == 1 \
                and scene.unknown(s, subject.id, s.robot) and scene.unknown(s, subject.id, s.speaker):
            self.concept, self.object, self.rounds = None, subject.id, 1
            return self.ask(replace(out, speech=Speech("mode_line", words=("ask_object",))))[0]
        return None

    # ------------------------------------------------------------ the answer to its question
    def consult(self, text: str, sentences: Sequence[Sentence], s: Any) -> Optional[Outcomes]:
        if not self.asking or (sentences and is_new_request(sentences[0])):
            return None
        data = s.language.modes
        group = reading.class_group(reading.answer_group(sentences), data)
        known, new = reading.class_named(group, s.k, s.language.vocab) if group is not None else (None, None)
        if known is None and new is None:
            if reading.dont_know(text, data) or reading.disagrees(sentences, text, s.language.vocab):
                return self.done(line("mode_line", words=("never_mind",)))
            return self.ask(self.asked, line("mode_not_understood"))
        if self.concept is not None:
            return self._kind(s, known, new)
        return self._object(s, known, new)

    def _kind(self, s: Any, known: Optional[str], new: Optional[str]) -> Outcomes:
        """"a kind of container": the class asked about goes under it (a new class is asked about in turn)."""
        cls = self.concept
        sup = known or new
        stmts = [Statement(cls, "rdfs:subClassOf", sup)]
        if known is None:
            stmts.insert(0, Statement(new, CLASS.p, CLASS.o))
            self.rounds += 1
            if self.rounds <= s.language.modes.max_questions:
                self.concept = new
                learnt = lesson(s, stmts, Speech("ask_concept", values=(new,)))
                return self.ask(learnt) if learnt.kind != "failure" else self.done(learnt)
        self.concept = None
        return self.done(lesson(s, stmts, Speech("learnt_kind", values=(cls, sup))))

    def _object(self, s: Any, known: Optional[str], new: Optional[str]) -> Outcomes:
        """"a teapot" for "What is it?": the object is one (a new class is asked about)."""
        obj, self.object = self.object, None
        if known is not None:
            return self.done(lesson(s, [Statement(obj, "rdf:type", known)], Speech("learnt_object", values=(known,)),
                                    (obj,)))
        stmts = [Statement(new, CLASS.p, CLASS.o), Statement(obj, "rdf:type", new)]
        self.concept, self.rounds = new, 1
        learnt = lesson(s, stmts, Speech("ask_concept", values=(new,)), (obj,))
        return self.ask(learnt) if learnt.kind != "failure" else self.done(learnt)
