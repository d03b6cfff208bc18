"""The Spy game's questions: which one narrows the candidates down fastest (thesis 6.2.2, figure 6.9).

The KB's discriminants (algorithm 3.2.4, over what the speaker can see) give,
for each property, the candidates' values. Each property offers an
alternative question listing its values ("What colour is it: blue or
yellow?"; an open one when there are too many to list) and a yes/no question
per value ("Is it blue?"). The world is open: a candidate whose value the
robot does not know stays whatever the answer. Every question is scored by
the expected number of questions still needed after it, log2 of the
candidates left, averaged over the candidates (each equally likely to be the
one thought of, each answered truthfully); the lowest wins, an alternative
before a yes/no question, then in the KB's own ranking. Pure functions: no KB,
no English.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Optional, Sequence

TYPE = "rdf:type"
LOCATION = "location"          # every location predicate as one question ("Where is it: on the table or ...?")
OTHER = "other"                # an answer naming none of the values offered ("I don't know", "neither")
IDENTITY = "identity"          # "Is it the table?": a candidate by its name, when nothing else tells them apart

Values = dict[str, tuple]      # candidate -> its values for one property


@dataclass(frozen=True)
class Probe:
    """One question about a property: the values offered (one for a yes/no question) and, for each answer,
    the candidates it leaves."""

    prop: str
    values: tuple
    polar: bool = False
    open: bool = False                         # too many values to list them
    branches: tuple[tuple[object, frozenset], ...] = ()
    cost: float = 0.0                          # expected log2 of the candidates left
    rank: int = 0                              # the property's place in the KB's ranking
    unknown: frozenset = frozenset()           # the candidates whose value the robot does not know

    def left(self, answer: object) -> frozenset:
        """The candidates an answer leaves (a value offered, ``yes``/``no``, or ``OTHER``)."""
        return dict(self.branches).get(answer, frozenset())


def descriptors(discriminants: Sequence[dict], candidates: Sequence[str], speakable: Callable[[str], bool],
                location: Callable[[str], bool]) -> list[tuple[str, Values]]:
    """The properties a question may be about, in the KB's ranking, with each candidate's values; the
    location predicates merged into one (values ``(predicate, place)``)."""
    out: list[tuple[str, Values]] = []
    places: dict[str, list] = {}
    for disc in discriminants:
        prop, values = disc.get("property"), disc.get("values") or {}
        if location(prop):
            for c, vs in values.items():
                places.setdefault(c, []).extend((prop, v) for v in vs)
            if not any(p == LOCATION for p, _ in out):
                out.append((LOCATION, {}))
        elif speakable(prop):
            out.append((prop, {c: tuple(vs) for c, vs in values.items() if c in candidates and vs}))
    return [(p, {c: tuple(dict.fromkeys(v)) for c, v in places.items() if c in candidates} if p == LOCATION else vs)
            for p, vs in out]


def probes(table: Sequence[tuple[str, Values]], candidates: Sequence[str], max_options: int,
           member: Callable[[str, str, object], bool]) -> list[Probe]:
    """Every question the properties allow, scored. ``member(candidate, prop, value)``: would the answer
    ``value`` fit the candidate (for a class: the candidate is an instance of it)?"""
    cands = frozenset(candidates)
    out: list[Probe] = []
    for rank, (prop, values) in enumerate(table):
        offered = tuple(sorted({v for vs in values.values() for v in vs}, key=str))
        if len(offered) < 2 and len(values) == len(cands):
            continue
        unknown = cands - set(values)

        def fits(v: object) -> frozenset:
            return frozenset(c for c in values if member(c, prop, v))
        fit = {v: fits(v) for v in offered}
        branches = {v: fit[v] | unknown for v in offered}
        branches[OTHER] = unknown | frozenset(c for c in values if not any(c in fit[v] for v in offered))
        answer = {c: min((v for v in offered if c in fit[v]), key=lambda v: len(branches[v]), default=OTHER)
                  for c in cands}
        if len(offered) > 1:        # one value: only "Is it ...?" makes sense
            out.append(Probe(prop, offered, open=len(offered) > max_options, branches=tuple(branches.items()),
                             cost=_cost({c: branches[answer[c]] for c in cands}), rank=rank, unknown=unknown))
        for v in offered:
            yes, no = fit[v] | unknown, cands - fit[v]
            out.append(Probe(prop, (v,), polar=True, branches=(("yes", yes), ("no", no)),
                             cost=_cost({c: yes if c in fit[v] else no for c in cands}), rank=rank, unknown=unknown))
    return out


def identity(candidate: str, candidates: Sequence[str]) -> Probe:
    """"Is it the table?" about one candidate."""
    rest = frozenset(candidates) - {candidate}
    return Probe(IDENTITY, (candidate,), polar=True, branches=(("yes", frozenset([candidate])), ("no", rest)),
                 cost=(math.log2(max(len(rest), 1)) * len(rest)) / max(len(candidates), 1))


def _cost(left: dict) -> float:
    """Mean log2 of the candidates each candidate's truthful answer leaves."""
    return sum(math.log2(max(len(b), 1)) for b in left.values()) / max(len(left), 1)


def best(candidates: Sequence[str], options: Sequence[Probe]) -> Optional[Probe]:
    """The question with the fewest questions expected after it; None when none tells any candidate apart."""
    useful = [p for p in options if p.cost < math.log2(max(len(candidates), 1)) - 1e-9]
    if not useful:
        return None
    return min(useful, key=lambda p: (round(p.cost, 9), p.polar, p.rank, p.prop, str(p.values)))
