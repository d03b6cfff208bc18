"""Dialogue modes: the robot-initiated dialogues of the thesis (6.2.2), as small objects a session consults.

A session is in one mode at a time (``Session.mode``; ``chat``, the plain dialogue, by default). The
modes, by the name the REPL (``dialogs chat --mode``), REST (``"mode"`` of a new session), XMPP
(``dialogs xmpp --mode``) and corpus cases (``mode:``) take:

- ``point-and-learn`` (``learn.py``): the speaker points at something and names it; an unknown class
  is asked about ("What is a teapot?" → "a kind of container") and learnt with the instance;
- ``odd-one-out`` (``odd.py``): the robot asks what each object it cannot classify is, places new classes
  along the taxonomy ("Is it a kind of tableware?"), then says which object is odd;
- ``spy-guess`` (``spy.py``): the speaker thinks of something they can see; the robot asks the questions
  that narrow the candidates down fastest (from ``discriminate``) until it names it;
- ``spy-answer`` (``spy.py``): the robot thinks of something and answers "Is it red?" from its model.

``enter(session, spec)`` puts a session in a mode and returns the robot's opening line. The session
knows modes only through the hooks of ``base.Mode``; this package imports the session's parts, never
the reverse.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Any, Optional

from dialogs.modes.base import Mode

PLAIN = "chat"


class ModeError(ValueError):
    """A mode name or option that does not exist, or an option the mode does not take."""


@dataclass(frozen=True)
class ModeSpec:
    """A mode by name, with its options (each mode reads only its own)."""

    name: str = PLAIN
    secret: Optional[str] = None          # spy-answer: the object the robot thinks of (default: a random one)
    seed: Optional[int] = None            # spy-answer: seed of the random choices (default: unseeded)
    expected: tuple[str, ...] = ()        # odd-one-out: classes every object should belong to (thesis: Tableware, Food)

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"name": self.name}
        for f in fields(self)[1:]:
            value = getattr(self, f.name)
            if value not in (None, ()):
                out[f.name] = list(value) if isinstance(value, tuple) else value
        return out


def _classes() -> dict[str, type]:
    """The modes by name (imported here: a mode pulls in the pipeline's parts)."""
    from dialogs.modes.learn import PointAndLearn
    from dialogs.modes.odd import OddOneOut
    from dialogs.modes.spy import SpyAnswer, SpyGuess

    return {PLAIN: Mode, "point-and-learn": PointAndLearn, "odd-one-out": OddOneOut,
            "spy-guess": SpyGuess, "spy-answer": SpyAnswer}


MODE_NAMES = (PLAIN, "point-and-learn", "odd-one-out", "spy-guess", "spy-answer")


def mode_spec(value: Any) -> ModeSpec:
    """A ModeSpec from a name ("spy-guess"), a mapping (``{"name": "spy-answer", "secret": "cup"}``), None
    (the plain dialogue) or a ModeSpec; ModeError naming what is wrong."""
    if value is None:
        return ModeSpec()
    if isinstance(value, ModeSpec):
        spec = value
    elif isinstance(value, str):
        spec = ModeSpec(name=value.strip())
    elif isinstance(value, dict):
        known = {f.name for f in fields(ModeSpec)}
        unknown = sorted(set(value) - known)
        if unknown:
            raise ModeError(f"unknown mode option {unknown[0]!r} (options: {', '.join(sorted(known - {'name'}))})")
        data = dict(value)
        if isinstance(data.get("expected"), (list, tuple)):
            data["expected"] = tuple(str(x) for x in data["expected"])
        spec = ModeSpec(**data)
    else:
        raise ModeError(f"a mode is a name or a mapping, not {type(value).__name__}")
    cls = _classes().get(spec.name)
    if cls is None:
        raise ModeError(f"no mode {spec.name!r} (modes: {', '.join(MODE_NAMES)})")
    given = [f.name for f in fields(ModeSpec)[1:] if getattr(spec, f.name) not in (None, ())]
    extra = [g for g in given if g not in cls.options]
    if extra:
        raise ModeError(f"the mode {spec.name!r} takes no option {extra[0]!r}"
                        + (f" (its options: {', '.join(cls.options)})" if cls.options else ""))
    return spec


def make_mode(value: Any) -> Optional[Mode]:
    """The mode object of a spec (None for the plain dialogue)."""
    spec = mode_spec(value)
    if spec.name == PLAIN:
        return None
    return _classes()[spec.name](spec)


def enter(session: Any, value: Any) -> Any:
    """Put ``session`` in the mode ``value`` (name, mapping or ModeSpec); its opening Reply, or None."""
    return session.start_mode(make_mode(value))


__all__ = ["Mode", "ModeSpec", "ModeError", "MODE_NAMES", "PLAIN", "mode_spec", "make_mode", "enter"]
