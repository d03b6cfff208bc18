"""Rules of the code base, checked on the source (issue 9, point 7).

- No import cycle in ``dialogs/``, ``kb_client/``, ``action_library/``: neither
  between modules nor between parts (a subpackage or top-level module, e.g.
  ``dialogs.resolution`` ↔ ``dialogs.verbalisation``). Imports inside functions count.
- No function over 80 lines outside ``tests/``.

The restructuring that removes today's offenders is under way, so each rule has
a list of the known offenders that may only shrink: a new offender fails, and
so does a listed one that no longer offends (remove it from the list).
"""

from __future__ import annotations

from code_rules import cycles, import_graph, long_functions, unit_graph

MAX_FUNCTION_LINES = 80
CODE = ("dialogs", "kb_client", "action_library", "bench")

KNOWN_MODULE_CYCLES: set[frozenset[str]] = set()
KNOWN_PART_CYCLES: set[frozenset[str]] = set()
KNOWN_LONG_FUNCTIONS: set[str] = set()


def _shown(cycle: frozenset[str]) -> str:
    return " ↔ ".join(sorted(cycle))


def _check_cycles(found: set[frozenset[str]], known: set[frozenset[str]], what: str) -> None:
    new = [c for c in found if not any(c <= k for k in known)]
    assert not new, f"new import cycle(s) between {what}: " + "; ".join(map(_shown, new))
    gone = [k for k in known if k not in found]
    assert not gone, (f"known cycle(s) between {what} changed or gone, update the list to what remains: "
                      + "; ".join(map(_shown, gone)) + f" (now: {'; '.join(map(_shown, found)) or 'none'})")


def test_no_import_cycle_between_modules():
    _check_cycles(cycles(import_graph()), KNOWN_MODULE_CYCLES, "modules")


def test_no_import_cycle_between_parts():
    _check_cycles(cycles(unit_graph(import_graph())), KNOWN_PART_CYCLES, "parts")


def test_no_function_over_80_lines():
    found = long_functions(MAX_FUNCTION_LINES, CODE)
    new = {k: v for k, v in found.items() if k not in KNOWN_LONG_FUNCTIONS}
    assert not new, f"functions over {MAX_FUNCTION_LINES} lines: " + ", ".join(f"{k} ({v})" for k, v in new.items())
    fixed = KNOWN_LONG_FUNCTIONS - set(found)
    assert not fixed, f"no longer over {MAX_FUNCTION_LINES} lines, remove from the list: {', '.join(sorted(fixed))}"


def test_the_rules_see_a_cycle_and_a_long_function(tmp_path):
    """The checks themselves can fail: a cycle through an import inside a function, and an 81-line function."""
    import code_rules

    graph = {"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}
    assert cycles(graph) == {frozenset({"a", "b", "c"})}
    assert cycles(unit_graph({"dialogs.x.m": {"dialogs.y.n"}, "dialogs.y.n": {"dialogs.x.k"}})) == \
        {frozenset({"dialogs.x", "dialogs.y"})}

    pkg = tmp_path / "pkg"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "one.py").write_text("from pkg import two\n")
    (pkg / "two.py").write_text("def later():\n    from . import one\n    return one\n")
    body = "".join(f"    x{i} = {i}\n" for i in range(80))
    (pkg / "long.py").write_text(f"class K:\n    def f(self):\n{body}".replace("\n    x", "\n        x"))
    old_root, old_packages = code_rules.ROOT, code_rules.PACKAGES
    code_rules.ROOT, code_rules.PACKAGES = tmp_path, ("pkg",)
    try:
        assert cycles(code_rules.import_graph()) == {frozenset({"pkg.one", "pkg.two"})}
        assert code_rules.long_functions(80, ("pkg",)) == {"pkg/long.py::K.f": 81}
    finally:
        code_rules.ROOT, code_rules.PACKAGES = old_root, old_packages
