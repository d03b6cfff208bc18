"""Orders and desires become ``speaker desires ?sit`` situations (thesis 5.3.2, figure 5.5).

"Give me the banana", "please give...", "can you give me...", "I want you to
give me...", "I'd like the juice" all express the same thing: an agent
desires a situation where an action (typed by the action library) is performed
with its thematic roles. Each sentence creates its own situations: nothing
leaks into the next turn. Resolution grounded the actions; here they become
statements, checked against the robot's model.
"""

from __future__ import annotations

from dialogs import forms
from dialogs.document import NoContent, Outcome, Refused, SaidAction, Speech, failed
from dialogs.interpretation.outcome import Interpreter, Reading
from dialogs.statements import Statement, new_id


def requested(r: Reading, i: Interpreter) -> list[tuple[str, object]]:
    """(who desires, action) for each action the sentence requests, in the order it says them."""
    sentence, vocab = r.sentence, i.vocab
    speaker = i.k.speaker
    order = r.action("order")
    if order is not None:
        return [(speaker, order)]
    out = []
    for j, vg in enumerate(sentence.verbs):
        key = f"verbs.{j}"
        if sentence.type == "statement" and forms.is_goal(vg, vocab):
            desirer = r.g("subject.0")
            who = desirer.id if desirer is not None and desirer.ok else speaker
            secondary = [r.action(f"{key}.secondary.{m}") for m in range(len(vg.secondary))]
            out += [(who, a) for a in secondary + [r.action(f"{key}.goal")] if a is not None]
            continue
        action = r.action(key)
        if action is not None:
            out.append((speaker, action))
    return out


def interpret_desire(r: Reading, i: Interpreter) -> Outcome:
    """One desired situation per requested action; refused ones ("don't give me...") are only said."""
    requests = requested(r, i)
    failure = next((a.cause for _, a in requests if a.cause is not None), None) or \
        next((g.cause for k, g in r.unit.groundings.items() if g.cause is not None and k.startswith(r.prefix)), None)
    if failure is not None:
        return failed(failure)
    if not requests:
        return failed(NoContent())
    stmts: list[Statement] = []
    said: list[SaidAction] = []
    situations: list[str] = []
    for desirer, action in requests:
        parts = tuple((f.slot, f.prep, f.grounding.ids, f.grounding.group, f.grounding.among) for f in action.fillers)
        wanted = tuple((f.grounding.ids, f.grounding.group, f.grounding.among) for f in action.fillers
                       if f.slot == "direct_object")
        said.append(SaidAction(action.performer, action.verb, will=not action.negative, parts=parts,
                               desirer=desirer, wanted=wanted))
        if action.negative:
            continue
        sit = new_id(action.concept)
        stmts += action.facts()
        stmts += [Statement(desirer, "desires", sit)] + action.statements(sit)
        situations.append(sit)
    models = [i.k.speaker, i.k.robot] if i.k.speaker != i.k.robot else [i.k.robot]
    if stmts:
        clash = i.first_clash(stmts, [i.k.robot])
        if clash is not None:
            return failed(Refused(clash))
    mentions = r.mentions
    return Outcome("ack", Speech("actions", actions=tuple(said)),
                   add=tuple((m, tuple(stmts)) for m in models) if stmts else (),
                   mentions=mentions, active=mentions + tuple(situations))
