"""Suite-wide test policy: what a test needs from the machine, and which tests are slow.

``@pytest.mark.needs("prosody", "openssl", file=PATH)``: the test needs these
programs on the PATH (system packages) or this file. Off CI a missing one skips
the test with the reason; under ``CI=true`` it FAILS, so that a broken install
step in ``.ci/run`` cannot go unseen.

``@pytest.mark.slow``: left out by ``make test-fast`` (``-m "not slow"``), the
edit-test loop; ``make test`` runs everything. Folders whose owners have not
marked their slow tests yet are listed in ``SLOW_ELSEWHERE``.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

TESTS = Path(__file__).parent

#: Slow tests (node-id prefixes) in folders that carry no marker of their own yet.
SLOW_ELSEWHERE = (
    "ontology/test_commonsense.py::test_living_room_scene_is_consistent",
    "ontology/test_commonsense.py::test_one_object_with_two_colours_is_inconsistent",
    "server/test_server.py::test_twenty_concurrent_clients_lose_and_duplicate_nothing",
    "server/test_server.py::test_dialogs_kb_",
    "server/test_remote.py::test_large_writes_are_chunked_but_stay_all_or_nothing",
    "server/test_remote.py::test_connect_timeout",
    "server/test_remote.py::test_reconnects_and_resubscribes_after_a_server_restart",
    "server/test_remote.py::test_silent_server_gives_a_read_timeout",
    "server/test_knowledgecore.py::",
    "server/test_dialogs1.py::",
    "server/test_pykb.py::",
    "kb/test_reasoning.py::test_owl_rl_rule_matches_owlrl",
    "kb/test_reasoning.py::test_incremental_",
    "kb/test_memory_events.py::",
)


def under_ci() -> bool:
    """True when the suite runs in CI (``CI`` set, and not to 0/false)."""
    return os.environ.get("CI", "").strip().lower() not in ("", "0", "false", "no")


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Mark the listed tests of other folders slow; a listed prefix that matches nothing is an error."""
    used = set()
    collected_files = set()
    for item in items:
        node = Path(item.path).relative_to(TESTS).as_posix() + "::" + item.name if _inside(item) else None
        if node is None:
            continue
        collected_files.add(node.split("::")[0])
        for prefix in SLOW_ELSEWHERE:
            if node.startswith(prefix):
                item.add_marker(pytest.mark.slow)
                used.add(prefix)
    stale = [p for p in SLOW_ELSEWHERE if p.split("::")[0] in collected_files and p not in used]
    if stale:
        raise pytest.UsageError(f"tests/conftest.py SLOW_ELSEWHERE names no test: {', '.join(stale)}")


def _inside(item: pytest.Item) -> bool:
    try:
        Path(item.path).relative_to(TESTS)
        return True
    except ValueError:
        return False


def pytest_runtest_setup(item: pytest.Item) -> None:
    """Skip, or fail under CI, a test whose ``needs`` are missing on this machine."""
    missing = []
    for mark in item.iter_markers("needs"):
        missing += [f"program {name!r}" for name in mark.args if shutil.which(name) is None]
        path = mark.kwargs.get("file")
        if path is not None and not Path(path).exists():
            missing.append(f"file {path}")
    if not missing:
        return
    what = ", ".join(missing)
    if under_ci():
        pytest.fail(f"missing under CI: {what} (.ci/run installs the system packages; CI lays shared/ beside the "
                    "clone)", pytrace=False)
    pytest.skip(f"missing: {what}")
