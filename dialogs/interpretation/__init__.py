"""Interpretation: a grounded sentence becomes an outcome, as data (thesis 5.3).

``interpret(unit, interpreter)`` is the stage: from the unit's intent and the
groundings resolution made, it builds the ``Outcome`` — the statements to add
and remove per model (information, desires, learning), the answer of a
question as KB ids or a polarity, and what to say as a ``Speech`` act for the
verbaliser. It reads the KB (queries, consistency checks) but never writes.
"""

from __future__ import annotations

from dialogs.document import NotUnderstood, Outcome, Speech, Unit, failed
from dialogs.interpretation.desires import interpret_desire
from dialogs.interpretation.information import interpret_information
from dialogs.interpretation.outcome import Interpreter, Reading
from dialogs.interpretation.polar import interpret_polar
from dialogs.interpretation.questions import interpret_question

__all__ = ["interpret", "Interpreter"]

_BY_INTENT = {"information": interpret_information, "desire": interpret_desire,
              "question": interpret_question, "polar": interpret_polar}


def interpret(unit: Unit, i: Interpreter) -> Outcome:
    """The interpretation stage for one grounded sentence."""
    sentence = unit.sentence
    if unit.intent == "social":
        return Outcome("social", Speech("social", words=(sentence.type,)), closing=sentence.type == "farewell")
    if unit.intent == "address":
        return Outcome("social", Speech("silent"))
    if unit.intent == "help":
        return Outcome("social", Speech("help"))
    if unit.intent == "learn":
        return learn(Reading(unit, sentence), i)
    handler = _BY_INTENT.get(unit.intent or "")
    if handler is None:
        return failed(NotUnderstood(sentence.text.strip()))
    return handler(Reading(unit, sentence), i)


def learn(r: Reading, i: Interpreter) -> Outcome:
    """"learn that ...", "remember that I want ...": every subordinate, as one outcome."""
    from dialogs import forms
    outcomes = []
    for n, sub in enumerate(r.sentence.verbs[0].subordinates):
        sr = r.sub(f"verbs.0.subordinates.{n}.", sub)
        kind = interpret_desire if forms.intent(sub, i.vocab) == "desire" else interpret_information
        outcomes.append(kind(sr, i))
    bad = next((o for o in outcomes if o.kind == "failure"), None)
    if bad is not None or not outcomes:
        return bad or failed(NotUnderstood(r.sentence.text.strip()))
    last = outcomes[-1]
    speech = Speech("learnt") if last.kind == "ack" else last.speech
    return Outcome(last.kind, speech, add=_merged(o.add for o in outcomes),
                   safe_add=_merged(o.safe_add for o in outcomes), remove=_merged(o.remove for o in outcomes),
                   mentions=tuple(m for o in outcomes for m in o.mentions),
                   active=tuple(a for o in outcomes for a in o.active))


def _merged(parts) -> tuple:
    """(model, statements) pairs of several outcomes, one pair per model."""
    by_model: dict = {}
    for part in parts:
        for model, stmts in part:
            by_model.setdefault(model, []).extend(stmts)
    return tuple((m, tuple(dict.fromkeys(s))) for m, s in by_model.items())
