"""Fixtures of the knowledge-base suite.

Every test uses ``kb`` (a fresh KB on the tiny fixture ontology) or the
``make_kb(**kwargs)`` factory, so the same suite can be re-run through other
KB implementations (e.g. RemoteKB over a socket) by overriding these fixtures.
"""

import os

import pytest

import kb_client

from kb_helpers import DATA, MINI, ORO_OWL  # shared helpers live in a uniquely named module


@pytest.fixture(params=["embedded", "remote"])
def make_kb(request, tmp_path):
    """Factory: ``make_kb(ontologies=[MINI], commonsense=False)`` -> a fresh KB, closed afterwards.

    Every test runs twice: on the EmbeddedKB itself, and through RemoteKB <-> a dialogs-kb
    server (real socket on 127.0.0.1) serving a fresh EmbeddedKB, whose data directory
    (where clients may load and save) are the test's ``tmp_path`` and the test ontologies'.
    """
    created = []

    def factory(ontologies=(MINI,), commonsense=False):
        kb = kb_client.connect("embedded", ontologies=list(ontologies), commonsense=commonsense)
        if request.param == "remote":
            from kb_client.access import Policy
            from kb_client.server import ServerThread
            dirs = (str(tmp_path), DATA, os.path.dirname(ORO_OWL))
            server = ServerThread(kb, policy=Policy(data_dirs=dirs)).start()
            created.append(server)
            kb = kb_client.connect(server.address, timeout=30)
        created.append(kb)
        return kb

    yield factory
    for kb in reversed(created):
        if hasattr(kb, "stop"):
            kb.stop()
        else:
            kb.close()


@pytest.fixture
def kb(make_kb):
    """A fresh KB holding the fixture ontology (tests/kb/data/mini.ttl)."""
    return make_kb()
