"""Text clean-up before spaCy: sentence splitting, contractions, chat typos, numbers in words.

The output is plain English that the statistical parser handles well. It is
bounded: at most ``MAX_CHARS`` characters, ``MAX_SENTENCES`` sentences and
``MAX_WORDS`` words per sentence are kept, and ``truncated`` says when input
was dropped.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass

from dialogs.language.lexicon import Lexicon
from dialogs.parser.numbers import convert_number_words, ordinal_value, word_value

MAX_CHARS = 5000
MAX_SENTENCES = 20
MAX_WORDS = 60


@dataclass(frozen=True)
class Preprocessed:
    """The cleaned text, split in sentences."""

    text: str
    sentences: tuple[str, ...]
    truncated: bool = False


_QUOTES = {"\u2019": "'", "\u2018": "'", "`": "'", "\u00b4": "'", "\u201c": " ", "\u201d": " ", '"': " "}
_DROP = re.compile(r"[*#~^|<>\[\]{}()\\]+")
# a clock time ("9:30") and a dotted abbreviation ("a.m.", "e.g.") are one word each
_WORD = re.compile(r"\d{1,2}:\d{2}(?!\d)|(?<!\w)(?:[A-Za-z]\.){2,}|[\w']+(?:-[\w']+)*|[^\w\s]", re.UNICODE)
_SENT_END = re.compile(r"([.!?;]+)(?=\s|$)")


def _after_article(lex: Lexicon):
    """Text ending with an article ("give me the"): an emoji there is the thing named ("the 🍌")."""
    words = "|".join(re.escape(w) for w in sorted(lex.articles))
    return re.compile(rf"(?:^|[^\w'])(?:{words}) *$", re.I)


def _clean_chars(text: str, lex: Lexicon) -> str:
    """Normalise Unicode, drop control characters, emoji and markup symbols.

    An emoji right after an article is kept as a word ("give me the 🍌"): it is what the speaker named,
    and the article must not be left alone; other emoji are dropped ("I like it 😀")."""
    text = unicodedata.normalize("NFKC", text)
    after_article = _after_article(lex)
    out = []
    for ch in text:
        if ch in _QUOTES:
            out.append(_QUOTES[ch])
            continue
        cat = unicodedata.category(ch)
        if ch in "\n\t":
            out.append("\n" if ch == "\n" else " ")
        elif cat == "So" and after_article.search("".join(out[-8:])):
            out.append(" " + ch + " ")
        elif cat[0] == "C" or cat in ("So", "Sk", "Sm"):
            out.append(" ")
        else:
            out.append(ch)
    return _DROP.sub(" ", "".join(out))


def split_sentences(text: str, lex: Lexicon) -> list[str]:
    """Split on line breaks and on . ! ? ; followed by a space (not after an abbreviation)."""
    abbrevs = lex.abbreviations
    sentences: list[str] = []
    for line in text.split("\n"):
        start = 0
        for m in _SENT_END.finditer(line):
            before = line[start:m.start()].split()
            if m.group(1) == "." and before and before[-1].lower().rstrip(".") in abbrevs:
                continue
            sentences.append(line[start:m.end()])
            start = m.end()
        sentences.append(line[start:])
    return [s.strip() for s in sentences if s.strip()]


def _case(word: str, template: str) -> str:
    """Give ``word`` the capital first letter of ``template``."""
    if template[:1].isupper() and word[:1].islower():
        return word[:1].upper() + word[1:]
    return word


def _expand_word(word: str, next_word: str, t: Lexicon) -> str:
    """Expand one word: contractions, typos; returns possibly several words."""
    low = word.lower()
    if low in t.contractions:
        return _case(t.contractions[low], word)
    if low in t.typos:
        return _case(t.typos[low], word) if t.typos[low] != "I" else "I"
    if "'" not in word:
        return word
    if low.endswith("'s") and len(low) > 2:
        stem = word[:-2]
        if stem.lower() in t.s_is_after:
            verb = "has" if next_word.lower() in t.s_has_after_next else "is"
            return f"{stem} {verb}"
        return word
    if low.endswith("'d") and len(low) > 2:
        verb = "had" if next_word.lower() in t.d_had_before else "would"
        return f"{_expand_word(word[:-2], '', t)} {verb}"
    for suffix, expansion in t.suffixes:
        if low.endswith(suffix) and len(low) > len(suffix):
            stem = word[: -len(suffix)]
            return f"{_expand_word(stem, '', t)}{expansion}"
    return word


def _normalise_case(words: list[str]) -> list[str]:
    """Lower-case shouted words ("WHITE CLUSTER", "GIVE ME"), keep "I" and words with digits."""
    return [w.lower() if len(w) > 1 and w.isalpha() and w.isupper() else w for w in words]


def _clean_sentence(sentence: str, lex: Lexicon) -> str:
    """Words of one sentence, normalised, joined with spaces (punctuation tidied)."""
    words = _WORD.findall(sentence)
    words = _normalise_case(words)
    expanded: list[str] = []
    for i, w in enumerate(words):
        nxt = words[i + 1] if i + 1 < len(words) else ""
        expanded.extend(_expand_word(w, nxt, lex).split())
    # hyphenated numbers: "twenty-two" -> "twenty two"; other hyphenated words stay ("coffee-cup")
    merged: list[str] = []
    for w in expanded:
        parts = w.split("-")
        if len(parts) > 1 and all(word_value(p, lex) is not None or ordinal_value(p, lex) is not None for p in parts):
            merged.extend(parts)
        else:
            merged.append(w)
    words = convert_number_words(merged, lex)
    # stray and repeated punctuation
    out: list[str] = []
    for w in words:
        if not w[0].isalnum() and w[0] not in "'_":
            if w in "-'":
                continue
            if not out:           # leading punctuation
                continue
            if not out[-1][0].isalnum() and out[-1][0] not in "'_":
                if w in ".!?" and out[-1] == ",":
                    out[-1] = w    # "bottle ,." -> "bottle."
                continue           # repeated punctuation: keep the first
        out.append(w)
    while out and out[-1] in (",", ":", "-"):
        out.pop()
    out = _drop_closing_please(out, lex)
    if len(out) > MAX_WORDS:
        out = out[:MAX_WORDS]
    text = " ".join(out)
    return re.sub(r" ([,.!?;:])", r"\1", text).replace(" 's", "'s").replace(" '", "'")


def _drop_closing_please(out: list[str], lex: Lexicon) -> list[str]:
    """A "please" (polite word) that closes the request confuses the tagger ("the left please" read as a
    noun group, "the window please, Ravi" as a compound): drop it at the end of the sentence and before a
    comma; before a trailing name ("the scissors please Greta") a comma stands in its place."""
    end = len(out) - 1 if out and out[-1] in (".", "!", "?") else len(out)
    if end > 1 and out[end - 1].lower() in lex.polite_words:
        del out[end - 1]
        if end - 2 >= 0 and out[end - 2] == ",":
            del out[end - 2]
        end = len(out) - 1 if out and out[-1] in (".", "!", "?") else len(out)
    for k in range(end - 1, 0, -1):
        if out[k].lower() not in lex.polite_words or not out[k - 1][:1].isalnum():
            continue
        after = out[k + 1:end]
        if after and after[0] == ",":
            del out[k]
        elif 0 < len(after) <= 2 and all(w[:1].isupper() and w.isalpha() for w in after):
            out[k] = ","
        break
    return out


def preprocess(text: object, lex: Lexicon) -> Preprocessed:
    """Clean ``text`` and split it into at most ``MAX_SENTENCES`` sentences."""
    raw = text if isinstance(text, str) else ("" if text is None else str(text))
    truncated = len(raw) > MAX_CHARS
    raw = raw[:MAX_CHARS]
    pieces = split_sentences(_clean_chars(raw, lex), lex)
    sentences = []
    for piece in pieces:
        cleaned = _clean_sentence(piece, lex)
        if any(ch.isalnum() for ch in cleaned):
            if len(cleaned.split()) >= MAX_WORDS:
                truncated = True
            sentences.append(cleaned)
    if len(sentences) > MAX_SENTENCES:
        sentences = sentences[:MAX_SENTENCES]
        truncated = True
    return Preprocessed(" ".join(sentences), tuple(sentences), truncated)
