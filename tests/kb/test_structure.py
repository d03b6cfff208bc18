"""Rules of the house for kb_client, checked on its source with ``ast`` (issue 9, points 6-8).

No import cycle between kb_client's modules (imports inside functions count), no function
over 80 lines, and no broad ``except`` that turns a bug into a normal result: a handler of
``Exception``/``BaseException`` (or a bare one) must log with the traceback or re-raise.
"""

import ast
import os

import pytest

import kb_client

PACKAGE_DIR = os.path.dirname(kb_client.__file__)
MAX_FUNCTION_LINES = 80


def _modules() -> dict:
    """Module name -> parsed tree, for every kb_client source file."""
    out = {}
    for name in sorted(os.listdir(PACKAGE_DIR)):
        if name.endswith(".py"):
            mod = "kb_client" if name == "__init__.py" else "kb_client." + name[:-3]
            with open(os.path.join(PACKAGE_DIR, name), encoding="utf-8") as f:
                out[mod] = ast.parse(f.read(), filename=name)
    return out


def _imports(tree, modules) -> set:
    """kb_client modules a module imports, anywhere in its body (functions included)."""
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name in modules)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            for a in node.names:
                sub = f"{node.module}.{a.name}"
                if sub in modules:
                    found.add(sub)
                elif node.module in modules:
                    found.add(node.module)
    return found


def find_cycle(graph: dict):
    """A list of modules forming an import cycle, or None."""
    state, stack = {}, []

    def visit(m):
        state[m] = "open"
        stack.append(m)
        for n in sorted(graph.get(m, ())):
            if state.get(n) == "open":
                return stack[stack.index(n):] + [n]
            if n not in state:
                cycle = visit(n)
                if cycle:
                    return cycle
        state[m] = "done"
        stack.pop()
        return None

    for m in sorted(graph):
        if m not in state:
            cycle = visit(m)
            if cycle:
                return cycle
    return None


def test_the_cycle_finder_finds_cycles():
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"b"}, "b": set()}) is None


def test_no_import_cycles():
    modules = _modules()
    graph = {m: _imports(tree, modules) - {m} for m, tree in modules.items()}
    # a submodule importing the package itself would close a loop through __init__
    graph = {m: deps - ({"kb_client"} if m != "kb_client" else set()) for m, deps in graph.items()}
    assert find_cycle(graph) is None


@pytest.mark.parametrize("module", sorted(_modules()))
def test_functions_are_short(module):
    tree = _modules()[module]
    long = [f"{n.name} ({n.end_lineno - n.lineno + 1} lines)" for n in ast.walk(tree)
            if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef))
            and n.end_lineno - n.lineno + 1 > MAX_FUNCTION_LINES]
    assert not long


def _is_broad(handler: ast.ExceptHandler) -> bool:
    names = []
    if handler.type is None:
        return True
    for t in (handler.type.elts if isinstance(handler.type, ast.Tuple) else [handler.type]):
        names.append(t.id if isinstance(t, ast.Name) else getattr(t, "attr", ""))
    return any(n in ("Exception", "BaseException") for n in names)


def _logs_or_raises(handler: ast.ExceptHandler) -> bool:
    for node in ast.walk(handler):
        if isinstance(node, ast.Raise):
            return True
        if isinstance(node, ast.Call) and getattr(node.func, "attr", "") == "exception":
            return True
    return False


@pytest.mark.parametrize("module", sorted(_modules()))
def test_broad_excepts_log_or_reraise(module):
    tree = _modules()[module]
    bad = [f"line {h.lineno}" for h in ast.walk(tree)
           if isinstance(h, ast.ExceptHandler) and _is_broad(h) and not _logs_or_raises(h)]
    assert not bad
