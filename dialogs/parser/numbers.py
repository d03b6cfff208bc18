"""Numbers written in words: "twenty two" -> 22, "the thirty thousand twenty eighth" -> 30028th."""

from __future__ import annotations

import re
from typing import Optional

from dialogs.language.lexicon import Lexicon


def ordinal_suffix(n: int) -> str:
    """English suffix of an ordinal number: 1 -> st, 12 -> th, 22 -> nd."""
    if 10 <= n % 100 <= 20:
        return "th"
    return {1: "st", 2: "nd", 3: "rd"}.get(n % 10, "th")


_ORDINAL_DIGITS = re.compile(r"^(\d+)(st|nd|rd|th)$", re.I)


def word_value(word: str, lex: Lexicon) -> Optional[int]:
    """Cardinal value of one word or digit string ("two", "12"), else None."""
    w = word.lower()
    if w.isdigit():
        return int(w)
    return lex.units.get(w, lex.tens.get(w, lex.scales.get(w)))


def ordinal_value(word: str, lex: Lexicon) -> Optional[int]:
    """Ordinal value of "fourth" or "4th", else None."""
    m = _ORDINAL_DIGITS.match(word)
    if m:
        return int(m.group(1))
    return lex.ordinals.get(word.lower())


class _Run:
    """Accumulates one number while words keep forming a well-formed number."""

    def __init__(self) -> None:
        self.total = 0
        self.current = 0
        self.last = ""      # category of the last word: unit, teen, tens, hundred, scale
        self.words = 0
        self.ordinal = False

    def accepts(self, category: str, value: int) -> bool:
        if self.ordinal:
            return False
        if self.words == 0:
            return category != "scale" or False
        last = self.last
        if category in ("unit", "teen"):
            return last in ("tens", "hundred", "scale") and not (last == "tens" and category == "teen")
        if category == "tens":
            return last in ("hundred", "scale")
        if category == "hundred":
            return last in ("unit", "teen", "tens") and self.current < 100
        if category == "scale":
            return last in ("unit", "teen", "tens", "hundred") and (self.current > 0)
        return False

    def add(self, category: str, value: int) -> None:
        if category == "hundred":
            self.current *= 100
        elif category == "scale":
            self.total += self.current * value
            self.current = 0
        else:
            self.current += value
        self.last = category
        self.words += 1

    @property
    def value(self) -> int:
        return self.total + self.current


def _category(word: str, lex: Lexicon) -> Optional[tuple[str, int, bool]]:
    """(category, value, is_ordinal) of a number word."""
    units, tens, scales, ordinals = lex.units, lex.tens, lex.scales, lex.ordinals
    w = word.lower()
    if w in units:
        return ("teen" if units[w] >= 10 else "unit"), units[w], False
    if w in tens:
        return "tens", tens[w], False
    if w == "hundred":
        return "hundred", 100, False
    if w in scales:
        return "scale", scales[w], False
    if w in ordinals:
        v = ordinals[w]
        if v == 100:
            return "hundred", 100, True
        if v >= 1000:
            return "scale", v, True
        cat = "tens" if v >= 20 else ("teen" if v >= 10 else "unit")
        return cat, v, True
    return None


def convert_number_words(words: list[str], lex: Lexicon) -> list[str]:
    """Replace runs of two or more number words by digits ("twenty two" -> "22", "... eighth" -> "28th").

    Single words ("two", "fourth") are left as written; "and" inside a number
    ("one hundred and five") is absorbed.
    """
    out: list[str] = []
    i = 0
    while i < len(words):
        cat = _category(words[i], lex)
        if cat is None:
            out.append(words[i])
            i += 1
            continue
        run = _Run()
        j = i
        while j < len(words):
            w = words[j]
            if w.lower() == "and" and run.words and run.last in ("hundred", "scale") and j + 1 < len(words):
                nxt = _category(words[j + 1], lex)
                if nxt and nxt[0] in ("unit", "teen", "tens"):
                    j += 1
                    continue
            c = _category(w, lex)
            if c is None or not run.accepts(c[0], c[1]):
                break
            run.add(c[0], c[1])
            run.ordinal = c[2]
            j += 1
        if run.words >= 2:
            v = run.value
            out.append(f"{v}{ordinal_suffix(v)}" if run.ordinal else str(v))
            i = j
        else:
            out.append(words[i])
            i += 1
    return out
