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
from dialogs.interpretation.situations import action_question, asked, doings, wanted
from dialogs.parser.model import VerbalGroup
from dialogs.statements import Statement


def query(i: Interpreter, patterns: list[Statement], var: str) -> list:
    """Solve in the speaker's model; when it knows nothing, in the robot's (the robot answers what it knows).
    Never a situation the dialogue made (an order's ``give_39e68b``): it is no answer."""
    found = i.k.find(patterns, var)
    return things(i, found or i.k.find(patterns, var, models=[i.k.robot]))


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
               "relation": relation_question, "capability": capability, "featured": featured,
               "scene": scene, "action": action_question, "doings": doings, "asked": asked}.get(r.unit.form or "other")
    if handler is None:
        return failed(Unanswerable("kind"))
    return handler(r, i, vg)


def places_of(i: Interpreter, ident: str) -> list[tuple[str, str]]:
    """(location predicate, place) of one thing, the most specific predicate to each place, those places first
    (isAt only when alone); from what the speaker's model holds about it, else the robot's (one request each)."""
    for models in (i.k.speaker_model, [i.k.robot]):
        places = most_specific_places(i, i.k.about(ident, models=models), ident)
        if places:
            return places
    return []


def most_specific_places(i: Interpreter, stmts, ident: str) -> list[tuple[str, str]]:
    """Of statements about a thing, its places, each with its most specific relation (isOn before isAt)."""
    order = i.vocab.location_predicates
    best: dict[str, str] = {}
    for st in stmts:
        if st.s == ident and st.p in order and st.o != ident:
            if st.o not in best or order.index(st.p) < order.index(best[st.o]):
                best[st.o] = st.p
    places = sorted(((p, o) for o, p in best.items()), key=lambda po: order.index(po[0]))
    specific = [(p, o) for p, o in places if p not in i.vocab.implied_location_predicates] or places
    kept = {p: nearest(i, p, [o for q, o in specific if q == p]) for p in dict.fromkeys(p for p, _ in specific)}
    return [(p, o) for p, o in specific if o in kept[p]]


def nearest(i: Interpreter, pred: str, places: list, reverse: bool = False) -> list:
    """Of several places of one thing by a chained relation ("under the counter" and "under the mugs on it"),
    the nearest: those no other of them stands in that relation to; ``reverse``: of several things at one place
    ("in the garage": the box and what is in the box), those in no other of them."""
    if pred not in i.vocab.chained_location_predicates or len(places) < 2:
        return list(places)
    among = set(places)
    pairs = {(row["a"], row["b"]) for models in (i.k.speaker_model, [i.k.robot])
             for row in i.k.rows([Statement("?a", pred, "?b")], ["?a", "?b"], models=models)}
    if reverse:
        return [x for x in places if not any((x, y) in pairs for y in among if y != x)]
    return [x for x in places if not any((y, x) in pairs for y in among if y != x)]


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


def row_end(i: Interpreter, patterns: list[Statement], places: list, var: str) -> list:
    """ "which binder is at the left?", no anchor said: those the patterns describe at that end of the row they
    make (left of another, and none left of them); [] when they make no row (then the speaker's left is meant)."""
    sides = {(p.predicate, p.anchor) for p in places}
    base = [st for st in patterns if not (st.s == var and (st.p, st.o) in sides)]
    found = query(i, base, var) if base else None
    for predicate in dict.fromkeys(p.predicate for p in places):
        rel = [Statement("?a", predicate, "?b")]
        pairs = {(row["a"], row["b"]) for row in i.k.rows(rel, ["?a", "?b"]) or
                 i.k.rows(rel, ["?a", "?b"], models=[i.k.robot])}
        among = set(found) if found is not None else {x for pair in pairs for x in pair}
        among -= {i.k.speaker, i.k.robot}
        found = sorted((c for c in among if any(a == c and b in among for a, b in pairs)
                        and not any(b == c and a in among for a, b in pairs)), key=str)
    return found or []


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
    featured = next((g for g in (r.g(f"subject.{n}") for n in range(len(r.sentence.subject)))
                     if g is not None and g.features and not g.ids), None)
    if featured is not None:                        # "what is hot and on the counter?"
        patterns += [Statement("?x", p, v) for p, v in featured.features]
    if not patterns:
        return failed(Unanswerable("vague"))
    unanchored = [g.place for _, _, g in i.places(r, vg, "verbs.0") if g.ok and g.place and g.place.implicit]
    found = row_end(i, patterns, unanchored, "?x") if unanchored else []
    found = _keep(i, d, found or query(i, patterns, "?x"))
    spots = {p for _, _, g in i.places(r, vg, "verbs.0") if g.place for p in g.place.ids}
    found = things(i, [x for x in found if x not in spots])   # "what is at my left?": what is there, not the place
    if (r.sentence.aim or "").lower() == "person":
        found = people(i, found)                    # "who is in the kitchen?"
    chained = [pred for _, pred, g in i.places(r, vg, "verbs.0") if g.ok and g.ids]
    if len(chained) == 1 and len(found) > 1:        # "what is in the garage?": the box, not what is in the box
        found = nearest(i, chained[0], found, reverse=True)
    places = tuple(x for _, _, x in said if x)
    if not found:
        person = ("person",) if (r.sentence.aim or "").lower() == "person" else ()
        return answer(Speech("there_none", values=tuple(said), words=person), [], places)
    kind = [p.bind(d.description.var, "?x") for p in d.description.patterns] \
        if d is not None and not d.description.generic else []
    others = tuple(query(i, kind, "?x")) if kind and len(found) < 3 else ()    # to say which one ("the green one")
    return answer(Speech("there", ids=tuple(found), values=tuple(said), each=others), found, tuple(found) + places)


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
        found = nearest(i, pred, found)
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
    """"What do you see?" (the object is asked), "which tape does Tom see?" (described), "who sees the bottle?"
    (the subject is asked); knowing is answered from the knower's model (``knowledge``)."""
    rel = i.vocab.relation_verbs[(vg.verb or "").lower()]
    subj = next((r.g(f"subject.{n}") for n in range(len(r.sentence.subject)) if r.g(f"subject.{n}") is not None),
                None)
    objects = [(None, r.g(f"verbs.0.direct_objects.{n}")) for n in range(len(vg.direct_objects))]
    objects += [((ic.prep or "").lower(), r.g(f"verbs.0.indirect.{j}.groups.{n}"))
                for j, ic in enumerate(vg.indirect) for n in range(len(ic.groups))]
    objects = [(prep, g) for prep, g in objects if g is not None]
    for g in [subj] + [g for _, g in objects]:
        if g is not None and not g.ok:
            return failed(g.cause)
    desc = next((g for _, g in objects if g.description is not None), None)
    about = next((g for prep, g in objects if prep in i.vocab.about_prepositions and g.description is None), None)
    obj = next((g for _, g in objects if g.description is None and g is not about), None)
    if rel == i.vocab.knowing_predicate and subj is not None:
        return knowledge(r, i, subj, desc, about)
    if rel == i.vocab.desire_predicate and subj is not None and desc is None and obj is None:
        return wanted(i, subj)
    seeing = rel == i.vocab.perception_predicate
    if subj is not None and desc is not None:
        return which_related(i, subj, desc, rel, seeing)
    if subj is not None and obj is None:
        found = query(i, [Statement(subj.id, rel, "?x")], "?x")
        if seeing:
            found = seen_by(i, subj.id, rel)
        found = things(i, found)
        act = "relation_of" if found else "relation_of_none"
        return answer(Speech(act, ids=(subj.id,), predicate=rel, values=tuple(found)), found,
                      tuple(found) + subj.ids)
    if obj is None:
        return failed(Unanswerable("vague"))
    found = query(i, [Statement("?x", rel, obj.id)], "?x")
    if not found and rel == i.vocab.desire_predicate:
        # "who wants the scissors?": who desires a situation the thing is involved in
        found = query(i, [Statement("?x", rel, "?s"), Statement("?s", i.language.actions.fallback_predicate,
                                                                  obj.id)], "?x")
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
    found = things(i, [x for x in candidates if x in related])
    act = "relation_of" if found else "relation_of_none_kind"
    return answer(Speech(act, ids=(who,), predicate=rel, values=tuple(found), words=(desc.cls or "",)), found,
                  tuple(found) or (who,))


def model_of(i: Interpreter, agent: str) -> list[str]:
    """The model holding what an agent knows: the robot's own, or the robot's model of that agent."""
    return [i.k.robot] if agent == i.k.robot else [agent]


def knowledge(r: Reading, i: Interpreter, subj: Grounding, desc: Optional[Grounding],
              about: Optional[Grounding]) -> Outcome:
    """"What do you know?", "who do you know?", "which humans do you know?", "what does Tom know about the box?":
    an agent knows what its model holds (thesis 3.2), the robot its own model."""
    who, rel = subj.id, i.vocab.knowing_predicate
    model = model_of(i, who)
    if about is not None:
        facts = known_facts(i, about.id, model)
        act = "about" if facts else "about_none"
        return answer(Speech(act, ids=(who,) + about.ids, group=about.group, facts=tuple((f, False) for f in facts),
                             predicate=rel), [], about.ids, about)
    if desc is not None:
        patterns = [p.bind(desc.description.var, "?x") for p in desc.description.patterns]
        found = _keep(i, desc, i.k.find(patterns, "?x", models=model))
    else:
        person = (r.sentence.aim or "").lower() == "person"
        kind = i.vocab.agent_class if person else None
        patterns = [Statement("?x", "rdf:type", kind)] if kind else \
            [Statement("?x", "rdf:type", "?c"), Statement("?c", "rdf:type", "owl:Class")]
        found = i.k.find(patterns, "?x", models=model)
        if not person:
            excluded: set = set()
            for cls in i.vocab.generic_excluded_classes:
                excluded.update(i.k.find([Statement("?x", "rdf:type", cls)], "?x", models=model))
            found = [x for x in found if x not in excluded]
    found = [x for x in things(i, found) if x != who and isinstance(x, str) and ":" not in x]
    if desc is not None and not found:
        return answer(Speech("relation_of_none_kind", ids=(who,), predicate=rel, words=(desc.cls or "",)), [], (who,))
    act = "relation_of" if found else "relation_of_none"
    return answer(Speech(act, ids=(who,), predicate=rel, values=tuple(found)), found, tuple(found))


def known_facts(i: Interpreter, thing: str, model: list[str]) -> list[Statement]:
    """What a model holds about a thing that can be said: its kinds, its places (the most specific relation to
    each place), its features and relations, and who perceives or owns it; no label, no schema statement and
    nothing about the situations the dialogue made."""
    hidden = set(i.language.phrases.unspeakable_classes)
    out = [Statement(thing, "rdf:type", c) for c in i.k.classes_of(thing, direct=True, models=model)
           if c not in hidden]
    stmts = i.k.about(thing, models=model)
    gone = i.k.situations([t for st in stmts for t in (st.s, st.o)], i.vocab.situation_class)
    stmts = [st for st in stmts if st.s not in gone and st.o not in gone and st.s != st.o
             and st.p != "rdf:type" and ":" not in st.p]
    places = i.vocab.location_predicates
    out += [Statement(thing, p, o) for p, o in most_specific_places(i, stmts, thing)]
    relations = set(i.vocab.relation_verbs.values())
    out += [st for st in stmts if st.p not in places and (st.s == thing or st.p in relations) and st not in out]
    return out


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
    # "what is the kettle?": its class only repeats the question, its super-classes say what it is
    supers = tuple(c for c in i.k.superclasses(classes[0], direct=True) if c != "owl:Thing") \
        if len(classes) == 1 and g.group.noun and not g.group.proper and not g.group.pronoun else ()
    speech = Speech("identity", ids=(ident,), group=g.group, values=tuple(sorted(classes)),
                    words=(label,) if label else (), each=supers)
    # "who is Lena?" asks for a person: the answer is who (said with her label and class); "what is this?" its kind
    person = (r.sentence.aim or "").lower() == "person"
    out = answer(speech, list(g.ids) if person else sorted(classes), g.ids)
    return Outcome(out.kind, out.speech, answer=out.answer, mentions=out.mentions, active=out.active,
                   topic_class=g.cls or (sorted(classes)[0] if classes else None), topic_noun=g.group.noun)


def featured(r: Reading, i: Interpreter, vg: VerbalGroup) -> Outcome:
    """"What is orange?", "what is big and heavy?": the things that have the features (not the adjective's category)."""
    key, group = forms.identity_target(r.sentence, vg, i.vocab)
    g = r.g(key)
    if g is None or not g.features:
        return failed(Unanswerable("about"))
    patterns = [Statement("?x", p, v) for p, v in g.features]
    # "what is visible?": what the speaker sees (SPARK's isVisible in their model, or their "sees")
    visible = Statement(*i.vocab.visible_patterns[0].format(x="?x", speaker=i.k.speaker).split(" ", 2)) \
        if i.vocab.visible_patterns else None
    if visible in patterns:
        patterns.remove(visible)
        seen = seen_by(i, i.k.speaker, i.vocab.perception_predicate)
        found = [x for x in (query(i, patterns, "?x") if patterns else seen) if x in seen]
    else:
        found = query(i, patterns, "?x")
    said = " and ".join(a for a, _ in group.adjectives)
    if not found:
        return answer(Speech("featured_none", words=(said,)), [])
    return answer(Speech("which", ids=tuple(found), words=(said,), values=(False,)), found, found)


def seen_by(i: Interpreter, who: str, sees: str) -> list:
    """What an agent sees: ``who sees ?x`` (its model, else the robot's) and what is visible in its own model
    (SPARK's ``isVisible``); never the speaker or the robot themselves."""
    found = query(i, [Statement(who, sees, "?x")], "?x") if who != i.k.robot else \
        i.k.find([Statement(who, sees, "?x")], "?x", models=[i.k.robot])
    visible = i.k.find([Statement("?x", "isVisible", "true")], "?x", models=[who])
    return [x for x in things(i, list(found) + list(visible)) if x not in (i.k.speaker, i.k.robot)]


def people(i: Interpreter, found) -> list:
    """Those of the things that are agents (a "who" question), in the speaker's or the robot's model."""
    agent = i.vocab.agent_class
    if not agent or not found:
        return []
    known = set(i.k.find([Statement("?x", "rdf:type", agent)], "?x")) | \
        set(i.k.find([Statement("?x", "rdf:type", agent)], "?x", models=[i.k.robot]))
    return [x for x in found if x in known]


def things(i: Interpreter, found) -> list:
    """Individuals a person can be told about, each once: no situation the dialogue made (an order's generated
    id); what was learnt ("there is a cup on the table" made ``cup_3f2a1c``) stays."""
    found = list(dict.fromkeys(found))
    gone = i.k.situations(found, i.vocab.situation_class)
    return [x for x in found if x not in gone]


def scene(r: Reading, i: Interpreter, vg: VerbalGroup) -> Outcome:
    """"What is here?", "what is there?": what the speaker sees, else what the robot sees."""
    sees = i.vocab.perception_predicate
    for who in (i.k.speaker, i.k.robot):
        found = seen_by(i, who, sees)
        if (r.sentence.aim or "").lower() == "person":
            found = people(i, found)                # "who is here?"
        if found:
            return answer(Speech("relation_of", ids=(who,), predicate=sees, values=tuple(found)), found, found)
    return answer(Speech("relation_of_none", ids=(i.k.robot,), predicate=sees), [])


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
            if rel == i.vocab.knowing_predicate:
                # "how many tools do you know?": what the knower's model holds
                found = _keep(i, counted, things(i, i.k.find([p.bind(desc.var, "?x") for p in desc.patterns] +
                                                              patterns, "?x", models=model_of(i, who.id))))
            else:
                # perception lives in the perceiver's model: check the relation in either model
                related = set(i.k.find([Statement(who.id, rel, "?x")], "?x")) | \
                    set(i.k.find([Statement(who.id, rel, "?x")], "?x", models=[i.k.robot]))
                if rel == i.vocab.perception_predicate:
                    related |= set(seen_by(i, who.id, rel))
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
