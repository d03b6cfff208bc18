"""The commit stage: a unit's outcome is written to the KB, and only then to the dialogue's memory.

The statements of the outcome go to their models (as they are, or kept
consistent); the ids it talked about join the anaphora history; the individuals
it was about are marked ``ActiveConcept`` in the robot's model for a short time
(thesis 3.2.3). A unit that is not committed leaves no trace anywhere.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional

from dialogs.document import Clash, Refused, Unit
from dialogs.gateway import Gateway
from dialogs.resolution.context import DialogueContext
from dialogs.statements import Statement, is_name

ACTIVE_LIFESPAN = "short_term"
MAX_ACTIVE = 10          # concepts marked ActiveConcept per sentence (the referents, not whole query results)


@dataclass
class Changes:
    """What a turn changed, per model, as the Reply reports it."""

    added: dict[str, list[str]] = field(default_factory=dict)
    removed: dict[str, list[str]] = field(default_factory=dict)

    def note(self, book: dict, model: str, stmts) -> None:
        bucket = book.setdefault(model, [])
        for s in stmts:
            if str(s) not in bucket:
                bucket.append(str(s))


def commit(unit: Unit, k: Gateway, context: DialogueContext, changes: Changes,
           topic: tuple = (None, None)) -> Optional[Refused]:
    """Write the unit's outcome; returns why the speaker's model refused it, or None (then it is committed)."""
    out = unit.outcome
    for model, stmts in out.remove:
        gone = k.remove(list(stmts), models=[model])
        changes.note(changes.removed, model, gone)
    for model, stmts in out.add:
        k.add(list(stmts), models=[model])
        changes.note(changes.added, model, stmts)
    for model, stmts in out.safe_add:
        rejected = k.safe_add(list(stmts), models=[model])
        refused = {s for s, _ in rejected}
        if refused and model == k.speaker:
            bad = next((s for s in stmts if str(s) in refused), stmts[0])
            return Refused(Clash(bad, "plain"))
        changes.note(changes.added, model, [s for s in stmts if str(s) not in refused])
    remember(unit, k, context, changes, topic)
    unit.committed = True
    return None


def remember(unit: Unit, k: Gateway, context: DialogueContext, changes: Changes, topic: tuple) -> None:
    """The anaphora history and the active concepts (short-term memory, thesis 3.2.3).

    ``topic``: (class, noun) of the first thing spoken about, for "the green one" when the outcome names none."""
    out = unit.outcome
    if out.kind == "failure":
        return
    mentions = [m for m in out.mentions if isinstance(m, str)]
    # what a statement or an order named is the plausible antecedents of "it"; after a question, its topic
    named = tuple(i for g in unit.groundings.values() for i in g.ids) if out.kind == "ack" else ()
    if out.topic_class:
        context.note(mentions, out.topic_class, out.topic_noun, named=named)
    else:
        context.note(mentions, *topic, named=named)
    plural = [g.ids for g in unit.groundings.values() if len(g.ids) > 1]
    if plural:
        context.last_plural = plural[-1]
    active = [a for a in dict.fromkeys(out.active) if isinstance(a, str) and is_name(a)][:MAX_ACTIVE]
    if active:
        stmts = [Statement(a, "rdf:type", "ActiveConcept") for a in active]
        k.add(stmts, models=[k.robot], lifespan=ACTIVE_LIFESPAN)
        changes.note(changes.added, k.robot, stmts)
