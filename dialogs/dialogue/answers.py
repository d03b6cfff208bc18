"""Reading the speaker's answer to a clarification question (thesis 5.3.3, figure 5.6).

The answer is merged into the ambiguous group ("the banana" + "the green one")
and grounded among the candidates only; an option of a closed question, a
candidate's name, "yes"/"no" to "Do you mean ...?", an ordinal ("the second
one") or a negation ("not the yellow one") also select candidates. Reads only.
"""

from __future__ import annotations

import re
from dataclasses import replace
from typing import Optional

from dialogs.document import Ambiguity, NominalGroup, Question
from dialogs.gateway import Gateway
from dialogs.language.vocabulary import Vocabulary
from dialogs.parser.model import Sentence, VerbalGroup
from dialogs.resolution.context import DialogueContext
from dialogs.resolution.nominal import AmbiguousGroup, Choice, Resolver, Ungrounded, merge_answer


def normalise(text: str) -> str:
    """Lower case, letters, digits, spaces and hyphens only (to compare answers)."""
    return re.sub(r"[^a-z0-9 \-]", "", (text or "").lower()).strip()


def answer_group(sentence: Sentence) -> Optional[NominalGroup]:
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
                rel = Sentence(type="statement", verbs=(VerbalGroup(verb="be", indirect=(ic,)),))
                return NominalGroup(det="the", noun="one", pronoun=True, relatives=(rel,), negative=vg.negative)
    return None


def is_new_request(sentence: Sentence) -> bool:
    """An answer that is a new sentence (a question, an order, a statement) rather than a fragment."""
    if sentence.type in ("w_question", "yes_no_question", "greeting", "farewell"):
        return True
    verbs = [vg for vg in sentence.verbs if vg.verb and vg.verb not in ("be", "mean")]
    if sentence.type == "imperative":
        return bool(verbs)
    return sentence.type == "statement" and bool(verbs) and bool(sentence.subject) \
        and any(vg.direct_objects or vg.indirect for vg in verbs)


class Chooser:
    """Which candidates an answer designates, grounded like any group but among the candidates only."""

    def __init__(self, k: Gateway, context: DialogueContext, vocab: Vocabulary):
        self.k, self.context, self.vocab = k, context, vocab

    def among(self, group: NominalGroup, candidates: list) -> tuple[list, Optional[object]]:
        """The candidates a (merged) group designates, and why none when none."""
        resolver = Resolver(self.k, self.context, self.vocab, choices={group: Choice(tuple(candidates))})
        try:
            g = resolver.ground(group)
        except AmbiguousGroup as amb:
            return [c for c in amb.candidates if c in candidates], None
        except Ungrounded as e:
            return [], e.cause
        return [i for i in g.ids if i in candidates], None

    def choose(self, amb: Ambiguity, base: NominalGroup, question: Question, text: str, parsed: list):
        """(candidates the answer designates, the group completed by the answer, the cause when none)."""
        candidates = list(amb.candidates)
        first = parsed[0] if parsed else None
        # "no, not the yellow one": the group may come after a disagreement
        group = next((g for g in map(answer_group, parsed) if g is not None), None)
        said = normalise(text)
        for opt in question.options:
            if normalise(opt.text) == said:
                return list(opt.ids), merge_answer(base, group, self.vocab) if group else base, None
        raw = text.strip().strip(".!?").lower()
        named = [c for c in candidates if raw in (c.lower(), (self.k.label(c) or "").lower())]
        if named:
            return named, base, None               # the answer is a candidate's id or name
        polar = {o.text: o for o in question.options if o.text in ("yes", "no")}
        if polar and first is not None:
            # "Do you mean the one on the table?" answered "yeah" / "no, not that one"
            if first.type == "agreement" or said in self.vocab.yes_words:
                return list(polar["yes"].ids), base, None
            if first.type == "disagreement" or said in self.vocab.no_words:
                return list(polar["no"].ids), base, None
        if group is None:
            return [], base, None
        return self._by_group(amb, base, question, group, candidates)

    def _by_group(self, amb: Ambiguity, base, question: Question, group: NominalGroup, candidates: list):
        """The candidates an answer group designates: negated, an ordinal, or merged into the question's group."""
        if group.negative:
            # "not the yellow one": every candidate but the ones it designates
            excluded, problem = self.among(merge_answer(base, replace(group, negative=False), self.vocab), candidates)
            rest = [c for c in candidates if c not in excluded]
            return (rest, base, None) if excluded and rest else ([], base, problem)
        if group.ordinal and question.options and group.ordinal <= len(question.options) \
                and (group.noun or "one") in ("one", amb.group.noun):
            return list(question.options[group.ordinal - 1].ids), base, None
        merged = merge_answer(base, group, self.vocab)
        chosen, problem = self.among(merged, candidates)
        if not chosen and group.noun and not group.pronoun and not group.adjectives:
            # "orange" for "the juice": the answer's noun qualifies the group ("orange juice")
            as_adjective = merge_answer(base, replace(group, noun="one", pronoun=True,
                                                      adjectives=((group.noun.lower(), ()),)), self.vocab)
            again, _ = self.among(as_adjective, candidates)
            if again:
                return again, as_adjective, None
        return chosen, merged, problem
