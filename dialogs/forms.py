"""Sentence forms: what a parsed sentence says by its shape alone (no KB).

Resolution reads these to know how to ground each group, and interpretation
to know what to build; both read the same functions so they agree. Content
analysis (thesis 5.2: information, desire, question, learning, social) is
``intent``; ``question_form`` tells the kinds of w-questions apart.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Optional

from dialogs.language.vocabulary import Vocabulary
from dialogs.parser.model import IndirectComplement, NominalGroup, Sentence, VerbalGroup

COPULA = "be"


# ------------------------------------------------------------------ group forms
def is_wh(group: NominalGroup, vocab: Vocabulary) -> bool:
    """Is the group the questioned one ("what", "which bottle", "how many tapes", "something")?"""
    words = ((group.det or "").lower(), (group.noun or "").lower())
    return any(w in vocab.wh_words or vocab.pronoun_class(w) == "interrogative" for w in words if w) \
        or ((group.noun or "").lower() in vocab.pronouns.get("indefinite", ()) and not group.det)


def is_generic(group: NominalGroup) -> bool:
    """"bananas" (bare plural), "a banana" in "a banana is a fruit": the class, not an individual."""
    return group.quantifier == "all" and not group.det and not group.pronoun and not group.proper


def is_indefinite(group: NominalGroup, vocab: Vocabulary) -> bool:
    """"a cup", "some cups", "two cups": an indefinite group."""
    det = (group.det or "").lower()
    definite = det in vocab.articles and det not in vocab.indefinite_determiners \
        or det in vocab.demonstrative_determiners or det in vocab.possessive_determiners
    return det in vocab.indefinite_determiners or (group.quantifier == "some" and not det) \
        or (group.quantifier == "digit" and not definite)


def is_definite(group: NominalGroup, vocab: Vocabulary) -> bool:
    """A group that names a thing already there ("the cup", "this", "my cup", "Tom", "it")."""
    det = (group.det or "").lower()
    return group.proper or group.pronoun or det in vocab.demonstrative_determiners \
        or det in vocab.possessive_determiners or (det in vocab.articles and det not in vocab.indefinite_determiners)


def strip_wh(group: NominalGroup, vocab: Vocabulary) -> NominalGroup:
    """"which tape", "how many tapes" → "the tapes" (all of them, to be filtered by the question)."""
    det = (group.det or "").lower()
    wh = det in vocab.wh_words or det.startswith("how")
    return replace(group, det="the" if wh else group.det, quantifier="all")


# ------------------------------------------------------------------ copula complements
def locations(vg: VerbalGroup, vocab: Vocabulary) -> tuple[IndirectComplement, ...]:
    """The copula's location complements with their groups ("... next to the toolbox")."""
    return tuple(ic for ic in vg.indirect if ic.groups and vocab.place_predicate(ic.prep, ic.groups))


def located(group: NominalGroup, vg: VerbalGroup, vocab: Vocabulary) -> NominalGroup:
    """The group described by the copula's locations: in "what colour are the things next to the toolbox?"
    the parser may attach the place to the verb, but it tells which things are meant (a relative clause)."""
    places = locations(vg, vocab)
    if not places:
        return group
    rel = Sentence(type="statement", verbs=(VerbalGroup(verb=COPULA, indirect=places),))
    return replace(group, relatives=group.relatives + (rel,))


def without_locations(vg: VerbalGroup, vocab: Vocabulary) -> VerbalGroup:
    """The copula once its locations have moved to the subject ("are the cups [on the table] red?")."""
    places = locations(vg, vocab)
    return replace(vg, indirect=tuple(ic for ic in vg.indirect if ic not in places))


def generic_copula(sentence: Sentence, vg: VerbalGroup, vocab: Vocabulary) -> bool:
    """"bananas are fruits", "a cat is an animal": a statement about the class itself."""
    if not sentence.subject:
        return False
    first = sentence.subject[0]
    return is_generic(first) or (
        is_indefinite(first, vocab) and bool(first.noun) and not vg.indirect and bool(vg.direct_objects)
        and all(o.noun and is_indefinite(o, vocab) for o in vg.direct_objects))


def existential(sentence: Sentence, vg: VerbalGroup, vocab: Vocabulary) -> bool:
    """"there is a cup on the table", "a cup is on the table": a new (or any) individual."""
    if not sentence.subject:
        return False
    first = sentence.subject[0]
    return is_indefinite(first, vocab) and bool(first.noun) and not any(o.noun for o in vg.direct_objects)


# ------------------------------------------------------------------ question shapes said another way
def normalised(sentence: Sentence, vocab: Vocabulary) -> Sentence:
    """The sentence in the shape the stages read, when the parse says the same thing another way:
    "do you know where the ladle is?" → "where is the ladle?"; "which one is red?" keeps its "which" (the
    parser takes it for the aim); "is anything in the drawer?" has "anything" for subject."""
    embedded = embedded_question(sentence, vocab) or description_request(sentence, vocab)
    if embedded is not None:
        return embedded
    if sentence.type == "w_question" and (sentence.aim or "") == "choice":
        subject = tuple(replace(g, det="which") if _bare_substitute(g, vocab) else g for g in sentence.subject)
        return replace(sentence, subject=subject)
    vg = sentence.verbs[0] if len(sentence.verbs) == 1 else None
    if sentence.type == "yes_no_question" and not sentence.subject and vg is not None \
            and (vg.verb or "").lower() == COPULA and vg.direct_objects and locations(vg, vocab) \
            and is_indefinite(vg.direct_objects[0], vocab):
        return replace(sentence, subject=vg.direct_objects[:1],
                       verbs=(replace(vg, direct_objects=vg.direct_objects[1:]),))
    return sentence


def _bare_substitute(group: NominalGroup, vocab: Vocabulary) -> bool:
    return (group.noun or "").lower() in vocab.pronouns["substitute"] and not group.det


def description_request(sentence: Sentence, vocab: Vocabulary) -> Optional[Sentence]:
    """"Tell me about the kettle", "describe the kettle", "can you describe it?": "what do you know about the
    kettle?" (None when the sentence is no such request)."""
    if len(sentence.verbs) != 1 or sentence.type not in ("imperative", "yes_no_question", "statement"):
        return None
    vg = sentence.verbs[0]
    if (vg.verb or "").lower() not in vocab.describing_verbs or vg.negative or vg.subordinates:
        return None
    if sentence.subject and not addressed_to_robot(sentence, vocab):
        return None
    if any(vocab.pronoun_class(g.noun) != "speaker" for ic in vg.indirect if not ic.prep for g in ic.groups):
        return None                                 # "tell Jerry about the box": an order to tell someone else
    about = [g for ic in vg.indirect if (ic.prep or "").lower() in vocab.about_prepositions for g in ic.groups]
    if about and any(vocab.pronoun_class(g.noun) != "speaker" for g in vg.direct_objects):
        return None
    things = about or ([g for g in vg.direct_objects if vocab.pronoun_class(g.noun) != "speaker"]
                       if not any(ic.prep for ic in vg.indirect) else [])
    knowing = next((verb for verb, p in vocab.relation_verbs.items() if p == vocab.knowing_predicate), None)
    robot = min(vocab.pronouns["robot"]) if vocab.pronouns["robot"] else None
    if len(things) != 1 or knowing is None or robot is None or not vocab.about_prepositions:
        return None
    ask = VerbalGroup(verb=knowing, tense="present simple",
                      indirect=(IndirectComplement(prep=vocab.about_prepositions[0], groups=tuple(things)),))
    return Sentence(type="w_question", aim="thing", text=sentence.text,
                    subject=(NominalGroup(noun=robot, pronoun=True),), verbs=(ask,))


def embedded_question(sentence: Sentence, vocab: Vocabulary) -> Optional[Sentence]:
    """"Do you know where the ladle is?", "can you tell me what you see?", "tell me who Ben is": the question
    embedded in the verb, as a w-question of its own (None when there is none)."""
    if len(sentence.verbs) != 1:
        return None
    vg = sentence.verbs[0]
    others = [g for ic in vg.indirect for g in ic.groups]
    if (vg.verb or "").lower() not in vocab.embedding_verbs or vg.negative or vg.direct_objects \
            or len(vg.subordinates) != 1 or any(vocab.pronoun_class(g.noun) != "speaker" for g in others):
        return None
    sub = vg.subordinates[0]
    wh = (sub.conjunction or "").lower()
    if wh not in vocab.wh_words or not sub.verbs:
        return None
    return replace(sub, type="w_question", aim=vocab.aim_words.get(wh, "thing"), conjunction=None)


# ------------------------------------------------------------------ content analysis (thesis 5.2)
def is_goal(vg: VerbalGroup, vocab: Vocabulary) -> bool:
    """"I want", "I need", "I'd like" (but not "I like bananas")."""
    when = vocab.goal_verbs.get((vg.verb or "").lower())
    if when is None:
        return False
    return when == "any" or (when == "conditional" and (vg.tense == "conditional" or vg.modal in ("would", "should")))


def is_help_request(sentence: Sentence, vocab: Vocabulary) -> bool:
    """"help", "help!", "help please": the short help reply; "help me" (with someone to help) stays an order."""
    if sentence.type != "imperative" or len(sentence.verbs) != 1:
        return False
    vg = sentence.verbs[0]
    return (vg.verb or "").lower() in vocab.help_verbs and not vg.negative and not vg.secondary \
        and not vg.direct_objects and not vg.indirect and not vg.subordinates


def addressed_to_robot(sentence: Sentence, vocab: Vocabulary) -> bool:
    """Is the robot the subject ("can *you* ...")?"""
    return any(vocab.pronoun_class(g.noun) == "robot" for g in sentence.subject)


def said_by_speaker(sentence: Sentence, vocab: Vocabulary) -> bool:
    """Is the speaker the subject ("*I* want ...")?"""
    return any(vocab.pronoun_class(g.noun) == "speaker" for g in sentence.subject)


def speaker_request(sentence: Sentence, vocab: Vocabulary) -> Optional[str]:
    """"Can I have the wine?": the action the speaker asks the robot to do for them, or None."""
    vg = sentence.verbs[0] if sentence.verbs else None
    if vg is None or vg.negative or vg.modal not in vocab.speaker_request_modals or not vg.direct_objects:
        return None
    if not said_by_speaker(sentence, vocab):
        return None
    return vocab.speaker_request_verbs.get((vg.verb or "").lower())


def elliptic_order(sentence: Sentence, vocab: Vocabulary, said: str = "") -> bool:
    """"Juice please.", "a coke pls": a verbless group with a polite word (in ``said``, the input as typed)."""
    words = {w.strip(".,!?").lower() for w in (said or sentence.text).split()}
    return not sentence.verbs and bool(sentence.subject) and bool(words & vocab.polite_words)


def _request_modal(sentence: Sentence, vg: VerbalGroup, vocab: Vocabulary) -> bool:
    """"can you give me...", "could you...": a modal question to the robot about an action."""
    return vg.modal in vocab.request_modals and addressed_to_robot(sentence, vocab) \
        and (vg.verb or "").lower() not in vocab.capability_verbs and vg.verb != COPULA


def intent(sentence: Sentence, vocab: Vocabulary, said: str = "") -> str:
    """``social``, ``question``, ``polar``, ``desire``, ``learn``, ``information``, ``help`` or ``unknown``.

    ``said`` is the input as typed (the parser drops words such as "please")."""
    t = sentence.type
    if t in vocab.social_types:
        return "social"
    verbs = sentence.verbs
    if t == "w_question":
        return "question"
    if t in ("yes_no_question", "statement") and verbs and speaker_request(sentence, vocab):
        return "desire"
    if t == "yes_no_question":
        vg = verbs[0] if verbs else None
        if vg and _request_modal(sentence, vg, vocab):
            return "desire"
        if vg and is_goal(vg, vocab) and addressed_to_robot(sentence, vocab) and vg.modal == "would":
            return "desire"          # "would you like to give me ..." — rare but polite
        return "polar"
    if not verbs:
        return "desire" if elliptic_order(sentence, vocab, said) else "unknown"
    vg = verbs[0]
    if t == "imperative":
        if (vg.verb or "").lower() in vocab.learning_verbs and vg.subordinates:
            return "learn"
        if is_help_request(sentence, vocab):
            return "help"
        return "desire"
    if t == "statement":
        if is_goal(vg, vocab) and not vg.negative:
            return "desire"
        if _request_modal(sentence, vg, vocab):
            return "desire"      # "jido can you give me..." typed without the question mark
        return "information"
    return "unknown"


# ------------------------------------------------------------------ w-question forms
def question_form(sentence: Sentence, vocab: Vocabulary) -> str:
    """Which kind of w-question: ``where``, ``feature``, ``count``, ``owner``, ``stranded`` ("what is it on?"),
    ``located`` ("what is the thing on the table?"), ``there`` ("what is in the box?"), ``which``
    ("which bottle is blue?"), ``featured`` ("what is orange?": the things with a feature), ``scene``
    ("what is here?"), ``identity`` ("what is this?"), ``relation`` ("what do you see?"),
    ``capability`` ("what can you do?"), ``doings`` ("what did you do?"), ``asked`` ("what did I ask you?"),
    ``action`` ("who gave the atlas to Lena?": over the actions the KB holds) or ``other``."""
    aim = (sentence.aim or "thing").lower()
    vg = sentence.verbs[0] if sentence.verbs else VerbalGroup(verb=COPULA)
    if aim == "place":
        return "where"
    if vocab.feature_aims.get(aim):
        return "feature"
    if aim == "quantity":
        return "count"
    if aim == "owner":
        return "owner"
    verb = (vg.verb or COPULA).lower()
    described = described_wh(sentence, vocab)
    if verb == COPULA:
        if any(not ic.groups for ic in vg.indirect):
            return "stranded"
        target = next((g for g in sentence.subject if not is_wh(g, vocab)), None)
        if target is not None and (target.noun or not target.adjectives) and described is None \
                and locations(vg, vocab):
            return "located"
        if any(vocab.place_predicate(ic.prep, ic.groups) for ic in vg.indirect):
            return "there"
        if described is not None and vg.direct_objects:
            return "which"
        if target is not None and not target.noun and target.adjectives and not vg.direct_objects:
            return "featured"
        if target is None and not vg.direct_objects and not vg.indirect and names_place(sentence, vocab):
            return "scene"
        return "identity"
    if vocab.relation_verbs.get(verb):
        return "relation"
    if verb in vocab.any_action_verbs and vg.modal in ("can", "could") and addressed_to_robot(sentence, vocab):
        return "capability"
    if aim not in ("thing", "person", "choice"):
        return "other"
    if verb in vocab.any_action_verbs and not vg.direct_objects:
        return "doings"
    if verb in vocab.asking_verbs and tense_past_or_perfect(vg) and \
            all(vocab.pronoun_class(g.noun) == "robot" for g in vg.direct_objects):
        return "asked"                              # "what did I ask you to do?"
    return "action"


def names_place(sentence: Sentence, vocab: Vocabulary) -> bool:
    """Does the sentence say "here" or "there" ("what is there?": the parser keeps no existential "there")?"""
    words = {w.strip(".,!?").lower() for w in sentence.text.split()} | {a.lower() for vg in sentence.verbs
                                                                       for a in vg.adverbs}
    return bool(words & vocab.pronouns["place"])


def tense_past_or_perfect(vg: VerbalGroup) -> bool:
    """"did you take", "has Ben given": about what was done."""
    return "past" in (vg.tense or "") or "perfect" in (vg.tense or "")


def described_wh(sentence: Sentence, vocab: Vocabulary) -> Optional[NominalGroup]:
    """The questioned subject group when it has a noun of its own ("which *bottle* is blue?")."""
    wh = next((g for g in sentence.subject if is_wh(g, vocab)), None)
    if wh is not None and wh.noun and wh.noun.lower() not in vocab.wh_words:
        return wh
    return None


def identity_target(sentence: Sentence, vg: VerbalGroup, vocab: Vocabulary) -> Optional[tuple[str, NominalGroup]]:
    """(key, group) of what "what is X?" asks about: the first non-questioned subject, else object."""
    for i, g in enumerate(sentence.subject):
        if not is_wh(g, vocab):
            return f"subject.{i}", g
    for i, g in enumerate(vg.direct_objects):
        if not is_wh(g, vocab):
            return f"verbs.0.direct_objects.{i}", g
    return None
