"""Orders and desires become ``speaker desires ?sit`` situations (thesis 5.3.2, figure 5.5).

"Give me the banana", "please give...", "can you give me...", "I want you to
give me...", "I'd like the juice" all express the same thing: the speaker
desires a situation where an action (typed by the action library) is performed
with its thematic roles. Each sentence creates its own situation: nothing leaks
into the next turn.
"""

from __future__ import annotations

from dialogs.interpretation.analysis import is_goal, speaker_request
from dialogs.interpretation.outcome import Outcome
from dialogs.interpretation.turn import Turn
from dialogs.parser.model import IndirectComplement, NominalGroup, Sentence, VerbalGroup
from dialogs.resolution.verbal import GroundedAction, ground_action
from dialogs.verbalisation.phrases import join, plural


def interpret_desire(sentence: Sentence, turn: Turn) -> Outcome:
    """Build one desired situation per requested action."""
    requests = _requests(sentence, turn)
    stmts: list[str] = []
    spoken: list[str] = []
    refused: list[str] = []
    situations: list[str] = []
    for desirer, performer, vg in requests:
        action = ground_action(vg, performer, turn.resolver(), library=turn.library,
                               explain=lambda a, v, i, r, c: _refusal(turn, v, i, r, c))
        if action.negative:
            refused.append(_phrase(turn, action, will=False))
            continue
        sit = turn.k.new_id(action.action.concept)
        stmts += action.facts()
        stmts += [f"{desirer} desires {sit}"] + action.statements(sit)
        spoken.append(_phrase(turn, action, will=True))
        situations.append(sit)
    if stmts:
        models = [turn.k.speaker, turn.k.robot] if turn.k.speaker != turn.k.robot else [turn.k.robot]
        turn.k.add(stmts, models=models)
    parts = spoken + refused
    text = "Alright, " + join(parts) + "." if parts else "Alright."
    return Outcome("ack", text, mentions=tuple(turn.mentions), active=tuple(turn.mentions) + tuple(situations))


def _requests(sentence: Sentence, turn: Turn) -> list[tuple[str, str, VerbalGroup]]:
    """(who desires, who performs, what verbal group) for each action requested by the sentence."""
    vocab, speaker, robot = turn.vocab, turn.k.speaker, turn.k.robot
    out = []
    if not sentence.verbs and sentence.subject:
        # "juice please": the robot gives the thing to the speaker
        return [(speaker, robot, _to_speaker(vocab.goal_object_action, sentence.subject))]
    wanted = speaker_request(sentence, vocab)
    if wanted:
        # "can I have the wine?": the robot gives it to the speaker
        return [(speaker, robot, _to_speaker(wanted, sentence.verbs[0].direct_objects))]
    for vg in sentence.verbs:
        if sentence.type == "statement" and is_goal(vg, vocab):
            desirer = turn.resolve(sentence.subject[0]).id if sentence.subject else speaker
            if vg.secondary:
                # "I want you to give me the bottle": the object of want performs the secondary verb
                performer = turn.resolve(vg.direct_objects[0]).id if vg.direct_objects else desirer
                out += [(desirer, performer, sec) for sec in vg.secondary]
            elif desirer == speaker:
                # "I want the juice": the robot gives it to the speaker
                out.append((desirer, robot, _to_speaker(vocab.goal_object_action, vg.direct_objects)))
            else:
                out.append((desirer, robot, VerbalGroup(verb=vocab.goal_object_action, tense="imperative",
                                                        direct_objects=vg.direct_objects)))
            continue
        performer = robot
        if sentence.type in ("yes_no_question", "statement") and sentence.subject:
            # "can you give me...": the subject performs; a name before "you" is a vocative
            robotic = [g for g in sentence.subject if vocab.pronoun_class(g.noun) == "robot"]
            performer = turn.resolve(robotic[0] if robotic else sentence.subject[0]).id
        out.append((speaker, performer, vg))
    return out


def _to_speaker(verb: str, objects) -> VerbalGroup:
    """"<verb> me <objects>": an order whose recipient is the speaker."""
    me = NominalGroup(noun="me", pronoun=True)
    return VerbalGroup(verb=verb, tense="imperative", direct_objects=tuple(objects),
                       indirect=(IndirectComplement(prep=None, groups=(me,)),))


def _phrase(turn: Turn, action: GroundedAction, will: bool) -> str:
    """"I'll give you the banana" / "I won't give you the banana" / "Tom will go to the kitchen"."""
    d = turn.describer
    who = action.performer
    subject = "I'll" if who == turn.k.robot and will else "I won't" if who == turn.k.robot else \
        f"{d.name(who, 'subject')} will" if will else f"{d.name(who, 'subject')} won't"
    words = [subject, action.verb]
    datives = [f for f in action.fillers if f.slot == "bare_indirect"]
    objects = [f for f in action.fillers if f.slot == "direct_object"]
    others = [f for f in action.fillers if f.slot == "indirect"]
    words += [_describe(turn, f) for f in datives]
    if objects:
        words.append(join([_describe(turn, f) for f in objects]))
    for f in others:
        words.append(f"{f.prep} {_describe(turn, f)}" if f.prep else _describe(turn, f))
    return " ".join(w for w in words if w)


def _describe(turn: Turn, filler) -> str:
    """How to say a role filler: the speaker's own words, from the robot's side."""
    ref = filler.referent
    if len(ref.ids) > 1:
        return join([turn.describer.name(i) for i in ref.ids])
    return turn.describer.group(ref.group, ref.id)


def _refusal(turn: Turn, vg: VerbalGroup, ident: str, role_range: str, clash: str) -> str:
    """"I can't give you the table: tables are furniture, not graspable objects."."""
    d = turn.describer
    kind = d.most_specific_class(ident) or clash
    return (f"I can't {vg.verb} {'you ' if _has_dative(vg) else ''}{d.name(ident)}: "
            f"{plural(d.class_name(kind))} are {d.class_name(clash)}, not {plural(d.class_name(role_range))}.")


def _has_dative(vg: VerbalGroup) -> bool:
    """Does the order say who receives it ("give *me*")?"""
    return any(ic.prep is None and any(g.noun in ("me",) for g in ic.groups) for ic in vg.indirect)
