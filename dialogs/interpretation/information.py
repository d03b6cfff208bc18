"""Statements of information become facts (thesis 5.3.1, figure 5.4).

"The yellow banana is big" → ``banana_01 hasSize big``; "the bottle is on the
table" → ``isOn``; "Toto is a robot" → ``rdf:type``; "bananas are fruits" →
``rdfs:subClassOf``; "there is a cup on the table" → a new cup; "I see the
bottle" → ``sees``; negations retract. Facts go to the speaker's model, and to
the robot's when consistent.
"""

from __future__ import annotations

from dialogs.parser.model import Sentence, VerbalGroup
from dialogs.interpretation.outcome import Outcome, failure
from dialogs.interpretation.turn import Turn


def interpret_information(sentence: Sentence, turn: Turn) -> Outcome:
    """Turn a statement into facts and commit them."""
    stmts: list[str] = []
    negative = False
    topic_class = None
    topic_noun = None
    for vg in sentence.verbs:
        negative = negative or vg.negative
        verb = (vg.verb or "").lower()
        if verb == "be":
            new, cls, noun = _copula(sentence, vg, turn)
        elif verb in turn.vocab.relation_verbs:
            new, cls, noun = _relation(sentence, vg, turn), None, None
        else:
            new, cls, noun = _event(sentence, vg, turn), None, None
        stmts += new
        topic_class = topic_class or cls
        topic_noun = topic_noun or noun
    if not stmts:
        return failure("I understood the sentence, but I don't see what it tells me.")
    stmts = [f"{c} rdf:type owl:Class" for c in dict.fromkeys(turn.new_classes)] + stmts
    active = tuple(turn.mentions)
    if negative:
        gone = turn.k.remove(stmts, models=turn.k.speaker_model) + turn.k.remove(stmts, models=[turn.k.robot])
        text = "Alright, I won't believe that any more." if gone else "Alright, I didn't think so either."
        return Outcome("ack", text, mentions=active, topic_class=topic_class, topic_noun=topic_noun, active=active)
    ok, clash = turn.commit(stmts)
    if not ok:
        return failure(f"I can't accept that: {clash}.")
    text = "Alright." if not clash else f"Alright, I'll remember that you think so, but {clash}."
    return Outcome("ack", text, mentions=active, topic_class=topic_class, topic_noun=topic_noun, active=active)


def _copula(sentence: Sentence, vg: VerbalGroup, turn: Turn):
    """"X is Y": features, class membership, location; generic subjects give subclass axioms."""
    out: list[str] = []
    subjects = sentence.subject
    if not subjects:
        return out, None, None
    first = subjects[0]
    # "bananas are fruits", "a cat is an animal": a statement about the class itself
    generic = turn.is_generic(first) or (
        turn.is_indefinite(first) and first.noun and not vg.indirect and vg.direct_objects
        and all(o.noun and turn.is_indefinite(o) for o in vg.direct_objects))
    if generic:
        vg = turn.nouns_for_class_adjectives(vg)     # "mugs are tableware": tableware is a class
    if generic and any(o.noun for o in vg.direct_objects):
        for g in subjects:
            cls = turn.class_of_noun(g, create=True)
            out += turn.attribute_facts(cls, vg, generic=True)
        return out, None, None
    if turn.is_indefinite(first) and first.noun and not any(o.noun for o in vg.direct_objects):
        return _existential(sentence, vg, turn)
    exclude = turn.predicates_in(vg)
    for g in subjects:
        ref = turn.resolve(g, exclude)
        out += list(ref.facts)
        for ident in ref.ids:
            out += turn.attribute_facts(ident, vg, exclude)
    return out, None, first.noun


def _existential(sentence: Sentence, vg: VerbalGroup, turn: Turn):
    """"There is a cup on the table" / "a cup is on the table": a new individual, unless it is already known."""
    out: list[str] = []
    for g in sentence.subject:
        resolver = turn.resolver()
        desc = resolver.describe(g, "?obj")
        location = turn.attribute_facts("?obj", vg)
        wanted = g.number if g.quantifier == "digit" and g.number else 1    # "there are two cups ..."
        known = turn.k.find(desc.patterns + location, "?obj")
        turn.mentions.extend(known[:wanted])
        cls = desc.cls or turn.class_of_noun(g, create=turn.learn)
        for _ in range(max(0, wanted - len(known))):
            new = turn.k.new_id(cls)
            out.append(f"{new} rdf:type {cls}")
            out += [p.replace("?obj", new) for p in desc.patterns if "rdf:type" not in p]
            out += [p.replace("?obj", new) for p in location]
            turn.mentions.insert(0, new)
    return out, None, sentence.subject[0].noun


def _relation(sentence: Sentence, vg: VerbalGroup, turn: Turn) -> list[str]:
    """"I see the bottle", "Tom looks at the box": a relation between subject and object."""
    pred = turn.vocab.relation_verbs[(vg.verb or "").lower()]
    objects = list(vg.direct_objects) + [g for ic in vg.indirect for g in ic.groups]
    out = []
    for s in sentence.subject:
        sref = turn.resolve(s)
        for o in objects:
            oref = turn.resolve(o)
            out += list(oref.facts)
            out += [f"{a} {pred} {b}" for a in sref.ids for b in oref.ids]
    return out


def _event(sentence: Sentence, vg: VerbalGroup, turn: Turn) -> list[str]:
    """Any other verb: the situation it describes, with its thematic roles ("I gave you the bottle")."""
    from dialogs.resolution.verbal import ground_action

    out = []
    for s in sentence.subject or ():
        performer = turn.resolve(s).id
        action = ground_action(vg, performer, turn.resolver(), library=turn.library)
        sit = turn.k.new_id(action.action.concept)
        out += action.facts() + action.statements(sit)
    return out
