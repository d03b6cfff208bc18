"""Sentence-level rules: social turns, sentence starts, vocatives, sentence type, w-question aim, fragments.

``analyse(doc, reparse)`` turns one spaCy doc (one preprocessed sentence) into
one or more ``Sentence`` objects ("Yes, give me the bottle" gives an agreement
and an imperative). ``reparse`` re-runs spaCy on a rewritten text when its
parse of an imperative is wrong ("Point at the box" tagged as a noun).
"""

from __future__ import annotations

import logging
from bisect import bisect_right
from dataclasses import replace
from typing import Callable, Optional

from dialogs.nlp import load_entities, word_index
from dialogs.parser.build import NOMINAL_POS, SUBJECT_DEPS, VERB_POS, _Builder
from dialogs.language.lexicon import Lexicon
from dialogs.parser.model import IndirectComplement, NominalGroup, Sentence, VerbalGroup
from dialogs.parser.numbers import ordinal_value
from dialogs.parser.repair import kept_whole, noun_singular

log = logging.getLogger(__name__)
Reparse = Optional[Callable[[str], object]]
_SOCIAL_RUN_WORDS = 8     # a turn of social phrases in a row is short ("yes, of course, no problem")
# social kinds that a leading interjection makes a turn of its own ("yes give me ...", "oh no, ...")
_LEADING_SOCIAL = ("agreement", "disagreement", "gratitude", "greeting", "apology", "exclamation")


def _alpha(tokens) -> list:
    return [t for t in tokens if not t.is_punct and not t.is_space]


def _phrase(tokens) -> str:
    return " ".join(t.lower_ for t in tokens if not t.is_punct and not t.is_space).replace("'", "")


def social_type(tokens, lex: Lexicon) -> tuple[Optional[str], Optional[NominalGroup]]:
    """Type of a whole social turn ("thanks", "hello Jido", "yes, of course"), with a trailing addressee."""
    words = _alpha(tokens)
    kind = _social_kind(words, lex)
    if kind:
        return kind, None
    # trailing addressee: "thank you Jido", "bye robot"
    for k in (1, 2):
        if len(words) > k:
            tail = words[-k:]
            kind = _social_kind(words[:-k], lex)
            if kind and (all(t.pos_ == "PROPN" or t.text[:1].isupper() or t.lower_ in lex.addressees for t in tail)
                         or _lowercase_addressee(tail, kind, lex)):
                noun = " ".join(t.text for t in tail)
                proper = tail[-1].lower_ not in lex.addressees
                return kind, NominalGroup(noun=noun if proper else tail[-1].lower_, proper=proper,
                                          pronoun=tail[-1].lower_ == "you", text=noun)
            if kind in lex.addressable_social and _adverbial_tail(words[:-k], tail):
                return kind, None           # "see you tomorrow", "thanks again": the phrase with an adverb
    return None, None


def _adverbial_tail(head, tail) -> bool:
    """Do the ``tail`` words only modify the phrase of the ``head`` words, as an adverb or a time ("tomorrow")?"""
    inside = {t.i for t in tail}
    ids = {t.i for t in head}
    tops = [t for t in tail if t.head.i not in inside]
    return bool(tops) and all(t.dep_ in ("advmod", "npadvmod") and t.head.i in ids for t in tops)


def _social_kind(words, lex: Lexicon) -> Optional[str]:
    """The social kind of a turn: a social phrase, or a social word followed by a social phrase of the
    same kind, which says one thing ("yes, of course", "no, not at all"); else None. A phrase that points
    at something stays apart: "no, not that one" is a refusal and a negated group."""
    kind = lex.social.get(_phrase(words)) or _with_complement(words, lex)
    if kind or not 2 <= len(words) <= _SOCIAL_RUN_WORDS:
        return kind
    first = lex.social.get(words[0].lower_)
    if first and not any(t.lower_ in lex.pronoun_nouns for t in words[1:]) and _social_kind(words[1:], lex) == first:
        return first
    return None


def _with_complement(words, lex: Lexicon) -> Optional[str]:
    """ "Sorry about the noise", "thanks for the coffee", "thank you for your help", "hello from the kitchen": a
    social phrase of a kind that takes no object (``addressable_social``), with a prepositional complement
    hung on it that ends the turn, says that one thing; its kind, else None."""
    prep = next((k for k, t in enumerate(words) if k and t.pos_ == "ADP" and t.dep_ == "prep"), None)
    if prep is None:
        return None
    kind = lex.social.get(_phrase(words[:prep]))
    aside = {t.i for t in words[prep].subtree if t.dep_ == "appos" for t in t.subtree}   # "..., Jido": addressed
    inside = {t.i for t in words[prep].subtree} - aside
    if kind not in lex.addressable_social or words[prep].head.i not in {t.i for t in words[:prep]} \
            or any(t.i not in inside for t in words[prep:]):
        return None
    return kind


def _lowercase_addressee(tail, kind: Optional[str], lex: Lexicon) -> bool:
    """ "thanks jido", "bye tom", "ok jido": a lower-case name after a social phrase.

    After the kinds that take no object (``addressable_social``: "hello", "thanks") any
    noun-like word is an addressee; after others ("ok", "no") only a word English does not know.
    """
    if kind is None or not all(t.is_alpha and not t.is_stop for t in tail):
        return False
    known = lambda t, pos: t.lower_ in word_index(pos)  # noqa: E731
    if kind in lex.addressable_social:
        return not any(known(t, "adj") or known(t, "adv") for t in tail)
    return not any(known(t, pos) for t in tail for pos in ("noun", "adj", "adv", "verb"))


def analyse(doc, lex: Lexicon, reparse: Reparse = None) -> list[Sentence]:
    """All sentences of one doc; a tree too deep for the recursive rules is an ``unknown`` sentence, logged."""
    try:
        return _analyse(doc, lex, reparse)
    except RecursionError:
        log.warning("parse tree of %r too deep for the rules", doc.text[:80])
        return [Sentence(text=doc.text, type="unknown")]


def _analyse(doc, lex: Lexicon, reparse: Reparse) -> list[Sentence]:
    text = doc.text
    tokens = [t for t in doc if not t.is_space]
    if not any(t.is_alpha or t.like_num or kept_whole(t) for t in tokens):
        return [Sentence(text=text, type="unknown")]
    kind, voc = social_type(tokens, lex)
    if kind:
        return [Sentence(text=text, type=kind, vocative=voc)]
    if not _looks_english(tokens):
        return [Sentence(text=text, type="unknown")]
    if _phrase(tokens) in lex.starts:
        return [Sentence(text=text, type="start")]
    out, skip, started = _leading_turns(doc, lex)
    rest = [t for t in doc if t.i not in skip and not t.is_punct and not t.is_space]
    if not rest:
        return out or [Sentence(text=text, type="unknown")]
    if out:     # "Yes, give me the bottle": the clause's own text
        text = doc[rest[0].i:].text
    # "well, thanks": the start word dropped, a social turn; "good night, see you soon": two; but "no, not
    # that one" points at something (a refusal and a negated group)
    pointing = any(t.lower_ in lex.pronoun_nouns for t in rest)
    kind, voc = social_type(rest, lex) if started or (out and not pointing) else (None, None)
    if kind:
        return out + [Sentence(text=text, type=kind, vocative=voc)]
    return out + _clause_turn(doc, rest, skip, text, lex, reparse)


def _leading_turns(doc, lex: Lexicon) -> tuple[list[Sentence], set[int], bool]:
    """Leading social words and sentence starts ("yes, ...", "ok so ...", "well, ..."): the social turns they
    make, the tokens they take, and whether a start word ("so", "well") was dropped."""
    out: list[Sentence] = []
    skip: set[int] = set()
    started = False
    i, n = 0, len(doc)
    while i < n:
        while i < n and (doc[i].is_punct or doc[i].is_space):
            skip.add(i)
            i += 1
        comma = next((k for k in range(i, min(n, i + 5)) if doc[k].text == ","), None)
        if comma is not None and comma > i:
            head = doc[i:comma]
            k2, v2 = social_type(head, lex)
            if k2:
                out.append(Sentence(text=head.text, type=k2, vocative=v2))
                skip.update(range(i, comma + 1))
                i = comma + 1
                continue
            if _phrase(head) in lex.starts:       # "Well, I have no idea": one sentence, "well" dropped
                started = True
                skip.update(range(i, comma + 1))
                i = comma + 1
                continue
        if i < n - 1 and doc[i].lower_ in lex.starts:
            started = True
            skip.add(i)                           # "so I need to leave": one sentence
            i += 1
            continue
        if i < n - 1 and doc[i].pos_ == "INTJ" and lex.social.get(doc[i].lower_) in _LEADING_SOCIAL \
                and doc[i].lower_ not in lex.polite_words:
            out.append(Sentence(text=doc[i].text, type=lex.social[doc[i].lower_]))
            skip.add(i)
            i += 1
            continue
        break
    return out, skip, started


def _clause_turn(doc, rest, skip: set[int], text: str, lex: Lexicon, reparse: Reparse) -> list[Sentence]:
    """The sentences of the clause made of the ``rest`` tokens: its conjunction, tag question, vocative and
    politeness words taken off, then its structure."""
    conjunction = None
    if rest[0].lower_ in lex.initial_conjunctions and len(rest) > 1:
        conjunction = rest[0].lower_
        skip.add(rest[0].i)
        rest = rest[1:]
    if len(rest) > 2 and rest[0].lower_ in lex.polite_words and doc[rest[0].i + 1].text == ",":
        skip.update((rest[0].i, rest[0].i + 1))      # "Please, Jido, give me..."
        rest = [t for t in rest if t.i not in skip]
    tag_question = _tag_question(doc, rest, skip, lex)
    rest = [t for t in rest if t.i not in skip]
    vocative, voc_groups = _vocative(doc, rest, skip, lex)
    rest = [t for t in rest if t.i not in skip]
    skip.update(t.i for t in rest if t.lower_ in lex.polite_words
                and (t.pos_ == "INTJ" or t.dep_ in ("intj", "advmod", "discourse")))
    rest = [t for t in rest if t.i not in skip]
    if not rest:
        return [Sentence(text=text, type="unknown", vocative=vocative)]
    if vocative is None and reparse is not None and _addressed_order(rest, lex):
        built = _reparsed_order(doc, rest[1:], text, lex, reparse, transitive=True)
        if built is not None:       # "Robot guide Lena to the yard": spaCy made "robot guide" one noun
            addressee = _addressee_group(rest[:1], lex)
            return [_decorate(s, addressee, [addressee], conjunction) for s in built]
    if reparse is not None and _misread_imperative(rest, lex):
        built = _reparsed_order(doc, rest, text, lex, reparse)
        if built is not None:
            return [_decorate(s, vocative, voc_groups, conjunction) for s in built]
    built = _clause_sentences(doc, skip, rest, text, lex)
    if tag_question and built and built[0].type == "statement":
        built[0] = replace(built[0], type="yes_no_question")
    return [_decorate(s, vocative, voc_groups, conjunction) for s in built]


def _reparsed_order(doc, rest, text: str, lex: Lexicon, reparse, transitive: bool = False) -> Optional[list[Sentence]]:
    """An order spaCy read as nouns ("Point at the box"), parsed again with "please" in front, from the
    first ``rest`` word; None unless spaCy then reads that word as a base-form verb (``transitive``: with
    an object)."""
    start = rest[0].idx
    rewritten = "please " + doc.text[start:start + 1].lower() + doc.text[start + 1:]
    new = reparse(rewritten)
    first = next((t for t in new if t.i == 1), None)
    if first is None or first.pos_ != "VERB" or first.tag_ != "VB":
        return None
    if transitive and not any(c.dep_ in ("dobj", "dative") for c in first.children):
        return None
    return _clause_sentences(new, {0}, [t for t in new if t.i > 0 and not t.is_punct], text, lex)


def _addressed_order(rest, lex: Lexicon) -> bool:
    """ "Robot guide Lena to the yard": an addressee word or a name, then a word English knows as a verb, in a
    sentence that spaCy reads without any verb (it made "robot guide" one noun)."""
    if len(rest) < 3 or any(t.pos_ in VERB_POS for t in rest):
        return False
    first, second = rest[0], rest[1]
    addressee = first.lower_ in lex.addressees or first.pos_ == "PROPN"
    return addressee and second.is_alpha and second.lower_ in word_index("verb") and second.tag_ in ("NN", "VB", "VBP")


def _tag_question(doc, rest, skip: set[int], lex: Lexicon) -> bool:
    """ "The bottle is red, isn't it?", "..., right?": drop the tag, the sentence is a yes/no question."""
    if len(rest) < 4 or not any(t.text == "?" for t in doc[-2:]):
        return False
    commas = [t for t in doc if t.text == "," and t.i > rest[0].i]
    if not commas:
        return False
    tail = [t for t in doc[commas[-1].i + 1:] if not t.is_punct]
    words = [t.lower_ for t in tail]
    is_tag = (len(tail) == 1 and words[0] in lex.tag_words) or (
        2 <= len(tail) <= 3 and (tail[0].pos_ == "AUX" or tail[0].tag_ == "MD")
        and tail[-1].pos_ == "PRON" and all(w in ("not", "n't") for w in words[1:-1]))
    if is_tag:
        skip.update(t.i for t in tail)
        skip.add(commas[-1].i)
    return is_tag


def _looks_english(tokens) -> bool:
    """Is a 3+ word sentence English (not another language or keyboard mashing)?

    It needs an English function word and half of its words known to the
    lemmatizer's word lists, or nearly all its words known ("Mug Tableware Computer").
    """
    words = [t for t in tokens if t.is_alpha]
    if words and not any(ch.isascii() for t in words for ch in t.text):
        return False            # another script only: "给我瓶子"
    if len(words) < 3:
        return True
    known = stops = 0
    for t in words:
        low = t.lower_
        if t.is_stop:
            stops += 1
            known += 1
        elif any(low in word_index(pos) or t.lemma_.lower() in word_index(pos)
                 for pos in ("noun", "verb", "adj", "adv")):
            known += 1
    return (stops > 0 and known * 2 >= len(words)) or known * 10 >= len(words) * 9


def _decorate(s: Sentence, vocative, voc_groups, conjunction) -> Sentence:
    """Put the vocative (and, for "Patrick and you, give...", the addressees as subject) on a sentence."""
    subject = s.subject
    if s.type == "imperative" and len(voc_groups) > 1 and not subject:
        subject = tuple(voc_groups)
    return replace(s, vocative=vocative if s.vocative is None else s.vocative, subject=subject,
                   conjunction=s.conjunction or conjunction)


def _vocative(doc, rest, skip: set[int], lex: Lexicon) -> tuple[Optional[NominalGroup], list[NominalGroup]]:
    """ "Jido, ...", "Patrick and you, ...", "..., Jido": mark the addressee tokens as skipped."""
    # head vocative
    toks = [t for t in doc if t.i >= rest[0].i]
    comma = next((t for t in toks[:7] if t.text == ","), None)
    if comma is not None and comma.i > rest[0].i:
        prefix = [t for t in doc[rest[0].i:comma.i]]
        polite = prefix[:1] if len(prefix) > 1 and prefix[0].lower_ in lex.polite_words else []
        prefix = prefix[len(polite):]                 # "Please Mia, close the window"
        after = [t for t in doc[comma.i + 1:] if not t.is_punct]
        if after and after[0].lower_ in lex.polite_words and len(after) > 1:
            after = after[1:]
        ok_prefix = all(t.pos_ in ("PROPN", "PRON", "CCONJ", "NOUN", "DET", "ADJ") for t in prefix) and any(
            (t.pos_ == "PROPN" or t.lower_ in lex.addressees) for t in prefix) or _title(prefix, lex)
        if ok_prefix and after and (_starts_clause(after[0], lex) or _own_subject(prefix, after[0])
                                    or _named_then_you(prefix, after[0], lex)):
            skip.update(t.i for t in polite)
            heads = [t for t in prefix if t.head.i == t.i or t.head.i not in {p.i for p in prefix}]
            head = next((h for h in heads if h.pos_ in NOMINAL_POS), prefix[-1])
            groups = _Builder(doc, lex, skip=set(skip) | {t.i for t in doc if t.i not in {p.i for p in prefix}}).ng_list(head)
            if not groups:
                typed = " ".join(t.text for t in prefix)
                groups = [NominalGroup(noun=typed, proper=True, text=typed)]
            if groups[0].noun and groups[0].noun.lower() in lex.addressees:   # "Robot, ...": a common noun
                groups[0] = replace(groups[0], noun=groups[0].noun.lower(), proper=False,
                                    pronoun=groups[0].noun.lower() == "you")
            skip.update(t.i for t in prefix)
            skip.add(comma.i)
            return groups[0], groups
    # "jido give me the bottle", "captain raise the sails", "Ada please turn on the radio": a singular name
    # or a bare singular noun before a base-form verb (a subject would need "gives", "the captain")
    if len(rest) > 2 and _leading_addressee(rest, lex):
        g = _addressee_group(rest[:1], lex)
        skip.add(rest[0].i)
        return g, [g]
    # "Milo where are my keys": a name before a question word, an inverted auxiliary and its subject
    if len(rest) > 3 and rest[0].pos_ == "PROPN" and rest[1].lower_ in lex.wh_words \
            and rest[1].tag_ in ("WRB", "WP") and (rest[2].pos_ == "AUX" or rest[2].tag_ == "MD") \
            and rest[3].pos_ in NOMINAL_POS:
        g = _addressee_group(rest[:1], lex)
        skip.add(rest[0].i)
        return g, [g]
    # "jido can you give me...": a name before an inverted auxiliary and "you"
    if len(rest) > 3 and (rest[0].pos_ == "PROPN" or rest[0].text[:1].isupper() or rest[0].lower_ in lex.addressees
                          or rest[0].lower_ not in word_index("noun")) \
            and rest[0].pos_ in ("PROPN", "NOUN") and (rest[1].tag_ == "MD" or rest[1].pos_ == "AUX") \
            and rest[2].lower_ == "you":
        low = rest[0].lower_
        g = NominalGroup(noun=low if low in lex.addressees else rest[0].text, proper=low not in lex.addressees,
                         text=rest[0].text)
        skip.add(rest[0].i)
        return g, [g]
    # tail vocative: "give me the bottle, Jido"
    commas = [t for t in toks if t.text == ","]
    if commas:
        last = commas[-1]
        tail = [t for t in doc[last.i + 1:] if not t.is_punct]
        named = 0 < len(tail) <= 3 and all(t.pos_ == "PROPN" or t.lower_ in lex.addressees for t in tail)
        # "Tell me a story, grandma": one bare singular noun after a request (an order or a question)
        bare = len(tail) == 1 and _bare_singular(tail[0]) and tail[0].dep_ != "conj" and (
            rest[0].tag_ == "VB" or doc[-1].text == "?" or rest[0].tag_ == "MD")
        if (named or bare) and any(t.pos_ in VERB_POS for t in doc[rest[0].i:last.i]):
            g = _addressee_group(tail, lex)
            skip.update(t.i for t in tail)
            skip.add(last.i)
            return g, [g]
    if _trailing_name(doc, rest, lex):          # "please sweep the stage Mila"
        g = _addressee_group(rest[-1:], lex)
        skip.add(rest[-1].i)
        return g, [g]
    return None, []


def _trailing_name(doc, rest, lex: Lexicon) -> bool:
    """ "please sweep the stage Mila", "follow me Tom": a name without comma closing a complete order (the verb
    has its complement before it) that spaCy hangs on the verb, where it has no other role, addresses
    someone. Not after a verb of giving, whose name there may be the recipient ("give the cup Mila"), nor
    after a verb of naming ("name the cat Tom"), nor a date ("clean the kitchen Monday")."""
    name = rest[-1]
    verb = name.head
    if len(rest) < 3 or name.pos_ != "PROPN" or not name.is_alpha or any(not c.is_punct for c in name.children) \
            or name.dep_ not in ("npadvmod", "dobj") or verb.dep_ != "ROOT" or verb.tag_ != "VB":
        return False
    lemma = verb.lemma_.lower()
    if lemma in lex.dative_verbs or lemma in lex.naming_verbs or any(c.dep_ in SUBJECT_DEPS for c in verb.children):
        return False
    before = [c for c in verb.children if verb.i < c.i < name.i and c.dep_ in ("dobj", "prep", "prt", "advmod")]
    if not before or (name.dep_ == "dobj" and not any(c.dep_ == "dobj" for c in before)):
        return False                        # "follow Mila": the name is the object
    load_entities()(doc)
    return not any(e.label_ in ("DATE", "TIME") and e.start <= name.i < e.end for e in doc.ents)


def _title(tokens, lex: Lexicon) -> bool:
    """One bare singular common noun that may address someone ("nurse", "captain"): not a word English
    also uses as an adverb ("today", "tomorrow": "Today, we stay home") nor a social word."""
    return len(tokens) == 1 and _bare_singular(tokens[0]) and tokens[0].lower_ not in word_index("adv") \
        and tokens[0].lower_ not in lex.social


def _bare_singular(tok) -> bool:
    """A singular common noun alone, without determiner or modifier ("captain", "grandma")."""
    return tok.tag_ == "NN" and tok.is_alpha and not any(not c.is_punct for c in tok.children)


def _leading_addressee(rest, lex: Lexicon) -> bool:
    """Is the first word a name or title addressed before an order ("jido give me", "waiter please bring")?"""
    first, verb = rest[0], rest[1]
    if rest[1].lower_ in lex.polite_words:          # "Ada please turn on the radio"
        verb = rest[2]
        # "Hobbes please guide ...", "kids please sit down": "please" between them, even a word that looks
        # plural is addressed (a subject would not take "please" before its verb)
        return first.pos_ in ("PROPN", "NOUN") and first.tag_ in ("NNP", "NNPS", "NN", "NNS") \
            and verb.tag_ == "VB" and (first.tag_ != "NN" or _bare_singular(first))
    if first.head.i != verb.i or first.dep_ not in ("nsubj", "intj", "npadvmod"):
        return False                                # "Nuko bring me ...": spaCy may hang the name as "intj"
    if first.tag_ == "NNP":
        return verb.tag_ == "VB" or (verb.tag_ == "VBP" and verb.lower_ in lex.imperative_verbs)
    if first.dep_ == "nsubj" and verb.tag_ == "VB" and _bare_singular(first) and first.lower_ not in lex.social:
        return True         # "bolt bring me ...": a noun subject of a base form is read as a noun, never an adverb
    return _title([first], lex) and (verb.tag_ in ("VB", "VBP") if first.dep_ == "nsubj" else verb.tag_ == "VB")


def _addressee_group(tokens, lex: Lexicon) -> NominalGroup:
    """The vocative group of the addressee words ("Jido", "waiter", "you")."""
    typed = " ".join(t.text for t in tokens)
    last = tokens[-1]
    # a capitalised word English does not know is a name whatever its tag ("Tiko bring me ...")
    if (last.pos_ == "PROPN" or last.text[:1].isupper() and last.lower_ not in word_index("noun")) \
            and last.lower_ not in lex.addressees:
        return NominalGroup(noun=typed, proper=True, text=typed)
    return NominalGroup(noun=last.lower_, pronoun=last.lower_ == "you", text=typed)


def _own_subject(prefix, first) -> bool:
    """ "Nico, I need your help", "Petra, Jonas is waiting": after a name and a comma, a clause whose own
    subject is not coordinated with the name (unlike "Tom, Jerry and I are here")."""
    if len(prefix) > 3 or any(t.pos_ == "CCONJ" for t in prefix):
        return False
    subj = first if first.dep_ in SUBJECT_DEPS else None
    if subj is None:
        subj = next((a for a in first.ancestors if a.dep_ in SUBJECT_DEPS and a.left_edge.i == first.i), None)
    if subj is None or subj.left_edge.i != first.i or subj.head.pos_ not in VERB_POS or subj.head.i < subj.i:
        return False
    ids = {t.i for t in prefix}
    return not any(c.dep_ == "conj" for c in subj.children) and subj.head.i not in ids and \
        not any(t.head.i == subj.i or t.dep_ == "conj" for t in prefix)


def _named_then_you(prefix, first, lex: Lexicon) -> bool:
    """ "Nadia, you and Ivan will guard the gate": the name before a subject list that opens with "you" is the
    addressee (``repair._relabel_addressed_lists`` hangs it beside the subject)."""
    if len(prefix) != 1 or first.lower_ not in lex.hearer_pronouns or first.dep_ not in SUBJECT_DEPS:
        return False
    return first.head.i == prefix[0].head.i and first.head.pos_ in VERB_POS and prefix[0].dep_ not in SUBJECT_DEPS


def _starts_clause(tok, lex: Lexicon) -> bool:
    """Can ``tok`` open the clause after a vocative (verb, auxiliary, wh-word, "do")?"""
    return (tok.tag_ in ("VB", "MD") or tok.pos_ == "AUX" or tok.lower_ in lex.wh_words
            or tok.lower_ in lex.imperative_verbs or tok.lower_ in lex.polite_words or tok.lower_ in lex.modals
            or tok.lower_ in ("do", "let"))


def _misread_imperative(rest, lex: Lexicon) -> bool:
    """First word is an imperative verb, no subject before it, but spaCy did not make it a base-form verb head."""
    t0 = rest[0]
    if t0.lower_ not in lex.imperative_verbs:
        return False
    if t0.pos_ == "AUX" or t0.dep_ in ("aux", "auxpass", "neg"):
        return False          # "Do you like tea?", "Do not touch it"
    if t0.pos_ == "VERB" and t0.dep_ in ("ROOT", "conj", "ccomp", "advcl", "xcomp") and \
            (t0.tag_ == "VB" or not any(c.dep_ in SUBJECT_DEPS for c in t0.children)):
        return False
    if len(rest) == 1:
        return t0.pos_ not in VERB_POS
    return True


def _content_root(doc, rest):
    ids = {t.i for t in rest}
    roots = [t for t in rest if t.head.i == t.i or t.head.i not in ids]
    spacy_root = next((t for t in roots if t.dep_ == "ROOT"), None)
    if spacy_root is not None:
        return spacy_root
    verbs = [t for t in roots if t.pos_ in VERB_POS]
    return (verbs or roots or rest)[0]


def _aim(doc, rest, skip: set[int], lex: Lexicon) -> tuple[Optional[str], set[int]]:
    """W-question aim from the first words; the question words that leave a gap are skipped."""
    t0 = rest[0]
    if t0.pos_ == "ADP" and len(rest) > 2 and rest[1].lower_ in lex.wh_words and t0.head.pos_ in VERB_POS | {"ADP"}:
        # "To whom did Sara lend her bike?", "In which box is it?": the preposition stays, the slot is asked
        t1 = rest[1]
        if t1.dep_ in ("det", "poss"):
            return lex.aim_words.get(t1.lower_, "thing"), set()
        return lex.aim_words.get(t1.lower_, "thing"), {t1.i}
    if t0.lower_ not in lex.wh_words or _opens_leading_clause(doc, t0):
        return None, set()
    t1 = rest[1] if len(rest) > 1 else None
    if t1 is not None:
        two = f"{t0.lower_} {t1.lower_}"
        if two in lex.aim_phrases:
            gone = {t0.i, t1.i}
            if two in ("what about",):
                gone = {t0.i, t1.i}
            if two in ("which one", "which ones"):
                gone = {t0.i}
            return lex.aim_phrases[two], gone
        if t0.lower_ in ("what", "which") and t1.lemma_.lower() in lex.aim_attributes and t1.pos_ == "NOUN" \
                and (t0.head.i == t1.i or t1.head.i == t0.i or t0.dep_ == "det"):
            gone = {t0.i, t1.i}
            nxt = doc[t1.i + 1] if t1.i + 1 < len(doc) else None
            if nxt is not None and nxt.lower_ == "of":
                gone.add(nxt.i)
                obj = next((c for c in nxt.children if c.dep_ == "pobj"), None)
                if obj is not None:
                    gone.update(x.i for x in obj.subtree)
            return lex.aim_attributes[t1.lemma_.lower()], gone
    aim = lex.aim_words.get(t0.lower_, "thing")
    if t0.lower_ in lex.opinion_wh and any(
            c.dep_ == "prep" and c.lower_ in lex.opinion_prepositions for c in t0.head.children) \
            and t0.head.lemma_.lower() in lex.opinion_verbs:
        return "opinion", {t0.i}   # "What do you feel about X?", "what do you think of X"
    if t0.dep_ in ("det", "poss") and t0.head.pos_ in NOMINAL_POS:
        return aim, set()          # "which box", "whose car": the group stays, with its determiner
    if t0.lower_ == "how" and t1 is not None and t1.pos_ in ("ADJ", "ADV") and t1.head.i == t0.i:
        return "manner", {t0.i}
    return aim, {t0.i}


def _opens_leading_clause(doc, wh) -> bool:
    """ "When Lina called, we were eating", "When the bell rings, open the door": the wh-word opens a
    subordinate clause placed before the main clause (a comma after it), so the sentence is no w-question."""
    clause = wh.head
    if clause.i == wh.i or clause.pos_ not in VERB_POS or clause.dep_ not in ("advcl", "ccomp", "csubj"):
        return False
    main = clause.head
    right = clause.right_edge.i
    return main.i > right and main.pos_ in VERB_POS and right + 1 < len(doc) and doc[right + 1].text == ","


def _echo_aim(rest, lex: Lexicon) -> tuple[Optional[str], set[int]]:
    """ "The bottom of what?", "You put it where?": a question word inside a clause that ends with "?"
    asks that slot (left empty), unless it opens an embedded clause ("Do you know where it is?")."""
    for t in rest[1:]:
        if t.lower_ not in lex.wh_words or t.tag_ not in ("WP", "WRB", "WDT") or t.dep_ == "det":
            continue
        up = t
        while up.head.i != up.i:
            if up.dep_ in ("ccomp", "advcl", "relcl", "xcomp", "acl", "csubj", "pcomp"):
                return None, set()
            up = up.head
        return lex.aim_words.get(t.lower_, "thing"), {t.i}
    return None, set()


def _clause_sentences(doc, skip: set[int], rest, text: str, lex: Lexicon) -> list[Sentence]:
    """Type, aim, and structure of the clause made of the ``rest`` tokens (one per spaCy root)."""
    groups: dict[int, list] = {}
    starts = [sent.start for sent in doc.sents]      # once: ``Token.sent`` rebuilds the span every time
    for t in rest:
        groups.setdefault(starts[bisect_right(starts, t.i) - 1], []).append(t)
    if len(groups) > 1:      # "I like tea but I hate coffee": spaCy made two roots
        out: list[Sentence] = []
        for k, group in enumerate(groups.values()):
            conj = None
            if k and group[0].dep_ == "cc" and len(group) > 1:
                conj = group[0].lower_
                group = group[1:]
            inner = set(skip) | {t.i for t in doc if t.i < group[0].i or t.i > group[-1].i}
            if conj:
                inner.add(group[0].i - 1)
            part = _one_clause(doc, inner, group, doc[group[0].i:group[-1].i + 1].text if k else text, lex)
            if conj and part:
                part[0] = replace(part[0], conjunction=conj)
            out.extend(part)
        return out
    return _one_clause(doc, skip, rest, text, lex)


def _one_clause(doc, skip: set[int], rest, text: str, lex: Lexicon) -> list[Sentence]:
    """Type, aim, and structure of one clause."""
    question_mark = any(t.text == "?" for t in doc[-2:])
    if len(rest) > 2 and rest[0].lower_ in lex.exclamative_wh and rest[1].lower_ in lex.articles \
            and lex.determiner_quantifiers.get(rest[1].lower_) == "some":
        # "What a mess!", "What a nice day it is!": an exclamation about the group
        built = _clause_structure(doc, set(skip) | {rest[0].i}, rest, text, lex, None, False)
        return [replace(built[0], type="exclamation")] + built[1:]
    aim, gone = _aim(doc, rest, skip, lex)
    if aim is None and question_mark:
        aim, gone = _echo_aim(rest, lex)
    return _clause_structure(doc, set(skip) | gone, rest, text, lex, aim, question_mark)


def _clause_structure(doc, skip: set[int], rest, text: str, lex: Lexicon, aim: Optional[str],
                      question_mark: bool) -> list[Sentence]:
    """Type and structure of one clause whose aim is known (``skip``: the asked words too)."""
    rest = [t for t in rest if t.i not in skip] or rest
    root = _content_root(doc, rest)
    b = _Builder(doc, lex, skip=skip)
    lone_noun = len(rest) == 1 and root.lower_ not in lex.imperative_verbs and root.lower_ in word_index("noun")
    if rest[-1].lower_ in lex.substitutes and len(rest) <= 4 and aim is None:
        one = _elliptic_one(b, rest)      # "left one": spaCy reads "left" as a verb
        if one is not None:
            kind = "yes_no_question" if question_mark else "statement"
            return [Sentence(text=text, type=kind, subject=(one,), fragment="nominal")]
    copula = _verbless_copula(b, root, rest, text, "yes_no_question" if question_mark else "statement") \
        if aim is None else None
    if copula is not None:
        return [copula]
    # a head with auxiliaries or a subject is a verb whatever its tag ("Do you like/IN tea?")
    verb_like = any(c.dep_ in ("aux", "auxpass", "nsubj", "nsubjpass") for c in root.children)
    if (root.pos_ in VERB_POS or verb_like) and not lone_noun:
        kind = _clause_type(doc, root, rest, skip, lex, aim, question_mark)
        sentences = b.clause(root, imperative=kind == "imperative")
        main = replace(sentences[0], text=text, type=kind, aim=aim)
        if kind == "w_question":
            main = _asked_be(main, lex)
        others = [_retype(s) for s in sentences[1:]]
        return b.before + [main] + others + b.after
    b.fragment_start = rest[0].i
    kind = "w_question" if aim else ("yes_no_question" if question_mark else "statement")
    return [_fragment(b, root, rest, text, kind, aim)]


def _clause_type(doc, root, rest, skip: set[int], lex: Lexicon, aim: Optional[str], question_mark: bool) -> str:
    """The sentence type of a clause headed by the verb ``root``."""
    subj_toks = [c for c in root.children if c.dep_ in SUBJECT_DEPS | {"expl"} and c.i not in skip]
    first_tok = min(t.i for t in rest)
    first = doc[first_tok]
    aux_first = first.pos_ == "AUX" or first.tag_ == "MD"
    if aim is not None:
        return "w_question"
    if aux_first and subj_toks and any(s.i > first_tok for s in subj_toks) and first.head.i in (root.i, first_tok):
        return "yes_no_question"
    if not subj_toks and (root.tag_ == "VB" or (aux_first and first.lemma_ == "do")
                          or (root.i == first_tok and root.tag_ in ("VBP", "VBD") and root.lower_ in lex.imperative_verbs)):
        return "imperative"          # also "give me the bottle?"
    return "yes_no_question" if question_mark else "statement"


def _asked_be(main: Sentence, lex: Lexicon) -> Sentence:
    """A w-question with "be": "What is in the box?" has the object as subject; "What is the colour of the
    bottle?", "what is its colour?" ask the attribute (aim ``color``) of the bottle, of "it"."""
    if main.verbs and main.verbs[0].verb == "be" and not main.subject and main.verbs[0].direct_objects:
        vg = main.verbs[0]
        main = replace(main, subject=vg.direct_objects, verbs=(replace(vg, direct_objects=()),) + main.verbs[1:])
    if main.aim != "thing" or len(main.subject) != 1 or not main.verbs or main.verbs[0].verb != "be":
        return main
    g = main.subject[0]
    attribute = lex.aim_attributes.get(g.noun or "")
    if attribute and g.det == "the" and len(g.complements) == 1 and not g.adjectives:
        owner = replace(g.complements[0], relatives=g.complements[0].relatives + g.relatives)
        return replace(main, aim=attribute, subject=(owner,))
    if attribute and g.det in lex.possessive_owners and not g.complements and not g.adjectives:
        owner = NominalGroup(noun=lex.possessive_owners[g.det], pronoun=True)   # "what is its colour?"
        return replace(main, aim=attribute, subject=(owner,))
    return main


def _fragment(b: _Builder, root, rest, text: str, kind: str, aim: Optional[str]) -> Sentence:
    """A verbless clause: prepositional ("on the table"), adjectival ("blue"), adverbial ("here") or
    nominal ("the green one", "Which box, the toolbox or the cardboard box?")."""
    if root.pos_ == "ADP" or b.multiword(root):
        pp = b.prep_phrase(root) or (root.lower_, [])
        groups = tuple(g for o in pp[1] for g in b.ng_list(o))
        negative = any(c.dep_ == "neg" for c in root.children)       # "not on the table"
        vg = VerbalGroup(verb="be", negative=negative, indirect=(IndirectComplement(pp[0], groups),))
        return Sentence(text=text, type=kind, aim=aim, verbs=(vg,), fragment="prepositional")
    if (root.pos_ == "ADJ" or _bare_adjective(root, rest)) and not any(c.dep_ == "det" for c in root.children):
        return Sentence(text=text, type=kind, aim=aim, subject=tuple(b.adjective_groups(root)), fragment="adjectival")
    if root.pos_ == "ADV":
        vg = VerbalGroup(verb="be", adverbs=(root.lower_,))
        return Sentence(text=text, type=kind, aim=aim, verbs=(vg,), fragment="adverbial")
    if root.pos_ in NOMINAL_POS | {"ADJ", "X", "INTJ", "SYM"} or root.is_alpha:
        one = _elliptic_one(b, rest)
        if one is not None:
            return Sentence(text=text, type=kind, aim=aim, subject=(one,), fragment="nominal")
        groups = b.ng_list(root)
        # "Which box, the toolbox or the cardboard box?": the alternatives follow the group
        for a in root.children:
            if a.dep_ == "appos" and a.i not in b.skip:
                groups.extend(b.ng_list(a))
        if not root.is_alpha and not root.like_num and not kept_whole(root):
            return Sentence(text=text, type="unknown")
        return Sentence(text=text, type=kind, aim=aim, subject=tuple(groups), fragment="nominal")
    return Sentence(text=text, type="unknown")


def _adjective_word(tok, lex: Lexicon) -> bool:
    """A word used as an adjective after a noun ("toolbox red", "bottle blue?"), not a direction ("left")."""
    if tok.lower_ in lex.direction_words or tok.pos_ in ("VERB", "AUX", "ADP", "DET", "PRON"):
        return False
    return tok.tag_ == "JJ" or tok.lower_ in lex.compound_adjectives


def _verbless_copula(b: _Builder, root, rest, text: str, kind: str) -> Optional[Sentence]:
    """A sloppy statement without "is/are": "toolbox red", "the bottle blue?", "teacups tableware".

    The colour (or any adjective after the noun) is the predicate, as in "the toolbox is red";
    two bare nouns with a plural first are a class statement ("teacups [are] tableware").
    """
    if any(c.dep_ in ("aux", "auxpass", "cop") or c.pos_ in VERB_POS for c in rest if c.i != root.i):
        return None
    last = rest[-1]
    subject_tok = predicate = None
    if _adjective_word(root, b.lex) and root.pos_ not in VERB_POS | {"ADP"}:
        subj = [c for c in root.children if c.dep_ in SUBJECT_DEPS and c.i < root.i and c.i not in b.skip]
        if subj and root.i == last.i and not any(c.dep_ == "det" for c in root.children):
            subject_tok, predicate = subj[0], root          # "the toolbox red": spaCy made "red" the head
    elif root.pos_ in ("NOUN", "PROPN") and len(rest) >= 2 and last.i > root.i and last.head.i == root.i \
            and _adjective_word(last, b.lex) and not list(last.children) or (
            root.pos_ in ("NOUN", "PROPN") and len(rest) >= 3 and last.i > root.i and last.head.i == root.i
            and _adjective_word(last, b.lex) and all(c.dep_ == "advmod" for c in last.children)
            and rest[-2].head.i == last.i):
        subject_tok, predicate = root, last                # "toolbox red", "the bottle very big"
    elif root.pos_ in ("NOUN", "PROPN") and len(rest) == 2 and rest[0].head.i == root.i \
            and rest[0].dep_ == "compound" and rest[0].is_alpha and root.is_alpha:
        singular = noun_singular(rest[0].lower_)
        # "sports car" (a plural modifier tagged NNS before a singular) stays a compound
        if singular and rest[0].lower_ not in word_index("noun") and (
                root.tag_ == "NNS" or rest[0].tag_ != "NNS"):
            subject = NominalGroup(noun=singular, quantifier="all", text=rest[0].text)
            b.skip.add(rest[0].i)
            vg = VerbalGroup(verb="be", direct_objects=tuple(b.ng_list(root)))
            return Sentence(text=text, type=kind, subject=(subject,), verbs=(vg,))
    if subject_tok is None:
        return None
    b.skip.add(predicate.i)
    subject = b.ng_list(subject_tok)
    b.skip.discard(predicate.i)
    vg = VerbalGroup(verb="be", direct_objects=tuple(b.adjective_groups(predicate)))
    return Sentence(text=text, type=kind, subject=tuple(subject), verbs=(vg,))


def _elliptic_one(b: _Builder, rest) -> Optional[NominalGroup]:
    """ "the purple one", "the cardboard one": spaCy often heads these on the adjective; rebuild them."""
    last = rest[-1]
    lex = b.lex
    if last.lower_ not in lex.substitutes or len(rest) < 2 or last.head.i == last.i and all(
            t.head.i == last.i for t in rest[:-1]):
        return None
    modifiers = lex.compound_adjectives | lex.direction_words
    if any((t.pos_ in VERB_POS and t.lower_ not in modifiers) or t.pos_ in ("ADP", "CCONJ") or t.text == ","
           for t in rest):
        return None
    det = None
    adjectives = []
    ordinal = None
    negative = False
    for t in rest[:-1]:
        if t.dep_ == "neg" or t.lower_ in ("not", "n't"):
            negative = True                 # "not the purple one"
        elif det is None and (t.pos_ == "DET" or t.lower_ in lex.possessive_determiners) and not adjectives:
            det = t.lower_
        elif ordinal_value(t.text, lex) is not None:
            ordinal = ordinal_value(t.text, lex)
        else:
            adjectives.append((t.lower_, ()))
    if det == "another":
        adjectives.insert(0, ("other", ()))
    quantifier = lex.determiner_quantifiers.get(det or "", "one")
    return NominalGroup(det=det, noun=last.lower_, pronoun=True, adjectives=tuple(adjectives),
                        text=" ".join(t.text for t in rest if t.dep_ != "neg" and t.lower_ not in ("not", "n't")),
                        quantifier=quantifier, ordinal=ordinal, negative=negative)


def _bare_adjective(root, rest) -> bool:
    """A one-word answer that English uses as an adjective ("Blue.", "green")."""
    return len(rest) == 1 and root.pos_ in ("NOUN", "PROPN") and root.lower_ in word_index("adj")


def _retype(s: Sentence) -> Sentence:
    """Type of an extra sentence split from a run-on input ("..., put it on the table")."""
    if s.subject or not s.verbs or s.verbs[0].tense not in ("present simple", "imperative"):
        return replace(s, type="statement")
    verbs = tuple(replace(v, tense="imperative") for v in s.verbs)
    return replace(s, type="imperative", verbs=verbs)
