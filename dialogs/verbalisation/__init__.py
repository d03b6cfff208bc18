"""Verbalisation: the only stage that produces English (labels, articles, lists, questions).

``verbalise(unit, describer, ...)`` sets ``unit.text`` from its outcome, or
``unit.question`` (a ``Question`` with its options) from its ambiguity. The
describer names KB terms through the narrow ``Lexical`` protocol, so the stage
is tested without a KB.
"""

from __future__ import annotations

from dialogs.document import Unit
from dialogs.verbalisation.clarification import ask, question_noun
from dialogs.verbalisation.describer import Describer, Lexical
from dialogs.verbalisation.english import English, capitalise, indefinite, join
from dialogs.verbalisation.replies import clash, failure, say

__all__ = ["verbalise", "Describer", "English", "Lexical", "say", "failure", "clash", "ask",
           "join", "indefinite", "capitalise"]


def verbalise(unit: Unit, describer: Describer, is_pronoun) -> Unit:
    """The verbalisation stage for one unit: its reply text, or its clarification question
    (``is_pronoun(noun)``: the group's noun says nothing of it, "it", "one")."""
    if unit.pending is not None:
        noun = question_noun(unit.pending, describer, is_pronoun)
        unit.question = ask(describer, noun, unit.pending)
        unit.text = unit.question.text
    elif unit.outcome is not None:
        unit.text = say(unit.outcome, describer)
    return unit
