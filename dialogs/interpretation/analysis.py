"""Content analysis: is a sentence information, a desire, a question, learning or a social turn?

Thesis 5.2: the intent decides how the resolved sentence becomes statements
(information), a `desires` situation (orders and requests, however polite) or
a KB query (questions). The word lists come from the vocabulary data.
"""

from __future__ import annotations

from typing import Optional

from dialogs.parser.model import Sentence, VerbalGroup
from dialogs.resolution.vocabulary import Vocabulary, vocabulary

SOCIAL_TYPES = ("greeting", "farewell", "gratitude", "apology", "agreement", "disagreement", "exclamation")


def is_goal(vg: VerbalGroup, vocab: Vocabulary) -> bool:
    """"I want", "I need", "I'd like" (but not "I like bananas")."""
    when = vocab.goal_verbs.get((vg.verb or "").lower())
    if when is None:
        return False
    return when == "any" or (when == "conditional" and (vg.tense == "conditional" or vg.modal in ("would", "should")))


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


def analyse(sentence: Sentence, vocab: Optional[Vocabulary] = None, said: str = "") -> str:
    """``social``, ``question``, ``polar``, ``desire``, ``learn``, ``information`` or ``unknown``.

    ``said`` is the input as typed (the parser drops words such as "please")."""
    vocab = vocab or vocabulary()
    t = sentence.type
    if t in SOCIAL_TYPES:
        return "social"
    verbs = sentence.verbs
    if t == "w_question":
        return "question"
    if t in ("yes_no_question", "statement") and verbs and speaker_request(sentence, vocab):
        return "desire"
    if t == "yes_no_question":
        vg = verbs[0] if verbs else None
        if vg and vg.modal in vocab.request_modals and addressed_to_robot(sentence, vocab) \
                and (vg.verb or "").lower() not in vocab.capability_verbs and vg.verb != "be":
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
        return "desire"
    if t == "statement":
        if is_goal(vg, vocab) and not vg.negative:
            return "desire"
        if vg.modal in vocab.request_modals and addressed_to_robot(sentence, vocab) \
                and (vg.verb or "").lower() not in vocab.capability_verbs and vg.verb != "be":
            return "desire"      # "jido can you give me..." typed without the question mark
        return "information"
    return "unknown"
