"""The parser: English text to ``Sentence`` structures (thesis 5.2, figure 5.3).

``parse(text) -> ParseResult`` never raises and is bounded in time. Stages:

1. ``preprocess.py``: Unicode and control characters, sentence splitting,
   contractions and chat spellings ("dont", "whats", "pls"), numbers in words,
   repeated punctuation, shouted words; bounded to ``MAX_CHARS`` characters,
   ``MAX_SENTENCES`` sentences and ``MAX_WORDS`` words per sentence
   (``ParseResult.truncated`` says when input was cut).
2. spaCy (``dialogs.nlp.load_nlp``) parses each sentence; ``repair.py`` fixes
   its known misparses (copula questions, "like" read as a preposition, progressive
   questions, nouns tagged as adjectives, one-word fragments, list items and
   compound nouns split from their list or head, names read as adverbs or verbs,
   irregular pasts read as presents, a time word heading a compound, participles
   of a state) and keeps ids and names ("bottle_2", "jido-e", "Lord of the
   Robots") one proper noun. A repaired tree spaCy refuses is dropped with a
   warning; any other error in a rule is logged with its traceback and the
   sentence kept as ``unknown``.
3. ``analysis.py``: sentence-level rules (social turns, "so"/"well" starts,
   vocatives, tag questions, sentence type, w-question aim, fragments);
   ``build.py``: nominal and verbal groups. Word lists live in ``data/*.yaml``.

Conventions where the spec leaves a choice (the JSON is ``shared/spec/parse-format.md``):

- The questioned slot of a w-question stays empty: "What is in the box?" has no
  subject; "which"/"whose" stay as the determiner of their group ("which box").
  "What colour is X", "What is the colour of X", "What is its colour" all give
  aim ``color`` with X (or "it") as subject.
- A reduced relative ("the bottle on the table") is a relative SENTENCE with
  verb ``be``, the prepositional complement, no subject and no conjunction; a
  full relative has its relative pronoun as ``conjunction`` and leaves the
  relative pronoun's slot empty.
- "there is X on Y": X is the subject, ``on Y`` an indirect complement of ``be``.
- A fragment is a sentence with an extra ``fragment`` key: ``nominal`` ("the
  green one": the group is the subject), ``adjectival`` ("blue": a noun-less
  subject group), ``prepositional`` ("on the table") and ``adverbial``
  ("here"), the latter two with verb ``be``. Its type is ``statement`` (or a
  question type when it ends with "?" or starts with a wh-word).
- "Yes, give me the bottle" gives two sentences (``agreement``, ``imperative``),
  "Yes, of course" one (a social word and a social phrase of the same kind; "no,
  not that one" stays two: the phrase points at something);
  a start word stays in its sentence ("so I need to leave", "Well, could you open
  the door." are one sentence each; the start word is only in ``text``), and is
  a ``start`` sentence alone ("so"); "And where is..." keeps ``and`` as the
  sentence's ``conjunction``; run-on clauses become sentences. A wh-word that opens
  a subordinate clause before the main one makes no w-question ("When Ann
  arrived, we were eating."); one inside a clause ending with "?" does ("The top
  of what?"); "What a mess!" is an ``exclamation``.
- "Patrick and you, give me...": the vocative is the first group; an imperative
  addressed to several groups lists them all as its subject. "Anna, Tom and you
  will cook" is a subject list, but "Nadia, you and Ivan will guard the gate" (a
  name, its comma, then a subject list that opens with "you": the one just named)
  has the vocative Nadia and the subject "you and Ivan"; "Nico, I need your help" (a clause with its own
  subject after the comma), "captain raise the sails", "waiter, bring me ...",
  "Please Mia, close ...", "Robot please fetch ..." and "Tell me a story, grandma"
  have a vocative; a capitalised word English does not know is a name ("Tiko bring
  me ..."); a word English also uses as an adverb is none ("Today, bring me ..."),
  unless spaCy reads it as the noun subject of a base form ("bolt bring me ...");
  "Robot guide Lena to the yard" (spaCy: one noun "robot guide") is the vocative
  and an order. A name without comma closing a complete order is a vocative
  ("please sweep the stage Mila", "follow me Tom"), but not the object ("follow
  Tom"), nor after a verb of giving, where it may be the recipient ("give the cup
  Mila"), or of naming ("name the cat Tom"), nor a date ("clean it Monday").
- Coordination: an adjective list joined by "and" is one adjective-only group
  ("the mug is red, big and heavy"); "or" gives one group per adjective.
  Coordinated ordinals, numbers or "or"-adjectives before one noun give one group
  each, with that noun ("the second and fifth box", "three or four chairs", "the
  green or blue mug"); "a big and heavy box" stays one group.
- Time phrases are one adverb as typed ("tomorrow evening", "two weeks ago"),
  never a direct object nor the head of a compound ("deliver the parcel tomorrow":
  spaCy's entity recogniser tells the date); with a preposition they are an
  indirect complement of the verb ("at 9 am", "at the same moment", "for a while"),
  the word after the number heading the group ("at 10 am": noun ``am``, number 10;
  "9:30" and "a.m." are one word each). A time complement tells an event: "The
  ship sails to Lisbon at dawn" has the verb ``sail`` (spaCy: the compound noun
  "ship sails"), while "the coffee cups on the table" stays a group.
- A state is no passive: present-tense "be" + a participle with no "by" agent and
  no complement is "be" with an adjective-only group, the participle as typed
  ("the calculator is broken", "is it broken?", like "is blue"); "the cup was taken
  by Tom", "the box is moved to the kitchen" stay passive verbs.
- A word spaCy reads in a part of speech English does not have it in (an adverb
  or a verb no word list knows, a pronoun that is no stop word) is a name when the
  sentence parses with a name in its place ("Raj will wash the van", "pls follow
  raj", "give it to marco", "Milo stop the music").
- A social phrase followed only by adverbs of it is that social turn ("see you
  tomorrow", "thanks again"); so is one of a kind that takes no object with its
  prepositional complement ("Sorry about the noise", "thanks for the coffee").
- A place after the object describes the object when the robot has to find it:
  after a verb of giving, an order verb or in the speaker's present need ("give me
  the bottle on the table", "open the box on the table", "we need the glass in the
  kitchen": a relative of the object). It is the verb's after a verb of placing
  ("put the bottle on the table"), and a source or goal is the verb's after a verb
  with a particle ("pick up the keys from the floor"); after other verbs spaCy's attachment stands
  ("the students finished the exam at the same hour"). A group without determiner after
  the preposition is a time and stays the verb's ("call the plumber at noon").
- A negated fragment ("not the bottle", "no, not that one", "not red") has the
  extra NG key ``negative: true`` (absent otherwise); "not on the table" is a
  negative ``be``.
- Sloppy verbless statements get the copula: "toolbox red" = "the toolbox is
  red", "teacups tableware" = "teacups are tableware".
- Ids and names stay one proper noun as written ("bottle_2", "OBJ002", "jido-e",
  "Lord of the Robots"); a lower-case name after a social phrase is its vocative
  ("thanks jido").
- A stranded preposition is the asked slot, an indirect complement with no group,
  whatever its meaning: "What is the toolbox on?", "What is the book about?", "What
  is Tom pointing at?" (verb ``point``, present progressive, subject Tom).
- "are cats animals?": a copula question needs a predicate, so a compound noun with
  nothing after it is subject + predicate ("are teacups tableware?").
- An article is never a noun: left alone it is the determiner of a noun-less group.
  An emoji right after an article is kept as the noun typed ("give me the 🍌": det
  ``the``, noun ``🍌``); other emoji are dropped.
- Each NG from the parse has the extra key ``text``: its words as typed, with its
  complements and relatives ("lord of the robots", whose complement noun is the
  lemma "robot"), so that names can be looked up as typed. It is not compared.
- "another bottle": det ``another`` plus the adjective ``other``. A phrasal verb
  keeps its particle, as the spec asks ("pick up the cup", "turn the music down":
  verbs ``pick up``, ``turn down``; the particle is no adverb); "go" + a gerund keeps
  the activity (``go hiking``); "please" is dropped.
- Modals: should, could, would, might give the tense ``conditional`` (the spec),
  whatever follows ("could have been"); the others keep the tense of the verb.
"""

from __future__ import annotations

import logging
from typing import TYPE_CHECKING, Iterable, Optional

from dialogs.parser.model import (  # noqa: F401  (public API)
    IndirectComplement, NominalGroup, ParseResult, Sentence, VerbalGroup,
)

if TYPE_CHECKING:
    from dialogs.language.lexicon import Lexicon

__all__ = ["parse", "parse_many", "ParseResult", "Sentence", "NominalGroup", "VerbalGroup",
           "IndirectComplement"]

log = logging.getLogger(__name__)


def parse(text: object, lexicon: Optional["Lexicon"] = None) -> ParseResult:
    """Parse one input (any number of sentences); never raises.

    ``lexicon``: the parser's word lists (``Language.lexicon``); without one the shipped language data
    is loaded for this call (slower: pass it when parsing many inputs)."""
    return parse_many([text], lexicon)[0]


def parse_many(texts: Iterable[object], lexicon: Optional["Lexicon"] = None) -> list[ParseResult]:
    """Parse several inputs, batching the spaCy calls."""
    from dialogs.nlp import load_nlp
    from dialogs.parser.analysis import analyse
    from dialogs.parser.preprocess import preprocess
    from dialogs.parser.repair import repair

    if lexicon is None:
        from dialogs.language import load_language
        lexicon = load_language().lexicon
    lex = lexicon
    nlp = load_nlp()
    prepared = [(t, _preprocess(preprocess, t, lex)) for t in texts]
    pieces = [s for _, p in prepared for s in p.sentences]
    docs = iter(_spacy_docs(nlp, pieces))
    results = []
    for raw, pre in prepared:
        sentences = []
        for piece in pre.sentences:
            doc = next(docs)
            if doc is None:
                sentences.append(Sentence(text=piece, type="unknown"))
                continue
            try:
                sentences.extend(analyse(repair(doc, lex, nlp), lex, reparse=lambda t: repair(nlp(t), lex, nlp)))
            except Exception:  # noqa: BLE001 - a rule bug must not lose the input, but it is logged
                log.exception("parser rule failed on %r", piece)
                sentences.append(Sentence(text=piece, type="unknown"))
        raw_text = raw if isinstance(raw, str) else ("" if raw is None else str(raw))
        if not sentences:   # empty input, only punctuation or symbols
            sentences.append(Sentence(text=pre.text, type="unknown"))
        results.append(ParseResult(input=raw_text, preprocessed=pre.text, sentences=tuple(sentences),
                                   truncated=pre.truncated))
    return results


def _preprocess(preprocess, text: object, lex: "Lexicon"):
    """``preprocess(text)``; a bug there loses only this input (logged), never the batch."""
    try:
        return preprocess(text, lex)
    except Exception:  # noqa: BLE001
        from dialogs.parser.preprocess import Preprocessed
        log.exception("parser preprocessing failed on %r", text)
        return Preprocessed(text="", sentences=())


def _spacy_docs(nlp, pieces: list[str]) -> list:
    """spaCy's docs of the sentences, batched; if the batch fails, one by one (None for a failing one)."""
    if not pieces:
        return []
    try:
        return list(nlp.pipe(pieces))
    except Exception:  # noqa: BLE001
        log.exception("spaCy failed on a batch of %d sentences", len(pieces))
    docs = []
    for piece in pieces:
        try:
            docs.append(nlp(piece))
        except Exception:  # noqa: BLE001
            log.exception("spaCy failed on %r", piece)
            docs.append(None)
    return docs
