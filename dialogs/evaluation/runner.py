"""Playing corpus cases against the real pipeline and a real KB, and checking their expectations.

The harness only uses the public contracts: ``Session.handle`` / ``Reply`` and
the KB API. Each case starts from a fresh KB (ontology, suite kb, case kb);
each turn applies its ``before`` changes, says its utterance, answers the
expected clarification questions, then checks what the turn added, removed and
answered. The first failing turn ends its case (later turns would only fail
for the same reason).
"""

from __future__ import annotations

import logging
import re
import time
from dataclasses import dataclass
from typing import Any, Callable, Optional, Union

from dialogs.evaluation.corpus import Case, Expect, Suite, Turn
from dialogs.evaluation.patterns import (
    PatternError,
    Triple,
    connected_groups,
    first_unmatched,
    format_triple,
    match_all,
    match_one,
    parse_statement,
    parse_term,
)
from dialogs.scenario import ALL, apply_kb, new_kb, prepare, reset_kb, robot_model
from kb_client.api import KbError

log = logging.getLogger(__name__)
MAX_SHOWN = 6   # statements quoted in a failure message


@dataclass(frozen=True)
class TurnResult:
    """What happened during one turn (the ``turns`` entries of the JSON report)."""

    speaker: str
    say: str
    reply: str
    kind: str
    clarifications: tuple[tuple[str, Optional[str]], ...]   # (question asked, answer given or None)
    added: tuple[str, ...]
    removed: tuple[str, ...]
    answer: Union[list, str, None]
    latency_ms: float
    failures: tuple[str, ...] = ()
    kb_calls: int = 0           # KB requests the turn made (utterance and clarification answers)
    kb_calls_max: int = 0       # ... the most of them one input made (the utterance or one answer)

    def to_json(self) -> dict[str, Any]:
        return {"speaker": self.speaker, "say": self.say, "reply": self.reply,
                "clarifications": [{"question": q, "answer": a} for q, a in self.clarifications],
                "added": list(self.added), "removed": list(self.removed),
                "answer": self.answer, "latency_ms": round(self.latency_ms, 3), "kb_calls": self.kb_calls,
                "kb_calls_max": self.kb_calls_max}


@dataclass(frozen=True)
class CaseResult:
    """The outcome of one case: passed, the failures in words, the turns played."""

    suite: str
    file: str
    id: str
    failures: tuple[str, ...]
    turns: tuple[TurnResult, ...]
    ms: float
    opening: str = ""           # what the robot said to open the case's dialogue mode

    @property
    def passed(self) -> bool:
        return not self.failures

    def to_json(self) -> dict[str, Any]:
        out = {"id": self.id, "passed": self.passed, "failures": list(self.failures),
               "turns": [t.to_json() for t in self.turns]}
        if self.opening:
            out["opening"] = self.opening
        return out


def _quote(text: str, limit: int = 160) -> str:
    """A one-line, length-limited repr of some text for failure messages."""
    text = " ".join(str(text).split())
    return repr(text if len(text) <= limit else text[: limit - 1] + "…")


def _shown(statements: list[str]) -> str:
    """A few statements joined for a failure message ("nothing" when there are none)."""
    if not statements:
        return "nothing"
    more = f", … ({len(statements)} in all)" if len(statements) > MAX_SHOWN else ""
    return "; ".join(statements[:MAX_SHOWN]) + more


def _flatten(per_model: Any) -> list[str]:
    """``{model: [stmts]}`` (as in a Reply) → one list of statements, each once, in order."""
    out: dict[str, None] = {}
    if isinstance(per_model, dict):
        for stmts in per_model.values():
            for s in stmts or ():
                out[str(s)] = None
    elif isinstance(per_model, (list, tuple)):
        for s in per_model:
            out[str(s)] = None
    return list(out)


def _triples(statements: list[str]) -> list[Triple]:
    """Parse statements reported by the pipeline, skipping any that are not triples."""
    out = []
    for s in statements:
        try:
            out.append(parse_statement(s, allow_patterns=True))
        except PatternError:
            continue   # not a triple (cannot match any pattern)
    return out


class Player:
    """Plays one case: sessions per speaker over one KB, turn by turn."""

    def __init__(self, suite: Suite, case: Case, kb: Any, session_factory: Callable[..., Any]):
        from dialogs.evaluation.instrument import RecordingKB
        self.suite, self.case = suite, case
        self.kb = RecordingKB(kb, record=False)      # counts the requests each turn makes
        self.robot = suite.scenario.robot
        self._new_session = session_factory
        self._sessions: dict[str, Any] = {}

    def session(self, speaker: str) -> Any:
        """The speaker's session (one per speaker, all over the case's KB)."""
        if speaker not in self._sessions:
            self._sessions[speaker] = self._new_session(self.kb, speaker, self.robot)
        return self._sessions[speaker]

    def open_mode(self) -> tuple[str, list[str]]:
        """Put the case's speaker in the case's dialogue mode: the robot's opening line, and the failures
        (an opening that does not match ``opening``, or a mode the session does not take)."""
        from dialogs.modes import enter
        case = self.case
        if case.mode is None:
            return "", []
        reply = enter(self.session(case.speaker), case.mode)
        text = reply.text if reply is not None else ""
        if case.opening is not None and not re.search(case.opening, text, re.IGNORECASE):
            return text, [f"opening of the mode {case.mode.name!r}: {_quote(text)} does not match /{case.opening}/"]
        return text, []

    def play(self, index: int, turn: Turn) -> TurnResult:
        """Apply the turn's ``before`` changes, say it, answer the expected questions, check its expectations."""
        where = f"turn {index + 1} ({_quote(turn.say, 60)})"
        for action in ("remove", "add", "update"):
            if action in turn.before:
                try:
                    apply_kb(self.kb, turn.before[action], self.robot, self.case.agents, action)
                except Exception as exc:  # a statement the KB refuses: the case cannot run as written
                    return self._result(turn, "", "failure", [], [], [], None, 0.0,
                                        [f"{where}: before.{action} failed in the KB: {exc}"])
        session = self.session(turn.speaker)
        added: dict[str, None] = {}
        removed: dict[str, None] = {}
        asked: list[tuple[str, Optional[str]]] = []
        failures: list[str] = []
        elapsed = 0.0
        calls = self.kb.count
        most = 0

        def say(text: str) -> Any:
            nonlocal elapsed, most
            start, before = time.perf_counter(), self.kb.count
            reply = session.handle(text)
            elapsed += time.perf_counter() - start
            most = max(most, self.kb.count - before)
            for s in _flatten(getattr(reply, "added", {})):
                added[s] = None
            for s in _flatten(getattr(reply, "removed", {})):
                removed[s] = None
            return reply

        reply = say(turn.say)
        expected = list(turn.clarify)
        while _is_clarification(reply):
            question = _question_text(reply)
            if len(asked) >= len(expected):
                asked.append((question, None))
                failures.append(f"{where}: unexpected clarification question {_quote(question)} "
                                f"(expected {len(expected)} question{'s' if len(expected) != 1 else ''})")
                break
            item = expected[len(asked)]
            asked.append((question, item.answer))
            if item.question is not None and not re.search(item.question, question, re.IGNORECASE):
                failures.append(f"{where}: clarification question {len(asked)} {_quote(question)} "
                                f"does not match /{item.question}/")
                break
            reply = say(item.answer)
        else:
            if len(asked) < len(expected):
                failures.append(f"{where}: expected {len(expected)} clarification question"
                                f"{'s' if len(expected) != 1 else ''}, the system asked {len(asked)} "
                                f"and replied {_quote(reply.text)}")
        if not failures:
            failures.extend(self.check(where, turn.expect, reply, list(added), list(removed)))
        return self._result(turn, reply.text, str(reply.kind), asked, list(added), list(removed),
                            getattr(reply, "answer", None), elapsed * 1000, failures, self.kb.count - calls, most)

    def _result(self, turn: Turn, text: str, kind: str, asked: list, added: list, removed: list, answer: Any,
                ms: float, failures: list[str], kb_calls: int = 0, kb_calls_max: int = 0) -> TurnResult:
        """Freeze what a turn did into a TurnResult."""
        if isinstance(answer, (tuple, set, frozenset)):
            answer = sorted(map(str, answer))
        return TurnResult(turn.speaker, turn.say, text, kind, tuple(asked), tuple(added), tuple(removed),
                          answer, ms, tuple(failures), kb_calls, kb_calls_max)

    # ------------------------------------------------------------ expectations
    def check(self, where: str, expect: Expect, reply: Any, added: list[str], removed: list[str]) -> list[str]:
        """Every failed expectation of a completed turn, in words."""
        failures: list[str] = []
        understood = reply.kind != "failure"
        if expect.understood and not understood:
            failures.append(f"{where}: the system did not understand: {_quote(reply.text)}")
        if not expect.understood:
            if understood:
                failures.append(f"{where}: expected the system to say it could not understand, "
                                f"it replied ({reply.kind}) {_quote(reply.text)}")
            elif added:
                failures.append(f"{where}: expected nothing added (not understood), it added {_shown(added)}")
        added_t, removed_t = _triples(added), _triples(removed)
        if expect.statements:
            failures.extend(_must_match(where, "added", expect.statements, added_t, added))
        for group in connected_groups([parse_statement(p) for p in expect.absent]):
            for binding in match_all(group, added_t):
                stmts = [format_triple(next(s for s in added_t if match_one(p, s, binding) is not None))
                         for p in group]
                failures.append(f"{where}: added statement{'s' if len(group) > 1 else ''} matching absent "
                                f"pattern {'; '.join(map(format_triple, group))}: {'; '.join(stmts)}")
                break
        if expect.removed:
            failures.extend(_must_match(where, "removed", expect.removed, removed_t, removed))
        for model, patterns in expect.holds.items():
            for kb_model in self._models(model):
                try:
                    ok = self.kb.exist(list(patterns), models=[kb_model])
                except Exception as exc:
                    failures.append(f"{where}: holds query in model {kb_model} failed: {exc}")
                    continue
                if not ok:
                    failures.append(f"{where}: does not hold in model {kb_model}: {'; '.join(patterns)}")
        if expect.answer is not None:
            got = _answer_of(reply)
            if got is None and expect.answer == frozenset():
                got = frozenset()   # "answer: []": nothing referred to, whether or not an answer was given
            if got != expect.answer:
                failures.append(f"{where}: answer {_show_answer(got)}, expected {_show_answer(expect.answer)} "
                                f"(reply {_quote(reply.text)})")
        if expect.reply is not None and not re.search(expect.reply, reply.text or "", re.IGNORECASE):
            failures.append(f"{where}: reply {_quote(reply.text)} does not match /{expect.reply}/")
        return failures

    def _models(self, key: str) -> list[str]:
        """KB models named by a ``holds`` key (``all``: the robot's and every agent's)."""
        if key == ALL:
            return [robot_model(self.robot)] + list(self.case.agents)
        return [robot_model(self.robot) if key == self.robot else key]


def _must_match(where: str, what: str, patterns: tuple[str, ...], triples: list[Triple], texts: list[str]) -> list[str]:
    """Failures of a ``statements``/``removed`` list: all patterns must match jointly."""
    parsed = [parse_statement(p) for p in patterns]
    stuck = first_unmatched(parsed, triples)
    if stuck is None:
        return []
    alone = next(iter(match_all([parsed[stuck]], triples)), None) is not None
    detail = " (it matches alone, not jointly with the patterns before it)" if alone and stuck else ""
    return [f"{where}: no {what} statement matches {patterns[stuck]}{detail}; {what}: {_shown(texts)}"]


def _is_clarification(reply: Any) -> bool:
    """Does this reply ask the speaker a clarification question?"""
    return reply.kind == "clarification" or getattr(reply, "clarification", None) is not None


def _question_text(reply: Any) -> str:
    """The text of the clarification question a reply asks."""
    clarification = getattr(reply, "clarification", None)
    return (getattr(clarification, "question", None) or reply.text or "") if clarification else (reply.text or "")


def _answer_of(reply: Any) -> Union[frozenset, str, None]:
    """The reply's grounded answer: a set of ids, yes/no/unknown, or None."""
    answer = getattr(reply, "answer", None)
    if isinstance(answer, bool):
        return "yes" if answer else "no"
    if isinstance(answer, str):
        low = answer.strip().lower()
        return low if low in ("yes", "no", "unknown") else frozenset([_id(answer)])
    if isinstance(answer, (list, tuple, set, frozenset)):
        return frozenset(_id(a) for a in answer)
    return None


def _id(term: Any) -> str:
    """A KB id in the corpus' short form (``oro:x``, full IRIs → ``x``)."""
    try:
        return str(parse_term(str(term), allow_patterns=False))
    except PatternError:
        return str(term)


def _show_answer(answer: Union[frozenset, str, None]) -> str:
    """An answer as written in failure messages."""
    if answer is None:
        return "none"
    if isinstance(answer, str):
        return answer
    return "[" + ", ".join(sorted(answer)) + "]"


class Harness:
    """Runs cases, each from a fresh KB: embedded (a new one per case) or remote (reset before each case)."""

    def __init__(self, kb_address: str = "embedded", session_factory: Optional[Callable[..., Any]] = None):
        self.kb_address = kb_address
        self._remote: Any = None
        if session_factory is None:
            from dialogs.language import load_language
            from dialogs.session import Session
            language = load_language()      # once for every case: sessions share it

            def session_factory(kb: Any, speaker: str, robot: str) -> Any:
                return Session(kb, speaker, robot, language=language)
        self._session_factory = session_factory

    def fresh_kb(self, suite: Suite, agents: tuple[str, ...] = ()) -> Any:
        """A KB holding only the suite's ontology, in the robot's model and each agent's."""
        if self.kb_address in ("embedded", "", None):
            return new_kb(suite.scenario.ontology, "embedded")
        if self._remote is None:
            import kb_client
            self._remote = kb_client.connect(self.kb_address)
        reset_kb(self._remote, suite.scenario.ontology, agents)
        return self._remote

    def run_case(self, suite: Suite, case: Case) -> CaseResult:
        """Play one case from a fresh KB; never raises."""
        start = time.perf_counter()
        turns: list[TurnResult] = []
        failures: list[str] = []
        kb = None
        try:
            kb = self.fresh_kb(suite, case.agents)
            prepare(kb, [suite.scenario.kb, case.kb], suite.scenario.robot, case.agents)
        except Exception as exc:
            failures.append(f"setting up the KB failed: {type(exc).__name__}: {exc}")
        opening = ""
        if not failures:
            player = Player(suite, case, kb, self._session_factory)
            try:
                opening, problems = player.open_mode()
            except Exception as exc:   # the harness must report, not crash
                problems = [f"opening the mode failed: {type(exc).__name__}: {exc}"]
            failures.extend(problems)
        if not failures:
            for i, turn in enumerate(case.turns):
                try:
                    result = player.play(i, turn)
                except Exception as exc:   # the harness must report, not crash; a bug keeps its traceback
                    log.exception("case %s of %s: turn %d raised", case.id, suite.name, i + 1)
                    failures.append(f"turn {i + 1} ({_quote(turn.say, 60)}): error {type(exc).__name__}: {exc}")
                    break
                turns.append(result)
                if result.failures:
                    failures.extend(result.failures)
                    break
        if kb is not None and kb is not self._remote:
            try:
                kb.close()
            except (OSError, KbError):
                log.debug("closing the case's KB failed", exc_info=True)
        return CaseResult(suite.name, str(suite.file), case.id, tuple(failures), tuple(turns),
                          (time.perf_counter() - start) * 1000, opening)

    def close(self) -> None:
        """Close the connection to a remote KB, if any."""
        if self._remote is not None:
            try:
                self._remote.close()
            except (OSError, KbError):
                log.debug("closing the remote KB failed", exc_info=True)
            self._remote = None
