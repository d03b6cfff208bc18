"""Partial-structure matching for the table-driven parser tests.

An expected value matches the parser's JSON when: a dict has a subset of the
keys, each matching; a list has the same length, element by element; a string
expected where a nominal group is found is compared with the group's words
("my nice blue bottle" = det + adjectives + noun); a string where a verbal group
is found is compared with its verb; anything else is compared with ``==``.
"""

from __future__ import annotations

from typing import Any

import yaml


def ng_words(ng: dict[str, Any]) -> str:
    words = [ng["det"]] if ng.get("det") else []
    words += [a for a, _ in ng.get("adjectives", [])]
    if ng.get("noun"):
        words.append(ng["noun"])
    return " ".join(words)


def mismatch(expected: Any, actual: Any, path: str = "$") -> str | None:
    """None when ``actual`` matches ``expected``, else a message naming the first difference."""
    if isinstance(expected, dict):
        if not isinstance(actual, dict):
            return f"{path}: expected an object, got {actual!r}"
        for key, value in expected.items():
            if key not in actual and value is None:
                continue            # optional keys (conjunction, fragment) are left out when null
            if key not in actual:
                return f"{path}: missing key {key!r} in {actual!r}"
            m = mismatch(value, actual[key], f"{path}.{key}")
            if m:
                return m
        return None
    if isinstance(expected, list):
        if not isinstance(actual, list):
            return f"{path}: expected a list, got {actual!r}"
        if len(expected) != len(actual):
            shown = [ng_words(a) if isinstance(a, dict) and "noun" in a else a for a in actual]
            return f"{path}: expected {len(expected)} items, got {len(actual)}: {shown!r}"
        for k, (e, a) in enumerate(zip(expected, actual)):
            m = mismatch(e, a, f"{path}[{k}]")
            if m:
                return m
        return None
    if isinstance(expected, str) and isinstance(actual, dict):
        if "noun" in actual:
            got = ng_words(actual)
        elif "verb" in actual:
            got = actual["verb"]
        else:
            return f"{path}: cannot compare {expected!r} with {actual!r}"
        return None if got == expected else f"{path}: expected {expected!r}, got {got!r}"
    if expected != actual:
        return f"{path}: expected {expected!r}, got {actual!r}"
    return None


class CaseLoader(yaml.SafeLoader):
    """YAML where only true/false are booleans (yes/no/on/off stay words: "prep: on")."""


CaseLoader.yaml_implicit_resolvers = {
    first: [(tag, rx) for tag, rx in resolvers if tag != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
import re  # noqa: E402

CaseLoader.add_implicit_resolver("tag:yaml.org,2002:bool", re.compile(r"^(?:true|false)$"), list("tf"))


def load_cases(path) -> list[dict[str, Any]]:
    with open(path, encoding="utf-8") as f:
        return yaml.load(f, Loader=CaseLoader) or []


def check_case(parse, case: dict[str, Any]) -> None:
    """Assert that ``parse`` gives what a table case expects (its ``pre`` and its ``s``)."""
    result = parse(case["text"]).to_json()
    if "pre" in case:
        assert result["preprocessed"] == case["pre"]
    problem = mismatch(case["s"], result["sentences"], "sentences")
    assert problem is None, problem
