"""Resolution: grounding the parsed sentence in the KB from the speaker's point of view (thesis 5.2).

``resolve(unit, ...)`` is the stage: it sets the unit's intent and grounds every
group its interpretation needs (``reading``), or leaves the ambiguity that
stops it in ``unit.pending`` with the KB's discriminants. It only reads the KB
and the dialogue context. Inside:

- ``nominal``: nominal groups → ids (descriptions, pronouns, "other", "one", perspective filters, ambiguity);
- ``verbal``: verbal groups → actions with thematic roles (action library, range checks);
- ``reading``: which groups of a sentence stand for what;
- ``context``: the anaphora history the session keeps.
"""

from __future__ import annotations

from dataclasses import replace

from dialogs import forms
from dialogs.document import Ambiguity, Unit
from dialogs.gateway import Gateway
from dialogs.language import Language
from dialogs.parser.model import NominalGroup, Sentence
from dialogs.resolution.context import DialogueContext
from dialogs.resolution.nominal import AmbiguousGroup, Resolver, Ungrounded
from dialogs.resolution.reading import Reader

__all__ = ["resolve", "DialogueContext"]


def resolve(unit: Unit, k: Gateway, context: DialogueContext, language: Language, said: str = "",
            resuming: bool = False) -> Unit:
    """The resolution stage for one sentence (``said``: the input as typed; ``resuming``: after a
    clarification answer, with ``unit.choices`` holding what it settled)."""
    vocab = language.vocab
    sentence = unit.sentence
    if unit.intent is None:
        unit.sentence = sentence = forms.normalised(sentence, vocab)
        unit.intent = forms.intent(sentence, vocab, said)
    resolver = Resolver(k, context, vocab, choices=unit.choices, learn=unit.learn, current=[])
    reader = Reader(unit, resolver, vocab, language.actions, resuming=resuming)
    try:
        if unit.intent == "information" and topicalised_order(sentence, reader):
            # "the toolbox, give it to me": the subject is the topic of an order, not its performer
            unit.intent = "desire"
            unit.sentence = sentence = replace(sentence, type="imperative", subject=())
        if not sentence.verbs and sentence.subject and all(_names_robot(g, resolver) for g in sentence.subject):
            unit.intent = "address"        # "hello jido": the name alone only says who is addressed
            return unit
        reader.read(unit.intent, sentence)
    except AmbiguousGroup as amb:
        exclude = widen(amb.exclude, vocab)
        unit.pending = Ambiguity(key=getattr(amb, "key", ""), group=amb.group, candidates=tuple(amb.candidates),
                                 cls=amb.cls, exclude=exclude,
                                 discriminants=tuple(k.discriminate(amb.candidates, exclude=exclude)))
    return unit


def widen(exclude: tuple, vocab) -> tuple:
    """Asking about a feature excludes its super-property too (hasColor ⊂ hasFeature)."""
    features = set(vocab.adjective_categories.values())
    extra = (vocab.default_adjective_predicate,) if any(e in features for e in exclude) else ()
    return tuple(dict.fromkeys(tuple(exclude) + extra))


def topicalised_order(sentence: Sentence, reader: Reader) -> bool:
    """An action verb whose subject cannot act ("the cup, put it there"); the subject becomes the topic."""
    vg = sentence.verbs[0] if sentence.verbs else None
    if vg is None or vg.tense not in ("present simple", "past simple") or len(sentence.subject) != 1 \
            or not reader.library.lookup(vg.verb or ""):
        return False
    k = reader.r.k
    current = list(reader.r.current)
    try:
        topic = reader.r.ground(sentence.subject[0])
    except (Ungrounded, AmbiguousGroup):
        reader.r.current[:] = current
        return False
    if any(k.is_instance_of(i, "Agent") for i in topic.ids):
        return False
    # the KB says it cannot act, or "it" points back at it ("the cup, put it on the table")
    groups = list(vg.direct_objects) + [g for ic in vg.indirect for g in ic.groups]
    resumed = any(reader.vocab.pronoun_class(g.noun) == "anaphoric" for g in groups)
    if resumed or all(k.disjoint_classes(i, "Agent") for i in topic.ids):
        reader.keep("topic", topic)         # "it" in the order now points back at it
        return True
    reader.r.current[:] = current
    return False


def _names_robot(group: NominalGroup, resolver: Resolver) -> bool:
    """Does the group name the robot ("Jido", "robot")?"""
    try:
        return resolver.ground(group).ids == (resolver.k.robot,)
    except (Ungrounded, AmbiguousGroup):
        return False

