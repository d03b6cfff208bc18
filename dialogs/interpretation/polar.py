"""Polar questions: yes, no, or "I don't know" under the open-world assumption (thesis 5.3.3).

``exist`` in the KB says yes; ``check`` failing says no (the fact would
contradict what is known); otherwise the robot does not know. The speaker's
model is asked first, then the robot's. Perception questions ("do you see the
bottle?") are answered from the perceiver's own model (SPARK's ``isVisible``).
"""

from __future__ import annotations

from dialogs import forms
from dialogs.document import NotFound, Outcome, Speech, Unanswerable, UnknownConcept, UnknownName, failed
from dialogs.interpretation.outcome import Interpreter, Reading
from dialogs.interpretation.situations import polar_action
from dialogs.parser.model import VerbalGroup
from dialogs.statements import Statement, complement_of, is_generated


UNKNOWN = (UnknownName, UnknownConcept, NotFound)


def yes_no(value: str, facts=(), ids=(), mentions=(), among=()) -> Outcome:
    """"Yes, the bottle is on the table." / "No, ..." / "I don't know." (as data); ``among``: the things the
    facts' terms are told apart from when said ("the red mug", of the mugs asked about)."""
    mentions = tuple(dict.fromkeys(tuple(ids) + tuple(mentions)))
    return Outcome("answer", Speech("polar", values=(value,), facts=tuple(facts), each=tuple(among)), answer=value,
                   mentions=mentions, active=mentions)


def interpret_polar(r: Reading, i: Interpreter) -> Outcome:
    """Dispatch a polar question on its form (set by resolution)."""
    vg = r.sentence.verbs[0] if r.sentence.verbs else VerbalGroup(verb=forms.COPULA)
    form = r.unit.form
    if form == "taxonomy":
        return taxonomy(r, i)
    if form == "existential":
        return existential(r, i, vg)
    if form == "action":
        return polar_action(r, i, vg)
    if form == "relation" and i.vocab.relation_verbs.get((vg.verb or "").lower()) == i.vocab.knowing_predicate:
        return knowing(r, i, vg)
    if form == "relation" and any(g.description is not None for k, g in r.unit.groundings.items()
                                  if k.startswith(r.prefix + "verbs.0.direct_objects.")):
        return some_related(r, i, vg)
    stmts = copula_facts(r, i, vg) if form == "copula" else relation_facts(r, i, vg)
    if isinstance(stmts, Outcome):
        return stmts
    stmts = list(dict.fromkeys(stmts))
    if not stmts:
        return failed(Unanswerable("vague"))
    return decide(r, i, vg, stmts)


def taxonomy(r: Reading, i: Interpreter) -> Outcome:
    """"are bananas fruits?", "are teacups tableware?": a question about the taxonomy."""
    sub, sup = r.g("subject.0"), r.g("verbs.0.direct_objects.0")
    for g in (sub, sup):
        if g is None or not g.ok:
            return failed(g.cause if g is not None else Unanswerable("vague"))
    supers = i.k.superclasses(sub.cls)
    if sub.cls == sup.cls or sup.cls in supers:
        return yes_no("yes")
    # "cups are not boxes" made cups a subclass of ComplementOfBox
    return yes_no("no" if complement_of(sup.cls) in supers or i.k.classes_disjoint(sub.cls, sup.cls)
                  else "unknown")


def existential(r: Reading, i: Interpreter, vg: VerbalGroup) -> Outcome:
    """"is there a bottle on the table?", "is a bottle on the table?"."""
    g = r.g("subject.0")
    if g is None or not g.ok:
        return failed(g.cause if g is not None else Unanswerable("vague"))
    var = g.description.var
    found = i.k.find(list(g.description.patterns) + i.attribute_facts(r, var, vg, "verbs.0"), var) or \
        i.k.find(list(g.description.patterns) + i.attribute_facts(r, var, vg, "verbs.0"), var, models=[i.k.robot])
    return yes_no("yes" if found else "unknown", ids=found, mentions=r.mentions)


def copula_facts(r: Reading, i: Interpreter, vg: VerbalGroup):
    """The facts "is X ...?" asks about (the places describing X moved to X, as resolution did)."""
    if vg.direct_objects and forms.locations(vg, i.vocab):
        vg = forms.without_locations(vg, i.vocab)
    stmts: list[Statement] = []
    for n in range(len(r.sentence.subject)):
        g = r.g(f"subject.{n}")
        if g is None:
            continue
        if not g.ok:
            return failed(g.cause)
        for ident in g.ids:
            stmts += i.attribute_facts(r, ident, vg, "verbs.0")
    bad = next((g.cause for k, g in r.unit.groundings.items() if k.startswith(r.prefix + "verbs.0") and not g.ok
                and g.cause is not None), None)
    return failed(bad) if bad and not stmts else stmts


def relation_facts(r: Reading, i: Interpreter, vg: VerbalGroup):
    """"do you see the bottle?", "does Tom know the robot?": the relation between each subject and object."""
    rel = i.vocab.relation_verbs.get((vg.verb or "").lower())
    if not rel:
        return failed(Unanswerable("polar_verb", vg.verb or ""))
    keys = [f"subject.{n}" for n in range(len(r.sentence.subject))]
    objects = [f"verbs.0.direct_objects.{n}" for n in range(len(vg.direct_objects))]
    objects += [f"verbs.0.indirect.{j}.groups.{n}" for j, ic in enumerate(vg.indirect) for n in range(len(ic.groups))]
    for k in keys + objects:
        g = r.g(k)
        if g is not None and not g.ok:
            return failed(g.cause)
    subjects = [r.g(k) for k in keys if r.g(k) is not None]
    things = [r.g(k) for k in objects if r.g(k) is not None]
    return [Statement(a, rel, b) for s in subjects for o in things for a in s.ids for b in o.ids]


def some_related(r: Reading, i: Interpreter, vg: VerbalGroup) -> Outcome:
    """"Do you see a mug?", "does Ben have anything?": whether the subject relates to something the indefinite
    group describes (yes, with what; no when the robot's own perception has other things; else unknown)."""
    from dialogs.interpretation.questions import query, seen_by
    rel = i.vocab.relation_verbs.get((vg.verb or "").lower())
    subj = next((r.g(f"subject.{n}") for n in range(len(r.sentence.subject)) if r.g(f"subject.{n}") is not None),
                None)
    desc = next(g for k, g in r.unit.groundings.items()
                if k.startswith(r.prefix + "verbs.0.direct_objects.") and g.description is not None)
    for g in (subj, desc):
        if g is None or not g.ok:
            return failed(g.cause if g is not None else Unanswerable("vague"))
    who = subj.id
    if rel == i.vocab.perception_predicate:
        related = set(seen_by(i, who, rel))
    else:
        related = set(i.k.find([Statement(who, rel, "?x")], "?x")) | \
            set(i.k.find([Statement(who, rel, "?x")], "?x", models=[i.k.robot]))
    d = desc.description
    candidates = query(i, [p.bind(d.var, "?x") for p in d.patterns], "?x") if related else []
    found = [x for x in candidates if x in related]
    if found:
        among = candidates if not d.generic and len(candidates) <= i.language.phrases.list_cap else ()
        return yes_no("yes", [(Statement(who, rel, x), False) for x in found[:3]], mentions=tuple(found),
                      among=among)
    if who == i.k.robot and related:
        return yes_no("no", mentions=r.mentions)
    return yes_no("unknown", mentions=r.mentions)


def knowing(r: Reading, i: Interpreter, vg: VerbalGroup) -> Outcome:
    """"Do you know Lena?", "does Tom know the box?": an agent knows what its model holds (thesis 3.2); the robot
    knows its own model, so what is not in it, it does not know."""
    rel = i.vocab.knowing_predicate
    subjects = [r.g(f"subject.{n}") for n in range(len(r.sentence.subject)) if r.g(f"subject.{n}") is not None]
    keys = [f"verbs.0.direct_objects.{n}" for n in range(len(vg.direct_objects))]
    keys += [f"verbs.0.indirect.{j}.groups.{n}" for j, ic in enumerate(vg.indirect) for n in range(len(ic.groups))]
    things = [r.g(k) for k in keys if r.g(k) is not None]
    for g in subjects:
        if not g.ok:
            return failed(g.cause)
    if not subjects or not things:
        return failed(Unanswerable("vague"))
    robot = all(g.ids == (i.k.robot,) for g in subjects)
    unknown = next((g for g in things if not g.ok), None)
    if unknown is not None:
        # "do you know Bob?": a name the robot cannot ground is someone it does not know
        return yes_no("no") if robot and isinstance(unknown.cause, UNKNOWN) else failed(unknown.cause)
    stmts = [Statement(a, rel, b) for s in subjects for o in things for a in s.ids for b in o.ids if a != b]
    if not stmts:
        return failed(Unanswerable("vague"))
    known = [x for x in stmts if knows(i, x.s, x.o)]
    if len(known) == len(stmts):
        return yes_no("yes", [(x, False) for x in stmts], mentions=r.mentions)
    if robot:
        return yes_no("no", [(x, True) for x in stmts if x not in known], mentions=r.mentions)
    return yes_no("unknown", mentions=r.mentions)


def knows(i: Interpreter, agent: str, thing: str) -> bool:
    """Does the agent's model hold the thing (or a statement that the agent knows it)?"""
    model = [i.k.robot] if agent == i.k.robot else [agent]
    return i.k.exist([Statement(agent, i.vocab.knowing_predicate, thing)], models=model) or \
        bool(i.k.about(thing, models=model))


def decide(r: Reading, i: Interpreter, vg: VerbalGroup, stmts: list[Statement]) -> Outcome:
    """Yes when the facts hold, no when they cannot, else unknown; the speaker's model first."""
    seeing = (vg.verb or "").lower() != forms.COPULA and \
        i.vocab.relation_verbs.get((vg.verb or "").lower()) == i.vocab.perception_predicate
    mentions = r.mentions
    if seeing and all(visible_to(i, x) for x in stmts):
        return yes_no("yes", [(x, False) for x in stmts], mentions=mentions)
    if seeing and any(visible_to(i, x, False) for x in stmts):
        return yes_no("no", [(x, True) for x in stmts], mentions=mentions)
    for models in (i.k.speaker_model, [i.k.robot]):
        if i.k.exist(stmts, models=models):
            return yes_no("yes", [(x, False) for x in stmts], mentions=mentions)
        if not i.k.check(stmts, models=models):
            return yes_no("no", [instead(i, x) for x in stmts], mentions=mentions)
    if seeing and all(x.s == i.k.robot for x in stmts) and \
            i.k.exist([Statement(i.k.robot, stmts[0].p, "?seen")], models=[i.k.robot]):
        # the robot knows what its own perception gives: seeing some things and not this one is a "no"
        return yes_no("no", [(x, True) for x in stmts], mentions=mentions)
    return yes_no("unknown", mentions=mentions)


def visible_to(i: Interpreter, stmt: Statement, visible: bool = True) -> bool:
    """"X sees Y" holds when Y is visible in X's own model (SPARK's isVisible), fails when it is not."""
    agent, _, thing = stmt
    model = [i.k.robot] if agent == i.k.robot else [agent]
    return i.k.exist([Statement(thing, "isVisible", "true" if visible else "false")], models=model)


def instead(i: Interpreter, stmt: Statement) -> tuple[Statement, bool]:
    """What holds instead of an impossible fact ("the toolbox is red" for "is the toolbox green?")."""
    s, p, o = stmt
    for models in (i.k.speaker_model, [i.k.robot]):
        others = [v for v in i.k.find([Statement(s, p, "?v")], "?v", models=models)
                  if v != o and not is_generated(v)]     # "some other place" is no answer
        if others and p != "rdf:type":
            return Statement(s, p, others[0]), False
    return stmt, True
