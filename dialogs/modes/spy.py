"""The Spy game (thesis 6.2.2, figures 6.7-6.9), in both roles.

``SpyGuess``: the speaker thinks of something they can see. Their hint ("It
is a tableware") keeps the candidates it describes, among what they can see
and the robot does not know to be hidden from it; then the robot asks the
question expected to leave the fewest candidates (``probes``, from the KB's
discriminants in the speaker's model) until one is left: "The object is the
blue bottle!". No candidate left: it gives up; candidates nothing tells apart:
the speaker wins.

``SpyAnswer``: the robot thinks of something the speaker can see (the
``secret`` option, else a random one) and answers the speaker's "Is it red?",
"Is it on the table?" from the KB, through the pipeline with "it" standing for
that thing, saying only yes, no or "I don't know" (never what it is); "Is it
the blue bottle?" is a guess; "I give up" makes it tell.
"""

from __future__ import annotations

import random
from dataclasses import replace
from typing import Any, Optional, Sequence

from dialogs import forms
from dialogs.dialogue.answers import Chooser, normalise
from dialogs.document import Outcome, Speech, Unit
from dialogs.modes import probes, reading, scene
from dialogs.modes.base import Mode, Outcomes, line
from dialogs.parser.model import NominalGroup, Sentence
from dialogs.resolution.context import DialogueContext
from dialogs.resolution.nominal import Choice, Resolver, merge_answer
from dialogs.verbalisation.modes import option

BASE = NominalGroup(det="the", noun="thing")     # what an answer ("blue", "the bottle") is merged into


def among(s: Any, group: NominalGroup, cands: Sequence[str]) -> list[str]:
    """The candidates a group designates, grounded without the dialogue's memory (the game is not about
    what was just spoken of: "the bottle" stays ambiguous between two bottles)."""
    chosen, _ = Chooser(s.k, DialogueContext(), s.language.vocab).among(group, list(cands))
    return chosen


def candidates(s: Any) -> list[str]:
    """What the speaker can see and the robot does not know to be hidden from it."""
    hidden = set(scene._found(s, s.language.vocab.hidden_patterns, s.robot, s.robot))
    return [c for c in scene.objects(s, s.speaker) if c not in hidden]


class SpyGuess(Mode):
    """The robot guesses what the speaker thinks of."""

    name = "spy-guess"
    reasks = True

    def __init__(self, spec: Any = None):
        super().__init__(spec)
        self.left: Optional[list[str]] = None     # the candidates; None: no game under way
        self.first: tuple[str, ...] = ()          # the candidates the hint left
        self.visible: tuple[str, ...] = ()        # every candidate of the game (to name the one found)
        self.probe: Optional[probes.Probe] = None
        self.settled: set = set()                 # properties answered (or found useless): not asked about again
        self.claimed: Optional[str] = None
        self.questions = 0
        self.games: list[tuple[int, int, bool]] = []   # (candidates at the start, questions asked, found)

    def opening(self, s: Any) -> Outcomes:
        return (line("mode_line", words=("guess_opening",)),)

    def consult(self, text: str, sentences: Sequence[Sentence], s: Any) -> Optional[Outcomes]:
        vocab = s.language.vocab
        if self.claimed is not None:
            self.claimed = None
            if reading.disagrees(sentences, text, vocab):
                return (line("mode_line", words=("guess_wrong",)),)
            if reading.agrees(sentences, text, vocab):
                return (Outcome("social", Speech("social", words=("agreement",))),)
        asks = bool(sentences) and sentences[0].type in ("w_question", "yes_no_question")
        if self.left is None or self.probe is None:
            if sentences and all(x.type in vocab.social_types for x in sentences):
                return (line("mode_line", words=("guess_opening",)),)     # "hello": no hint yet
            return None if asks else self._start(s, sentences)
        if asks:
            return None                            # a question of the speaker's: answered, then asked again
        left = self._read(s, text, sentences)
        if left is None:
            return self.ask(self.asked, line("mode_not_understood"))
        p = self.probe
        if set(self.left) <= left or not p.polar or (p.prop != probes.LOCATION and left == p.left("yes")):
            self.settled.add(p.prop)       # its value is told (a place may be one of several), or it helps no more
        self.left = [c for c in self.left if c in left]
        return self._move(s)

    def _start(self, s: Any, sentences: Sequence[Sentence]) -> Outcomes:
        """A new game: the candidates the hint describes (all when it says nothing of the thing)."""
        cands = candidates(s)
        self.visible = tuple(cands)
        patterns = reading.hint(sentences, Resolver(s.k, DialogueContext(), s.language.vocab), s.language.vocab)
        if patterns:
            described = set(s.k.find(patterns, reading.VAR))
            cands = [c for c in cands if c in described]
        self.left, self.first, self.questions, self.settled = cands, tuple(cands), 0, set()
        return self._move(s)

    def _move(self, s: Any) -> Outcomes:
        """Name the one left, give up, or ask the best question."""
        left = self.left
        if len(left) == 1:
            self._over(found=True)
            self.claimed = left[0]
            return self.done(Outcome("answer", Speech("guess_found", ids=(left[0],), each=self.visible),
                                     answer=[left[0]], mentions=(left[0],)))
        if not left:
            self._over(found=False)
            return self.done(line("mode_line", words=("guess_lost",)))
        self.probe = self._best(s, left) or self._by_name(s, left)
        if self.probe is None:
            self._over(found=False)
            return self.done(line("guess_tie", ids=tuple(left)))
        self.questions += 1
        p = self.probe
        if p.prop == probes.IDENTITY:
            return self.ask(line("guess_is", ids=p.values, each=self.visible))
        if p.polar:
            return self.ask(line("guess_yes_no", predicate=p.prop, values=p.values))
        return self.ask(line("guess_ask", predicate=p.prop, values=p.values, count=int(p.open)))

    def _over(self, found: bool) -> None:
        self.games.append((len(self.first), self.questions, found))
        self.left, self.probe = None, None

    def _best(self, s: Any, left: list[str]) -> Optional[probes.Probe]:
        """The question expected to leave the fewest candidates (discriminants in the speaker's model), never
        one already found useless, nor about classes that say nothing of a thing (perception's Object)."""
        en = s.describer.en
        speakable = lambda p: p == probes.TYPE or p in en.features      # noqa: E731
        silent = scene.silent_classes(s)
        discs = [d if d.get("property") != probes.TYPE else
                 {**d, "values": {c: [v for v in vs if v not in silent and scene.placed(s, v)]
                                  for c, vs in (d.get("values") or {}).items()}}
                 for d in s.k.discriminate(left)]
        table = probes.descriptors(discs, left, speakable, lambda p: en.location(p) is not None)
        options = [p for p in probes.probes(table, left, s.language.modes.max_options, self._member(s))
                   if p.prop not in self.settled]
        return probes.best(left, options)

    def _by_name(self, s: Any, left: list[str]) -> Optional[probes.Probe]:
        """Nothing said tells them apart (what the robot does not know may hold of any): "Is it the table?",
        for a candidate its name tells from the others; None when their names are the same."""
        names = {c: s.describer.distinguished(c, self.visible) for c in left}
        told = [c for c in left if list(names.values()).count(names[c]) == 1]
        return probes.identity(told[0], left) if told else None

    def _member(self, s: Any):
        def member(c: str, prop: str, value: object) -> bool:
            if prop == probes.TYPE:
                return s.k.is_instance_of(c, value)
            if prop == probes.LOCATION:
                pred, place = value
                return place in s.k.values(c, pred)
            return value in s.k.values(c, prop)
        return member

    def _read(self, s: Any, text: str, sentences: Sequence[Sentence]) -> Optional[frozenset]:
        """The candidates the answer to the current question leaves; None when it cannot be read."""
        p, vocab = self.probe, s.language.vocab
        if p.prop == probes.IDENTITY:
            return p.left("yes") if reading.agrees(sentences, text, vocab) else p.left("no")
        if reading.dont_know(text, s.language.modes):
            return frozenset(self.left) if p.polar else p.left(probes.OTHER)
        if p.polar and reading.agrees(sentences, text, vocab):
            return p.left("yes")
        if reading.disagrees(sentences, text, vocab):
            return p.left("no") if p.polar else p.left(probes.OTHER)
        offered = {normalise(option(s.describer, p.prop, v)): v for v in p.values}
        said = reading.answer_group(sentences)
        for text_said in (normalise(text), normalise(said.text) if said is not None and said.text else ""):
            if text_said in offered:                    # the robot's own words for one of the values
                return p.left("yes") if p.polar else p.left(offered[text_said])
        group = said
        if group is None:
            return None
        # "blue", "a bottle", "on the table": grounded among the candidates; the open world keeps those whose
        # value is not known; a value none of them has leaves those, or, for "Is it blue?", the "no" side
        chosen = among(s, merge_answer(BASE, group, vocab), self.left)
        if chosen:
            return frozenset(chosen) | p.unknown
        return p.left("no") if p.polar else p.left(probes.OTHER)


class SpyAnswer(Mode):
    """The robot thinks of something; the speaker asks about it."""

    name = "spy-answer"
    options = ("secret", "seed")

    def __init__(self, spec: Any = None):
        super().__init__(spec)
        seed = getattr(spec, "seed", None)
        self.rng = random.Random(seed) if seed is not None else random.Random()
        self.secret: Optional[str] = None
        self.found: list[str] = []

    def opening(self, s: Any) -> Outcomes:
        self.secret = self._think(s, getattr(self.spec, "secret", None))
        if self.secret is None:
            return (line("mode_line", words=("think_nothing",)),)
        return (line("mode_line", words=("think_opening",)),)

    def _think(self, s: Any, wanted: Optional[str] = None) -> Optional[str]:
        """The thing to think of: the one asked for, else one of the candidates, a new one if possible."""
        if wanted:
            return wanted
        cands = candidates(s)
        fresh = [c for c in cands if c not in self.found and c != self.secret] or cands
        return self.rng.choice(fresh) if fresh else None

    def consult(self, text: str, sentences: Sequence[Sentence], s: Any) -> Optional[Outcomes]:
        if self.secret is None:
            return None
        if reading.gives_up(text, s.language.modes):
            return self._again(s, line("think_reveal", ids=(self.secret,), each=tuple(candidates(s))))
        guess = self._guess(sentences, s)
        if guess is not None:
            # grounded without the dialogue's memory: "it" has been the thing thought of all along
            cands = candidates(s) or [self.secret]
            chosen = among(s, guess, cands)
            if chosen == [self.secret]:
                return self._again(s, Outcome("answer", Speech("think_found", ids=(self.secret,), each=tuple(cands)),
                                              answer="yes", mentions=(self.secret,)))
            if self.secret in chosen:
                return (line("mode_line", words=("think_which",)),)
            return (Outcome("answer", Speech("think_reply", values=("no",)), answer="no"),)
        return None

    def settle(self, sentence: Sentence, s: Any) -> dict:
        """"it" is the thing thought of, whatever was said or pointed at before."""
        if self.secret is None:
            return {}
        vocab = s.language.vocab
        groups = list(sentence.subject) + [g for vg in sentence.verbs for g in
                                           list(vg.direct_objects) + [x for ic in vg.indirect for x in ic.groups]]
        return {g: Choice((self.secret,), g) for g in groups
                if g.pronoun and vocab.pronoun_class(g.noun) == "anaphoric" and g.noun not in vocab.personal_pronouns}

    def _again(self, s: Any, said: Outcome) -> Outcomes:
        """Tell what it was, think of something else."""
        self.found.append(self.secret)
        self.secret = self._think(s)
        return (said, line("mode_line", words=("think_again",))) if self.secret else (said,)

    def _guess(self, sentences: Sequence[Sentence], s: Any) -> Optional[NominalGroup]:
        """The group of a guess: "is it the blue bottle?", "it is the blue bottle", "the blue bottle"."""
        if not sentences:
            return None
        sentence, vocab = sentences[0], s.language.vocab
        vg = reading.copula(sentence)
        if vg is not None and vg.direct_objects and sentence.subject and \
                all(vocab.pronoun_class(g.noun) in ("anaphoric", "demonstrative") for g in sentence.subject):
            group = vg.direct_objects[0]
        elif sentence.fragment == "nominal" and sentence.subject:
            group = sentence.subject[0]
        else:
            return None
        definite = group.proper or forms.is_definite(group, vocab)
        return group if definite and group.noun and not vocab.pronoun_class(group.noun) else None

    def review(self, unit: Unit, s: Any) -> Optional[Outcome]:
        """An answer about the thing thought of: yes, no, "I don't know", its colour or place, never its name."""
        subject = unit.groundings.get("subject.0")
        out = unit.outcome
        if self.secret is None or subject is None or subject.ids != (self.secret,) or out.kind == "failure":
            return None
        if unit.intent == "polar" and out.answer in ("yes", "no", "unknown"):
            # the robot knows what it thinks of: a kind it is not known to be, it is not
            answer = "no" if out.answer == "unknown" and _asks_kind(unit) else out.answer
            return Outcome("answer", Speech("think_reply", values=(answer,)), answer=answer, mentions=(self.secret,))
        if unit.intent == "question" and unit.form in ("feature", "where") and out.answer:
            values = out.speech.values if unit.form == "feature" else \
                tuple(place for _, places in out.speech.each for place in places)
            return Outcome("answer", Speech("think_told", predicate=out.speech.predicate, values=tuple(values)),
                           answer=out.answer, mentions=(self.secret,))
        if unit.intent == "question":
            return Outcome("answer", Speech("mode_line", words=("think_secret",)), mentions=(self.secret,))
        return replace(out, active=tuple(a for a in out.active if a != self.secret))


def _asks_kind(unit: Unit) -> bool:
    """"Is it a bottle?": a polar question whose attribute is a class (not a feature, a place or a thing)."""
    attributes = [g for key, g in unit.groundings.items() if key.startswith("verbs.0.direct_objects.")]
    return bool(attributes) and all(g.cls and not g.ids and not g.features for g in attributes) and \
        not any(".indirect." in key for key in unit.groundings)
