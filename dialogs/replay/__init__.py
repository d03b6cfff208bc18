"""``dialogs replay``: play a recorded session (``dialogs serve --record``, ``dialogs-kb --record``) again.

A recording is JSON Lines (``kb_client/record.py``). The replay builds a fresh
KB as the recording's header says, then, in the recorded order (and pace, unless
``--fast``): re-issues every KB request that came from a client, runs every
dialogue step (a session opened, a turn) through a new ``Session`` and checks
that the requests the step makes and the reply it gives are the recorded ones.
The first difference is reported with its line number (``runner``), modulo the
ids and timestamps that differ between two runs by design (``compare``).
"""
