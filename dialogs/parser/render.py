"""A readable tree of parsed sentences, in the style of the thesis' figure 5.3."""

from __future__ import annotations

from dialogs.parser.model import NominalGroup, ParseResult, Sentence, VerbalGroup


def ng_text(g: NominalGroup) -> str:
    """ "my nice blue bottle", "the 4th bottle", "(very big) one"."""
    words = [g.det] if g.det else []
    if g.ordinal is not None and (not g.det or str(g.ordinal) not in g.det):
        words.append(f"#{g.ordinal}")
    for adj, advs in g.adjectives:
        words.append(" ".join(list(advs) + [adj]))
    if g.noun:
        words.append(g.noun)
    flags = []
    if g.proper:
        flags.append("proper")
    if g.pronoun:
        flags.append("pronoun")
    if g.negative:
        flags.append("negative")
    if g.quantifier != "one":
        flags.append(f"quantifier {g.quantifier}" + (f" {g.number}" if g.number is not None else ""))
    text = " ".join(words) or "(empty)"
    return text + (f" [{', '.join(flags)}]" if flags else "")


def _ng_lines(g: NominalGroup, depth: int, label: str = "NP") -> list[str]:
    pad = "  " * depth
    conj = f"{g.conjunction} " if g.conjunction else ""
    lines = [f"{pad}{conj}{label}: {ng_text(g)}"]
    for c in g.complements:
        lines += _ng_lines(c, depth + 1, "complement NP")
    for r in g.relatives:
        lines += _sentence_lines(r, depth + 1, "RELATIVE")
    return lines


def _vg_lines(v: VerbalGroup, depth: int, label: str = "VP") -> list[str]:
    pad = "  " * depth
    info = [v.tense]
    if v.modal:
        info.append(f"modal {v.modal}")
    if v.negative:
        info.append("negative")
    if v.passive:
        info.append("passive")
    conj = f"{v.conjunction} " if v.conjunction else ""
    lines = [f"{pad}{conj}{label}: {v.verb} ({', '.join(info)})"]
    if v.adverbs:
        lines.append(f"{pad}  adverbs: {', '.join(v.adverbs)}")
    if v.direct_objects:
        lines.append(f"{pad}  direct objects:")
        for g in v.direct_objects:
            lines += _ng_lines(g, depth + 2)
    for s in v.secondary:
        lines += _vg_lines(s, depth + 2, "secondary VP")
    if v.indirect:
        lines.append(f"{pad}  indirect objects:")
        for ic in v.indirect:
            for g in ic.groups or (NominalGroup(),):
                lines += _ng_lines(g, depth + 2, f"NP ({ic.prep})" if ic.prep else "NP")
    for s in v.subordinates:
        lines += _sentence_lines(s, depth + 1, "SUBSENTENCE")
    return lines


def _sentence_lines(s: Sentence, depth: int, label: str | None = None) -> list[str]:
    pad = "  " * depth
    if label:
        head = f"{pad}{label}" + (f" (aim: {s.conjunction})" if s.conjunction else "")
    else:
        head = f"{pad}>> {s.type.upper().replace('_', ' ')}"
        extras = []
        if s.aim:
            extras.append(f"aim: {s.aim}")
        if s.fragment:
            extras.append(f"fragment: {s.fragment}")
        if s.conjunction:
            extras.append(f"conjunction: {s.conjunction}")
        if extras:
            head += f" ({', '.join(extras)})"
    lines = [head]
    inner = depth + (1 if label else 0)
    if s.vocative:
        lines += _ng_lines(s.vocative, inner, "vocative NP")
    for g in s.subject:
        lines += _ng_lines(g, inner)
    for v in s.verbs:
        lines += _vg_lines(v, inner)
    return lines


def render(result: ParseResult) -> str:
    """The whole result as text: one block per sentence."""
    blocks = []
    for s in result.sentences:
        blocks.append("\n".join(_sentence_lines(s, 0)))
    if not blocks:
        blocks.append(">> (nothing to parse)")
    if result.truncated:
        blocks.append("(input truncated: the parser reads at most the first sentences/characters)")
    return "\n\n".join(blocks)
