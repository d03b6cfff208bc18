"""Serve a real knowledge_core 2.8.10 KnowledgeCore over its own socket front-end (peer for interop tests and bench).

Its ``knowledge_core`` launcher only works as ``__main__`` (its accept handler reads a global
``kb``) and insists on ROS, so we reuse its channel class and run the same loop ourselves.
Usage: ``python knowledgecore_server.py PORT [ONTOLOGY...]`` (PORT 0: any free port); prints
``READY <port> reasoner=<bool>`` when listening. Note: knowledge_core binds every interface.
"""

import asyncore
import os
import runpy
import shutil
import signal
import sys
import warnings


def load_frontend():
    """The channel/server classes of the installed ``knowledge_core`` script (its real wire code)."""
    script = shutil.which("knowledge_core", path=os.path.dirname(sys.executable)) or shutil.which("knowledge_core")
    if not script:
        raise SystemExit("knowledge_core script not found (pip install knowledgecore==2.8.10)")
    namespace = runpy.run_path(script, run_name="knowledge_core_script")
    return namespace["KnowledgeCoreChannel"], namespace["KnowledgeCoreServer"]


def main(argv):
    warnings.simplefilter("ignore", DeprecationWarning)
    port, ontologies = int(argv[0]), argv[1:]
    Channel, Server = load_frontend()
    from knowledge_core.kb import KnowledgeCore

    kb = KnowledgeCore(ontologies)

    class PeerServer(Server):
        def handle_accept(self):
            conn, addr = self.accept()
            Channel(self, conn, addr, self.kb)

    server = PeerServer(port, kb)
    running = [True]
    signal.signal(signal.SIGTERM, lambda *_: running.__setitem__(0, False))
    port = server.socket.getsockname()[1]  # port 0: the kernel picked one
    print("READY %d reasoner=%s" % (port, kb.reasoner_enabled), flush=True)
    try:
        while running[0]:
            asyncore.loop(timeout=0.02, count=1)
            kb.process()
    except KeyboardInterrupt:
        pass
    server.close()


if __name__ == "__main__":
    main(sys.argv[1:])
