"""Corrections right after a turn: "no, the other one", "no, the blue one", "I meant the toolbox".

The speaker's correction names another referent for one group of the last
turn. ``correction_group`` reads the correction; ``retarget`` finds the group of
the last turn it corrects and the referent it now means (grounded like any
group, from the speaker's point of view). The session then undoes what the
turn added and runs its sentence again with that referent. Reads only.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Optional

from dialogs.dialogue.answers import Chooser
from dialogs.document import Grounding, TurnDoc
from dialogs.language.vocabulary import Vocabulary
from dialogs.parser.model import NominalGroup, Sentence
from dialogs.resolution.nominal import AmbiguousGroup, Resolver, Ungrounded

LEADING = ("disagreement", "apology")     # "no, ...", "sorry, ..." before a correction


def correction_group(parsed: list[Sentence], vocab: Vocabulary) -> Optional[NominalGroup]:
    """The group a correction gives ("no, the blue one" → "the blue one"), or None when the input is no
    correction: after "no"/"sorry", one nominal fragment or "I mean(t) X"."""
    body = [s for s in parsed if s.type not in LEADING]
    if len(body) != 1:
        return None
    s = body[0]
    if s.fragment == "nominal" and len(s.subject) == 1 and not s.verbs:
        return s.subject[0] if len(body) < len(parsed) or _substitute(s.subject[0], vocab) else None
    vg = s.verbs[0] if len(s.verbs) == 1 else None
    if vg is not None and vg.verb == "mean" and len(vg.direct_objects) == 1 \
            and all(vocab.pronoun_class(g.noun) == "speaker" for g in s.subject):
        return vg.direct_objects[0]
    return None


def _substitute(group: NominalGroup, vocab: Vocabulary) -> bool:
    """"the other one", "the blue one": a group that can only stand for something said before."""
    return vocab.pronoun_class(group.noun) == "substitute"


def corrected(original: NominalGroup, correction: NominalGroup, vocab: Vocabulary) -> NominalGroup:
    """The original group with the correction's words instead of its own ("the black stapler" + "the red
    one" → "the red stapler"; "the book" + "the cookbook" → "the cookbook")."""
    noun, proper, pronoun = original.noun, original.proper, original.pronoun
    substitute = _substitute(correction, vocab)
    if correction.noun and ((original.pronoun and substitute) or (not substitute and not correction.pronoun)):
        # a pronoun ("it") is corrected as a whole: "the grey one" then stands for a thing said before
        noun, proper, pronoun = correction.noun, correction.proper, correction.pronoun
    return replace(original, noun=noun, proper=proper, pronoun=pronoun, det=correction.det or original.det,
                   adjectives=correction.adjectives or original.adjectives,
                   ordinal=correction.ordinal, relatives=correction.relatives or original.relatives,
                   text=None)


def retarget(doc: TurnDoc, correction: NominalGroup, chooser: Chooser, vocab: Vocabulary,
             agents: tuple) -> Optional[tuple[int, Grounding, NominalGroup, str]]:
    """(unit index, grounding corrected, group as corrected, the referent it now means), or None.

    The groups the context chose come first, then the others of the turn, last sentence first."""
    found = []
    for index, unit in enumerate(doc.units):
        if not unit.committed:
            continue
        for g in unit.groundings.values():
            if len(g.ids) == 1 and g.id not in agents and g.group.noun:
                found.append((index, g))
    found.sort(key=lambda item: (not item[1].among, -item[0]))
    for index, g in found:
        group = corrected(g.group, correction, vocab)
        target = _ground(group, g, chooser)
        if target is not None and target != g.id:
            return index, g, group, target
    return None


def _ground(group: NominalGroup, was: Grounding, chooser: Chooser) -> Optional[str]:
    """The one referent of the corrected group, other than the one the turn chose."""
    resolver = Resolver(chooser.k, chooser.context, chooser.vocab)
    try:
        g = resolver.ground(group)
    except AmbiguousGroup as amb:
        rest = [c for c in amb.candidates if c != was.id]
        return rest[0] if len(rest) == 1 else None
    except Ungrounded:
        return None
    rest = [i for i in g.ids if i != was.id]
    return rest[0] if len(rest) == 1 else (g.ids[0] if len(g.ids) == 1 else None)
