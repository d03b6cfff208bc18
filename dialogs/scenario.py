"""Scenarios: the initial situation of a dialogue (ontology, robot, speaker, knowledge per model).

A scenario file is YAML with the suite-header keys of the corpus format
(``../shared/spec/corpus-format.md``): ``ontology``, ``robot``, ``speaker`` and
``kb`` (model → statements). The evaluation harness (suite kb + case kb) and
``dialogs chat|serve|xmpp --scenario`` share this one implementation, so a scene
behaves the same in a test and in a live chat.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Mapping, Optional

import yaml

from dialogs.evaluation.patterns import PatternError, parse_statement

BUILTIN_SCENARIO = Path(__file__).parent / "data" / "living_room.yaml"
ALL = "all"
_ID = re.compile(r"^[A-Za-z_][A-Za-z0-9_.\-]*$")
HEADER_KEYS = ("ontology", "robot", "speaker", "kb")

KBMapping = Mapping[str, tuple[str, ...]]


class ScenarioError(ValueError):
    """A malformed scenario or corpus file; the message names the file, the case and the key."""

    def __init__(self, file: Any, key: str, message: str, case: Optional[str] = None):
        self.file, self.key, self.case, self.reason = str(file), key, case, message
        where = f"{self.file}: " + (f"case {case!r}: " if case is not None else "") + f"key {key!r}"
        super().__init__(f"{where}: {message}")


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


class _Loader(yaml.SafeLoader):
    """YAML 1.2-style booleans: only true/false, so that ``say: no`` or ``answer: yes`` stay strings."""


_Loader.yaml_implicit_resolvers = {
    first: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_Loader.add_implicit_resolver("tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
                              list("tTfF"))


def read_yaml(path: Path) -> Any:
    """Parse one YAML file (UTF-8), turning read and syntax errors into ScenarioError."""
    try:
        with open(path, encoding="utf-8") as stream:   # a stream: YAML errors then name the file
            return yaml.load(stream, Loader=_Loader)
    except (OSError, UnicodeDecodeError) as exc:
        raise ScenarioError(path, "(file)", f"cannot read the file: {exc}") from None
    except yaml.YAMLError as exc:
        raise ScenarioError(path, "(file)", f"invalid YAML: {exc}".replace("\n", " ")) from None


def check_id(value: Any, file: Any, key: str, case: Optional[str] = None) -> str:
    """An agent/model id: a non-empty word usable as a KB term."""
    if not isinstance(value, str) or not _ID.match(value):
        raise ScenarioError(file, key, f"must be an id (a word like 'human'), got {value!r}", case)
    return value


def parse_statements(value: Any, file: Any, key: str, case: Optional[str] = None, *,
                     patterns: bool = False) -> tuple[str, ...]:
    """A list of statements (or patterns): each a string of three well-formed terms."""
    if isinstance(value, str):
        value = [value]
    if not isinstance(value, list):
        raise ScenarioError(file, key, f"must be a list of statements, got {type(value).__name__}", case)
    out = []
    for i, stmt in enumerate(value):
        try:
            parse_statement(stmt, allow_patterns=patterns)
        except PatternError as exc:
            raise ScenarioError(file, f"{key}[{i}]", str(exc), case) from None
        out.append(stmt.strip())
    return tuple(out)


def parse_kb_mapping(value: Any, file: Any, key: str = "kb", case: Optional[str] = None) -> dict[str, tuple[str, ...]]:
    """``{model: [statements]}`` as found under a ``kb`` key or a ``before`` change."""
    if value is None:
        return {}
    if not isinstance(value, dict):
        raise ScenarioError(file, key, "must be a mapping model → list of statements", case)
    out: dict[str, tuple[str, ...]] = {}
    for model, stmts in value.items():
        check_id(model, file, f"{key}.{model}", case)
        out[model] = parse_statements(stmts if stmts is not None else [], file, f"{key}.{model}", case)
    return out


def scenario_from_mapping(data: Any, path: Optional[Path], *, extra_keys: Iterable[str] = ()) -> Scenario:
    """Validate the header keys of a scenario/corpus mapping; other keys must be in ``extra_keys``."""
    file = path if path is not None else "(scenario)"
    if not isinstance(data, dict):
        raise ScenarioError(file, "(file)", "must hold one YAML mapping")
    allowed = set(HEADER_KEYS) | set(extra_keys)
    for key in data:
        if key not in allowed:
            raise ScenarioError(file, str(key), f"unknown key (expected one of: {', '.join(sorted(allowed))})")
    ontology = data.get("ontology", "commonsense")
    if not isinstance(ontology, str) or not ontology.strip():
        raise ScenarioError(file, "ontology", "must be 'commonsense', 'none' or a file path")
    if ontology not in ("commonsense", "none"):
        base = Path(path).parent if path is not None else Path.cwd()
        resolved = (base / ontology).resolve()
        if not resolved.is_file():
            raise ScenarioError(file, "ontology", f"no such ontology file: {resolved}")
        ontology = str(resolved)
    robot = check_id(data.get("robot", "myself"), file, "robot")
    speaker = check_id(data.get("speaker", "human"), file, "speaker")
    kb = parse_kb_mapping(data.get("kb"), file, "kb")
    return Scenario(ontology=ontology, robot=robot, speaker=speaker, kb=kb, path=Path(path) if path else None)


def load_scenario(path: Any = None) -> Scenario:
    """Read a scenario file (the built-in living room when ``path`` is None)."""
    path = Path(path) if path is not None else BUILTIN_SCENARIO
    data = read_yaml(path)
    # A corpus file is a valid scenario too: its suite/cases keys are simply not used here.
    return scenario_from_mapping(data, path, extra_keys=("suite", "description", "cases"))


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
