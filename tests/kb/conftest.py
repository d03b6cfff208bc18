"""Fixtures of the knowledge-base suite.

Every test uses ``kb`` (a fresh KB on the tiny fixture ontology) or the
``make_kb(**kwargs)`` factory, so the same suite can be re-run through other
KB implementations (e.g. RemoteKB over a socket) by overriding these fixtures.
"""

import os
import queue
import time

import pytest

import kb_client

DATA = os.path.join(os.path.dirname(__file__), "data")
MINI = os.path.join(DATA, "mini.ttl")
ORO_OWL = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared",
                                        "ontologies", "oro.owl"))
if not os.path.exists(ORO_OWL):
    ORO_OWL = "/work/shared/ontologies/oro.owl"


@pytest.fixture(params=["embedded", "remote"])
def make_kb(request):
    """Factory: ``make_kb(ontologies=[MINI], commonsense=False)`` -> a fresh KB, closed afterwards.

    Every test runs twice: on the EmbeddedKB itself, and through RemoteKB <-> a dialogs-kb
    server (real socket on 127.0.0.1) serving a fresh EmbeddedKB.
    """
    created = []

    def factory(ontologies=(MINI,), commonsense=False):
        kb = kb_client.connect("embedded", ontologies=list(ontologies), commonsense=commonsense)
        if request.param == "remote":
            from kb_client.server import ServerThread
            server = ServerThread(kb).start()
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


def wait_for(predicate, timeout=3.0, step=0.02):
    """Poll ``predicate`` until it is true or ``timeout`` seconds pass; return its last value."""
    deadline = time.time() + timeout
    while True:
        value = predicate()
        if value or time.time() > deadline:
            return value
        time.sleep(step)


class Collector:
    """Event callback that stores every delivery in a queue."""

    def __init__(self):
        self.q = queue.Queue()

    def __call__(self, bindings):
        self.q.put(bindings)

    def get(self, timeout=2.0):
        return self.q.get(timeout=timeout)

    def empty_after(self, delay=0.3):
        time.sleep(delay)
        return self.q.empty()
