"""The scene a front end talks about: the scenario, its KB, and a Session per speaker.

Shared by ``dialogs chat``, ``dialogs serve`` and ``dialogs xmpp``, so that all set
up a scene the same way as the evaluation harness (``dialogs.scenario``).
"""

from __future__ import annotations

import logging
import sys
import threading
from dataclasses import dataclass, field
from typing import Any, Callable, Optional

from dialogs.statements import AGENT_ID_PATTERN as ID_PATTERN  # noqa: F401  (the one id rule, for REST)
from dialogs.statements import is_agent_id

log = logging.getLogger(__name__)



@dataclass
class Scene:
    """One KB shared by every session, in the initial state of a scenario."""

    kb: Any
    robot: str
    speaker: str                     # the scenario's default speaker
    shared: tuple[str, ...] = ()     # the scenario's ``all`` statements, for speakers it does not name
    scenario: Any = None             # the dialogs.scenario.Scenario it was built from
    language: Any = None             # the dialogs.language.Language every session shares (loaded once)
    _models_lock: threading.Lock = field(default_factory=threading.Lock, repr=False)

    def new_session(self, speaker: Optional[str] = None) -> Any:
        """A fresh Session for ``speaker`` (default: the scenario's speaker)."""
        from dialogs.language import load_language
        from dialogs.session import Session

        speaker = speaker or self.speaker
        self.ensure_agent(speaker)
        if self.language is None:
            self.language = load_language()
        return Session(self.kb, speaker, self.robot, language=self.language)

    def end_session(self, speaker: str, live=None) -> None:
        """A dialogue with ``speaker`` ended: the KB may let their model go, unless the scene names them or
        another live session still talks with them (``live.speakers()``)."""
        if speaker == self.robot or (self.scenario is not None and speaker in self.scenario.agents()):
            return
        if live is not None and speaker in live.speakers():
            return
        try:
            self.kb.release_model(speaker)
        except Exception:   # the KB keeps the model: memory, not correctness
            log.exception("could not release the model of %r", speaker)

    def ensure_agent(self, speaker: str) -> Optional[str]:
        """Give a speaker the scene does not know a model holding what everybody knows (``all``).

        Returns a warning in words when the speaker was unknown (neither in the scenario nor a model of
        the KB), None otherwise: a front end shows it, since such a speaker sees only the shared scene."""
        if speaker == self.robot:
            return None
        with self._models_lock:
            try:
                if speaker in self.kb.models():
                    return None
                self.kb.create_model(speaker)
                if self.shared:
                    self.kb.add(list(self.shared), models=[speaker])
            except Exception:   # the session still works, with what the KB gives the new model
                log.exception("could not prepare the model of %r", speaker)
        named = self.scenario is not None and speaker in self.scenario.agents()
        if named:
            return None
        return (f"the scene does not know the speaker {speaker!r}: a model was made for them from what everybody "
                f"knows (the scenario's 'all' statements, {len(self.shared)})")


def open_scene(scenario_path: Optional[str], kb_address: str = "embedded",
               wrap: Optional[Callable[[Any, Any], Any]] = None) -> Scene:
    """Load a scenario (default: the built-in living room) and build its KB (embedded, or reset a remote one).

    ``wrap(kb, scenario)``: what the scene talks to instead of the fresh KB, before the scenario's statements
    go in (``dialogs serve --record`` records from there on)."""
    from dialogs.language import load_language
    from dialogs.scenario import ALL, build_kb, load_scenario, new_kb

    language = load_language()   # malformed language data or action library is reported now, before the KB
    scenario = load_scenario(scenario_path)
    kb = new_kb(scenario.ontology, kb_address or "embedded", scenario.agents())
    if wrap is not None:
        kb = wrap(kb, scenario)
    build_kb(scenario, kb=kb)
    return Scene(kb=kb, robot=scenario.robot, speaker=scenario.speaker,
                 shared=tuple(scenario.kb.get(ALL, ())), scenario=scenario, language=language)


def open_scene_for(command: str, scenario_path: Optional[str], kb_address: str = "embedded",
                   wrap: Optional[Callable[[Any, Any], Any]] = None) -> Optional[Scene]:
    """``open_scene`` for a command line: on failure, say why on stderr (prefixed by ``command``) and return None."""
    from dialogs.scenario import ScenarioError

    try:
        return open_scene(scenario_path, kb_address, wrap)
    except ScenarioError as exc:
        print(f"{command}: {exc}", file=sys.stderr)
    except Exception as exc:
        print(f"{command}: cannot set up the scene: {type(exc).__name__}: {exc}", file=sys.stderr)
    return None


def warm_up() -> None:
    """Load the parser's spaCy model now, so the first turn is not several seconds slow."""
    try:
        from dialogs.nlp import load_nlp
        load_nlp()("Hello.")
    except Exception:
        log.exception("parser warm-up failed (the first turn will tell more)")


#: Model names with a meaning of their own in the KB: no speaker may take them.
RESERVED_MODELS = frozenset({"all", "default", "myself"})


def valid_id(text: str) -> bool:
    """True for a speaker/model id usable as a KB term."""
    return is_agent_id(text)


def speaker_problem(speaker: str, robot: str = "myself") -> Optional[str]:
    """Why ``speaker`` cannot be a speaker id (None if it can): a KB term, and not a model with a meaning."""
    if not valid_id(speaker):
        return f"{speaker!r} is not an id (letters, digits, _ . -; starting with a letter or _)"
    if speaker in RESERVED_MODELS or speaker == robot:
        return f"{speaker!r} names the robot or a special KB model, not a person"
    return None
