"""Statements of information become facts (thesis 5.3.1, figure 5.4).

"The yellow banana is big" → ``banana_01 hasSize big``; "the bottle is on the
table" → ``isOn``; "Toto is a robot" → ``rdf:type``; "bananas are fruits" →
``rdfs:subClassOf``; "there is a cup on the table" → a new cup; "I see the
bottle" → ``sees``. Facts go to the speaker's model, and to the robot's when
consistent; a fact the speaker's model refuses is refused.

A negation retracts what it contradicts and adds what it says (issue 10), so
that a later "is it ...?" answers no: "X is not a vase" → X ``rdf:type``
``ComplementOfVase`` (``owl:complementOf Vase``); "forks are not spoons" →
``Fork rdfs:subClassOf ComplementOfSpoon``; "X is not Y" → ``owl:differentFrom``;
"X is not green" / "not on the stove" → X in the complement of the ``owl:hasValue``
class (``ComplementOfHasColorGreen``), and "X is not on Y" → X is on some place
different from Y; "A doesn't give B to C" → the matching known actions are retracted.
"""

from __future__ import annotations

from dialogs import forms
from dialogs.document import (NoContent, NotFound, Outcome, Refused, Speech, TooMany, UnclearReference,
                              UnknownConcept, failed)
from dialogs.interpretation.outcome import Interpreter, Reading, is_copula
from dialogs.parser.model import VerbalGroup
from dialogs.statements import (Statement, complement_axioms, complement_of, is_name, literal, new_id, value_class,
                                value_class_axioms)


def interpret_information(r: Reading, i: Interpreter) -> Outcome:
    """Turn a statement into facts (to commit) or retractions."""
    stmts: list[Statement] = []
    negative = False
    topic_class = topic_noun = None
    said: list[Statement] = []           # what a negation adds instead
    nobody = bool(r.sentence.subject) and r.sentence.subject[0].quantifier == "none"   # "no ball is on it"
    for j, vg in enumerate(r.sentence.verbs):
        denied = (vg.negative or neither(vg, i.vocab)) != (nobody and is_copula(vg))
        negative = negative or denied
        key = f"verbs.{j}"
        if is_copula(vg):
            kept = contrasted(vg, i.vocab) if denied else None          # "not red *but blue*"
            new = copula(r, i, vg, key, objects=denials(vg, i.vocab) if kept else None)
            if isinstance(new, tuple):
                new, noun = new
                topic_noun = topic_noun or noun
            if nobody and isinstance(new, Outcome) and isinstance(new.speech.cause, NotFound):
                new = []                   # "there is no ball on the bench" and the robot knows of none
            if denied and not isinstance(new, Outcome):
                new = [x for x in new if x not in presupposed(new)]
                said += negated(i, new, elsewhere=not nobody)
                if kept:
                    also = copula(r, i, vg, key, objects=kept, places=False)
                    said += also[0] if isinstance(also, tuple) else []
        elif (vg.verb or "").lower() in i.vocab.relation_verbs:
            new = relation(r, i, vg, key)
        elif vg.negative:
            new = negated_event(r, i, vg, key)
        else:
            new = event(r, i, vg, key)
        if isinstance(new, Outcome):
            return new                     # a group the facts need could not be grounded
        stmts += new
    if not stmts and not (negative and (r.unit.actions or nobody)):
        return failed(NoContent())        # (what the robot did not know of can still be denied)
    stmts = list(dict.fromkeys(i.created_classes(r) + stmts))
    mentions = tuple(dict.fromkeys(tuple(r.unit.created) + r.mentions))
    if negative:
        return retract(i, stmts, said, mentions, topic_class, topic_noun)
    chosen = tuple((g.id, g.among) for g in r.unit.groundings.values() if len(g.among) > 1 and len(g.ids) == 1)
    return commit_facts(i, stmts, mentions, topic_noun, chosen)


def retract(i: Interpreter, stmts: list[Statement], said: list[Statement], mentions: tuple,
            topic_class=None, topic_noun=None) -> Outcome:
    """A negation: the statements it contradicts are retracted from both models, what it says is added."""
    models = [i.k.speaker, i.k.robot]
    held = [s for s in stmts if any(i.k.exist([s], models=[m]) for m in models)]
    said = list(dict.fromkeys(said))
    return Outcome("ack", Speech("retract", count=len(held)), remove=tuple((m, tuple(stmts)) for m in models),
                   safe_add=tuple((m, tuple(said)) for m in models) if said else (),
                   mentions=mentions, topic_class=topic_class, topic_noun=topic_noun, active=mentions)


def presupposed(stmts: list[Statement]) -> set[Statement]:
    """What a negation does not deny: in "that is not my cup" it is a cup, only not mine."""
    owned = {x.s for x in stmts if x.p == OWNER}
    return {x for x in stmts if x.p == "rdf:type" and x.s in owned}


def negated(i: Interpreter, stmts: list[Statement], elsewhere: bool = True) -> list[Statement]:
    """What "X is not ..." says, for each statement "X is ..." would make (issue 10); ``elsewhere``: "X is not
    on Y" also puts X on some other place."""
    out: list[Statement] = []
    for stmt in stmts:
        s, p, o = stmt
        if p in ("rdf:type", "rdfs:subClassOf"):
            if is_name(o) and ":" not in o:
                # "the jar is not a vase", "forks are not spoons": the complement class
                out += complement_axioms(o) + [Statement(s, p, complement_of(o))]
        elif p == "owl:sameAs":
            out.append(Statement(s, "owl:differentFrom", o))             # "Ravi is not Mei"
        elif is_name(o) and ":" not in p and p != "rdfs:label":
            # "the teapot is not green", "the pan is not on the stove": outside the owl:hasValue class
            cls = value_class(p, o)
            out += value_class_axioms(p, o) + complement_axioms(cls) + [Statement(s, "rdf:type", complement_of(cls))]
            if elsewhere and p in i.vocab.elsewhere_predicates and not [v for v in i.k.find([Statement(s, p, "?v")], "?v")
                                                          if v != o]:
                # "X is not on Y": X is on some place other than Y
                other = new_id("place")
                out += [Statement(s, p, other), Statement(other, "owl:differentFrom", o)]
    return out


def negated_event(r: Reading, i: Interpreter, vg: VerbalGroup, key: str):
    """"Ravi doesn't give the jug to Mei": the known actions matching the sentence, to retract."""
    actions = subject_actions(r, key)
    if isinstance(actions, Outcome):
        return actions
    out: list[Statement] = []
    for action in actions:
        pattern = action.statements("?act")
        found: list = []
        for models in (i.k.speaker_model, [i.k.robot]):
            found += [a for a in i.k.find(pattern, "?act", models=models) if a not in found]
        known_verb = i.language.actions.lookup(action.verb)
        roles = {f.predicate for f in action.fillers} | {x.p for x in pattern} | \
            {role.predicate for role in (known_verb.roles if known_verb else ())}
        for act in found:
            known = [x for m in (i.k.speaker, i.k.robot) for x in i.k.about(act, [m])]
            out += [x.bind("?act", act) for x in pattern]
            out += [x for x in known if (x.s == act and x.p in roles and x.p != "rdf:type")
                    or (x.o == act and x.p == DESIRES)]
    return out


DESIRES = "desires"          # a desire for a retracted action goes with it
OWNER = "belongsTo"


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


def neither(vg: VerbalGroup, vocab) -> bool:
    """"the cup is neither red nor blue": a denial of every object."""
    return is_copula(vg) and any((o.conjunction or "").lower() in vocab.denying_conjunctions
                                 for o in vg.direct_objects)


def contrasted(vg: VerbalGroup, vocab):
    """The objects a denial asserts instead ("not red but blue": blue), as indices, or None."""
    if neither(vg, vocab):
        return None
    start = next((n for n, o in enumerate(vg.direct_objects)
                  if (o.conjunction or "").lower() in vocab.contrast_conjunctions), None)
    return set(range(start, len(vg.direct_objects))) if start else None


def denials(vg: VerbalGroup, vocab) -> set:
    """The objects a denial denies: those before the contrast."""
    kept = contrasted(vg, vocab) or set()
    return {n for n in range(len(vg.direct_objects)) if n not in kept}


def copula(r: Reading, i: Interpreter, vg: VerbalGroup, key: str, objects=None, places: bool = True):
    """"X is Y": features, class membership, location; generic subjects give subclass axioms (``objects`` and
    ``places`` select the complements, as ``Interpreter.attribute_facts``)."""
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
            out += i.attribute_facts(r, g.cls, vg, key, generic=True, objects=objects, places=places)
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
            out += i.attribute_facts(r, ident, vg, key, telling=True, objects=objects, places=places)
    return out, first.noun


def _class_failure(r: Reading, keys):
    """An object noun that names no class ("the cup is a zorglub"), or no owner ("the cup is his")."""
    for key in keys:
        g = r.g(key)
        if g is not None and isinstance(g.cause, (UnknownConcept, UnclearReference)):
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


def subject_actions(r: Reading, key: str):
    """The action each subject of the verb at ``key`` performs, or the failure of a group it needs."""
    actions = []
    for n, _ in enumerate(r.sentence.subject):
        g = r.g(f"subject.{n}")
        if g is None or not g.ok:
            return failed(g.cause if g is not None else NoContent())
        action = r.action(f"{key}.{n}")
        if action is None:
            continue
        if action.cause is not None:
            return failed(action.cause)
        actions.append(action)
    return actions


def event(r: Reading, i: Interpreter, vg: VerbalGroup, key: str):
    """Any other verb: the situation it describes, with its thematic roles ("I gave you the bottle")."""
    if vg.passive:
        action = r.action(f"{key}.0")
        if action is None or action.cause is not None:
            return failed(action.cause if action is not None else NoContent())
        sit = new_id(action.concept)
        return action.facts() + action.statements(sit) + when(i, vg, sit)
    actions = subject_actions(r, key)
    if isinstance(actions, Outcome):
        return actions
    out = []
    for action in actions:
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
