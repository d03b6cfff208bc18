"""Statements of information become facts (thesis 5.3.1, figure 5.4).

"The yellow banana is big" → ``banana_01 hasSize big``; "the bottle is on the
table" → ``isOn``; "Toto is a robot" → ``rdf:type``; "bananas are fruits" →
``rdfs:subClassOf``; "there is a cup on the table" → a new cup; "I see the
bottle" → ``sees``; negations retract. Facts go to the speaker's model, and to
the robot's when consistent; a fact the speaker's model refuses is refused.
"""

from __future__ import annotations

from dialogs import forms
from dialogs.document import NoContent, Outcome, Refused, Speech, TooMany, UnknownConcept, failed
from dialogs.interpretation.outcome import Interpreter, Reading, is_copula
from dialogs.parser.model import VerbalGroup
from dialogs.statements import Statement, literal, new_id


def interpret_information(r: Reading, i: Interpreter) -> Outcome:
    """Turn a statement into facts (to commit) or retractions."""
    stmts: list[Statement] = []
    negative = False
    topic_class = topic_noun = None
    for j, vg in enumerate(r.sentence.verbs):
        negative = negative or vg.negative
        key = f"verbs.{j}"
        if is_copula(vg):
            new = copula(r, i, vg, key)
            if isinstance(new, tuple):
                new, noun = new
                topic_noun = topic_noun or noun
        elif (vg.verb or "").lower() in i.vocab.relation_verbs:
            new = relation(r, i, vg, key)
        else:
            new = event(r, i, vg, key)
        if isinstance(new, Outcome):
            return new                     # a group the facts need could not be grounded
        stmts += new
    if not stmts:
        return failed(NoContent())
    stmts = list(dict.fromkeys(i.created_classes(r) + stmts))
    mentions = tuple(dict.fromkeys(tuple(r.unit.created) + r.mentions))
    if negative:
        models = [i.k.speaker, i.k.robot]
        held = [s for s in stmts if any(i.k.exist([s], models=[m]) for m in models)]
        return Outcome("ack", Speech("retract", count=len(held)), remove=tuple((m, tuple(stmts)) for m in models),
                       mentions=mentions, topic_class=topic_class, topic_noun=topic_noun, active=mentions)
    chosen = tuple((g.id, g.among) for g in r.unit.groundings.values() if len(g.among) > 1 and len(g.ids) == 1)
    return commit_facts(i, stmts, mentions, topic_noun, chosen)


def commit_facts(i: Interpreter, stmts: list[Statement], mentions: tuple, topic_noun=None,
                 chosen: tuple = ()) -> Outcome:
    """Facts for the speaker's model, and the robot's when consistent (a clash there is remarked upon).

    ``chosen``: (id, candidates) of the things the context picked among others the words fitted: the
    reply says which ("Alright, the red pen is empty.")."""
    refused = i.guard(stmts)
    if refused is not None:
        return failed(refused)
    clash = i.first_clash(stmts, [i.k.speaker])
    if clash is not None:
        return failed(Refused(clash))
    remark = i.first_clash(stmts, [i.k.robot]) if i.k.robot != i.k.speaker else None
    models = ((i.k.speaker, tuple(stmts)),) + (((i.k.robot, tuple(stmts)),) if i.k.robot != i.k.speaker else ())
    said = tuple((s, False) for s in stmts if any(s.s == ident for ident, _ in chosen))
    return Outcome("ack", Speech("fact", clash=remark, facts=said, each=chosen), safe_add=models, mentions=mentions,
                   topic_noun=topic_noun, active=mentions)


def _failure_among(r: Reading, keys) -> object:
    """The first group the facts need that could not be grounded."""
    for key in keys:
        g = r.g(key)
        if g is not None and not g.ok and not g.features:
            return g.cause
    return None


def copula(r: Reading, i: Interpreter, vg: VerbalGroup, key: str):
    """"X is Y": features, class membership, location; generic subjects give subclass axioms."""
    sentence, vocab = r.sentence, i.vocab
    if not sentence.subject:
        return [], None
    first = sentence.subject[0]
    keys = [f"subject.{n}" for n in range(len(sentence.subject))]
    object_keys = [f"{key}.direct_objects.{n}" for n in range(len(vg.direct_objects))]
    place_keys = [f"{key}.indirect.{j}.groups.{n}" for j, ic in enumerate(vg.indirect) for n in range(len(ic.groups))]
    classes = [r.g(k) for k in keys]
    if forms.generic_copula(sentence, vg, vocab) and classes and all(g is not None and g.cls and not g.ids
                                                                      for g in classes):
        # "bananas are fruits", "a cat is an animal": statements about the class itself
        bad = _class_failure(r, object_keys) or _failure_among(r, place_keys)
        if bad:
            return failed(bad)
        out = []
        for g in classes:
            out += i.attribute_facts(r, g.cls, vg, key, generic=True)
        return out, None
    if forms.existential(sentence, vg, vocab):
        return existential(r, i, vg, key)
    bad = _failure_among(r, keys) or _class_failure(r, object_keys) or _failure_among(r, place_keys)
    if bad:
        return failed(bad)
    out = []
    for k in keys:
        g = r.g(k)
        out += list(g.facts)
        for ident in g.ids:
            out += i.attribute_facts(r, ident, vg, key)
    return out, first.noun


def _class_failure(r: Reading, keys):
    """An object noun that names no class ("the cup is a zorglub")."""
    for key in keys:
        g = r.g(key)
        if g is not None and isinstance(g.cause, UnknownConcept):
            return g.cause
    return None


def existential(r: Reading, i: Interpreter, vg: VerbalGroup, key: str):
    """"There is a cup on the table" / "a cup is on the table": a new individual, unless it is already known."""
    out: list[Statement] = []
    for n, group in enumerate(r.sentence.subject):
        g = r.g(f"subject.{n}")
        if g is None or g.description is None:
            return failed(g.cause if g is not None and g.cause else NoContent())
        desc = g.description
        location = i.attribute_facts(r, desc.var, vg, key)
        wanted = group.number if group.quantifier == "digit" and group.number else 1    # "there are two cups ..."
        if wanted > i.vocab.max_created:
            return failed(TooMany(wanted, i.vocab.max_created))
        known = i.k.find(list(desc.patterns) + location, desc.var)
        cls = desc.cls
        if cls is None:
            return failed(UnknownConcept(group.noun or "thing"))
        for _ in range(max(0, wanted - len(known))):
            new = new_id(cls)
            out.append(Statement(new, "rdf:type", cls))
            out += [p.bind(desc.var, new) for p in desc.patterns if p.p != "rdf:type"]
            out += [p.bind(desc.var, new) for p in location]
            r.unit.created.insert(0, new)           # "there is a cup on the table. give it to me"
        r.unit.created[len(r.unit.created):] = [x for x in known[:wanted] if x not in r.unit.created]
    return out, r.sentence.subject[0].noun


def relation(r: Reading, i: Interpreter, vg: VerbalGroup, key: str):
    """"I see the bottle", "Tom looks at the box": a relation between subject and object."""
    pred = i.vocab.relation_verbs[(vg.verb or "").lower()]
    subjects = [r.g(f"subject.{n}") for n in range(len(r.sentence.subject))]
    objects = [r.g(f"{key}.direct_objects.{n}") for n in range(len(vg.direct_objects))]
    objects += [r.g(f"{key}.indirect.{j}.groups.{n}") for j, ic in enumerate(vg.indirect) for n in range(len(ic.groups))]
    bad = next((g.cause for g in subjects + objects if g is not None and not g.ok), None)
    if bad:
        return failed(bad)
    out = []
    for s in subjects:
        for o in objects:
            out += list(o.facts)
            out += [Statement(a, pred, b) for a in s.ids for b in o.ids]
    return out


def event(r: Reading, i: Interpreter, vg: VerbalGroup, key: str):
    """Any other verb: the situation it describes, with its thematic roles ("I gave you the bottle")."""
    out = []
    if vg.passive:
        action = r.action(f"{key}.0")
        if action is None or action.cause is not None:
            return failed(action.cause if action is not None else NoContent())
        sit = new_id(action.concept)
        return action.facts() + action.statements(sit) + when(i, vg, sit)
    for n, _ in enumerate(r.sentence.subject):
        g = r.g(f"subject.{n}")
        if g is None or not g.ok:
            return failed(g.cause if g is not None else NoContent())
        action = r.action(f"{key}.{n}")
        if action is None:
            continue
        if action.cause is not None:
            return failed(action.cause)
        sit = new_id(action.concept)
        out += action.facts() + action.statements(sit) + when(i, vg, sit)
    return out


def when(i: Interpreter, vg: VerbalGroup, situation: str) -> list[Statement]:
    """When the situation occurs and how sure it is ("Tom will drive the truck": future; "I can take the
    mug": an ability): a statement about a possible or future action, not an order."""
    out = []
    time = i.vocab.tense_times.get(vg.tense or "")
    if time:
        out.append(Statement(situation, "eventOccurs", literal(time)))
    if vg.modal:
        out.append(Statement(situation, "hasModality", literal(vg.modal)))
    return out
