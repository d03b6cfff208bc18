"""Run the original Dialogs 1.0 over a small corpus of thesis examples against a KB server.

Runs inside Dialogs 1.0's own virtual environment (see ``dialogs1_env.py``):
``python dialogs1_corpus.py HOST PORT CORPUS.json`` prints one JSON line: for each case, for
each turn, what Dialogs 1.0 said (its questions go to stdout), the statements it produced
and its verbalised reply. The corpus: ``[{"id", "speaker", "kb": {model: [stmts]},
"turns": [{"say", "answer" (optional: the reply to a clarification question)}]}]``.
"""

import contextlib
import io
import json
import logging
import os
import sys


def run_case(case):
    from dialogs.resources_manager import ResourcePool
    from dialogs.dialog_core import Dialog

    kb = ResourcePool().ontology_server
    kb.reset()
    speaker = case["speaker"]
    kb.revise([speaker + " rdf:type Human"], {"method": "add"})
    for model, stmts in case["kb"].items():
        kb.revise(stmts, {"method": "add", "models": [ResourcePool().get_model_mapping(model)]})
    dialog = Dialog(speaker)
    dialog.start()
    turns = []
    try:
        for turn in case["turns"]:
            said = io.StringIO()
            with contextlib.redirect_stdout(said):
                statements, (_sentence, reply) = dialog.test(speaker, turn["say"], turn.get("answer"))
            turns.append({"say": turn["say"], "said": said.getvalue(), "statements": statements,
                          "reply": reply or ""})
    finally:
        dialog.stop()
        dialog.join()
    return {"id": case["id"], "turns": turns}


def main(host, port, corpus):
    logging.basicConfig(level=logging.WARNING, stream=sys.stderr)
    from dialogs.resources_manager import ResourcePool

    data_path = os.path.join(sys.prefix, "share", "dialogs") + os.sep  # installed by its setup.py
    ResourcePool().init(kb_host=host, kb_port=int(port), data_path=data_path)
    if type(ResourcePool().ontology_server).__name__ != "KB":
        raise SystemExit("Dialogs 1.0 could not connect to the knowledge base at %s:%s" % (host, port))
    with open(corpus) as f:
        cases = json.load(f)
    try:
        results = [run_case(case) for case in cases]
    finally:
        ResourcePool().close()
    print(json.dumps(results), flush=True)


if __name__ == "__main__":
    main(*sys.argv[1:4])
