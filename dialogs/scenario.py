"""Scenarios: the initial situation of a dialogue (ontology, robot, speaker, knowledge per model).

A scenario file is YAML with the suite-header keys of the corpus format
(``docs/spec/scenario-format.md``): ``ontology``, ``robot``, ``speaker`` and
``kb`` (model → statements). The evaluation harness (suite kb + case kb) and
``dialogs chat|serve|xmpp --scenario`` share this one implementation, so a scene
behaves the same in a test and in a live chat.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any, Iterable, Mapping, Optional

from pydantic import AfterValidator, BeforeValidator, StringConstraints

from dialogs import datafiles
from dialogs.datafiles import DataFileError, Document, Schema
from dialogs.statements import is_agent_id
from kb_client.api import KbError
from kb_client.terms import parse_statement

BUILTIN_SCENARIO = Path(__file__).parent / "data" / "living_room.yaml"
ALL = "all"

KBMapping = Mapping[str, tuple[str, ...]]


#: The error of every malformed scenario or corpus file (``file:line: key: reason``).
ScenarioError = DataFileError


def is_id(value: Any) -> bool:
    """True for an agent/model id: a word usable as a KB term."""
    return is_agent_id(value)


def _id(value: str) -> str:
    """An agent/model id, or ValueError."""
    if not is_id(value):
        raise ValueError(f"must be an id (a word like 'human'), got {value!r}")
    return value


def _statement(text: str) -> str:
    """A ground statement the KB accepts: three terms, no variable, no ``*``."""
    try:
        parse_statement(text)
    except KbError as exc:
        reason = str(exc)
        if "variables are not allowed" in reason:
            reason = f"{text!r}: * and ?variables are only allowed in patterns (expect), not in knowledge"
        raise ValueError(reason) from None
    return text.strip()


def one_or_more(value: Any) -> Any:
    """A list key written as one string (or left empty) is a list of one (or none)."""
    if value is None:
        return []
    return [value] if isinstance(value, str) else value


Id = Annotated[str, AfterValidator(_id)]
Statement = Annotated[str, AfterValidator(_statement)]
Statements = Annotated[list[Statement], BeforeValidator(one_or_more)]
KbSpec = Optional[dict[Id, Statements]]


class ScenarioFile(Schema):
    """A scenario file: the suite-header keys of the corpus format (``docs/spec/scenario-format.md``)."""

    ontology: Annotated[str, StringConstraints(min_length=1)] = "commonsense"
    robot: Id = "myself"
    speaker: Id = "human"
    kb: KbSpec = None


class CorpusHeader(ScenarioFile):
    """A corpus file read as a scenario: its header is used, its cases are not (``dialogs check`` reads them)."""

    suite: Any = None
    description: Any = None
    cases: Any = None


@dataclass(frozen=True)
class Scenario:
    """The initial situation: which ontology, who the robot and the speaker are, what each model holds."""

    ontology: str = "commonsense"          # "commonsense", "none", or an absolute file path
    robot: str = "myself"
    speaker: str = "human"
    kb: KBMapping = field(default_factory=dict)
    path: Optional[Path] = None

    def agents(self) -> list[str]:
        """Agent models named by the scenario (kb keys and the speaker), robot excluded."""
        return agents_of([self.kb], [self.speaker], self.robot)


def check_id(value: Any, file: Any, key: str, case: Optional[str] = None) -> str:
    """An agent/model id given outside a file (``--speaker``); DataFileError when it is not one."""
    if not is_id(value):
        raise DataFileError(file, key, f"must be an id (a word like 'human'), got {value!r}", case=case)
    return value


def kb_mapping(spec: Optional[dict[str, list[str]]]) -> dict[str, tuple[str, ...]]:
    """A validated ``kb`` key as ``{model: (statements...)}``."""
    return {model: tuple(stmts) for model, stmts in (spec or {}).items()}


def scenario_of(header: ScenarioFile, doc: Document) -> Scenario:
    """The Scenario of a validated header; the ontology file is found relative to the file."""
    ontology = header.ontology
    if ontology not in ("commonsense", "none"):
        resolved = (Path(doc.file).parent / ontology).resolve()
        if not resolved.is_file():
            raise doc.error(("ontology",), f"no such ontology file: {resolved} "
                            "(give 'commonsense', 'none' or a path relative to this file)")
        ontology = str(resolved)
    return Scenario(ontology=ontology, robot=header.robot, speaker=header.speaker, kb=kb_mapping(header.kb),
                    path=Path(doc.file))


def load_scenario(path: Any = None) -> Scenario:
    """Read a scenario file (the built-in living room when ``path`` is None); DataFileError if malformed.

    A corpus file is a valid scenario too: it is then validated whole, and its header is used."""
    doc = datafiles.read(Path(path) if path is not None else BUILTIN_SCENARIO)
    is_corpus = isinstance(doc.data, dict) and ("cases" in doc.data or "suite" in doc.data)
    return scenario_of(doc.validate(CorpusHeader if is_corpus else ScenarioFile), doc)


def agents_of(mappings: Iterable[Mapping[str, Any]], speakers: Iterable[str], robot: str) -> list[str]:
    """Every agent model of a situation: model keys and speakers, minus the robot and ``all``, in order."""
    seen: dict[str, None] = {}
    for mapping in mappings:
        for model in mapping:
            if model not in (robot, ALL):
                seen[model] = None
    for speaker in speakers:
        if speaker not in (robot, ALL):
            seen[speaker] = None
    return list(seen)


def models_for(key: str, robot: str, agents: Iterable[str]) -> list[str]:
    """KB model names for a model key: the robot's own model, one agent's, or all of them for ``all``."""
    if key == ALL:
        return [robot_model(robot)] + [a for a in agents if a != robot]
    return [robot_model(robot) if key == robot else key]


def robot_model(robot: str) -> str:
    """The KB model that holds the robot's own beliefs: always the KB's ``myself``, whatever the robot's id."""
    from kb_client.api import ROBOT_MODEL
    return ROBOT_MODEL


def apply_kb(kb: Any, mapping: KBMapping, robot: str, agents: Iterable[str], action: str = "add") -> None:
    """Apply ``{model: statements}`` to the KB (``add``, ``remove`` or ``update``), ``all`` fanned out."""
    agents = list(agents)
    method = getattr(kb, action)
    for key, stmts in mapping.items():
        if stmts:
            method(list(stmts), models=models_for(key, robot, agents))


def new_kb(ontology: str = "commonsense", kb_address: str = "embedded", agents: Iterable[str] = ()) -> Any:
    """A KB holding only ``ontology`` (in the robot's model and each agent's): a new embedded KB, or a
    remote one reset. On a remote KB, ``commonsense`` means the server's own initial ontologies."""
    import kb_client

    if kb_address in ("embedded", "", None):
        if ontology in ("commonsense", "none"):
            return kb_client.connect("embedded", commonsense=(ontology == "commonsense"))
        return kb_client.connect("embedded", ontologies=[ontology], commonsense=False)
    kb = kb_client.connect(kb_address)
    reset_kb(kb, ontology, agents)
    return kb


def reset_kb(kb: Any, ontology: str = "commonsense", agents: Iterable[str] = ()) -> None:
    """Put an existing (remote) KB back to the initial state of ``ontology``, with a model per agent."""
    if ontology == "commonsense":
        kb.reset()
    else:
        kb.clear()
    for agent in agents:
        kb.create_model(agent)
    if ontology not in ("commonsense", "none"):
        # Models made after clear() start empty: the file goes into every model explicitly.
        # Read here and sent as statements: a KB server reads no client's files.
        from kb_client.files import read_statements
        kb.add(read_statements(ontology), models=["all"])


def prepare(kb: Any, mapping_list: Iterable[KBMapping], robot: str, agents: Iterable[str]) -> None:
    """Give every agent a model, then apply each ``{model: statements}`` mapping in order."""
    agents = list(agents)
    for agent in agents:
        kb.create_model(agent)
    for mapping in mapping_list:
        apply_kb(kb, mapping, robot, agents)


def build_kb(scenario: Scenario, kb_address: str = "embedded", kb: Any = None) -> Any:
    """A KB in the scenario's initial state: ontology, then the scenario's statements; every agent gets a model."""
    kb = new_kb(scenario.ontology, kb_address, scenario.agents()) if kb is None else kb
    prepare(kb, [scenario.kb], scenario.robot, scenario.agents())
    return kb
