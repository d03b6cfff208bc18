"""Repairs of spaCy's dependency tree before our rules read it.

``repair(doc, nlp)`` returns the doc itself or a corrected copy (same words).
Two kinds of repair:

- re-labelling a known misparse in place ("Is the banana yellow?" where spaCy
  makes "yellow" the subject and "banana" a compound of it);
- parsing a *surrogate* sentence where a word that confuses the small model is
  replaced by one it handles ("does Tom like Jerry?" with "like" read as a
  preposition is parsed as "does Tom enjoy Jerry?"; an id such as "bottle_2",
  "OBJ002" or a name such as "jido-e", "Lord of the Robots" is parsed as the
  name "Tom"), then putting the original words back on the surrogate's tree.

The surrogate words live in ``data/lexicon.yaml`` (``surrogate_verbs``, ``surrogate_name``, ``name_links``).
"""

from __future__ import annotations

import re
from functools import lru_cache
from typing import Optional

from dialogs.parser.lexicon import lexicon

# an identifier typed by the user: letters with an underscore or digits inside ("bottle_2", "OBJ002", "PR2")
_ID = re.compile(r"^(?=.*[A-Za-z])(?=.*[\d_])[A-Za-z0-9]+(?:_[A-Za-z0-9]+)*$")
_ORDINAL = re.compile(r"^\d+(st|nd|rd|th)$", re.I)
_HYPHENATED = re.compile(r"^[A-Za-z0-9]+(?:-[A-Za-z0-9]+)+$")


def _doc_from(doc, heads, deps, tags, pos, lemmas, words=None, spaces=None):
    """A new Doc with the given words and annotations (the vocabulary of ``doc``)."""
    from spacy.tokens import Doc

    return Doc(doc.vocab, words=words or [t.text for t in doc],
               spaces=spaces if spaces is not None else [bool(t.whitespace_) for t in doc],
               tags=tags, pos=pos, lemmas=lemmas, heads=heads, deps=deps)


def _arrays(doc):
    return ([t.head.i for t in doc], [t.dep_ for t in doc], [t.tag_ for t in doc], [t.pos_ for t in doc],
            [t.lemma_ for t in doc])


# ------------------------------------------------------------------ protected names and ids
_MAYBE_ID = re.compile(r"[\d_]|\w-\w")
_WORDS = re.compile(r"\w+(?:-\w+)+|\w+")


@lru_cache(maxsize=1)
def _title():
    """A capitalised title with lower-case links inside: "Lord of the Robots"."""
    links = "|".join(re.escape(w) for w in lexicon().name_links)
    return re.compile(rf"\b[A-Z][\w-]*(?: (?:{links}))+ [A-Z][\w-]*\b")


def is_name_word(word: str) -> bool:
    """An id or a hyphenated name that spaCy must see as one proper noun ("bottle_2", "OBJ002", "jido-e")."""
    from dialogs.parser.build import _word_index

    if _ORDINAL.match(word):
        return False
    if _ID.match(word):
        return True
    if _HYPHENATED.match(word):        # "coffee-cup" is English; "jido-e" is a name
        parts = word.lower().split("-")
        known = lambda p: any(p in _word_index(None, pos) for pos in ("noun", "adj", "verb", "adv"))  # noqa: E731
        return not all(known(p) and len(p) > 1 for p in parts)
    return False


def kept_whole(tok) -> bool:
    """A proper-noun token that ``repair`` kept whole: an id or a multi-word name."""
    return tok.pos_ == "PROPN" and (" " in tok.text or is_name_word(tok.text))


def _name_spans(text: str) -> list[tuple[int, int]]:
    """Character spans of the words to protect: ids, hyphenated names, "Lord of the Robots"-like titles."""
    spans = []
    if _MAYBE_ID.search(text):
        spans = [(m.start(), m.end()) for m in _WORDS.finditer(text) if is_name_word(m.group())]
    for m in _title().finditer(text):
        spans.append((m.start(), m.end()))
    spans.sort()
    merged: list[tuple[int, int]] = []
    for s, e in spans:
        if merged and s < merged[-1][1]:
            merged[-1] = (merged[-1][0], max(e, merged[-1][1]))
        else:
            merged.append((s, e))
    return merged


def _protect_names(doc, nlp):
    """Parse ids and multi-word names as the surrogate name, then put them back as single tokens."""
    text = doc.text
    spans = _name_spans(text)
    if not spans:
        return doc
    # nothing to do when each span is already one proper-noun token
    by_start = {t.idx: t for t in doc}
    if all(s in by_start and by_start[s].idx + len(by_start[s].text) == e and by_start[s].pos_ == "PROPN"
           for s, e in spans):
        return doc
    name = lexicon().surrogate_name
    pieces, originals, last = [], [], 0
    for s, e in spans:
        pieces.append(text[last:s])
        pieces.append(name)
        originals.append(text[s:e])
        last = e
    pieces.append(text[last:])
    masked = "".join(pieces)
    new = nlp(masked)
    words, spaces = [], []
    pos_in_masked = 0
    marks = []          # character offsets of the surrogates in ``masked``
    for piece in pieces[:-1:2]:
        pos_in_masked += len(piece)
        marks.append(pos_in_masked)
        pos_in_masked += len(name)
    mark_of = dict(zip(marks, originals))
    heads, deps, tags, pos, lemmas = _arrays(new)
    for t in new:
        original = mark_of.get(t.idx) if t.text == name else None
        words.append(original if original is not None else t.text)
        spaces.append(bool(t.whitespace_))
        if original is not None:
            tags[t.i], pos[t.i], lemmas[t.i] = "NNP", "PROPN", original
    if len(mark_of) != sum(1 for t in new if t.idx in mark_of and t.text == name):
        return doc
    try:
        return _doc_from(new, heads, deps, tags, pos, lemmas, words=words, spaces=spaces)
    except Exception:  # noqa: BLE001 - a bad surrogate parse keeps spaCy's own
        return doc


# ------------------------------------------------------------------ surrogate verbs
def _surrogate_verbs(doc, nlp):
    """ "does Tom like Jerry?", "Cats like milk": a verb read as a preposition; parse a synonym instead."""
    lex = lexicon()
    words = [t for t in doc if not t.is_punct]
    targets = [t for t in words if t.lower_ in lex.surrogate_verbs and t.pos_ == "ADP" and t.i > 0]
    if not targets:
        return doc
    t = targets[0]
    if t.dep_ == "ROOT" and any(c.dep_ == "nsubj" for c in t.children):
        return doc                # "do you like/IN tea?": the tree is right, only the tag is wrong
    do = [v for v in words if v.lemma_.lower() == "do" and v.i < t.i]
    start = do[0].i if do else t.i
    others = [v for v in words if v.pos_ in ("VERB", "AUX") and v.lemma_.lower() != "do"
              and not start < v.i <= t.i]  # "does jerry/VERB like cheese?": a name read as a verb
    if others:
        return doc                # "is it like a cup?", "I want one like this": a real preposition
    question = doc[-1].text == "?"
    if do and do[0].lower_ == "do" and not question and do[0].i == words[0].i:
        return doc                # "do it like this": an imperative
    prev = doc[t.i - 1]
    if not do and prev.pos_ not in ("NOUN", "PROPN", "PRON") and not prev.text[:1].isupper():
        return doc
    swap = lex.surrogate_verbs[t.lower_]
    masked = doc[:t.i].text_with_ws + swap + t.whitespace_ + doc[t.i + 1:].text_with_ws
    new = nlp(masked)
    if len(new) != len(doc) or new[t.i].pos_ != "VERB":
        return doc
    heads, deps, tags, pos, lemmas = _arrays(new)
    lemmas[t.i] = t.lower_
    try:
        return _doc_from(doc, heads, deps, tags, pos, lemmas)
    except Exception:  # noqa: BLE001
        return doc


# ------------------------------------------------------------------ re-labelling
def _relabel_copula_questions(doc):
    """ "Is the banana yellow?", "is Jerry a human?", "Is the blue bottle on the table?": subject and predicate."""
    from dialogs.parser.build import _word_index

    words = [t for t in doc if not t.is_punct]
    if len(words) < 3:
        return doc
    root = words[0]
    if root.lemma_.lower() != "be" or root.dep_ != "ROOT" or root.pos_ != "AUX":
        return doc
    kids = [c for c in root.children if not c.is_punct]
    deps = {c.dep_ for c in kids}
    if "expl" in deps:
        return doc
    heads, labels, tags, pos, lemmas = _arrays(doc)
    changed = False
    subj = [c for c in kids if c.dep_ == "nsubj"]
    attrs = [c for c in kids if c.dep_ == "attr"]
    # "is the banana yellow" (no "?"): spaCy makes "banana yellow" an attribute, with no subject
    lone_attr = not subj and len(attrs) == 1 and not deps & {"acomp", "prep", "advmod", "oprd"}
    if (subj and not deps & {"acomp", "attr", "prep", "advmod", "oprd"}) or lone_attr:
        s = subj[0] if subj else attrs[0]
        compounds = [c for c in s.children if c.dep_ == "compound" and c.pos_ in ("NOUN", "PROPN")]
        adjective = s.tag_ == "JJ" or s.lower_ in lexicon().compound_adjectives or (
            s.lower_ in _word_index(doc, "adj") and s.lower_ not in _word_index(doc, "noun"))
        if compounds and adjective and s.i == words[-1].i:
            # "Is the banana yellow?": "banana" is the subject, "yellow" the predicate
            noun = compounds[-1]
            heads[noun.i], labels[noun.i] = root.i, "nsubj"
            for c in s.children:
                if c.i < noun.i:
                    heads[c.i] = noun.i
            heads[s.i], labels[s.i], tags[s.i], pos[s.i] = root.i, "acomp", "JJ", "ADJ"
            changed = True
        elif subj:
            appos = [c for c in s.children if c.dep_ == "appos" and c.i > s.i and c.pos_ in ("NOUN", "PROPN")]
            if appos:           # "is Jerry a human?": the apposition is the predicate
                heads[appos[0].i], labels[appos[0].i] = root.i, "attr"
                changed = True
    if not changed and not subj and len(attrs) == 1 and not any(t.tag_ in ("WP", "WDT", "WRB") for t in words):
        # "Is the blue bottle on the table?": spaCy gives no subject, only an attribute
        attr = next(c for c in kids if c.dep_ == "attr")
        if attr.pos_ in ("NOUN", "PROPN") and any(c.dep_ == "prep" for c in attr.children):
            labels[attr.i] = "nsubj"
            changed = True
    if not changed:
        return doc
    try:
        return _doc_from(doc, heads, labels, tags, pos, lemmas)
    except Exception:  # noqa: BLE001
        return doc


def repair(doc, nlp: Optional[object] = None):
    """The doc with spaCy's known misparses repaired (``nlp`` is needed for surrogate parses)."""
    if nlp is not None:
        doc = _protect_names(doc, nlp)
        doc = _surrogate_verbs(doc, nlp)
    return _relabel_copula_questions(doc)
