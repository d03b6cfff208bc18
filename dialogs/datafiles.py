"""Data files (YAML) read with their line numbers and validated by a pydantic schema.

Every data file of the project (action library, scenarios, corpus files, the
pipeline's language data) goes through ``load(path, Schema)``. A mistake is one
``DataFileError`` that names the file, the line and the key path::

    actions.yaml:42: actions.give.synonym: unknown key (did you mean 'synonyms'?)

Schemas derive from ``Schema`` (unknown keys are refused, values are not
coerced: ``optional: "yes"`` is an error, not ``True``). YAML booleans are only
``true``/``false``, so ``say: no`` or a preposition ``on`` stay words.
"""

from __future__ import annotations

import difflib
import re
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional, Union

import yaml
from pydantic import BaseModel, ConfigDict, ValidationError

KeyPath = tuple[Union[str, int], ...]   # a key path: ("actions", "give", "roles", 2, "slot")


class Schema(BaseModel):
    """Base of every data-file schema: unknown keys are errors, values keep their YAML type."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)


class DataFileError(ValueError):
    """A data file that cannot be used: ``file:line: key.path: reason`` (several problems, one per line)."""

    def __init__(self, file: Any, key: str, reason: str, line: Optional[int] = None, case: Optional[str] = None,
                 more: tuple["DataFileError", ...] = ()):
        self.file, self.key, self.reason, self.line, self.case = str(file), key, reason, line, case
        self.more = more
        super().__init__("\n".join([self.one_line()] + [m.one_line() for m in more]))

    def one_line(self) -> str:
        """This problem alone, on one line."""
        where = self.file + (f":{self.line}" if self.line else "")
        case = f"case {self.case!r}: " if self.case is not None else ""
        return f"{where}: {case}{self.key}: {self.reason}"


class _Loader(yaml.SafeLoader):
    """YAML 1.2-style booleans: only true/false (``no``, ``on``, ``yes`` stay strings)."""


_Loader.yaml_implicit_resolvers = {
    first: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_Loader.add_implicit_resolver("tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
                              list("tTfF"))


def key_text(path: KeyPath) -> str:
    """``("actions", "give", "roles", 2)`` → ``actions.give.roles[2]``; the empty path is ``(file)``."""
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out or "(file)"


@dataclass
class Document:
    """A parsed data file: its data, and the line of every key and list item (1-based)."""

    file: str
    data: Any
    lines: dict[KeyPath, int] = field(default_factory=dict)

    def line(self, path: KeyPath) -> Optional[int]:
        """The line of ``path``, or of its nearest ancestor the file has (a missing key: its parent)."""
        path = tuple(path)
        while path and path not in self.lines:
            path = path[:-1]
        return self.lines.get(path)

    def error(self, path: KeyPath, reason: str, case: Optional[str] = None) -> DataFileError:
        """A DataFileError for ``path`` with its line."""
        return DataFileError(self.file, key_text(path), reason, self.line(path), case)

    def validate(self, schema: type[Schema], case_of=None) -> Any:
        """The data as an instance of ``schema``; every problem in one DataFileError.

        ``case_of(path)`` may name the corpus case a path lies in (for the messages)."""
        try:
            return schema.model_validate(self.data)
        except ValidationError as exc:
            problems = sorted((self._problem(e, schema, case_of) for e in exc.errors()), key=lambda p: p.line or 0)
            raise DataFileError(problems[0].file, problems[0].key, problems[0].reason, problems[0].line,
                                problems[0].case, tuple(problems[1:])) from None

    def _problem(self, err: dict, schema: type[Schema], case_of) -> DataFileError:
        """One pydantic error as a DataFileError on the data's own key path."""
        path = self._data_path(err["loc"], missing=err["type"] == "missing")
        reason = _reason(err, schema, path)
        return self.error(path, reason, case_of(path) if case_of else None)

    def _data_path(self, loc: tuple, missing: bool) -> KeyPath:
        """The parts of a pydantic location that are keys or indexes of the data (type tags dropped)."""
        path: list = []
        node = self.data
        for part in loc:
            if isinstance(node, dict) and part in node:
                node = node[part]
            elif isinstance(node, list) and isinstance(part, int) and 0 <= part < len(node):
                node = node[part]
            else:
                continue
            path.append(part)
        if missing and loc and isinstance(loc[-1], str):
            path.append(loc[-1])      # a missing key: named, though the file does not have it
        return tuple(path)


def _reason(err: dict, schema: type[Schema], path: KeyPath) -> str:
    """A short reason in words for one pydantic error."""
    kind, got = err["type"], err.get("input")
    if kind == "extra_forbidden":
        allowed = _fields_at(schema, path[:-1])
        close = difflib.get_close_matches(str(path[-1]), allowed, n=1, cutoff=0.6) if allowed else []
        if close:
            return f"unknown key (did you mean {close[0]!r}?)"
        return "unknown key" + (f" (expected one of: {', '.join(allowed)})" if allowed else "")
    if kind == "missing":
        return "missing (required)"
    message = err["msg"]
    if message.startswith("Value error, "):
        return message[len("Value error, "):]
    if message.startswith("Assertion failed, "):
        return message[len("Assertion failed, "):]
    return f"{message[0].lower()}{message[1:]}, got {_shown(got)}"


def _shown(value: Any) -> str:
    """A value for a message: short, on one line."""
    text = " ".join(repr(value).split())
    return text if len(text) <= 60 else text[:59] + "…"


def _fields_at(schema: Any, path: KeyPath) -> list[str]:
    """The keys the schema allows at ``path`` (a mapping), or [] when that is not a schema model."""
    node = schema
    for part in path:
        node = _inner(node, part)
        if node is None:
            return []
    node = _unwrap(node)
    if isinstance(node, type) and issubclass(node, BaseModel):
        return [f.alias or name for name, f in node.model_fields.items()]
    return []


def _unwrap(tp: Any) -> Any:
    """Optional[X] / Annotated[X, ...] → X."""
    while True:
        origin = typing.get_origin(tp)
        if origin is typing.Annotated:
            tp = typing.get_args(tp)[0]
        elif origin in (Union, types.UnionType):
            args = [a for a in typing.get_args(tp) if a is not type(None)]
            if len(args) != 1:
                return tp
            tp = args[0]
        else:
            return tp


def _inner(tp: Any, part: Union[str, int]) -> Any:
    """The type found under key/index ``part`` of a value of type ``tp``."""
    tp = _unwrap(tp)
    if isinstance(tp, type) and issubclass(tp, BaseModel):
        f = tp.model_fields.get(part) if isinstance(part, str) else None
        return f.annotation if f else None
    origin, args = typing.get_origin(tp), typing.get_args(tp)
    if origin is dict and len(args) == 2:
        return args[1]
    if origin in (list, tuple) and args:
        return args[0]
    return None


def _positions(node: yaml.Node, loader: yaml.SafeLoader, path: KeyPath, lines: dict[KeyPath, int]) -> None:
    """Record the line of every key (the key's own line) and list item under ``node``."""
    if isinstance(node, yaml.MappingNode):
        for key_node, value_node in node.value:
            key = loader.construct_object(key_node, deep=True)
            if isinstance(key, (str, int)) and not isinstance(key, bool):
                lines[path + (key,)] = key_node.start_mark.line + 1
                _positions(value_node, loader, path + (key,), lines)
    elif isinstance(node, yaml.SequenceNode):
        for i, item in enumerate(node.value):
            lines[path + (i,)] = item.start_mark.line + 1
            _positions(item, loader, path + (i,), lines)


def parse(text: str, file: str = "(text)") -> Document:
    """Parse YAML text into a Document; a syntax error is a DataFileError with its line."""
    loader = _Loader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            return Document(file, None, {(): 1})
        lines: dict[KeyPath, int] = {(): node.start_mark.line + 1}
        _positions(node, loader, (), lines)
        return Document(file, loader.construct_document(node), lines)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        reason = " ".join(f"invalid YAML: {exc.problem or exc.context}".split())
        raise DataFileError(file, "(file)", reason, mark.line + 1 if mark else None) from None
    except yaml.YAMLError as exc:
        raise DataFileError(file, "(file)", " ".join(f"invalid YAML: {exc}".split())) from None
    finally:
        loader.dispose()


def read(path: Union[str, Path]) -> Document:
    """Read and parse one YAML file (UTF-8); read errors are DataFileErrors too."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise DataFileError(path, "(file)", f"cannot read the file: {exc}") from None
    return parse(text, str(path))


def load(path: Union[str, Path], schema: type[Schema]) -> Any:
    """Read ``path`` and validate it against ``schema`` (an instance of it, or DataFileError)."""
    return read(path).validate(schema)
