"""w-questions become KB queries in the speaker's model; the answers are data (thesis 5.3.3).

where (``isAt`` and its sub-properties, the most specific kept), what/which/who
(identity, content "what is in the box?", perception "what do you see?"),
feature questions ("what colour is the bottle?" — never disambiguated by
colour), how many, whose. The speaker's model is asked first; what it does not
know, the robot's model answers. What to say is left to verbalisation.
"""

from __future__ import annotations

from typing import Optional

from dialogs import forms
from dialogs.document import Grounding, Outcome, Speech, Unanswerable, failed
from dialogs.interpretation.outcome import Interpreter, Reading
from dialogs.parser.model import VerbalGroup
from dialogs.statements import Statement


def query(i: Interpreter, patterns: list[Statement], var: str) -> list:
    """Solve in the speaker's model; when it knows nothing, in the robot's (the robot answers what it knows)."""
    found = i.k.find(patterns, var)
    return found or i.k.find(patterns, var, models=[i.k.robot])


def answer(speech: Speech, ids, mentions=(), topic: Optional[Grounding] = None) -> Outcome:
    """An answer outcome: its ids, what it talked about (for "it") and the concepts it made active."""
    mentions = tuple(dict.fromkeys(tuple(mentions)))
    return Outcome("answer", speech, answer=list(ids), mentions=mentions, active=mentions,
                   topic_class=topic.cls if topic else None, topic_noun=topic.group.noun if topic else None)


def _referent(r: Reading, key: str):
    """(grounding, failure outcome): the referent at ``key`` or why there is none."""
    g = r.g(key)
    if g is None:
        return None, failed(Unanswerable("vague"))
    if not g.ok:
        return None, failed(g.cause)
    return g, None


def interpret_question(r: Reading, i: Interpreter) -> Outcome:
    """Dispatch a w-question on its form (``Unit.form``, set by resolution)."""
    vg = r.sentence.verbs[0] if r.sentence.verbs else VerbalGroup(verb=forms.COPULA)
    handler = {"where": where, "feature": feature, "count": how_many, "owner": owner, "stranded": stranded,
               "located": identity, "there": there, "which": which_is, "identity": identity,
               "relation": relation_question, "capability": capability}.get(r.unit.form or "other")
    if handler is None:
        return failed(Unanswerable("kind"))
    return handler(r, i, vg)


def places_of(i: Interpreter, ident: str) -> list[tuple[str, str]]:
    """(location predicate, place) of one thing, the most specific predicates first (isAt only when alone)."""
    places: list[tuple[str, str]] = []
    for pred in i.vocab.location_predicates:
        for o in query(i, [Statement(ident, pred, "?o")], "?o"):
            if not any(o == known for _, known in places):
                places.append((pred, o))
    specific = [(p, o) for p, o in places if p != i.vocab.location_root]
    covered = {o for _, o in specific}
    return specific + [(p, o) for p, o in places if p == i.vocab.location_root and o not in covered]


def where(r: Reading, i: Interpreter, vg: VerbalGroup) -> Outcome:
    """"Where is the other tape?" → its places; several things ("where are the tapes?") each with theirs."""
    if not r.sentence.subject:
        return failed(Unanswerable("where"))
    refs = []
    for n in range(len(r.sentence.subject)):
        g, bad = _referent(r, f"subject.{n}")
        if bad:
            return bad
        refs.append(g)
    things = tuple(dict.fromkeys(x for g in refs for x in g.ids))
    each = tuple((x, tuple(places_of(i, x))) for x in things)
    ids = list(dict.fromkeys(o for _, places in each for _, o in places))
    group = refs[0].group if len(refs) == 1 else None
    if not ids:
        return answer(Speech("where_unknown", ids=things, group=group), [], things)
    return answer(Speech("where", ids=things, group=group, each=each), ids, things + tuple(ids), refs[0])


def owner(r: Reading, i: Interpreter, vg: VerbalGroup) -> Outcome:
    """"Whose tape is it?" → "It belongs to you."."""
    key = next((k for k in (f"subject.{n}" for n in range(len(r.sentence.subject))) if r.g(k) is not None), None) \
        or next((k for k in (f"verbs.0.direct_objects.{n}" for n in range(len(vg.direct_objects)))
                 if r.g(k) is not None), None) or ("owned" if r.g("owned") is not None else None)
    if key is None:
        return failed(Unanswerable("whose"))
    g, bad = _referent(r, key)
    if bad:
        return bad
    owners = query(i, [Statement(g.id, "belongsTo", "?o")], "?o")
    act = "owner" if owners else "owner_unknown"
    return answer(Speech(act, ids=g.ids, group=g.group, values=tuple(owners)), owners, g.ids)


def feature(r: Reading, i: Interpreter, vg: VerbalGroup) -> Outcome:
    """"What colour is the bottle?" → its colour (colour is not used to tell bottles apart)."""
    predicate = i.vocab.feature_aims[(r.sentence.aim or "").lower()]
    if not r.sentence.subject:
        return failed(Unanswerable("feature", predicate))
    g, bad = _referent(r, "subject.0")
    if bad:
        return bad
    each = tuple((x, tuple(query(i, [Statement(x, predicate, "?v")], "?v"))) for x in g.ids)
    values = list(dict.fromkeys(v for _, vs in each for v in vs))
    if len(g.ids) > 1:
        return answer(Speech("features", ids=g.ids, group=g.group, predicate=predicate, each=each), values, g.ids, g)
    act = "feature" if values else "feature_unknown"
    return answer(Speech(act, ids=g.ids, group=g.group, predicate=predicate, values=tuple(values)), values, g.ids, g)


def _constraints(r: Reading, i: Interpreter, vg: VerbalGroup, var: str):
    """Patterns on ``var`` from a copula's locations ("... is in the box"), the places said, and a failure."""
    patterns, said = [], []
    for prep, pred, g in i.places(r, vg, "verbs.0"):
        if not g.ok:
            return [], [], failed(g.cause)
        patterns += [Statement(var, pred, x) for x in g.ids]
        relational = g.place is not None and i.vocab.relational_noun(g.group)
        said.append((prep, g.group, None if relational else g.id))  # "at your left" is said as typed
    return patterns, said, None


def _described(r: Reading):
    """The questioned group's own grounding ("which *tape*"), or None."""
    for n, g in enumerate(r.sentence.subject):
        d = r.g(f"subject.{n}")
        if d is not None and d.description is not None:
            return d
    return None


def _keep(i: Interpreter, d: Optional[Grounding], found: list) -> list:
    """A generic description's matches minus values and agents ("which things are on the table?")."""
    if d is None or d.description is None or not d.description.generic:
        return list(found)
    excluded: set = set()
    for cls in i.vocab.generic_excluded_classes:
        excluded.update(i.k.find([Statement("?x", "rdf:type", cls)], "?x"))
    return [f for f in found if f not in excluded]


def there(r: Reading, i: Interpreter, vg: VerbalGroup) -> Outcome:
    """"What is in the box?" → what is there; "which tape is on the table?"."""
    patterns, said, bad = _constraints(r, i, vg, "?x")
    if bad:
        return bad
    d = _described(r)
    if d is not None and not d.ok:
        return failed(d.cause)
    if d is not None:
        patterns += [p.bind(d.description.var, "?x") for p in d.description.patterns]
    if not patterns:
        return failed(Unanswerable("vague"))
    found = _keep(i, d, query(i, patterns, "?x"))
    spots = {p for _, _, g in i.places(r, vg, "verbs.0") if g.place for p in g.place.ids}
    found = [x for x in found if x not in spots]      # "what is at my left?": what is there, not the place
    places = tuple(x for _, _, x in said if x)
    if not found:
        return answer(Speech("there_none", values=tuple(said)), [], places)
    return answer(Speech("there", ids=tuple(found), values=tuple(said)), found, tuple(found) + places)


def stranded(r: Reading, i: Interpreter, vg: VerbalGroup) -> Outcome:
    """A stranded preposition is the asked slot: "what is the toolbox on?" → ``toolbox isOn ?x``;
    "which box is the tape in?" also describes the answer (a box)."""
    preps = [ic.prep for ic in vg.indirect if not ic.groups]
    unknown = next((p for p in preps if not i.vocab.preposition_predicate(p)), None)
    if unknown:
        return failed(Unanswerable("preposition", unknown))
    key = next((k for k in [f"subject.{n}" for n in range(len(r.sentence.subject))] +
                [f"verbs.0.direct_objects.{n}" for n in range(len(vg.direct_objects))]
                if r.g(k) is not None and r.g(k).description is None), None)
    if key is None:
        return failed(Unanswerable("stranded", preps[0] or ""))
    g, bad = _referent(r, key)
    if bad:
        return bad
    d = _described(r)
    desc = [p.bind(d.description.var, "?x") for p in d.description.patterns] if d is not None and d.ok else []
    others, _, bad = _constraints(r, i, vg, "?x")        # "which box is the tape in, next to the table?"
    if bad:
        return bad
    places = []
    for prep in preps:
        pred = i.vocab.preposition_predicate(prep)
        found: list = []
        for x in g.ids:
            found += [y for y in query(i, [Statement(x, pred, "?x")] + desc + others, "?x")
                      if y not in found and y not in g.ids]
        if found:
            places.append((prep, tuple(found)))
    ids = tuple(dict.fromkeys(x for _, found in places for x in found))
    noun = d.group.noun if d is not None else None
    if not places:
        return answer(Speech("stranded_none", ids=g.ids, group=g.group, words=tuple(preps),
                             values=(noun,) if noun else ()), [], g.ids)
    return answer(Speech("stranded", ids=g.ids, group=g.group, each=tuple(places)), ids, g.ids + ids, g)


def which_is(r: Reading, i: Interpreter, vg: VerbalGroup) -> Outcome:
    """"Which bottle is blue?", "which cup is a mug?"."""
    d = _described(r)
    if d is None or not d.ok:
        return failed(d.cause if d is not None else Unanswerable("vague"))
    var = d.description.var
    facts = i.attribute_facts(r, var, vg, "verbs.0")
    found = _keep(i, d, query(i, list(d.description.patterns) + facts, var))
    said = tuple(" ".join([a for a, _ in o.adjectives] + ([o.noun] if o.noun else [])) or o.text
                 for o in vg.direct_objects)            # "which plate is Tom's?"
    if not found:
        return answer(Speech("which_none", words=(d.group.noun or "thing",)), [])
    return answer(Speech("which", ids=tuple(found), words=said,
                         values=tuple(bool(o.noun and (o.det or "") in ("a", "an")) for o in vg.direct_objects)),
                  found, found)


def relation_question(r: Reading, i: Interpreter, vg: VerbalGroup) -> Outcome:
    """"What do you see?" (the object is asked), "who sees the bottle?" (the subject is asked)."""
    rel = i.vocab.relation_verbs[(vg.verb or "").lower()]
    subj = next((r.g(f"subject.{n}") for n in range(len(r.sentence.subject)) if r.g(f"subject.{n}") is not None),
                None)
    obj_keys = [f"verbs.0.direct_objects.{n}" for n in range(len(vg.direct_objects))]
    obj_keys += [f"verbs.0.indirect.{j}.groups.{n}" for j, ic in enumerate(vg.indirect) for n in range(len(ic.groups))]
    obj = next((r.g(k) for k in obj_keys if r.g(k) is not None), None)
    for g in (subj, obj):
        if g is not None and not g.ok:
            return failed(g.cause)
    seeing = rel == i.vocab.relation_verbs.get("see")
    if subj is not None and obj is None:
        found = query(i, [Statement(subj.id, rel, "?x")], "?x")
        if seeing:
            # what is visible in an agent's own model is what it sees (SPARK's isVisible)
            found = sorted(set(found) | set(i.k.find([Statement("?x", "isVisible", "true")], "?x",
                                                     models=[subj.id])))
        act = "relation_of" if found else "relation_of_none"
        return answer(Speech(act, ids=(subj.id,), predicate=rel, values=tuple(found)), found,
                      tuple(found) + subj.ids)
    if obj is None:
        return failed(Unanswerable("vague"))
    if subj is not None and obj.description is not None:
        return which_related(i, subj, obj, rel, seeing)
    found = query(i, [Statement("?x", rel, obj.id)], "?x")
    act = "relation_to" if found else "relation_to_none"
    return answer(Speech(act, ids=obj.ids, group=obj.group, predicate=rel, values=tuple(found)), found,
                  tuple(found) + obj.ids)


def which_related(i: Interpreter, subj: Grounding, obj: Grounding, rel: str, seeing: bool) -> Outcome:
    """"Which bottles can I see?": the things the group describes that the subject relates to."""
    desc = obj.description
    who = subj.id
    candidates = _keep(i, obj, query(i, [p.bind(desc.var, "?x") for p in desc.patterns], "?x"))
    related = set(i.k.find([Statement(who, rel, "?x")], "?x")) | \
        set(i.k.find([Statement(who, rel, "?x")], "?x", models=[i.k.robot]))
    if seeing:
        related |= set(i.k.find([Statement("?x", "isVisible", "true")], "?x", models=[who]))
    found = [x for x in candidates if x in related]
    act = "relation_of" if found else "relation_of_none_kind"
    return answer(Speech(act, ids=(who,), predicate=rel, values=tuple(found), words=(desc.cls or "",)), found,
                  tuple(found) or (who,))


def identity(r: Reading, i: Interpreter, vg: VerbalGroup) -> Outcome:
    """"What is this?" → its classes; "Who is Tom?"; "what is a teacup?" → its super-classes."""
    target = forms.identity_target(r.sentence, vg, i.vocab)
    if target is None:
        return failed(Unanswerable("about"))
    g = r.g(target[0])
    if g is None:
        return failed(Unanswerable("about"))
    if not g.ok:
        return failed(g.cause)
    if not g.ids and g.cls:
        supers = [c for c in i.k.superclasses(g.cls, direct=True) if c != "owl:Thing"]
        return answer(Speech("kind", values=(g.cls,) + tuple(supers)), sorted(supers))
    ident = g.id
    classes = [c for c in i.k.classes_of(ident, direct=True) if c not in i.language.phrases.unspeakable_classes] or \
        [c for c in i.k.classes_of(ident, direct=True, models=[i.k.robot])
         if c not in i.language.phrases.unspeakable_classes]
    label = i.k.label(ident)
    speech = Speech("identity", ids=(ident,), group=g.group, values=tuple(sorted(classes)),
                    words=(label,) if label else ())
    out = answer(speech, sorted(classes), g.ids)
    return Outcome(out.kind, out.speech, answer=out.answer, mentions=out.mentions, active=out.active,
                   topic_class=g.cls or (sorted(classes)[0] if classes else None), topic_noun=g.group.noun)


def how_many(r: Reading, i: Interpreter, vg: VerbalGroup) -> Outcome:
    """"How many bottles are on the table?" → the count (of what the speaker's model holds)."""
    counted = next((r.g(k) for k in [f"subject.{n}" for n in range(len(r.sentence.subject))] +
                    [f"verbs.0.direct_objects.{n}" for n in range(len(vg.direct_objects))]
                    if r.g(k) is not None and r.g(k).description is not None), None)
    if counted is None:
        return failed(Unanswerable("count"))
    if not counted.ok:
        return failed(counted.cause)
    desc = counted.description
    patterns, said, bad = _constraints(r, i, vg, "?x")
    if bad:
        return bad
    found = _keep(i, counted, query(i, [p.bind(desc.var, "?x") for p in desc.patterns] + patterns, "?x"))
    rel = i.vocab.relation_verbs.get((vg.verb or "be").lower())
    who = None
    if rel:
        who = next((r.g(f"subject.{n}") for n in range(len(r.sentence.subject))
                    if r.g(f"subject.{n}") is not None and r.g(f"subject.{n}").description is None), None)
        if who is not None:
            if not who.ok:
                return failed(who.cause)
            # perception lives in the perceiver's model: check the relation in either model
            related = set(i.k.find([Statement(who.id, rel, "?x")], "?x")) | \
                set(i.k.find([Statement(who.id, rel, "?x")], "?x", models=[i.k.robot]))
            found = [x for x in found if x in related]
    who_id = who.id if who is not None else None
    speech = Speech("count", ids=tuple(found), count=len(found), words=(counted.group.noun or "thing",),
                    values=(desc.cls, who_id), predicate=rel if who_id else None, each=tuple(said))
    return Outcome("answer", speech, answer=list(found), mentions=tuple(found), active=tuple(found),
                   topic_class=desc.cls, topic_noun=counted.group.noun)


def capability(r: Reading, i: Interpreter, vg: VerbalGroup) -> Outcome:
    """"What can you do?": the action library says it."""
    return Outcome("answer", Speech("capability", words=tuple(a.verb for a in i.language.actions.actions)),
                   answer=[])
