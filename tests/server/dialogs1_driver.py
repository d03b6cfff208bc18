"""Run the original Dialogs 1.0 (PyPI ``dialogs==1.0``, via pykb) on one sentence against a KB server.

Runs inside its own virtual environment (its ``dialogs`` package clashes with ours):
``python dialogs1_driver.py HOST PORT SPEAKER SENTENCE`` prints one JSON line
``{"statements": [...], "reply": "..."}`` with what Dialogs 1.0 sent to the knowledge base.
"""

import json
import logging
import os
import sys


def main(host, port, speaker, sentence):
    logging.basicConfig(level=logging.WARNING, stream=sys.stderr)
    from dialogs.resources_manager import ResourcePool
    from dialogs.dialog_core import Dialog

    data_path = os.path.join(sys.prefix, "share", "dialogs") + os.sep  # installed by its setup.py
    ResourcePool().init(kb_host=host, kb_port=int(port), data_path=data_path)
    if type(ResourcePool().ontology_server).__name__ != "KB":
        raise SystemExit("Dialogs 1.0 could not connect to the knowledge base at %s:%s" % (host, port))
    ResourcePool().ontology_server.revise([speaker + " rdf:type Agent"], {"method": "add"})
    dialog = Dialog(speaker)
    dialog.start()
    try:
        statements, (_sentence, reply) = dialog.test(speaker, sentence)
    finally:
        dialog.stop()
        dialog.join()
        ResourcePool().close()
    print(json.dumps({"statements": statements, "reply": reply}), flush=True)


if __name__ == "__main__":
    main(*sys.argv[1:5])
