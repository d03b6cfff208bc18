"""Helpers shared by the knowledge-base tests (a uniquely named module, so that
``import kb_helpers`` works whichever test folders pytest collects together)."""

import os
import queue
import time

DATA = os.path.join(os.path.dirname(__file__), "data")
MINI = os.path.join(DATA, "mini.ttl")
ORO_OWL = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared",
                                        "ontologies", "oro.owl"))
if not os.path.exists(ORO_OWL):
    ORO_OWL = "/work/shared/ontologies/oro.owl"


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
