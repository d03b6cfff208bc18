"""Rules from one spaCy ``Doc`` (one preprocessed sentence) to ``Sentence`` structures.

spaCy gives tags and dependencies; the rules here read them into the thesis'
grammatical structure (figure 5.3) and repair the parses that matter to us:
vocatives read as subjects, sentence-initial imperatives tagged as nouns,
datives, prepositional attachments of "give me the bottle on the table".

Conventions beyond the spec (also in the module doc of ``dialogs.parser``):
- the questioned slot of a w-question is left empty ("What is in the box?" has
  no subject); "which"/"whose" stay as the determiner of their group;
- a reduced relative ("the bottle on the table") is a relative SENTENCE with
  verb ``be``, the prepositional complement and no conjunction;
- "there is X on Y" has X as subject and ``on Y`` as indirect complement;
- a fragment is a sentence with a ``fragment`` key: nominal ("the green one":
  the group is the subject), adjectival ("blue": a noun-less subject group),
  prepositional ("on the table") and adverbial ("here"): verb ``be``.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Callable, Iterable, Optional

from dialogs.language.lexicon import Lexicon
from dialogs.nlp import word_index
from dialogs.parser.model import IndirectComplement, NominalGroup, Sentence, VerbalGroup
from dialogs.parser.numbers import ordinal_value, word_value
from dialogs.parser.repair import kept_whole, noun_singular

Reparse = Callable[[str], object]   # text -> spaCy Doc

NOMINAL_POS = {"NOUN", "PROPN", "PRON", "NUM", "DET"}
VERB_POS = {"VERB", "AUX"}
SUBJECT_DEPS = {"nsubj", "nsubjpass", "csubj", "csubjpass"}


def _words(tokens: Iterable) -> str:
    return " ".join(t.lower_ for t in tokens if not t.is_punct)


@dataclass
class _Parts:
    """What the words around a head noun give its group, gathered by ``_Builder._modifiers``."""

    det: Optional[str] = None
    predet: Optional[str] = None
    number: Optional[int] = None
    ordinal: Optional[int] = None
    adjectives: list[tuple[str, tuple[str, ...]]] = field(default_factory=list)
    complements: list[NominalGroup] = field(default_factory=list)
    relatives: list[Sentence] = field(default_factory=list)
    compounds: list = field(default_factory=list)
    singular: bool = False      # a plural-looking noun that is a singular word ("atlas")


@dataclass
class _Slots:
    """The complements of one verb as ``_Builder.complements`` gathers them."""

    direct: list[NominalGroup] = field(default_factory=list)
    indirect: list[IndirectComplement] = field(default_factory=list)
    secondary: list[VerbalGroup] = field(default_factory=list)
    adverbs: list[str] = field(default_factory=list)
    subordinates: list[Sentence] = field(default_factory=list)
    extra: list[Sentence] = field(default_factory=list)          # run-on sentences found among them


_NEGATIONS = frozenset({"not", "n't"})    # negate the verb (``_Builder.vg``), never an adverb


class _Builder:
    """Reads one doc; ``skip`` holds token indices that no group or verb may use."""

    def __init__(self, doc, lex: Lexicon, skip: Optional[set[int]] = None):
        self.doc = doc
        self.lex = lex
        self.tokens = list(doc)                       # Token objects are costly to create: make them once
        self.skip: set[int] = set(skip or ())
        self.skip.update(t.i for t in self.tokens if t.is_punct or t.is_space)
        self.detached: set[int] = set()               # prepositions moved elsewhere
        self.moved: dict[int, list] = {}              # head index -> extra prepositions
        self.fragment_start: Optional[int] = None
        self.words = [t.lower_ for t in self.tokens]
        self._multiword: dict[int, Optional[tuple[str, object, list]]] = {}
        self.before: list[Sentence] = []             # run-on clauses that precede the main one
        self.after: list[Sentence] = []              # run-on clauses found inside groups

    # ------------------------------------------------------------------ helpers
    def kids(self, tok, *deps: str) -> list:
        """Children of ``tok`` (in ``deps`` if given), not skipped, not detached."""
        out = [c for c in tok.children if c.i not in self.skip and c.i not in self.detached
               and (not deps or c.dep_ in deps)]
        out.extend(self.moved.get(tok.i, []) if (not deps or "prep" in deps) else [])
        return sorted(out, key=lambda t: t.i)

    def multiword(self, tok) -> Optional[tuple[str, object, list]]:
        """A multi-word preposition starting at ``tok``: (text, last token, span tokens)."""
        i = tok.i
        if i in self._multiword:
            return self._multiword[i]
        found = None
        words = self.words
        for seq in self.lex.multiword_by_first.get(words[i], ()):
            end = i + len(seq)
            if tuple(words[i:end]) == seq:
                span = self.tokens[i:end]
                found = (" ".join(seq), span[-1], span)
                break
        self._multiword[i] = found
        return found

    def prep_phrase(self, tok) -> Optional[tuple[str, list]]:
        """(preposition, object tokens) of a prepositional child, multi-word aware."""
        mw = self.multiword(tok)
        if mw:
            text, last, span = mw
            inside = {t.i for t in span}
            objs = [c for c in last.children if c.dep_ in ("pobj", "dobj", "pcomp") and c.i not in inside]
            if not objs:
                objs = [c for t in span for c in t.children
                        if c.dep_ in ("pobj", "dobj") and c.i not in inside and c.i > last.i]
            if not objs:   # spaCy attached the object elsewhere: take the group right after
                nxt = last.i + 1
                if nxt < len(self.doc):
                    head = self.tokens[nxt]
                    while head.head.i > last.i and head.head.i != head.i and head.head.pos_ not in VERB_POS:
                        head = head.head
                    if head.pos_ in NOMINAL_POS:
                        objs = [head]
            self.skip.update(inside)
            return text, objs
        if tok.dep_ in ("prep", "agent", "dative") or tok.pos_ == "ADP":
            objs = [c for c in tok.children if c.dep_ in ("pobj",) and c.i not in self.skip]
            return tok.lower_, objs
        return None

    def prep_objects(self, tok) -> bool:
        """Does the preposition starting at ``tok`` have an object (not stranded)?"""
        mw = self.multiword(tok)
        last = mw[1] if mw else tok
        return any(c.dep_ == "pobj" for c in last.children)

    def is_spatial(self, tok) -> bool:
        mw = self.multiword(tok)
        text = mw[0] if mw else tok.lower_
        return text in self.lex.spatial_prepositions and (bool(mw) or tok.dep_ == "prep")

    # ------------------------------------------------------------ nominal groups
    def ng_list(self, tok) -> list[NominalGroup]:
        """The group headed by ``tok`` and its coordinated groups, each with its conjunction."""
        first = self.ng(tok)
        groups = self.shared_head(tok, first) if first else []
        # a verb "coordinated" with a noun ("I like tea but hate coffee") is handled with the verbs
        conjuncts = [c for c in tok.conjuncts if c.i > tok.i and c.i not in self.skip and c.pos_ not in VERB_POS]
        ccs = [c for c in self.tokens[tok.i: (conjuncts[-1].i if conjuncts else tok.i) + 1] if c.dep_ == "cc"]
        default = ccs[-1].lower_ if ccs else "and"
        prev = tok
        for c in conjuncts:
            between = [t for t in ccs if prev.i < t.i < c.i]
            g = self.ng(c)
            if g:
                groups.append(replace(g, conjunction=between[-1].lower_ if between else default))
            prev = c
        return groups

    def _modifier_kind(self, tok) -> Optional[str]:
        """ "ordinal", "number" or "adjective" for a pre-nominal modifier, else None."""
        if ordinal_value(tok.text, self.lex) is not None:
            return "ordinal"
        if tok.like_num or tok.pos_ == "NUM":
            return "number" if (word_value(tok.text, self.lex) is not None or _to_int(tok.text) is not None) else None
        if tok.pos_ == "ADJ" or tok.dep_ == "amod" or tok.lower_ in self.lex.compound_adjectives:
            return "adjective"
        return None

    def shared_head(self, n, group: NominalGroup) -> list[NominalGroup]:
        """ "the green or blue mug", "the second and fifth box", "three or four chairs": coordinated
        modifiers before one noun stand for one group each, with that noun.

        Numbers, ordinals and alternatives ("or") are exclusive, so they split; adjectives joined by
        "and" describe one thing ("a big and heavy box") and stay one group."""
        mods = [c for c in n.children if c.i < n.i and c.i not in self.skip
                and c.dep_ in ("amod", "nummod", "compound", "quantmod") and self._modifier_kind(c)]
        for m in mods:
            chain = [m] + [c for c in m.conjuncts if c.i > m.i and c.i < n.i and c.i not in self.skip]
            if len(chain) == 1:
                continue
            kind = self._modifier_kind(m)
            # comma-separated modifiers of the same kind before the chain: "the first, second and fourth"
            for o in sorted((x for x in mods if x.i < m.i and self._modifier_kind(x) == kind), key=lambda t: -t.i):
                if self.words[o.i + 1] == ",":
                    chain.insert(0, o)
            ccs = [t for t in self.tokens[chain[0].i:chain[-1].i + 1] if t.dep_ == "cc"]
            kinds = {self._modifier_kind(c) for c in chain}
            if len(kinds) != 1 or (kind == "adjective" and not any(c.lower_ in ("or", "nor") for c in ccs)):
                continue
            inside = {t.i for t in self.tokens[chain[0].i:chain[-1].i + 1]}
            out, prev = [], None
            for k, c in enumerate(chain):
                g = self._with_modifier(group, chain[0], c, kind)
                text = " ".join(t.text for t in n.subtree if not t.is_punct and (t.i not in inside or t.i == c.i)
                                and t.i not in self.detached)
                conj = None
                if k:
                    between = [t for t in ccs if prev.i < t.i < c.i]
                    conj = between[-1].lower_ if between else ccs[-1].lower_ if ccs else "and"
                out.append(replace(g, conjunction=conj if k else group.conjunction, text=text))
                prev = c
            return out
        return [group]

    def _with_modifier(self, group: NominalGroup, first, tok, kind: str) -> NominalGroup:
        """``group`` (built with the modifier ``first``) with ``tok`` in its place."""
        if kind == "ordinal":
            return replace(group, ordinal=ordinal_value(tok.text, self.lex))
        if kind == "number":
            v = word_value(tok.text, self.lex)
            v = v if v is not None else _to_int(tok.text)
            det = tok.lower_ if group.det == first.lower_ else group.det
            return replace(group, number=v, det=det, quantifier="digit")
        adjs = [a for a in group.adjectives if a[0] not in {c.lower_ for c in first.conjuncts}]
        adjs = [self.adjective(tok) if a[0] == first.lower_ else a for a in adjs]
        return replace(group, adjectives=tuple(adjs))

    def adjective(self, tok) -> tuple[str, tuple[str, ...]]:
        advs = tuple(c.lower_ for c in tok.children if c.dep_ in ("advmod", "npadvmod") and c.i not in self.skip)
        return tok.lower_, advs

    def ng(self, n) -> Optional[NominalGroup]:
        """One nominal group headed by token ``n`` (None if ``n`` is skipped)."""
        if n.i in self.skip:
            return None
        skipped = set(self.skip)       # before this group's relatives skip their relative pronouns
        g = self._modifiers(n)
        noun, proper, pronoun, quantifier = self._head(n, g)
        if quantifier is None:
            quantifier = self._quantifier(n, g, proper)
        negative = any(c.dep_ == "neg" for c in self.kids(n))      # "not the bottle"
        group = NominalGroup(det=g.det, noun=noun, proper=proper, pronoun=pronoun,
                             adjectives=tuple(g.adjectives), quantifier=quantifier, number=g.number,
                             ordinal=g.ordinal, complements=tuple(g.complements), relatives=tuple(g.relatives),
                             negative=negative, text=self.typed(n, skipped))
        if n.dep_ in ("attr", "acomp", "oprd") and n.head.lemma_.lower() == "be" \
                and any(c.dep_ == "case" for c in n.children):
            # "the apron is Sofia's": no head noun, the possessor is its complement
            return NominalGroup(noun=None, quantifier="one", complements=(replace(group, text=n.text),),
                                negative=negative, text=group.text)
        return group

    def _modifiers(self, n) -> "_Parts":
        """The determiners, numbers, adjectives, complements, relatives and compound words of the group of ``n``."""
        lex = self.lex
        g = _Parts()
        for c in self.kids(n):
            dep = c.dep_
            if dep in ("det", "predet") or (dep == "poss" and (c.tag_ in ("PRP$", "WP$") or c.lower_ in lex.possessive_determiners)):
                w = c.lower_
                if dep == "predet" or (g.det and w in ("all", "both")):
                    g.predet = w
                elif g.det is None:
                    g.det = w
                if w == "another":
                    g.adjectives.insert(0, ("other", ()))
            elif dep == "poss":
                g.complements.extend(self.ng_list(c))
            elif dep == "nummod" or (dep in ("amod", "compound", "quantmod") and c.like_num and ordinal_value(c.text, self.lex) is None):
                v = word_value(c.text, self.lex) if word_value(c.text, self.lex) is not None else _to_int(c.text)
                if v is not None:
                    g.number = v
                    g.det = g.det or c.lower_
            elif dep in ("amod", "compound", "advmod", "npadvmod") and self.multiword(c):
                g.relatives.extend(r for r in [self.reduced_relative(c)] if r)
            elif dep == "amod" or (dep == "compound" and (c.pos_ == "ADJ" or c.lower_ in lex.compound_adjectives)
                                   and not g.compounds) or (dep == "acomp"):
                self._adjective_modifier(c, g)
            elif dep == "compound":
                g.compounds.append(c)
                # "the blue flower pot": spaCy hangs the adjective on the first word of the compound noun
                g.adjectives.extend(self.adjective(a) for a in self.kids(c, "amod")
                                    if a.i < c.i and ordinal_value(a.text, self.lex) is None)
            elif dep in ("prep", "relcl", "acl"):
                self._clause_modifier(c, g)
        return g

    def _adjective_modifier(self, c, g: "_Parts") -> None:
        """An adjective before the noun, or a quantity word ("more information") or an ordinal read as one."""
        o = ordinal_value(c.text, self.lex)
        if g.det is None and c.lower_ in self.lex.determiner_quantifiers and not list(c.children):
            g.det = c.lower_              # "more information", "many bottles"
        elif o is not None:
            g.ordinal = o
        else:
            g.adjectives.append(self.adjective(c))
            g.adjectives.extend(self.adjective(a) for a in c.conjuncts if a.i > c.i and a.i not in self.skip)

    def _clause_modifier(self, c, g: "_Parts") -> None:
        """A complement ("of my brother"), a reduced relative ("on the table"), a relative or a participle."""
        dep = c.dep_
        if dep == "prep":
            if c.lower_ == "of" and not self.multiword(c):
                for o in self.kids(c, "pobj"):
                    g.complements.extend(self.ng_list(o))
            else:
                g.relatives.extend(r for r in [self.reduced_relative(c)] if r)
        elif dep == "relcl":
            if self._complete_clause(c):    # "give me the cup I am thirsty": a run-on, not a relative
                self.after.extend(self.run_on(c))
            else:
                g.relatives.append(self.relative(c))
        elif dep == "acl" and c.pos_ in VERB_POS:
            g.relatives.append(self.participle(c))

    def _head(self, n, g: "_Parts") -> tuple[Optional[str], bool, bool, Optional[str]]:
        """The head noun of the group of ``n`` (noun, proper, pronoun, and the quantifier a pronoun brings);
        a number, an ordinal, an adjective or an article heading the group goes into ``g``."""
        lex = self.lex
        proper = pronoun = False
        low = n.lower_
        quantifier = None
        if kept_whole(n):
            proper, noun = True, n.text          # an id or a name kept whole by repair.py ("bottle_2", "jido-e")
        elif low in lex.articles and g.det is None:
            noun, g.det = None, low                # "give me the 🍌": the emoji is dropped, the article stays a determiner
        elif n.pos_ == "PRON" or (n.pos_ == "DET" and n.tag_ != "PDT") or low in lex.indefinite_pronouns \
                or low in lex.possessive_pronouns:
            noun = "I" if n.text == "I" else low
            pronoun = True
            quantifier = lex.indefinite_pronouns.get(low)
        elif (n.pos_ == "PROPN" and n.text[:1].isupper() and not (n.tag_ != "NNP" and self._common_at_start(n))
              and not self._generic_plural_at_start(n)) \
                or (n.pos_ == "NOUN" and n.text[:1].isupper() and not g.compounds
                    and (not self._sentence_initial(n)
                         or (n.lower_ not in word_index("noun") and n.lemma_.lower() not in word_index("noun")))):
            proper, noun = True, self._name(n, g)   # "Jido", "Xavier Brossard", "Jido-E", "Toto" (tagged NN)
        elif n.pos_ == "NUM" or (n.like_num and n.pos_ != "NOUN"):
            noun = self._number(n, g)
            pronoun = noun is not None
        elif n.dep_ == "acomp" and not g.det and not g.compounds and (
                (n.pos_ in VERB_POS and (low in lex.compound_adjectives or low in word_index("adj")))
                or (n.pos_ == "NOUN" and low in lex.compound_adjectives)):
            noun = None                         # "is the cup red?": "red" tagged as a participle or a noun
            g.adjectives.append(self.adjective(n))
        elif n.pos_ in VERB_POS:            # a lone word the tagger took for a verb ("Artifact")
            noun = low
        elif n.pos_ == "NOUN" and g.det is not None and not g.compounds and low in lex.compound_adjectives \
                and low not in lex.direction_words and n.tag_ == "NN":
            noun = None                         # "the red", "the yellow or the green": elliptic groups
            g.adjectives.append(self.adjective(n))
        elif n.pos_ == "ADJ" and n.text[:1].isupper() and n.is_alpha and not self._sentence_initial(n) \
                and self._nominal_slot(n):
            proper, noun = True, n.text         # "She speaks French, German and Italian": names, tagged JJ
        elif n.pos_ == "ADJ" and g.complements and n.dep_ in ("dobj", "pobj", "nsubj", "attr") \
                and low in word_index("noun") and low not in lex.compound_adjectives \
                and low not in lex.direction_words:
            noun = low                          # "bring me Kai's remote": a possessed word is a noun
        elif n.pos_ == "ADJ" or (n.pos_ not in NOMINAL_POS and n.pos_ != "X"):
            o = ordinal_value(n.text, self.lex)
            noun = None
            if o is not None:
                g.ordinal = o
            elif (g.det is not None or g.complements) and low in lex.direction_words:
                noun = low                      # "on the left", "on Lea's left"
            elif low in lex.pronoun_nouns:
                noun, pronoun = low, True
            else:
                g.adjectives.append(self.adjective(n))
        elif n.text[:1].isupper() and n.i == self.fragment_start and not g.compounds and low not in word_index("noun"):
            proper, noun = True, n.text         # "Jido" alone, tagged as a common noun
        else:
            lemma = n.lemma_.lower() if n.pos_ != "PROPN" else (self._generic_plural_at_start(n) or low)
            nouns = word_index("noun")
            if lemma != low and lemma not in nouns and low in nouns:
                lemma, g.singular = low, True      # "atlas" is no plural of "atla": the word as typed
            if g.compounds:   # "video tape", "coffee-cup", "Jido robot": the compound words as written
                noun = "".join(t.text_with_ws if t.pos_ == "PROPN" else t.text_with_ws.lower()
                               for t in self.doc[g.compounds[0].i:n.i]) + lemma
            else:
                noun = lemma
            pronoun = noun in lex.pronoun_nouns
        return noun, proper, pronoun, quantifier

    def _name(self, n, g: "_Parts") -> str:
        """The proper name headed by ``n``, with the capitalised compounds before it ("Xavier Brossard")."""
        start = g.compounds[0].i if g.compounds and all(c.pos_ == "PROPN" or c.text[:1].isupper() for c in g.compounds) else n.i
        if start != n.i:
            noun = self.doc[start:n.i + 1].text
        else:
            noun = " ".join([c.text for c in g.compounds] + [n.text])
        if noun.endswith(".") and n.i == len(self.doc) - 1 and len(noun) > 2:
            noun = noun[:-1]     # "Give me Jido-E.": the tokenizer kept the final dot
        return noun

    def _number(self, n, g: "_Parts") -> Optional[str]:
        """A number heading a group goes into ``g`` (its number or ordinal); "one" is the pronoun it returns."""
        v = word_value(n.text, self.lex) if word_value(n.text, self.lex) is not None else _to_int(n.text)
        o = ordinal_value(n.text, self.lex)
        if o is not None and v is None:
            g.ordinal = o
        elif n.lower_ == "one":
            return "one"
        else:
            g.number = v
            g.det = g.det or n.lower_
        return None

    def _quantifier(self, n, g: "_Parts", proper: bool) -> str:
        """The quantifier of a group from its determiner, number and plural."""
        lex = self.lex
        if g.number is not None:
            return "digit"
        if g.predet in ("all", "both", "every"):
            return "all"
        if g.det in lex.determiner_quantifiers:
            return lex.determiner_quantifiers[g.det]
        if n.tag_ in ("NNS", "NNPS") and not g.singular and not proper and (g.det is None or g.det in ("the", "these", "those")
                                                         or g.det in lex.possessive_determiners):
            return "all"      # generic "cats", or definite plural "the bottles", "my keys"
        return "one"

    def typed(self, n, skipped: set[int]) -> str:
        """The words of the group headed by ``n`` as typed: its subtree without its coordinated groups,
        the prepositions moved to the verb and the words skipped before (vocative, "please", the asked slot)."""
        drop = set(skipped)
        for c in n.children:
            if c.i in self.detached or c.dep_ in ("conj", "cc", "preconj", "appos") \
                    or (c.dep_ == "neg" and c.i < n.i):
                drop.update(t.i for t in c.subtree)
        toks = {t.i: t for t in n.subtree if t.i not in drop and not t.is_punct}
        for p in self.moved.get(n.i, []):
            toks.update((t.i, t) for t in p.subtree if not t.is_punct)
        toks[n.i] = n
        return "".join(toks[i].text_with_ws for i in sorted(toks)).strip()

    def _nominal_slot(self, n) -> bool:
        """Does ``n`` (or the first group of its list) fill a noun's place: object, subject, after a preposition?"""
        while n.dep_ == "conj" and n.head.i != n.i:
            n = n.head
        return n.dep_ in ("dobj", "pobj", "nsubj", "nsubjpass", "dative")

    def _sentence_initial(self, n) -> bool:
        """Is ``n`` the first word of the sentence (or of a clause after a comma, not of a list item)?"""
        if n.dep_ in ("conj", "appos"):
            return False
        prev = [t for t in self.tokens[:n.i] if not t.is_space]
        return not prev or prev[-1].is_punct or all(t.i in self.skip for t in prev)

    def _generic_plural_at_start(self, n) -> Optional[str]:
        """ "Bananas are fruits" with "Bananas" tagged NNPS: a capitalised plural of an English noun
        at the start of the sentence is a generic common noun, not a name; its singular, else None."""
        if n.tag_ != "NNPS" or not self._sentence_initial(n):
            return None
        return noun_singular(n.lower_)

    def _common_at_start(self, n) -> bool:
        """A capitalised first word of a fragment that is an English noun ("Mug", "Bottle.")."""
        if self.fragment_start is None or n.i != self.fragment_start:
            return False
        index = word_index("noun")
        return n.lower_ in index

    def adjective_groups(self, tok) -> list[NominalGroup]:
        """Noun-less groups for a predicative adjective and its coordinated ones.

        A list joined by "and" is one group with all the adjectives ("red, big and heavy"); an
        alternative is one group per adjective, each with its conjunction ("blue or yellow")."""
        negative = any(c.dep_ == "neg" and c.i not in self.skip for c in tok.children)   # "not red"
        others = [a for a in tok.conjuncts if a.i > tok.i and a.i not in self.skip]
        ccs = [t for t in self.tokens[tok.i:(others[-1].i if others else tok.i) + 1] if t.dep_ == "cc"]
        if others and all(c.lower_ == "and" for c in ccs):
            chain = [tok] + others
            text = self.doc[tok.i:chain[-1].i + 1].text
            return [NominalGroup(adjectives=tuple(self.adjective(a) for a in chain), negative=negative, text=text)]
        groups = [NominalGroup(adjectives=(self.adjective(tok),), negative=negative, text=self._adjective_text(tok))]
        prev = tok
        for a in others:
            between = [c for c in ccs if prev.i < c.i < a.i]
            conj = between[-1].lower_ if between else (ccs[-1].lower_ if ccs else "and")
            groups.append(NominalGroup(adjectives=(self.adjective(a),), conjunction=conj,
                                       text=self._adjective_text(a)))
            prev = a
        return groups

    def _adjective_text(self, tok) -> str:
        """An adjective with its adverbs as typed ("very big")."""
        words = [c for c in tok.children if c.dep_ in ("advmod", "npadvmod") and c.i not in self.skip] + [tok]
        return " ".join(t.text for t in sorted(words, key=lambda t: t.i))

    def reduced_relative(self, prep) -> Optional[Sentence]:
        """ "the bottle on the table" -> relative "(which is) on the table"."""
        pp = self.prep_phrase(prep)
        if not pp:
            return None
        text, objs = pp
        groups = tuple(g for o in objs for g in self.ng_list(o))
        vg = VerbalGroup(verb="be", indirect=(IndirectComplement(text, groups),))
        return Sentence(text=_span_text(prep), type="statement", verbs=(vg,))

    def _complete_clause(self, v) -> bool:
        """A "relative" without relative pronoun whose clause lacks no group: "be" with subject and attribute."""
        if any(t.tag_ in ("WDT", "WP", "WP$", "WRB") or t.lower_ == "that" for t in v.subtree if t.i < v.i):
            return False
        kids = {c.dep_ for c in v.children}
        return v.lemma_ == "be" and "nsubj" in kids and bool(kids & {"acomp", "attr"})

    def relative(self, v) -> Sentence:
        """A relative clause; its relative pronoun is the ``conjunction``."""
        rel = next((t for t in v.subtree if t.i < v.i and (t.tag_ in ("WDT", "WP", "WP$", "WRB")
                    or (t.lower_ == "that" and t.dep_ in SUBJECT_DEPS | {"dobj", "pobj", "attr"}))), None)
        if rel is not None:
            self.skip.add(rel.i)
        s = self.clause(v, sub=True)[0]
        return replace(s, conjunction=rel.lower_ if rel is not None else None)

    def participle(self, v) -> Sentence:
        """ "the bottle lying on the table", "the book given to me"."""
        s = self.clause(v, sub=True)[0]
        if s.verbs and v.tag_ == "VBN":
            s = replace(s, verbs=(replace(s.verbs[0], passive=True, tense="present simple"),) + s.verbs[1:])
        elif s.verbs and v.tag_ == "VBG":
            s = replace(s, verbs=(replace(s.verbs[0], tense="present progressive"),) + s.verbs[1:])
        return s

    # -------------------------------------------------------------- verbal groups
    def fix_attachments(self, v) -> None:
        """Move complements between a verb and its object where spaCy chose badly."""
        lex = self.lex
        lemma = v.lemma_.lower()
        objs = [c for c in v.children if c.dep_ in ("dobj", "attr") and c.i not in self.skip]
        verb_preps = [c for c in v.children if c.i not in self.skip and c.dep_ in ("prep", "advmod") and self.is_spatial(c)]
        existential = any(c.dep_ == "expl" for c in v.children)
        self._fix_nested_complements(v, lemma)
        if not objs:
            return
        obj = objs[-1]
        last = [c for c in obj.conjuncts if c.i > obj.i]
        obj = last[-1] if last else obj          # "put a fork, a spoon and a knife on the tray"
        obj_preps = [c for c in obj.children if c.i not in self.skip and c.dep_ in ("prep", "advmod", "amod") and self.is_spatial(c)]
        directional = [c for c in obj.children if c.i not in self.skip and c.dep_ == "prep"
                       and c.lower_ in lex.directional_prepositions and c not in obj_preps]
        if lemma in lex.location_verbs and not verb_preps:
            # "move the shoe rack from the hallway to the attic": the source and the goal are the verb's
            obj_preps += directional
        elif not verb_preps and directional and any(c.dep_ == "prt" and c.lower_ in lex.particles for c in v.children):
            for p in directional:       # "pick up the keys from the floor": a particle makes a verb of motion
                self._move(p, v)
        if (lemma in lex.location_verbs or existential) and not verb_preps and obj_preps:
            for p in sorted(obj_preps, key=lambda t: t.i)[:1 if existential else None]:
                self._move(p, v)
        elif lemma not in lex.location_verbs and not existential and verb_preps:
            p = verb_preps[0]
            place = any(o.dep_ == "pobj" and (o.pos_ != "ADJ" or o.lower_ in lex.direction_words)
                        for o in p.children) or self.multiword(p)
            # not "built the hut on their own", nor "call you at 9 am" (a personal pronoun takes no place)
            if p.i == obj.right_edge.i + 1 and place and obj.tag_ != "PRP" and self._finds_object(v, lemma, obj, p):
                self._move(p, obj)

    def _finds_object(self, v, lemma: str, obj, prep) -> bool:
        """Does a place complement that spaCy hung on ``v``, right after its object ``obj``, tell which object
        is meant? Yes when the robot has to find that object: it is given ("give me the bottle on the
        table"), ordered about ("open the box on the table") or the speaker's present concern ("we need the
        box under the table"), unless it is a time ("call the plumber at noon"). After other verbs spaCy's
        attachment stands ("the students finished the exam at the same hour", "repair the bike in front of
        the garage")."""
        lex = self.lex
        mw = self.multiword(prep)
        objs = [o for o in (mw[1] if mw else prep).children if o.dep_ == "pobj"]
        if objs and all(self._time_word(o, obj) for o in objs):
            return False
        if lemma in lex.dative_verbs or lemma in lex.imperative_verbs:
            return True
        speaker = any(c.dep_ == "nsubj" and c.lower_ in lex.speaker_pronouns for c in v.children)
        auxes = [c for c in v.children if c.dep_ in ("aux", "auxpass") and c.i < v.i]
        return speaker and self.tense_of(v, auxes) in ("present simple", "present progressive", "conditional")

    def _time_word(self, o, obj) -> bool:
        """Is the object ``o`` of a preposition after the verb's object ``obj`` a time, not a located thing?
        A number ("at 8 am") is; so is a singular noun without determiner after an object that has one
        ("the plumber at noon"), while "open box on table" only lacks its articles."""
        if o.pos_ == "NUM":
            return True
        determined = lambda n, deps: any(k.dep_ in deps for k in n.children)  # noqa: E731
        return o.tag_ == "NN" and not determined(o, ("det", "poss")) and determined(obj, ("det", "poss", "nummod")) \
            and o.lower_ not in self.lex.direction_words

    def _fix_nested_complements(self, v, lemma: str) -> None:
        """Complements spaCy hung on the group of another complement of ``v``, that are the verb's:
        the goal after the source of a verb of motion ("walk from the door to the window") and the
        companion ("sit on the sofa with Tom": "with" + a name or a personal pronoun)."""
        lex = self.lex
        mine = {c.lower_ for c in v.children if c.dep_ == "prep"}
        for p in [c for c in v.children if c.dep_ == "prep" and c.i not in self.skip]:
            for o in p.children:
                for q in o.children:
                    if q.dep_ != "prep" or q.lower_ in mine or q.i in self.skip or q.i in self.detached:
                        continue
                    goal = lemma in lex.location_verbs and p.lower_ in lex.directional_prepositions \
                        and q.lower_ in lex.directional_prepositions
                    companion = q.lower_ in lex.comitative_prepositions and any(
                        k.dep_ == "pobj" and (k.tag_ in ("NNP", "PRP")) for k in q.children)
                    if goal or companion:
                        self._move(q, v)
                        mine.add(q.lower_)

    def _move(self, prep, head) -> None:
        """Attach the complement ``prep`` to ``head`` instead of its spaCy head."""
        self.detached.add(prep.i)
        self.moved.setdefault(head.i, []).append(prep)

    def tense_of(self, v, auxes: list) -> str:
        lex = self.lex
        words = [a.lower_ for a in auxes]
        lemmas = [a.lemma_.lower() for a in auxes]
        tag = v.tag_
        if any(w in lex.future_auxiliaries or w == "'ll" for w in words):
            return "future progressive" if tag == "VBG" else "future simple"
        if any(w in lex.conditional_modals for w in words):
            return "conditional"      # should, could, would, might (the spec), whatever follows them
        passive_be = [a for a in auxes if a.dep_ == "auxpass"]
        have = [a for a in auxes if a.lemma_.lower() == "have" and a.dep_ == "aux"]
        be = [a for a in auxes if a.lemma_.lower() == "be" and a.dep_ == "aux"]
        if have and (tag == "VBN" or passive_be or be):
            return "past perfect" if have[0].tag_ == "VBD" else "present perfect"
        if be and tag == "VBG":
            return "past progressive" if be[0].tag_ == "VBD" else "present progressive"
        if passive_be:
            return "past simple" if passive_be[0].tag_ == "VBD" else "present simple"
        if "do" in lemmas:
            do = auxes[lemmas.index("do")]
            return "past simple" if do.tag_ == "VBD" else "present simple"
        if any(w in lex.modals for w in words):
            return "present simple"
        if tag == "VBD" or (tag == "VBN" and not auxes):
            return "past simple"
        if tag == "TO" or any(a.tag_ == "TO" for a in auxes):
            return "infinitive"
        return "present simple"

    def vg(self, v, imperative: bool = False, infinitive: bool = False) -> tuple[VerbalGroup, list[Sentence]]:
        """The verbal group of verb ``v`` (coordinated verbs are handled by ``clause``)."""
        lex = self.lex
        self.fix_attachments(v)
        children = self.kids(v)
        auxes = [c for c in children if c.dep_ in ("aux", "auxpass") and c.i < v.i]
        lemma = v.lemma_.lower() if v.lemma_ else v.lower_
        if v.lower_ in ("'s", "'re", "'m"):
            lemma = "be"
        # "is not jammed", "is the box not open?": spaCy may hang the "not" on the predicate; it negates the verb
        predicate_neg = [n for c in children if c.dep_ == "acomp" for n in c.children if n.dep_ == "neg" and n.i < c.i]
        self.skip.update(n.i for n in predicate_neg)
        negative = bool(predicate_neg) or any(c.dep_ == "neg" for c in children) or any(
            c.dep_ == "neg" for a in auxes for c in a.children) or any(
            c.dep_ == "neg" for a in children if a.dep_ == "advmod" for c in a.children)   # "no longer"
        # "I am going to take it" -> take, future
        going = [c for c in children if c.dep_ == "xcomp" and c.pos_ in VERB_POS and c.tag_ == "VB"]
        if lemma == "go" and v.tag_ == "VBG" and going and any(a.lemma_ == "be" for a in auxes) \
                and not self.kids(v, "dobj", "prep"):
            inner, extra = self.vg(going[0])
            return replace(inner, tense="future simple", negative=inner.negative or negative), extra
        modal = next((a.lower_ for a in auxes if a.lower_ in lex.modals and a.lower_ != "would"), None)
        if modal is None and any(a.lower_ == "would" for a in auxes):
            modal = "would"
        passive = any(c.dep_ == "auxpass" for c in children) or any(c.dep_ == "nsubjpass" for c in v.children)
        if imperative:
            tense = "imperative"
        elif infinitive:
            tense = "infinitive"
        else:
            tense = self.tense_of(v, auxes)
        particles, particle_objects = self.phrasal(v, lemma, children)
        children = [c for c in self.kids(v) if c.i not in self.skip] + particle_objects
        children.extend(self.activity(v, lemma, children, particles))
        children.sort(key=lambda t: t.i)
        vg, extra = self.complements(v, lemma, children, particle_objects)
        verb = " ".join([lemma] + particles)
        return replace(vg, verb=verb, tense=tense, negative=negative, modal=modal, passive=passive), extra

    def phrasal(self, v, lemma: str, children: list) -> tuple[list[str], list]:
        """Particles of a phrasal verb, which the verb keeps ("pick up", "turn the music down", "come back"),
        and the words that hang on them: the object of a particle that spaCy read as a preposition
        ("switch on the light") and a complement of the particle ("go back to the kitchen")."""
        lex = self.lex
        if v.pos_ == "AUX":
            return [], []               # a copula has no particle: "the robot is up"
        prt = [c for c in children if c.dep_ == "prt"]
        particle_objects = []
        for c in children:
            if c.dep_ == "prep" and c.i == v.i + 1 and f"{lemma} {c.lower_}" in lex.phrasal_verbs:
                prt.append(c)
                particle_objects = [o for o in c.children if o.dep_ == "pobj"]
            elif c.dep_ == "advmod" and c.lower_ in lex.particles and c.i > v.i and self._after_verb(v, c):
                prt.append(c)           # "come back", "put the bottle back": spaCy reads the particle as an adverb
            elif c.dep_ == "advmod" and c.i > v.i:       # "put it down there": the particle hangs on "there"
                prt.extend(k for k in c.children if k.dep_ == "advmod" and k.i == c.i - 1
                           and k.lower_ in lex.particles and self._after_verb(v, k) and not list(k.children))
        self.skip.update(p.i for p in prt)
        for p in prt:           # "go back to the kitchen": the particle's complement is the verb's
            self.moved.setdefault(v.i, []).extend(k for k in p.children if k.dep_ == "prep" and k.i not in self.skip)
        return [p.lower_ for p in sorted(prt, key=lambda t: t.i)], particle_objects

    def _after_verb(self, v, tok) -> bool:
        """Is ``tok`` right after verb ``v``, or right after its direct object?"""
        if tok.i == v.i + 1:
            return True
        return any(o.dep_ == "dobj" and o.left_edge.i == v.i + 1 and o.right_edge.i + 1 == tok.i for o in v.children)

    def activity(self, v, lemma: str, children: list, particles: list) -> list:
        """ "go hiking", "went skiing in March": the gerund of an activity joins the verb (it becomes
        "go hiking", added to ``particles``); its complements, returned, are the verb's."""
        if lemma not in self.lex.activity_verbs or particles:
            return []
        gerund = next((c for c in children if c.i > v.i and (
            (c.dep_ in ("xcomp", "advcl", "dobj") and c.tag_ == "VBG"
             and not any(k.dep_ in SUBJECT_DEPS | {"aux", "mark", "dobj"} for k in c.children))
            or (c.dep_ in ("dobj", "xcomp", "npadvmod") and c.tag_ == "NN" and c.lower_.endswith("ing")
                and not list(c.children)))), None)      # "went skiing/NN": the tagger's noun reading
        if gerund is None or any(t.i not in self.skip and t.pos_ not in ("ADV", "PART") for t in self.tokens[v.i + 1:gerund.i]):
            return []
        particles.append(gerund.lower_)
        self.skip.add(gerund.i)
        return [k for k in gerund.children if k.i not in self.skip and k.i not in self.detached]

    def complements(self, v, lemma: str, children: list, particle_objects: list) -> tuple[VerbalGroup, list[Sentence]]:
        """Objects, indirect complements, secondary verbs, adverbs and subordinates of verb ``v``."""
        out = _Slots()
        objects = self._dative_first(lemma, children, out) + particle_objects
        for c in children:
            if not (self._object(c, lemma, objects, out) or self._prepositional(c, out)
                    or self._verbal(v, c, lemma, out)):
                self._adverbial(v, c, out)
        vg = VerbalGroup(verb=lemma, direct_objects=tuple(out.direct), indirect=tuple(out.indirect),
                         secondary=tuple(out.secondary), adverbs=tuple(out.adverbs),
                         subordinates=tuple(out.subordinates))
        return vg, out.extra

    def _dative_first(self, lemma: str, children: list, out: "_Slots") -> list:
        """The direct objects of a verb; "pass me the salt", "tell me where...": an object pronoun first is a
        bare dative, put in ``out``."""
        lex = self.lex
        dobjs = [c for c in children if c.dep_ == "dobj"]
        has_content = len(dobjs) > 1 or any(c.dep_ in ("ccomp", "xcomp") for c in children)
        if dobjs and dobjs[0].lower_ in lex.dative_pronouns and lemma in lex.dative_verbs and (
                has_content or dobjs[0].lower_ in ("me", "us")) and not any(c.dep_ == "dative" for c in children):
            out.indirect.append(IndirectComplement(None, tuple(self.ng_list(dobjs[0]))))
            dobjs = dobjs[1:]
        return dobjs

    def _object(self, c, lemma: str, objects: list, out: "_Slots") -> bool:
        """An object, a dative or a predicate ("is red", "is mine", "turn left"); False if ``c`` is none."""
        lex = self.lex
        dep = c.dep_
        if c in objects or (c.lower_ in lex.possessive_pronouns and dep in ("acomp", "attr", "oprd")):
            out.direct.extend(self.ng_list(c))
        elif dep == "dative":
            if c.pos_ == "ADP":
                pp = self.prep_phrase(c)
                if pp:
                    out.indirect.append(IndirectComplement(pp[0], tuple(g for o in pp[1] for g in self.ng_list(o))))
            else:
                out.indirect.append(IndirectComplement(None, tuple(self.ng_list(c))))
        elif self._prep_like(c):
            return False
        elif dep in ("attr", "oprd") or (dep == "acomp" and c.pos_ != "ADJ"):
            out.direct.extend(self.adjective_groups(c) if c.pos_ == "ADJ" else self.ng_list(c))
        elif dep in ("acomp", "xcomp", "advmod", "npadvmod") and c.pos_ == "ADJ" and not self.multiword(c):
            if c.lower_ in lex.direction_words and (lemma not in lex.linking_verbs or lemma == "turn"):
                out.adverbs.append(c.lower_)
            else:
                out.direct.extend(self.adjective_groups(c))
        else:
            return False
        return True

    def _prep_like(self, c) -> bool:
        """Does ``c`` open a prepositional complement (a preposition, an agent, a multi-word preposition)?"""
        return c.dep_ in ("prep", "agent") or (
            c.dep_ in ("advmod", "npadvmod", "amod", "conj", "acomp", "attr") and bool(self.multiword(c)))

    def _prepositional(self, c, out: "_Slots") -> bool:
        """Prepositional complements, with their coordinated prepositions ("on or under the table"); a
        preposition with a verb and no group opens a subordinate ("before leaving")."""
        if not self._prep_like(c):
            return False
        pps = [c] + [x for x in c.conjuncts if x.i > c.i and (x.pos_ == "ADP" or self.multiword(x))]
        for x in pps[1:]:
            self.skip.add(x.i)
        for pc in pps:
            pp = self.prep_phrase(pc)
            if not pp:
                continue
            prep, objs = pp
            groups = tuple(g for o in objs for g in self.ng_list(o))
            pcomp = [x for x in pc.children if x.dep_ == "pcomp" and x.pos_ in VERB_POS]
            if pcomp and not groups:
                sub = self.clause(pcomp[0], sub=True)[0]
                out.subordinates.append(replace(sub, conjunction=prep))
            else:
                out.indirect.append(IndirectComplement(prep, groups))
        return True

    def _verbal(self, v, c, lemma: str, out: "_Slots") -> bool:
        """Secondary verbs ("want you to give"), subordinate clauses, run-on clauses; an adjective clause."""
        dep = c.dep_
        if dep in ("xcomp", "ccomp") and c.pos_ in VERB_POS and c.tag_ == "VB" and self._is_secondary(c, lemma):
            for s in [s for s in c.children if s.dep_ in SUBJECT_DEPS and s.i not in self.skip]:
                out.direct.extend(self.ng_list(s))
                self.skip.add(s.i)
            sec, sec_extra = self.vg(c, infinitive=True)
            out.secondary.append(sec)
            out.secondary.extend(self._conj_vgs(c, infinitive=True))
            out.extra.extend(sec_extra)
        elif dep in ("ccomp", "advcl", "csubj") and c.pos_ in VERB_POS:
            if self._separate(v, c):
                (self.before if c.i < v.i else out.extra).extend(self.run_on(c))
            else:
                out.subordinates.append(self.subordinate(c))
        elif dep in ("parataxis", "dep") and c.pos_ in VERB_POS:
            out.extra.extend(self.run_on(c))
        elif dep == "advcl" and c.pos_ == "ADJ":
            out.direct.extend(self.adjective_groups(c))
        else:
            return False
        return True

    def _adverbial(self, v, c, out: "_Slots") -> None:
        """Adverbs and time phrases ("as soon as you see Tom" opens a subordinate); a mislabelled object."""
        dep = c.dep_
        if dep in ("advmod", "npadvmod", "prt") and c.lower_ not in self.lex.polite_words | _NEGATIONS:
            if c.tag_ == "WRB" and c.i in self.skip:
                return
            clauses = [x for x in c.children if x.dep_ in ("advcl", "ccomp") and x.pos_ in VERB_POS]
            if clauses:     # "as soon as you see Tom": the adverb is part of the conjunction
                sub = self.subordinate(clauses[0])
                head = " ".join(self.words[c.left_edge.i:c.i + 1])
                out.subordinates.append(replace(sub, conjunction=f"{head} {sub.conjunction or ''}".strip()))
            else:
                out.adverbs.append(self.time_phrase(c) or c.lower_)
        elif dep in ("punct", "dep") and c.pos_ in ("NOUN", "PROPN") and c.i > v.i and not out.direct:
            out.direct.extend(self.ng_list(c))     # "I like tea/punct but...": a mislabelled object

    def time_phrase(self, c) -> Optional[str]:
        """ "tomorrow evening", "last week", "ten days ago": a time phrase is one adverb, as typed."""
        if c.dep_ == "npadvmod" and c.pos_ in ("NOUN", "PROPN") or (
                c.dep_ == "advmod" and any(k.dep_ == "npadvmod" for k in c.children)):
            words = [t for t in c.subtree if not t.is_punct and t.i not in self.skip]
            if len(words) > 1 and words[-1].i - words[0].i == len(words) - 1:
                return " ".join(t.lower_ for t in words)
        return None

    def _is_secondary(self, c, main_lemma: str) -> bool:
        """Base-form complement verb without "that"/"if": "want you to give", "let the man go"."""
        if any(m.dep_ == "mark" for m in c.children):
            return False
        if any(t.tag_ in ("WDT", "WP", "WRB") and t.i < c.i and t.i not in self.skip for t in c.children):
            return False
        has_to = any(a.tag_ == "TO" for a in c.children)
        has_subj = any(s.dep_ in SUBJECT_DEPS for s in c.children)
        return has_to or not has_subj or main_lemma in self.lex.bare_infinitive_verbs or c.dep_ == "xcomp"

    def _separate(self, v, c) -> bool:
        """A run-on clause beside a comma is its own sentence ("give me the banana, I like it")."""
        if c.dep_ not in ("ccomp", "advcl") or any(m.dep_ == "mark" for m in c.children):
            return False
        if any(t.lower_ in self.lex.wh_words for t in c.children if t.i < c.i):
            return False
        if c.i < v.i:   # "give me the banana, I like it": spaCy made "give" a complement of "like"
            right = c.right_edge.i
            return right + 1 < len(self.tokens) and self.words[right + 1] in (",", ";")
        if c.dep_ == "advcl":
            return False
        if v.lemma_ == "be" and c.i > v.i:    # "the bottle is on the table it is red"
            return True
        left = c.left_edge.i
        return left > 0 and self.words[left - 1] in (",", ";") and any(s.dep_ in SUBJECT_DEPS for s in c.children)

    def _conj_vgs(self, v, imperative: bool = False, infinitive: bool = False) -> list[VerbalGroup]:
        out = []
        for c, conj in self._verb_conjuncts(v):
            if not any(s.dep_ in SUBJECT_DEPS for s in c.children):
                g, _ = self.vg(c, imperative=imperative, infinitive=infinitive)
                out.append(replace(g, conjunction=conj))
        return out

    def _verb_conjuncts(self, v) -> list[tuple[object, str]]:
        """Coordinated verbs of ``v`` with their conjunction word."""
        out = []
        prev = v
        objects = [o for o in v.children if o.dep_ in ("dobj", "attr", "pobj")]
        candidates = list(v.conjuncts) + [c for o in objects for c in o.conjuncts if c.pos_ in VERB_POS]
        for c in sorted(set(candidates), key=lambda t: t.i):
            if c.i <= v.i or c.i in self.skip or c.pos_ not in VERB_POS:
                continue
            cc = [t for t in self.tokens[prev.i:c.i] if t.dep_ == "cc"]
            out.append((c, cc[-1].lower_ if cc else "and"))
            prev = c
        return out

    def run_on(self, c) -> list[Sentence]:
        """A clause glued to another without punctuation or with a comma: its own sentence(s)."""
        sentences = self.clause(c)
        first = sentences[0]
        starts = c.left_edge.i == c.i or all(t.i in self.skip or t.dep_ in ("advmod", "cc") for t in self.tokens[c.left_edge.i:c.i])
        if not first.subject and first.verbs and (c.tag_ == "VB" or (starts and c.lower_ in self.lex.imperative_verbs)):
            first = replace(first, type="imperative",
                            verbs=tuple(replace(v, tense="imperative") for v in first.verbs))
        return [first] + sentences[1:]

    def subordinate(self, c) -> Sentence:
        """A subordinate clause with its conjunction: that, if, when, where, because..."""
        marks = [m for m in c.children if m.dep_ == "mark" and m.i < c.i]
        conj = " ".join(m.lower_ for m in marks) or None
        if conj is None:
            wh = next((t for t in c.subtree if t.i < c.i and t.lower_ in self.lex.wh_words
                       and t.i not in self.skip), None)
            if wh is not None:
                conj = wh.lower_
                if not (wh.dep_ in ("det", "poss") and wh.head.pos_ in NOMINAL_POS):
                    self.skip.add(wh.i)
        for m in marks:
            self.skip.add(m.i)
        s = self.clause(c, sub=True)[0]
        return replace(s, conjunction=conj)

    # -------------------------------------------------------------------- clauses
    def subjects(self, v) -> tuple[list[NominalGroup], bool]:
        """Subject groups of ``v`` and whether it is an existential "there is"."""
        subj: list[NominalGroup] = []
        existential = False
        for c in self.kids(v):
            if c.dep_ in ("nsubj", "nsubjpass") and c.lower_ != "there":
                subj.extend(self.ng_list(c))
            elif c.dep_ == "expl" or (c.dep_ == "nsubj" and c.lower_ == "there"):
                existential = True
        if subj:       # "Tom, Jerry and Jido are here": spaCy leaves "Tom" aside
            first = min(c.i for c in v.children if c.dep_ in ("nsubj", "nsubjpass"))
            heads = [c for c in v.children if c.dep_ == "npadvmod" and c.i < first and c.pos_ in ("PROPN", "NOUN")
                     and c.i + 1 < len(self.tokens) and self.words[c.i + 1] == "," and c.i not in self.skip]
            if heads:
                subj[0] = replace(subj[0], conjunction=subj[-1].conjunction or "and")
            subj = [g for c in heads for g in self.ng_list(c)] + subj
            for c in heads:
                self.skip.add(c.i)
        if not subj:   # "Why is the box open?": spaCy hangs the subject on the adjective
            for c in self.kids(v, "acomp", "attr"):
                for s in c.children:
                    if s.dep_ == "nsubj" and s.i not in self.skip:
                        subj.extend(self.ng_list(s))
                        self.skip.add(s.i)
        return subj, existential

    def fix_predicate_of_be(self, v) -> None:
        """ "Is the cup on the table?": spaCy hangs the predicate on the subject; it belongs to "be"."""
        if v.lemma_ != "be" or any(c.dep_ in ("attr", "acomp", "prep", "advmod", "oprd", "dobj")
                                   and c.i not in self.skip for c in v.children):
            return
        subj = [c for c in v.children if c.dep_ == "nsubj" and c.i not in self.skip]
        # "What is the name of the cluster on the table?": the question word is the predicate
        gap = any(c.i in self.skip and c.lower_ in self.lex.wh_words for c in v.children)
        if subj:
            # a stranded preposition is the asked slot whatever its meaning ("What is the book about?")
            preps = [p for p in subj[-1].children if p.dep_ in ("prep", "advmod", "amod") and p.i not in self.skip
                     and p.i not in self.detached and p.i > subj[-1].i
                     and (self.is_spatial(p) or (gap and p.pos_ == "ADP")) and not (gap and self.prep_objects(p))]
            if preps:
                self.detached.add(preps[0].i)
                self.moved.setdefault(v.i, []).append(preps[0])

    def clause(self, v, sub: bool = False, imperative: bool = False) -> list[Sentence]:
        """The sentence headed by verb ``v``; more sentences for coordinated clauses with their own subject."""
        self.fix_predicate_of_be(v)
        subj, existential = self.subjects(v)
        if existential:   # "there is a bottle on the table": the bottle is the subject
            attrs = [c for c in self.kids(v) if c.dep_ in ("attr", "dobj", "nsubj") and c.lower_ != "there"]
            self.fix_attachments_existential(v, attrs)
            subj = [g for a in attrs for g in self.ng_list(a)]
            self.skip.update(a.i for a in attrs)
        first, extra = self.vg(v, imperative=imperative)
        verbs = [first]
        sentences: list[Sentence] = []
        subj_text = {_words(c.subtree) for c in v.children if c.dep_ in SUBJECT_DEPS}
        for c, conj in self._verb_conjuncts(v):
            own = [s for s in c.children if s.dep_ in SUBJECT_DEPS]
            if own and {_words(s.subtree) for s in own} != subj_text:
                for s in self.clause(c):
                    sentences.append(replace(s, conjunction=s.conjunction or conj))
            else:
                for s in own:
                    self.skip.add(s.i)
                g, more = self.vg(c, imperative=imperative)
                verbs.append(replace(g, conjunction=conj))
                extra.extend(more)
        text = _span_text(v)
        s = Sentence(text=text, type="statement", subject=tuple(subj), verbs=tuple(verbs))
        return [s] + sentences + extra

    def fix_attachments_existential(self, v, attrs) -> None:
        for a in attrs:
            for p in a.children:
                if p.dep_ in ("prep", "advmod") and p.i not in self.skip and self.is_spatial(p):
                    self.detached.add(p.i)
                    self.moved.setdefault(v.i, []).append(p)


def _span_text(tok) -> str:
    toks = [t for t in tok.subtree]
    return tok.doc[toks[0].i: toks[-1].i + 1].text if toks else tok.text


def _to_int(text: str) -> Optional[int]:
    t = text.replace(",", "")
    return int(t) if t.isdigit() else None


