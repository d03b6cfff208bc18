"""Odd One Out (thesis 6.2.2, figures 6.5-6.6): the robot asks about the objects it cannot classify.

For each object it perceives but cannot classify (the table they are on is the
setting, not one of them), the robot asks "What is
this white thing on the table?". A known class is learnt at once; a new one is
placed in the taxonomy by yes/no questions walking down from the kinds of the
objects it already knows ("Is it a kind of tableware?", "Is it a kind of
cup?"): the kinds covering most known objects first, a chain of kinds covering
the same objects asked about at its most specific end. The speaker may also
name the kind ("a kind of container"). Once every object is known, the robot
says which one is odd: the one not among the classes all the others share
(common ancestors, algorithm 3.2.1), or, with the ``expected`` option, the
objects of none of the expected classes (the thesis' breakfast table:
Tableware, Food).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional, Sequence

from dialogs.dialogue.answers import is_new_request
from dialogs.document import Outcome, Speech
from dialogs.modes import reading, scene
from dialogs.modes.base import Mode, Outcomes, line
from dialogs.modes.learn import CLASS, lesson
from dialogs.parser.model import Sentence
from dialogs.statements import Statement


@dataclass
class Placement:
    """A new class being placed: under the most specific class said so far, away from the ones refused."""

    cls: str
    own: bool                           # the class of the object asked about ("Is it ...?")
    under: Optional[str] = None         # None: only under "object"
    refused: set = field(default_factory=set)
    kind: Optional[str] = None          # the class the last question asked about
    asked: int = 0


class OddOneOut(Mode):
    """Odd One Out: learn every unknown object, then tell the odd one."""

    name = "odd-one-out"
    options = ("expected",)
    reasks = True

    def __init__(self, spec: Any = None):
        super().__init__(spec)
        self.objects: list[str] = []
        self.skipped: set = set()               # objects the speaker could not tell
        self.obj: Optional[str] = None
        self.placing: Optional[Placement] = None

    def opening(self, s: Any) -> Outcomes:
        if not self._look(s):
            return self._next(s, line("mode_line", words=("odd_none_unknown",)))
        return self._next(s)

    def _look(self, s: Any) -> list[str]:
        """What the robot perceives now (perception may have changed), and which of it is unknown."""
        self.objects = scene.things(s, scene.objects(s, s.robot, s.robot), s.robot)
        return [o for o in self.objects if o not in self.skipped and scene.unknown(s, o, s.robot)]

    def _next(self, s: Any, *before: Outcome) -> Outcomes:
        """Ask about the next unknown object, or, when none is left, say which object is odd."""
        self.placing = None
        queue = self._look(s)
        if queue:
            self.obj = queue[0]
            return self.ask(line("odd_ask_object", ids=(self.obj,)), *before)
        self.obj = None
        said = tuple(before) if before else (line("mode_line", words=("odd_all_known",)),)
        return self.done(*said, self._verdict(s))

    def _then_next(self, s: Any) -> Outcomes:
        return self._next(s)

    # ------------------------------------------------------------ answers
    def consult(self, text: str, sentences: Sequence[Sentence], s: Any) -> Optional[Outcomes]:
        if not self.asking or (sentences and is_new_request(sentences[0])):
            return None                        # the pipeline answers; the question is asked again after it
        data, vocab = s.language.modes, s.language.vocab
        p = self.placing
        if reading.dont_know(text, data):
            if p is not None:
                return self._place(s)
            self.skipped.add(self.obj)
            return (line("mode_line", words=("never_mind",)), self._then_next)
        group = reading.class_group(reading.answer_group(sentences), data)
        known, new = reading.class_named(group, s.k, vocab) if group is not None else (None, None)
        if known is None and new is None and p is not None and p.kind is not None:
            if reading.agrees(sentences, text, vocab):
                p.under = p.kind
                return self._continue(s)
            if reading.disagrees(sentences, text, vocab):
                p.refused.add(p.kind)
                return self._continue(s)
        if known is None and new is None:
            return self.ask(self.asked, line("mode_not_understood"))
        if p is None:
            return self._named(s, known, new)
        if known is not None:
            p.under = known
            return self._place(s)
        # "a kind of computer", a class the robot does not know either: it is placed in turn
        stmts = [Statement(new, CLASS.p, CLASS.o), Statement(p.cls, "rdfs:subClassOf", new)]
        self.placing = Placement(new, own=False)
        return self._continue(s, stmts)

    def _named(self, s: Any, known: Optional[str], new: Optional[str]) -> Outcomes:
        """The object's class, as the speaker named it."""
        obj = self.obj
        if known is not None:
            said = lesson(s, [Statement(obj, "rdf:type", known)], Speech("learnt_object", values=(known,)), (obj,))
            return (said, self._then_next)
        self.placing = Placement(new, own=True)
        return self._continue(s, [Statement(new, CLASS.p, CLASS.o), Statement(obj, "rdf:type", new)])

    def _continue(self, s: Any, stmts: Sequence[Statement] = ()) -> Outcomes:
        """The next yes/no question about the class being placed, or its place (with what to learn first)."""
        p = self.placing
        kind = self._question(s, p) if p.asked < s.language.modes.max_questions else None
        if kind is None and p.asked:
            return self._place(s, stmts)
        p.kind, p.asked = kind, p.asked + 1
        # no known object to compare with: "What is a zorglub?", answered with a class
        question = Speech("odd_ask_kind", values=(p.cls, kind), ids=(self.obj,) if p.own else ()) if kind else \
            Speech("ask_concept", values=(p.cls,))
        if stmts:
            said = lesson(s, list(stmts), question, (self.obj,) if self.obj else ())
            return self.ask(said) if said.kind != "failure" else self._skip(said)
        return self.ask(Outcome("social", question))

    def _place(self, s: Any, stmts: Sequence[Statement] = ()) -> Outcomes:
        """Put the class under the most specific class said (or under "object"), then go on."""
        p = self.placing
        under = p.under or s.language.modes.unclassifying_classes[0]
        said = lesson(s, list(stmts) + [Statement(p.cls, "rdfs:subClassOf", under)],
                      Speech("learnt_kind", values=(p.cls, under)), (self.obj,) if self.obj else ())
        return (said, self._then_next)

    def _skip(self, refused: Outcome) -> Outcomes:
        """What the speaker said cannot be learnt (it contradicts the model): say why, go on."""
        return (refused, self._then_next)

    # ------------------------------------------------------------ the walk down the taxonomy
    def _question(self, s: Any, p: Placement) -> Optional[str]:
        """The kind to ask about next: among those of the known objects below what was said so far, the
        most general ones not refused, most objects covered first; each asked at the deep end of its chain."""
        known = [o for o in self.objects if o != self.obj and not scene.unknown(s, o, s.robot)]
        cover: dict[str, int] = {}
        for o in known:
            for c in _upward(s, o):
                cover[c] = cover.get(c, 0) + 1
        allowed = {c for c in cover if self._open(s, p, c)}
        tops = _most_general(s, allowed)
        if not tops:
            return None
        top = min(tops, key=lambda c: (-cover[c], c))
        return _deep_end(s, top, allowed, cover)

    def _open(self, s: Any, p: Placement, c: str) -> bool:
        """Can the class still be asked about: below what was said, not refused, not under a refused one."""
        supers = set(s.k.superclasses(c))
        if c == p.under or c == p.cls or (p.under is not None and p.under not in supers):
            return False
        return not ({c} | supers) & p.refused

    # ------------------------------------------------------------ the verdict
    def _verdict(self, s: Any) -> Outcome:
        """Which object is odd: of none of the expected classes, or not of the kinds all the others share."""
        known = [o for o in self.objects if not scene.unknown(s, o, s.robot)]
        expected = tuple(self.spec.expected) if self.spec is not None else ()
        if expected:
            odd = [o for o in known if not any(s.k.is_instance_of(o, c, models=[s.robot]) for c in expected)]
            return line("odd_several", ids=tuple(odd)) if odd else line("mode_line", words=("odd_nothing",))
        found = []
        for x in known if len(known) > 2 else ():
            others = [o for o in known if o != x]
            common = scene.shared(s, others, s.robot)
            if common and not any(s.k.is_instance_of(x, c, models=[s.robot]) for c in common):
                found.append((x, common))
        if len(found) == 1:
            x, common = found[0]
            return line("odd_one", ids=(x,), values=tuple(common), each=tuple(known))
        return line("mode_line", words=("odd_nothing",))


def _upward(s: Any, obj: str) -> set:
    """The kinds of a known object and their super-classes, silent ones left out."""
    silent = scene.silent_classes(s)
    out = set()
    for c in scene.kinds(s, obj, s.robot):
        out.add(c)
        out.update(x for x in s.k.superclasses(c) if x not in silent)
    return out


def _most_general(s: Any, classes: set) -> list[str]:
    """The classes of the set no other class of the set is above."""
    return sorted(c for c in classes if not any(d != c and d in s.k.superclasses(c) for d in classes))


def _deep_end(s: Any, top: str, allowed: set, cover: dict) -> str:
    """Down from ``top`` while one allowed class below covers most of its objects: the most specific kind
    of the largest group is asked about first (a "no" leaves the classes above it to ask about)."""
    node = top
    while True:
        below = [c for c in allowed if c != node and node in s.k.superclasses(c)]
        children = _most_general(s, set(below))
        child = min(children, key=lambda c: (-cover[c], c)) if children else None
        if child is None or 2 * cover[child] <= cover[node]:
            return node
        node = child
