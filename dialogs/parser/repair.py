"""Repairs of spaCy's dependency tree before our rules read it.

``repair(doc, nlp)`` returns the doc itself or a corrected copy (same words).
Two kinds of repair:

- re-labelling a known misparse in place ("Is the banana yellow?" where spaCy
  makes "yellow" the subject and "banana" a compound of it; "Are cats animals?"
  read as one compound; "What is Tom pointing at?" with "Tom" a compound of the
  verb; "Mugs are tableware." with the noun tagged as an adjective; "rang" tagged
  as a present; "the parcel tomorrow" read as a compound; "is broken" read as a
  passive where it says a state; "a wrench, a jack and a torch" with the second
  item hung on the verb; "at 10 am" with "am" outside the group; "The ship sails
  at dawn" read as the compound noun "ship sails"; "Nadia, you and Ivan" read as
  one list of three subjects);
- parsing a *surrogate* sentence where a word that confuses the small model is
  replaced by one it handles ("does Tom like Jerry?" with "like" read as a
  preposition is parsed as "does Tom enjoy Jerry?"; an id such as "bottle_2",
  "OBJ002" or a name such as "jido-e", "Lord of the Robots", and a word read in a
  part of speech English does not have it in ("Raj" as an adverb, "marco" as a
  verb) is parsed as the name "Tom"; "Juice." is tagged without its final stop, which makes any
  capitalised word a name), then putting the original words back on the surrogate's tree.

A repaired tree that spaCy refuses (``ValueError``) or that has a cycle is dropped with a warning
(``_rebuilt``); any other error is a bug and reaches ``parse_many``, which logs its traceback.

The surrogate words live in ``dialogs/language/data/parser.yaml`` (``surrogate_verbs``, ``surrogate_name``, ``name_links``).
"""

from __future__ import annotations

import logging
import re
from typing import Optional

from dialogs.language.lexicon import Lexicon
from dialogs.nlp import load_entities, noun_singular, verb_bases, word_index

log = logging.getLogger(__name__)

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


def _rebuilt(doc, fallback, heads, deps, tags, pos, lemmas, words=None, spaces=None):
    """``_doc_from``, or ``fallback`` when the repaired tree is impossible: spaCy refuses it with a
    ``ValueError`` (a head out of range, arrays of unequal lengths, a tag that is no UD tag), and a cycle it
    would accept but no rule can walk. Such a tree is a repair's mistake: logged, the sentence keeps the
    tree it had. Any other error is a bug and goes up to ``parse_many``, which logs it with its traceback."""
    if not _is_tree(heads):
        log.warning("repair made a cycle in the tree of %r; the repair is dropped", doc.text)
        return fallback
    try:
        return _doc_from(doc, heads, deps, tags, pos, lemmas, words=words, spaces=spaces)
    except ValueError:
        log.warning("spaCy refused a repaired tree of %r; the repair is dropped", doc.text, exc_info=True)
        return fallback


def _is_tree(heads: list[int]) -> bool:
    """Does every token reach a root (its own head) by its heads, with no cycle?"""
    n = len(heads)
    for i in range(n):
        seen = 0
        while 0 <= i < n and heads[i] != i and seen <= n:
            i, seen = heads[i], seen + 1
        if seen > n:
            return False
    return True


def _arrays(doc):
    return ([t.head.i for t in doc], [t.dep_ for t in doc], [t.tag_ for t in doc], [t.pos_ for t in doc],
            [t.lemma_ for t in doc])


# ------------------------------------------------------------------ protected names and ids
_MAYBE_ID = re.compile(r"[\d_]|\w-\w")
_WORDS = re.compile(r"\w+(?:-\w+)+|\w+")


def _title(lex: Lexicon):
    """A capitalised title with lower-case links inside: "Lord of the Robots"."""
    links = "|".join(re.escape(w) for w in lex.name_links)
    return re.compile(rf"\b[A-Z][\w-]*(?: (?:{links}))+ [A-Z][\w-]*\b")


def is_name_word(word: str) -> bool:
    """An id or a hyphenated name that spaCy must see as one proper noun ("bottle_2", "OBJ002", "jido-e")."""
    if _ORDINAL.match(word):
        return False
    if _ID.match(word):
        return True
    if _HYPHENATED.match(word):        # "coffee-cup" is English; "jido-e" is a name
        parts = word.lower().split("-")
        known = lambda p: any(p in word_index(pos) for pos in ("noun", "adj", "verb", "adv"))  # noqa: E731
        return not all(known(p) and len(p) > 1 for p in parts)
    return False


def kept_whole(tok) -> bool:
    """A proper-noun token that ``repair`` kept whole: an id or a multi-word name."""
    return tok.pos_ == "PROPN" and (" " in tok.text or is_name_word(tok.text))


def _name_spans(text: str, lex: Lexicon) -> list[tuple[int, int]]:
    """Character spans of the words to protect: ids, hyphenated names, "Lord of the Robots"-like titles."""
    spans = []
    if _MAYBE_ID.search(text):
        spans = [(m.start(), m.end()) for m in _WORDS.finditer(text) if is_name_word(m.group())]
    for m in _title(lex).finditer(text):
        spans.append((m.start(), m.end()))
    spans.sort()
    merged: list[tuple[int, int]] = []
    for s, e in spans:
        if merged and s < merged[-1][1]:
            merged[-1] = (merged[-1][0], max(e, merged[-1][1]))
        else:
            merged.append((s, e))
    return merged


def _protect_names(doc, nlp, lex: Lexicon):
    """Parse ids and multi-word names as the surrogate name, then put them back as single tokens."""
    spans = _name_spans(doc.text, lex)
    if not spans:
        return doc
    # nothing to do when each span is already one proper-noun token
    by_start = {t.idx: t for t in doc}
    if all(s in by_start and by_start[s].idx + len(by_start[s].text) == e and by_start[s].pos_ == "PROPN"
           for s, e in spans):
        return doc
    return _with_surrogate_names(doc, nlp, lex, spans) or doc


# Parts of speech whose words the lemmatizer lists (WordNet); pronouns and determiners are closed classes,
# whose words are all stop words.
_LISTED_POS = {"VERB": "verb", "ADV": "adv"}
_CLOSED_POS = ("PRON", "DET")


def _misread_name(tok, lex: Lexicon) -> bool:
    """A word that spaCy reads in a part of speech English does not have it in: an adverb or a verb that
    no word list of the model knows (nor, for a verb, as a noun), a pronoun or a determiner that is no stop
    word ("Raj will wash ...",
    "pls follow raj", "give it to marco", "Milo stop the music"). It is a name."""
    if not tok.is_alpha or tok.is_stop or len(tok.text) < 2 or tok.tag_ == "UH":
        return False
    low = tok.lower_
    if low in lex.social or low in lex.starts or low in lex.polite_words or low in lex.wh_words:
        return False
    if tok.pos_ in _CLOSED_POS:
        return True
    pos = _LISTED_POS.get(tok.pos_)
    if pos is None or low in word_index(pos) or tok.lemma_.lower() in word_index(pos):
        return False
    # a noun read as a verb is the tagger's noun/verb confusion, which the rules handle ("Artifact.")
    return not (pos == "verb" and (verb_bases(low) or low in word_index("noun") or noun_singular(low)))


def _misread_names(doc, nlp, lex: Lexicon):
    """Parse the words spaCy misreads for want of knowing them (``_misread_name``) as the surrogate name; kept
    only when the surrogate is read as a proper noun there, which shows the sentence wanted a name."""
    spans = [(t.idx, t.idx + len(t.text)) for t in doc if _misread_name(t, lex)]
    if not spans:
        return doc
    return _with_surrogate_names(doc, nlp, lex, spans, check=True) or doc


def _with_surrogate_names(doc, nlp, lex: Lexicon, spans: list[tuple[int, int]], check: bool = False):
    """The doc parsed with the surrogate name in each character span, the original words put back as
    single proper-noun tokens; None when that cannot be done (or, with ``check``, a surrogate is no PROPN)."""
    text = doc.text
    name = lex.surrogate_name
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
            if check and t.pos_ != "PROPN":
                return None
            tags[t.i], pos[t.i], lemmas[t.i] = "NNP", "PROPN", original
    if len(mark_of) != sum(1 for t in new if t.idx in mark_of and t.text == name):
        return None
    return _rebuilt(new, doc, heads, deps, tags, pos, lemmas, words=words, spaces=spaces)


# ------------------------------------------------------------------ surrogate verbs
def _surrogate_verbs(doc, nlp, lex: Lexicon):
    """ "does Tom like Jerry?", "Cats like milk": a verb read as a preposition; parse a synonym instead."""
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
    return _rebuilt(doc, doc, heads, deps, tags, pos, lemmas)


# ------------------------------------------------------------------ one-word fragments
def _retag_one_word(doc, nlp):
    """ "Juice." (also "Juice please.", whose "please" preprocess drops): with the final stop the tagger
    reads any capitalised word as a name; the word alone is tagged as a person means it ("Juice", "Tom")."""
    words = [t for t in doc if not t.is_punct]
    if len(words) != 1 or len(doc) != 2 or doc[1].text not in (".", "!"):
        return doc
    w = words[0]
    if w.tag_ != "NNP" or not w.is_alpha or not w.text[:1].isupper() or kept_whole(w):
        return doc
    alone = nlp(w.text)
    if len(alone) != 1 or alone[0].tag_ == w.tag_:
        return doc
    heads, deps, tags, pos, lemmas = _arrays(doc)
    tags[w.i], pos[w.i], lemmas[w.i] = alone[0].tag_, alone[0].pos_, alone[0].lemma_
    return _rebuilt(doc, doc, heads, deps, tags, pos, lemmas)


# ------------------------------------------------------------------ re-labelling
def _relabel_copula_questions(doc, lex: Lexicon):
    """ "Is the banana yellow?", "is Jerry a human?", "Is the blue bottle on the table?": subject and predicate."""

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
        adjective = s.tag_ == "JJ" or s.lower_ in lex.compound_adjectives or (
            s.lower_ in word_index("adj") and s.lower_ not in word_index("noun"))
        if compounds and s.i == words[-1].i and s.lower_ in word_index("adj") and compounds[-1].i == s.i - 1:
            adjective = True                # "Is the soap wet?": a last word English knows as an adjective
        before = _noun_before(s, lex)
        last = words[-1]
        hanging = (last.head.i == root.i and last.dep_ in ("punct", "dep")) or \
            (last.head.i == s.i and last.dep_ == "amod")         # "is the blue cup hot?"
        trailing = last if hanging and last.is_alpha and last.i > s.i and _adjective_word(last, lex) else None
        if not compounds and before is not None and adjective and s.i == words[-1].i:
            # "Is the ladle black?", "is the bowl orange?": spaCy hangs the subject on the colour word
            heads[before.i], labels[before.i], tags[before.i], pos[before.i] = root.i, "nsubj", "NN", "NOUN"
            lemmas[before.i] = before.lower_
            for c in s.children:
                if c.i < before.i:
                    heads[c.i] = before.i
            heads[s.i], labels[s.i], tags[s.i], pos[s.i] = root.i, "acomp", "JJ", "ADJ"
            changed = True
        elif subj and trailing is not None and not compounds:
            # "is the bowl orange" (no question mark): the last word is left hanging
            heads[trailing.i], labels[trailing.i], tags[trailing.i], pos[trailing.i] = root.i, "acomp", "JJ", "ADJ"
            changed = True
        elif compounds and adjective and s.i == words[-1].i:
            # "Is the banana yellow?": "banana" is the subject, "yellow" the predicate
            _subject_from_compound(heads, labels, s, compounds[-1], root)
            heads[s.i], labels[s.i], tags[s.i], pos[s.i] = root.i, "acomp", "JJ", "ADJ"
            changed = True
        elif compounds and s.i == words[-1].i and s.pos_ == "NOUN" and compounds[-1].pos_ == "NOUN" \
                and compounds[-1].i == s.i - 1:
            # "Are cats animals?", "Are teacups tableware?": a copula question needs a predicate, so the
            # compound "cats animals" is the subject "cats" and the predicate "animals"
            _subject_from_compound(heads, labels, s, compounds[-1], root)
            heads[s.i], labels[s.i] = root.i, "attr"
            changed = True
        elif subj:
            appos = [c for c in s.children if c.dep_ == "appos" and c.i > s.i and c.pos_ in ("NOUN", "PROPN")]
            late = [c for c in s.children if c.dep_ == "amod" and c.i > s.i]
            if appos:           # "is Jerry a human?": the apposition is the predicate
                heads[appos[0].i], labels[appos[0].i] = root.i, "attr"
                changed = True
            elif late and late[-1].i == words[-1].i:
                # "is the box heavy?": an adjective after its noun is the copula's predicate
                for c in late:
                    heads[c.i], labels[c.i] = root.i, "acomp"
                changed = True
    if not changed and not subj and len(attrs) == 1 and not any(t.tag_ in ("WP", "WDT", "WRB") for t in words):
        # "Is the blue bottle on the table?": spaCy gives no subject, only an attribute
        attr = next(c for c in kids if c.dep_ == "attr")
        if attr.pos_ in ("NOUN", "PROPN") and any(c.dep_ == "prep" for c in attr.children):
            labels[attr.i] = "nsubj"
            changed = True
    if not changed:
        return doc
    return _rebuilt(doc, doc, heads, labels, tags, pos, lemmas)


def _subject_from_compound(heads, labels, s, noun, root) -> None:
    """Make the compound ``noun`` of ``s`` the copula's subject, with the words before it (its determiner)."""
    heads[noun.i], labels[noun.i] = root.i, "nsubj"
    for c in s.children:
        if c.i < noun.i:
            heads[c.i] = noun.i


def _adjective_word(t, lex: Lexicon) -> bool:
    """Can the word be a predicate adjective ("orange", "white", "dirty")?"""
    return t.tag_ == "JJ" or t.lower_ in lex.compound_adjectives or t.lower_ in word_index("adj")


def _noun_before(s, lex: Lexicon):
    """The noun just before ``s`` hung on it as a modifier ("the *sink* white"), or None."""
    prev = s.doc[s.i - 1] if s.i > 0 else None
    if prev is None or prev.head.i != s.i or prev.dep_ not in ("amod", "compound", "nsubj") or not prev.is_alpha:
        return None
    if prev.pos_ in ("NOUN", "PROPN") or (prev.lower_ in word_index("noun") and prev.lower_ not in lex.compound_adjectives):
        return prev
    return None


def _relabel_noun_roots(doc, lex: Lexicon):
    """ "plates are not bowls": spaCy makes the plural noun the root, with "are" as its auxiliary; the copula
    is the root, the noun its attribute."""
    root = next((t for t in doc if t.dep_ == "ROOT"), None)
    if root is None or root.pos_ != "NOUN":
        return doc
    aux = [c for c in root.children if c.dep_ in ("aux", "auxpass") and c.lemma_.lower() == "be" and c.i < root.i]
    subj = [c for c in root.children if c.dep_ in ("nsubj", "nsubjpass") and c.i < (aux[0].i if aux else 0)]
    if len(aux) != 1 or not subj:
        return doc
    heads, labels, tags, pos, lemmas = _arrays(doc)
    be = aux[0]
    heads[be.i], labels[be.i], pos[be.i] = be.i, "ROOT", "AUX"
    heads[root.i], labels[root.i] = be.i, "attr"
    for c in root.children:
        if c.i < root.i and c.dep_ in ("nsubj", "nsubjpass", "neg", "aux", "auxpass", "advmod") and c.i != be.i:
            heads[c.i] = be.i
            if c.dep_ == "nsubjpass":
                labels[c.i] = "nsubj"
        elif c.dep_ == "punct":
            heads[c.i] = be.i
    return _rebuilt(doc, doc, heads, labels, tags, pos, lemmas)


def _relabel_possessed_directions(doc, lex: Lexicon):
    """ "the cup is on Tom's left": spaCy leaves "on" without its object and hangs "left" on the verb; the
    possessed direction word is the preposition's object."""
    heads, labels, tags, pos, lemmas = _arrays(doc)
    changed = False
    for p in doc:
        if p.dep_ != "prep" or p.i + 2 >= len(doc):
            continue
        owner = doc[p.i + 1]
        objects = [c for c in p.children if c.dep_ == "pobj"]
        if not objects and owner.dep_ == "poss":
            head = owner.head                       # "on Tom's left": "left" hung on the verb
        elif objects == [owner] and any(c.dep_ == "case" for c in owner.children) and p.i + 3 < len(doc):
            head = doc[p.i + 3]                     # "on kai's left": "kai" taken for the object
            if head.head.i == owner.i:
                continue
            heads[owner.i], labels[owner.i] = head.i, "poss"
        else:
            continue
        if head.i > owner.i and head.lower_ in lex.direction_words and head.head.i != p.i:
            heads[head.i], labels[head.i], tags[head.i], pos[head.i] = p.i, "pobj", "NN", "NOUN"
            lemmas[head.i] = head.lower_
            changed = True
        else:
            heads[owner.i], labels[owner.i] = owner.head.i, owner.dep_      # leave it as it was
    return _rebuilt(doc, doc, heads, labels, tags, pos, lemmas) if changed else doc


def _relabel_dative_compounds(doc, lex: Lexicon):
    """ "bring me kai's remote": spaCy makes "me" a compound of the possessor; it is the verb's dative."""
    heads, labels, tags, pos, lemmas = _arrays(doc)
    changed = False
    for t in doc:
        if t.lower_ in lex.dative_pronouns and t.dep_ == "compound" and t.head.dep_ == "poss" \
                and t.head.head.head.pos_ == "VERB" and t.i == t.head.i - 1:
            heads[t.i], labels[t.i] = t.head.head.head.i, "dative"
            changed = True
    return _rebuilt(doc, doc, heads, labels, tags, pos, lemmas) if changed else doc


def _relabel_question_subjects(doc, lex: Lexicon):
    """Copula questions whose subject spaCy misreads: "is this Tom's book?" (the demonstrative is the subject),
    "is the phone Ann's?" (the possessor is the predicate), "is Ann's cup red" (no subject), "is Tom hungry?"
    (the name hung on the adjective), "is mine red"."""
    words = [t for t in doc if not t.is_punct]
    if len(words) < 3:
        return doc
    root = words[0]
    if root.lemma_.lower() != "be" or root.dep_ != "ROOT":
        return doc
    kids = [c for c in root.children if not c.is_punct]
    subj = [c for c in kids if c.dep_ == "nsubj"]
    attrs = [c for c in kids if c.dep_ == "attr"]
    acomps = [c for c in kids if c.dep_ == "acomp"]
    heads, labels, tags, pos, lemmas = _arrays(doc)
    owner = next((c for c in kids if any(x.dep_ == "case" for x in c.children) and c.dep_ != "nsubj"), None)
    demonstratives = lex.pronoun_nouns - lex.substitutes
    if len(subj) == 1 and len(attrs) == 1 and owner is not None and owner is not attrs[0] \
            and subj[0].lower_ in demonstratives and attrs[0].i == subj[0].i + 1 and owner.i > attrs[0].i:
        # "is that pen Tom's?": "that pen" is the subject, "Tom's" the predicate
        d, n = subj[0], attrs[0]
        heads[d.i], labels[d.i], pos[d.i] = n.i, "det", "DET"
        labels[n.i] = "nsubj"
        labels[owner.i] = "attr"
    elif not acomps and ((len(subj) == 1 and not attrs) or (not subj and len(attrs) == 1 and owner is attrs[0])):
        s = (subj or attrs)[0]          # "is the cushion Kai's": spaCy may make the possessor either
        first = min(s.subtree, key=lambda t: t.i)
        case = [c for c in s.children if c.dep_ == "case"]
        noun = next((c for c in s.children if c.dep_ == "compound" and c.i < s.i and c.pos_ in ("NOUN", "PROPN")
                     and (c.pos_ == "NOUN" or c.lower_ in word_index("noun"))), None)
        if first.lower_ in demonstratives and first.dep_ == "det" and first.head.i != s.i \
                and first.head.dep_ == "poss":
            # "is this Tom's book?"
            heads[first.i], labels[first.i], pos[first.i], tags[first.i] = root.i, "nsubj", "PRON", "DT"
            labels[s.i] = "attr"
        elif case and noun is not None:
            # "is the phone Ann's?"
            heads[noun.i], labels[noun.i] = root.i, "nsubj"
            for c in s.children:
                if c.i < noun.i:
                    heads[c.i] = noun.i
            labels[s.i] = "attr"
        else:
            return doc
    elif not subj and len(attrs) == 1 and len(acomps) == 1 and attrs[0].i < acomps[0].i \
            and attrs[0].pos_ in ("NOUN", "PROPN") and acomps[0].i == words[-1].i:
        labels[attrs[0].i] = "nsubj"          # "is Ann's cup red"
    elif not subj and not attrs and len(acomps) == 1 and acomps[0].i == words[-1].i:
        a = acomps[0]
        name = next((c for c in a.children if c.i == a.i - 1 and c.dep_ in ("compound", "npadvmod", "nsubj")
                     and (c.pos_ in ("PROPN", "NOUN") or c.lower_ in lex.possessive_pronouns)), None)
        if name is None:
            return doc
        heads[name.i], labels[name.i] = root.i, "nsubj"           # "is Tom hungry?"
    else:
        return doc
    return _rebuilt(doc, doc, heads, labels, tags, pos, lemmas)


_PRESENT_BE = {"is", "are", "am", "'s", "'re", "'m"}
_STATE_DEPS = {"nsubjpass", "auxpass", "neg", "advmod", "punct", "cc", "conj"}


def _relabel_copula_contrasts(doc):
    """ "the cup is not red but blue", "not a bowl but a plate": spaCy hangs the second predicate on the verb;
    it is coordinated with the first (the conjunction is kept, so a denial can be told from an assertion)."""
    root = next((t for t in doc if t.dep_ == "ROOT"), None)
    if root is None or root.lemma_.lower() != "be":
        return doc
    preds = [c for c in root.children if c.dep_ in ("acomp", "attr") or (c.dep_ == "conj" and c.pos_ in ("ADJ", "NOUN"))]
    if len(preds) != 2 or preds[0].dep_ == "conj":
        return doc
    first, second = preds
    cc = [t for t in doc[first.i + 1:second.i] if t.dep_ == "cc" and t.head.i in (root.i, first.i, second.i)]
    if not cc:
        return doc
    heads, labels, tags, pos, lemmas = _arrays(doc)
    heads[second.i], labels[second.i] = first.i, "conj"
    heads[cc[-1].i] = first.i
    return _rebuilt(doc, doc, heads, labels, tags, pos, lemmas)


def _relabel_wh_determiners(doc, lex: Lexicon):
    """ "which humans do you know?", "which mug is white": spaCy hangs a lower-case "which" elsewhere (the verb's
    object, a preposition's) beside the noun; the wh-word is the noun's determiner, and the noun is the asked
    object when the verb has another subject ("you"), else the subject."""
    words = [t for t in doc if not t.is_punct]
    if len(words) < 3:
        return doc
    wh, noun = words[0], words[1]
    if wh.lower_ not in lex.wh_words or wh.tag_ != "WDT" or wh.dep_ == "det" or noun.pos_ not in ("NOUN", "PROPN"):
        return doc
    verb = noun.head
    if noun.dep_ != "nsubj" or wh.head.i == noun.i:
        return doc                  # (the wh-word may hang anywhere: "which/pobj mug is next to the kettle")
    heads, labels, tags, pos, lemmas = _arrays(doc)
    heads[wh.i], labels[wh.i], pos[wh.i] = noun.i, "det", "DET"
    if any(c.dep_ == "nsubj" and c.i > noun.i for c in verb.children):
        labels[noun.i] = "dobj" if wh.dep_ in ("dep", "pobj", "nsubj") else wh.dep_
    return _rebuilt(doc, doc, heads, labels, tags, pos, lemmas)


def _relabel_wh_relatives(doc):
    """ "What is on the plate that is not white?": a relative clause spaCy hangs on the wh-word belongs to the
    noun just before its relative pronoun."""
    heads, labels, tags, pos, lemmas = _arrays(doc)
    changed = False
    for t in doc:
        if t.dep_ != "relcl" or t.head.tag_ not in ("WP", "WDT"):
            continue
        first = min(t.subtree, key=lambda x: x.i)
        prev = doc[first.i - 1] if first.i > 0 else None
        if prev is not None and prev.pos_ in ("NOUN", "PROPN") and prev.i > t.head.i:
            heads[t.i] = prev.i
            changed = True
    return _rebuilt(doc, doc, heads, labels, tags, pos, lemmas) if changed else doc


_PREDICATE_DEPS = {"acomp", "attr", "prep", "advmod", "oprd", "dobj", "npadvmod"}


def _relabel_progressive_questions(doc, nlp, lex: Lexicon):
    """ "What is Tom pointing at?", "Is the robot holding the cup?": the subject read as a compound of the
    "-ing" word (or the "-ing" word as a noun or a participle of the subject); it is the progressive verb."""

    words = [t for t in doc if not t.is_punct]
    k = next((i for i, t in enumerate(words[:4]) if t.lemma_.lower() == "be" and t.pos_ == "AUX"), None)
    if k is None or len(words) < k + 3 or (k and (words[0].lower_ not in lex.wh_words or any(
            t.pos_ in ("VERB", "AUX") for t in words[:k]))):
        return doc
    be, wh = words[k], set(t.i for t in words[:k])
    cands = [t for t in words[k + 1:] if t.lower_.endswith("ing") and t.pos_ in ("NOUN", "VERB") and t.is_alpha]
    if not cands:
        return doc
    g = cands[0]
    compounds = [c for c in g.children if c.dep_ == "compound" and c.i == g.i - 1 and c.pos_ in ("NOUN", "PROPN")]
    if compounds and not any(c.dep_ in ("nsubj", "nsubjpass") for c in g.children):
        subject = compounds[0]          # "Tom pointing", "the robot pointing"
    elif g.dep_ == "acl" and g.tag_ == "VBG" and g.head.dep_ == "nsubj" and g.head.head.i == be.i \
            and g.head.i < g.i:
        subject = g.head                # "the robot (holding the cup)"
    else:
        return doc
    name = subject.pos_ == "PROPN" and not any(c.dep_ == "det" for c in g.children)      # "Tom", not "the Jido"
    if g.tag_ != "VBG" and not name and not any(c.dep_ in ("prep", "dobj") for c in g.children):
        return doc                      # a noun with no verb-like complement: "Where is the office building?"
    if g.dep_ == "ROOT" and g.pos_ == "VERB" and be.head.i == g.i and subject.dep_ == "compound":
        pass                            # only the subject is wrong ("What is Tom pointing at?")
    elif be.dep_ != "ROOT" and be.head.i != g.i:
        return doc
    # a copula with its own predicate is no progressive ("Is the building tall?")
    if any(c.dep_ in _PREDICATE_DEPS and c.i not in wh and c.i not in (g.i, subject.i)
           for c in be.children):
        return doc
    heads, labels, tags, pos, lemmas = _arrays(doc)
    heads[g.i], labels[g.i], tags[g.i], pos[g.i] = g.i, "ROOT", "VBG", "VERB"
    heads[subject.i], labels[subject.i] = g.i, "nsubj"
    for c in g.children:
        if c.i < subject.i:             # "the" of "the robot pointing"
            heads[c.i] = subject.i
    for c in be.children:
        if c.i != subject.i:
            heads[c.i] = g.i
    heads[be.i], labels[be.i] = g.i, "aux"
    stranded = next((c for c in g.children if c.dep_ == "prep" and c.i > g.i
                     and not any(o.dep_ == "pobj" for o in c.children)), None)
    for c in be.children:
        if c.i in wh:
            if stranded is not None and c.tag_ in ("WP", "WDT", "NN", "NNS"):
                heads[c.i], labels[c.i] = stranded.i, "pobj"     # "What is Tom pointing at?"
            elif c.tag_ == "WP" or c.pos_ == "NOUN":
                labels[c.i] = "dobj"                             # "What is Tom holding?"
    new = _rebuilt(doc, None, heads, labels, tags, pos, lemmas)
    if new is None:
        return doc
    if g.pos_ != "VERB":
        if nlp is None or not nlp.has_pipe("lemmatizer"):
            return doc
        lemma = nlp.get_pipe("lemmatizer").rule_lemmatize(new[g.i])
        if not lemma:
            return doc
        new[g.i].lemma_ = lemma[0]
    if new[g.i].lemma_.lower() not in word_index("verb"):
        return doc
    return new


def _relabel_predicate_nouns(doc, lex: Lexicon):
    """ "Mugs are tableware.": a predicate word tagged JJ that English knows only as a noun is a noun."""

    found = [t for t in doc if t.dep_ == "acomp" and t.tag_ == "JJ" and t.head.lemma_.lower() == "be"
             and t.is_alpha and not any(not c.is_punct for c in t.children)]
    found = [t for t in found if t.lower_ in word_index("noun") and t.lower_ not in word_index("adj")
             and t.lower_ not in lex.compound_adjectives]
    if not found:
        return doc
    heads, labels, tags, pos, lemmas = _arrays(doc)
    for t in found:
        labels[t.i], tags[t.i], pos[t.i], lemmas[t.i] = "attr", "NN", "NOUN", t.lower_
    return _rebuilt(doc, doc, heads, labels, tags, pos, lemmas)


# ------------------------------------------------------------------ lists and compounds
_NOUN_TAGS = ("NN", "NNS")
_ON_THE_VERB = ("npadvmod", "conj", "dobj")     # how spaCy may hang the second item of an object list


def _relabel_split_lists(doc):
    """ "Put a fork, a spoon and a knife on the tray", "Get me a wrench, a jack and a torch": spaCy hangs
    "a spoon" on the verb (npadvmod, a noun conjunct of the verb, a second object) with "a knife" its
    conjunct; after an object and a comma, such a group is the next item of the object list."""
    found = []
    for t in doc:
        on_verb = t.dep_ in _ON_THE_VERB and t.head.pos_ in ("VERB", "AUX")
        if not (on_verb or t.dep_ == "appos") or t.pos_ not in ("NOUN", "PROPN") or t.i < 2:
            continue
        comma = doc[t.left_edge.i - 1] if t.left_edge.i > 0 else None
        if comma is None or comma.text != ",":
            continue
        prev = doc[comma.i - 1]
        obj = next((o for o in t.head.children if o.dep_ in ("dobj", "pobj") and o.right_edge.i == prev.i
                    and o.i < t.i), None) if on_verb else (
            t.head if t.head.dep_ in ("dobj", "pobj", "nsubj", "nsubjpass") else None)   # "Anna, Tom and you"
        listed = any(c.dep_ == "cc" for c in t.children) and any(c.dep_ == "conj" for c in t.children)
        # "Mary, Jane and I": the apposition before the last item of its head's list is an item too
        later = t.dep_ == "appos" and any(c.dep_ == "cc" and c.i > t.i for c in t.head.children) and any(
            c.dep_ == "conj" and c.i > t.i for c in t.head.children)
        if obj is None or not (listed or later):
            continue
        found.append((t, obj, comma))
    if not found:
        return doc
    heads, deps, tags, pos, lemmas = _arrays(doc)
    for t, obj, comma in found:
        heads[t.i], deps[t.i] = obj.i, "conj"
        heads[comma.i] = obj.i
    return _rebuilt(doc, doc, heads, deps, tags, pos, lemmas)


def _relabel_addressed_lists(doc, lex: Lexicon):
    """ "Nadia, you and Ivan will guard the gate": spaCy lists the name with the subjects. Right after one
    name and its comma, "you" is the one just named, so the name is the addressee and "you and Ivan" the
    subject; "Anna, Tom and you will cook" stays a list of three ("you" comes last, after a third person)."""
    words = [t for t in doc if not t.is_space]
    if len(words) < 5 or words[1].text != ",":
        return doc
    name, you = words[0], words[2]
    if name.pos_ != "PROPN" or name.dep_ not in ("nsubj", "nsubjpass") or name.head.pos_ not in ("VERB", "AUX") \
            or you.lower_ not in lex.hearer_pronouns:
        return doc
    listed = you.dep_ == "conj" and you.head.i == name.i
    if not (listed or (you.dep_ == name.dep_ and you.head.i == name.head.i)):    # "Sam, you and the kids are"
        return doc
    heads, deps, tags, pos, lemmas = _arrays(doc)
    heads[you.i], deps[you.i] = name.head.i, name.dep_
    heads[name.i], deps[name.i] = name.head.i, "npadvmod"
    for c in name.children:
        if c.i > you.i:
            heads[c.i] = you.i          # "and Ivan" follows "you"
    return _rebuilt(doc, doc, heads, deps, tags, pos, lemmas)


def _relabel_split_compounds(doc):
    """ "Move the shoe rack", "Leave the car key": two nouns read as two objects (the second maybe tagged
    as a verb) are one compound noun headed by the last one: "the shoe rack"."""
    found = []
    toks = list(doc)
    for t, n in zip(toks, toks[1:]):
        if t.dep_ not in ("dobj", "attr", "nsubj") or t.tag_ != "NN" or n.head.i != t.head.i or not n.is_lower:
            continue
        if n.dep_ not in ("dobj", "oprd", "attr", "npadvmod") or n.pos_ not in ("NOUN", "VERB"):
            continue
        if any(c.dep_ in ("det", "poss", "amod", "nummod") for c in n.children) or t.right_edge.i != t.i:
            continue
        noun = n.lower_ in word_index("noun") or (n.tag_ == "VBZ" and noun_singular(n.lower_))
        if noun and n.tag_ in _NOUN_TAGS + ("VB", "VBP", "VBZ"):
            found.append((t, n))
    if not found:
        return doc
    heads, deps, tags, pos, lemmas = _arrays(doc)
    for t, n in found:
        for c in t.children:
            heads[c.i] = n.i
        heads[t.i], deps[n.i], deps[t.i] = n.i, deps[t.i], "compound"
        if n.pos_ == "VERB":
            plural = n.tag_ == "VBZ"
            tags[n.i], pos[n.i] = ("NNS" if plural else "NN"), "NOUN"
            lemmas[n.i] = (noun_singular(n.lower_) if plural else None) or n.lower_
    return _rebuilt(doc, doc, heads, deps, tags, pos, lemmas)


# ------------------------------------------------------------------ words of time, irregular pasts
_TIME_ENTITIES = ("DATE", "TIME")


def _split_time_compounds(doc):
    """ "The courier will deliver the parcel tomorrow": spaCy makes the time word the head of a compound
    noun ("the parcel tomorrow"). A date or a time (as the model's entity recogniser reads the sentence) is
    an adverb of the verb, never part of a group: the noun before it heads the group again. Only a compound
    head that English also uses as an adverb is asked about, so the recogniser runs on few sentences."""
    found = [t for t in doc if t.pos_ == "NOUN" and t.i > 0 and t.head.i != t.i and t.head.pos_ in ("VERB", "AUX")
             and t.dep_ in ("dobj", "attr", "oprd") and t.lower_ in word_index("adv")
             and doc[t.i - 1].dep_ == "compound" and doc[t.i - 1].head.i == t.i
             and doc[t.i - 1].pos_ in ("NOUN", "PROPN")]
    if not found:
        return doc
    load_entities()(doc)
    times = {t.i for e in doc.ents if e.label_ in _TIME_ENTITIES for t in e}
    found = [t for t in found if t.i in times and t.i - 1 not in times]
    if not found:
        return doc
    heads, deps, tags, pos, lemmas = _arrays(doc)
    for t in found:
        noun = doc[t.i - 1]
        heads[noun.i], deps[noun.i] = t.head.i, t.dep_
        for c in t.children:
            if c.i < noun.i:
                heads[c.i] = noun.i          # "the" of "the parcel", the words of a longer compound
        heads[t.i], deps[t.i] = t.head.i, "npadvmod"
    return _rebuilt(doc, doc, heads, deps, tags, pos, lemmas)


def _relabel_misread_objects(doc):
    """ "Tidy up the shelf, please.", "Haul the blue trailer.": spaCy may read a verb's determined group as an
    adverbial noun after the particle (like "this morning") or as an apposition of the verb; with no object,
    it is the verb's object unless the model's entity recogniser reads it as a date or a time (asked only
    for such sentences)."""
    found = [t for t in doc if t.pos_ == "NOUN" and t.head.pos_ == "VERB" and t.head.i < t.i
             and (t.dep_ == "appos" or (t.dep_ == "npadvmod"
                                        and any(c.dep_ == "prt" and c.i < t.i for c in t.head.children)))
             and not any(c.dep_ in ("dobj", "obj") for c in t.head.children)
             and any(c.dep_ in ("det", "poss") and c.i < t.i for c in t.children)]
    if not found:
        return doc
    load_entities()(doc)
    times = {t.i for e in doc.ents if e.label_ in _TIME_ENTITIES for t in e}
    found = [t for t in found if t.i not in times]
    if not found:
        return doc
    heads, deps, tags, pos, lemmas = _arrays(doc)
    for t in found:
        deps[t.i] = "dobj"
    return _rebuilt(doc, doc, heads, deps, tags, pos, lemmas)


def _clock_times(doc):
    """ "the parade starts at 10 am", "opens at 7 am": spaCy leaves the word after the number of a time
    outside its group (hung on the verb as a punctuation or an object, or as a second object of the
    preposition). When the entity recogniser reads the number and that word as one date or time, the word
    heads the preposition's group with the number as its count, as spaCy parses "at 10 am." itself."""
    found = [(n, doc[n.i + 1]) for n in doc[:-1] if n.like_num and n.dep_ == "pobj" and _outside(doc[n.i + 1], n)]
    if not found:
        return doc
    load_entities()(doc)
    spans = [range(e.start, e.end) for e in doc.ents if e.label_ in _TIME_ENTITIES]
    found = [(n, t) for n, t in found if any(n.i in s and t.i in s for s in spans)]
    if not found:
        return doc
    heads, deps, tags, pos, lemmas = _arrays(doc)
    for n, t in found:
        heads[t.i], deps[t.i], tags[t.i], pos[t.i], lemmas[t.i] = n.head.i, "pobj", "NN", "NOUN", t.lower_
        heads[n.i], deps[n.i] = t.i, "nummod"
    return _rebuilt(doc, doc, heads, deps, tags, pos, lemmas)


def _outside(t, n) -> bool:
    """Is ``t``, the word after the number ``n``, hung outside the number's group ("at 10 am", "at 9 a.m."), and
    no time of its own ("meet me at 5 tomorrow": "tomorrow" is the verb's noun adverb)?"""
    return t.text.replace(".", "").isalpha() and t.head.i != n.i and t.dep_ not in ("ROOT", "npadvmod") \
        and not list(t.children)


def _verbs_read_as_plurals(doc, nlp):
    """ "The ship sails to Lisbon at dawn", "the phone rings at night": in a sentence without any verb, spaCy
    may read a third-person verb after a singular noun as the plural head of a compound noun ("ship sails").
    A group has no time of its own: when a complement of that plural is a date or a time (the entity
    recogniser run on the complement alone, as the whole sentence hides it), the sentence tells an event.
    The plural is then the verb (its singular, which English knows as a verb, is the lemma) and the noun
    before it the subject; "the coffee cups on the table" stays a group."""
    root = next((t for t in doc if t.dep_ == "ROOT"), None) if nlp is not None else None
    if root is None or root.tag_ != "NNS" or not root.is_alpha or root.i == 0 \
            or any(t.pos_ in ("VERB", "AUX") for t in doc):
        return doc
    subject, base = doc[root.i - 1], noun_singular(root.lower_)
    if subject.head.i != root.i or subject.dep_ != "compound" or subject.tag_ not in ("NN", "NNP") \
            or base is None or base not in word_index("verb"):
        return doc
    after = [c for c in root.children if c.i > root.i and c.dep_ in ("prep", "npadvmod")]
    entities = load_entities()
    if not any(e.label_ in _TIME_ENTITIES for c in after for e in entities(nlp.make_doc(_span_text(c))).ents):
        return doc
    heads, deps, tags, pos, lemmas = _arrays(doc)
    tags[root.i], pos[root.i], lemmas[root.i] = "VBZ", "VERB", base
    heads[subject.i], deps[subject.i] = root.i, "nsubj"
    for c in root.children:
        if c.i < subject.i:
            heads[c.i] = subject.i          # "the" of "the ship", the words of a longer compound
    return _rebuilt(doc, doc, heads, deps, tags, pos, lemmas)


def _span_text(tok) -> str:
    """The words of the subtree of ``tok`` as typed."""
    return tok.doc[tok.left_edge.i:tok.right_edge.i + 1].text


def _relabel_split_one(doc):
    """ "give me the orange one", "take the light one": spaCy reads the adjective, which English also has as a
    noun, as one object and "one" as a second; "one" is the group's head, the adjective its modifier."""
    found = [(t, doc[t.i + 1]) for t in doc[:-1] if t.pos_ == "ADJ" and doc[t.i + 1].lower_ == "one"
             and doc[t.i + 1].pos_ == "NUM" and doc[t.i + 1].head.i == t.head.i != t.i
             and doc[t.i + 1].dep_ == t.dep_ and not list(doc[t.i + 1].children)]
    if not found:
        return doc
    heads, deps, tags, pos, lemmas = _arrays(doc)
    for adj, one in found:
        for c in adj.children:
            heads[c.i] = one.i                 # "the" of "the orange"
        heads[adj.i], deps[adj.i] = one.i, "amod"
    return _rebuilt(doc, doc, heads, deps, tags, pos, lemmas)


def _irregular_pasts(doc):
    """ "The two alarms rang at the same moment": an irregular past tagged as a present (VBP) is its own
    lemma; the lemmatizer's exception table knows its base ("ring"), and a form other than the base is a past."""
    found = [t for t in doc if t.pos_ == "VERB" and t.tag_ == "VBP" and t.is_alpha and t.lemma_.lower() == t.lower_
             and t.lower_ not in word_index("verb") and verb_bases(t.lower_)]
    if not found:
        return doc
    heads, deps, tags, pos, lemmas = _arrays(doc)
    for t in found:
        tags[t.i], lemmas[t.i] = "VBD", verb_bases(t.lower_)[0]
    return _rebuilt(doc, doc, heads, deps, tags, pos, lemmas)


# ------------------------------------------------------------------ states
_STATE_DEPS = {"auxpass", "nsubjpass", "neg", "punct", "advmod", "cc", "conj"}


def _adjectival_participles(doc):
    """ "The calculator is broken", "is it broken?": present-tense "be" with a past participle that has no
    agent and no complement says how the thing is, like "is blue": the participle is an adjective (as
    typed, "broken"), the predicate of "be". "The cup was taken by Tom", "the box is moved to the kitchen"
    and "it can be broken" stay passive verbs."""
    found = []
    predicates = []         # "are the windows locked?": spaCy already made the participle the predicate
    for v in doc:
        if v.tag_ != "VBN" or v.pos_ != "VERB":
            continue
        if v.dep_ == "acomp" and v.head.lemma_.lower() == "be" and v.head.tag_ in ("VBZ", "VBP"):
            predicates.append(v)
            continue
        kids = list(v.children)
        be = [c for c in kids if c.dep_ == "auxpass" and c.lemma_.lower() == "be" and c.tag_ in ("VBZ", "VBP")]
        if len(be) != 1 or any(c.dep_ not in _STATE_DEPS or (c.dep_ == "advmod" and c.tag_ == "WRB") for c in kids) \
                or any(c.dep_ == "conj" and (c.pos_ not in ("ADJ", "VERB") or any(
                    k.dep_ not in ("cc", "advmod", "punct") for k in c.children)) for c in kids):
            continue
        found.append((v, be[0]))
    if not found and not predicates:
        return doc
    heads, deps, tags, pos, lemmas = _arrays(doc)
    for v in predicates:
        tags[v.i], pos[v.i], lemmas[v.i] = "JJ", "ADJ", v.lower_
    for v, be in found:
        heads[be.i], deps[be.i] = (v.head.i, v.dep_) if v.head.i != v.i else (be.i, v.dep_)
        heads[v.i], deps[v.i], tags[v.i], pos[v.i], lemmas[v.i] = be.i, "acomp", "JJ", "ADJ", v.lower_
        for c in v.children:
            if c.dep_ in ("nsubjpass", "neg", "punct"):
                heads[c.i] = be.i
                deps[c.i] = "nsubj" if c.dep_ == "nsubjpass" else c.dep_
    return _rebuilt(doc, doc, heads, deps, tags, pos, lemmas)


# ------------------------------------------------------------------ lower-case names and do-support (chat typing)
_OPEN_CLASS = ("PROPN", "NOUN", "VERB", "ADJ", "ADV")


def _english(word: str) -> bool:
    """A word English knows (as a lemma of an open class, an irregular verb form, or a regular plural of a noun)."""
    return any(word in word_index(pos) for pos in ("noun", "verb", "adj", "adv")) or bool(verb_bases(word)) \
        or noun_singular(word) is not None


def _capitalise_unknown_words(doc, nlp, lex: Lexicon):
    """ "does carl know ben?", "what did carl eat?": a lower-case word English does not know is a name typed in
    lower case, which spaCy misreads (a compound, a verb); parse the sentence with it capitalised, as a name."""
    closed = lex.wh_words | lex.articles | lex.possessive_determiners | lex.pronoun_nouns | lex.modals | \
        lex.polite_words | frozenset(lex.indefinite_pronouns) | lex.possessive_pronouns | lex.addressees
    unknown = [t for t in doc if t.is_alpha and t.is_lower and len(t) > 1 and t.pos_ in _OPEN_CLASS
               and t.lower_ not in closed and not _english(t.lower_) and not _english(t.lemma_.lower())]
    if not unknown:
        return doc
    marks = {t.i for t in unknown}
    masked = "".join((t.text.capitalize() if t.i in marks else t.text) + t.whitespace_ for t in doc)
    new = nlp(masked)
    if len(new) != len(doc):
        return doc
    heads, deps, tags, pos, lemmas = _arrays(new)
    for i in marks:
        lemmas[i] = doc[i].text
    # the words as typed (a lower-case name stays lower-case), on the tree of the capitalised one
    return _rebuilt(doc, doc, heads, deps, tags, pos, lemmas)


def _lower_initial_verb(doc, nlp):
    """ "Guide Maria to the dock.", "Escort Tom to the door.", "Tow the red car.": spaCy reads a capitalised
    verb as a name (or the first word of the name after it), and the sentence has no verb. An order is what such a sentence meant when, with
    the first word lower-cased, spaCy reads that word as the root verb in its base form ("Lead" may already
    be tagged a verb, still a compound of the name)."""
    words = [t for t in doc if not t.is_punct]
    first = words[0] if words else None
    if len(words) < 3 or first.i != 0 or not first.is_title or first.pos_ not in ("PROPN", "VERB") \
            or (first.dep_, first.pos_) == ("ROOT", "VERB") or first.lower_ not in word_index("verb") \
            or any(t.pos_ in ("VERB", "AUX") for t in doc[1:]):
        return doc
    new = nlp(first.text.lower() + doc.text[len(first.text):])
    if len(new) != len(doc) or new[0].dep_ != "ROOT" or new[0].tag_ != "VB":
        return doc
    heads, deps, tags, pos, lemmas = _arrays(new)
    return _rebuilt(doc, doc, heads, deps, tags, pos, lemmas)


def _bare_word_subject(doc, lex: Lexicon):
    """ "is marco a librarian", "is olaf a gardener": a lower-case name after the opening "is" and before a
    determiner is the subject, but spaCy reads it as a verb, an attribute or an adjective (and the name "Tom"
    in its place fares no better); the copula is the root, the name its subject, the determined group its
    attribute (a common noun when English knows the word as one, else a name)."""
    words = [t for t in doc if not t.is_punct]
    if len(words) < 4:
        return doc
    be, x, det = words[0], words[1], words[2]
    if be.lemma_.lower() != "be" or be.tag_ not in ("VBZ", "VBP", "VBD") or be.i != 0:
        return doc
    closed = lex.wh_words | lex.articles | lex.possessive_determiners | lex.pronoun_nouns | \
        frozenset(lex.indefinite_pronouns) | lex.possessive_pronouns
    if not x.is_alpha or not (x.is_lower or x.pos_ == "PROPN") or x.lower_ in closed \
            or x.pos_ in ("PRON", "DET", "PART", "ADP") or x.lower_ == "there":
        return doc
    attr = det.head
    if (det.lower_ not in lex.articles and det.lower_ not in lex.possessive_determiners) \
            or attr.i <= det.i or attr.pos_ not in ("NOUN", "PROPN"):
        return doc
    if x.dep_ == "nsubj" and x.head.i == be.i:
        return doc
    heads, deps, tags, pos, lemmas = _arrays(doc)
    for t in doc:
        if t.head.i in (x.i, attr.i) and t.i not in (x.i, attr.i) and t.i != det.i:
            heads[t.i] = be.i                   # what hung on the misread name now hangs on the copula
    heads[be.i], deps[be.i], pos[be.i] = be.i, "ROOT", "AUX"
    heads[x.i], deps[x.i] = be.i, "nsubj"
    heads[attr.i], deps[attr.i] = be.i, "attr"
    known = x.is_lower and x.lower_ in word_index("noun")
    tags[x.i], pos[x.i], lemmas[x.i] = ("NN", "NOUN", x.lower_) if known else ("NNP", "PROPN", x.text)
    return _rebuilt(doc, doc, heads, deps, tags, pos, lemmas)


def _relabel_verb_compounds(doc):
    """ "what did carl eat?": spaCy makes the lower-case name a compound of the verb; a noun compounded to a verb
    that has no subject is its subject."""
    heads, labels, tags, pos, lemmas = _arrays(doc)
    changed = False
    for t in doc:
        v = t.head
        if t.dep_ == "compound" and t.pos_ in ("PROPN", "NOUN") and v.pos_ == "VERB" and t.i < v.i \
                and not any(c.dep_ in ("nsubj", "nsubjpass") for c in v.children):
            labels[t.i] = "nsubj"
            for c in t.children:
                if c.dep_ in ("aux", "auxpass", "neg"):
                    heads[c.i] = v.i            # "did" hung on the name belongs to the verb
            for c in v.children:
                if c.i < t.i and c.dep_ in ("det", "poss", "amod", "nummod"):
                    heads[c.i] = t.i            # "the bus leaves at 9:30": "the" hung on the verb is the noun's
            changed = True
    if not changed:
        return doc
    return _rebuilt(doc, doc, heads, labels, tags, pos, lemmas)


def _relabel_wh_pronoun_determiners(doc):
    """ "Who did Ida give the rake to?": spaCy makes "who" the determiner of the name (and hangs "did" on it),
    or a subject ("who did omar give the pot to", with "omar" a second subject; "who did the nurse show the
    chart to?", with "the nurse" an object of "did"). After "who did", the group before the verb is the
    subject; "who" is the verb's questioned complement, "did" its auxiliary."""
    words = [t for t in doc if not t.is_punct]
    if len(words) < 4 or words[0].tag_ != "WP" or words[0].dep_ not in ("det", "nsubj"):
        return doc
    wh, do = words[0], words[1]
    verb = next((t for t in words[2:] if t.pos_ == "VERB" and t.tag_ == "VB"), None)   # do-support: a base form
    if do.lemma_.lower() != "do" or verb is None or verb.i < 3:
        return doc
    # the subject: the nominal word before the verb that the words after "do" hang on
    noun = next((t for t in reversed(words[2:verb.i]) if t.pos_ in ("NOUN", "PROPN", "PRON")
                 and not (t.head.i > do.i and t.head.i < verb.i)), None)
    if noun is None:
        return doc
    heads, labels, tags, pos, lemmas = _arrays(doc)
    stranded = [c for c in verb.children if c.dep_ in ("prep", "dative") and c.pos_ in ("ADP", "PART")
                and not list(c.children) and c.i > noun.i]
    heads[wh.i], labels[wh.i] = verb.i, "dative" if stranded else "dobj"
    heads[noun.i], labels[noun.i] = verb.i, "nsubj"
    heads[do.i], labels[do.i], pos[do.i] = verb.i, "aux", "AUX"
    for t in doc:
        if t.head.i in (wh.i, do.i) and t.i not in (wh.i, do.i, noun.i, verb.i):
            heads[t.i] = verb.i           # what hung on the misread wh-word or "did" belongs to the verb
    for c in stranded:
        pos[c.i], tags[c.i], labels[c.i] = "ADP", "IN", "prep" if c.dep_ == "dative" and c.lower_ != "to" else c.dep_
    if verb.dep_ != "ROOT":
        heads[verb.i], labels[verb.i] = verb.i, "ROOT"
    return _rebuilt(doc, doc, heads, labels, tags, pos, lemmas)


def _relabel_do_support_nouns(doc):
    """ "what did Ida wash?", "what did Olaf fix?": spaCy reads the verb as a noun ("Ida wash", "Olaf fix"); a
    word with the auxiliary "do" is a verb, and the name before it its subject."""
    heads, labels, tags, pos, lemmas = _arrays(doc)
    changed = False
    words = [t for t in doc if not t.is_punct]
    do = words[1] if len(words) == 4 and words[0].tag_ in ("WP", "WDT") else None
    if do is not None and do.dep_ == "ROOT" and do.lemma_.lower() == "do" and words[3].head.i == do.i \
            and words[3].pos_ == "NOUN" and words[2].head.i == words[3].i:
        # "what did Ida prune?": "did" the root, "Ida prune" its subject; the last word is the verb
        verb = words[3]
        for t in doc:
            if t.head.i == do.i and t.i != verb.i:
                heads[t.i] = verb.i
        heads[verb.i], labels[verb.i] = verb.i, "ROOT"
        heads[do.i], labels[do.i], pos[do.i] = verb.i, "aux", "AUX"
        labels[words[0].i] = "dobj"
        tags[verb.i], pos[verb.i], lemmas[verb.i] = "VB", "VERB", verb.lower_
        labels[words[2].i] = "nsubj"
        changed = True
    for t in doc:
        if t.pos_ not in ("NOUN", "ADJ") or not any(c.dep_ == "aux" and c.lemma_.lower() == "do"
                                                    for c in t.children):
            continue
        subject = next((c for c in t.children if c.dep_ in ("compound", "amod", "nmod") and c.i < t.i
                        and c.pos_ in ("PROPN", "NOUN", "ADJ")), None)
        if subject is None or any(c.dep_ == "nsubj" for c in t.children):
            continue
        tags[t.i], pos[t.i], lemmas[t.i] = "VB", "VERB", t.lower_
        labels[subject.i] = "nsubj"
        if subject.pos_ == "ADJ":
            tags[subject.i], pos[subject.i] = ("NNP", "PROPN") if subject.text[:1].isupper() else ("NN", "NOUN")
        changed = True
    if not changed:
        return doc
    return _rebuilt(doc, doc, heads, labels, tags, pos, lemmas)


_PREDICATE_DEPS = {"acomp", "attr", "prep", "advmod", "oprd", "dobj", "npadvmod"}


def repair(doc, lex: Lexicon, nlp: Optional[object] = None):
    """The doc with spaCy's known misparses repaired (``nlp`` is needed for surrogate parses)."""
    if nlp is not None:
        doc = _misread_names(_protect_names(_capitalise_unknown_words(doc, nlp, lex), nlp, lex), nlp, lex)
        doc = _lower_initial_verb(doc, nlp)
        doc = _surrogate_verbs(doc, nlp, lex)
        doc = _retag_one_word(doc, nlp)
    doc = _adjectival_participles(_irregular_pasts(doc))
    doc = _relabel_wh_determiners(_relabel_wh_relatives(_relabel_noun_roots(doc, lex)), lex)
    doc = _relabel_copula_contrasts(doc)
    doc = _relabel_question_subjects(_relabel_possessed_directions(_relabel_dative_compounds(doc, lex), lex), lex)
    doc = _relabel_progressive_questions(doc, nlp, lex)
    doc = _clock_times(_split_time_compounds(_relabel_split_compounds(_relabel_split_lists(doc))))
    doc = _relabel_split_one(_relabel_misread_objects(_relabel_addressed_lists(doc, lex)))
    doc = _verbs_read_as_plurals(doc, nlp)
    doc = _relabel_verb_compounds(_relabel_do_support_nouns(_bare_word_subject(doc, lex)))
    doc = _relabel_wh_pronoun_determiners(doc)
    return _relabel_predicate_nouns(_relabel_copula_questions(doc, lex), lex)
