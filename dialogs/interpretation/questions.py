"""Questions become KB queries in the speaker's model; answers are said with labels (thesis 5.3.3).

w-questions: where (``isAt`` and its sub-properties, the most specific kept),
what/which/who (identity, content "what is in the box?", perception "what do
you see?"), feature questions ("what colour is the bottle?" — never
disambiguated by colour), how many. Polar questions are answered yes, no or
"I don't know" under the open-world assumption: *no* only when the fact would
contradict the KB.
"""

from __future__ import annotations

from typing import Optional, Sequence

from dialogs.interpretation.outcome import Outcome
from dialogs.interpretation.turn import Turn
from dialogs.parser.model import NominalGroup, Sentence, VerbalGroup
from dialogs.resolution.nominal import Referent, ResolutionError
from dialogs.resolution.vocabulary import vocabulary
from dialogs.verbalisation.phrases import (capitalise, indefinite, join, location_phrase, number_word, plural,
                                           relation_verb, feature_name, say_fact)

def _wh_words(turn: Turn) -> frozenset:
    """The interrogative words ("what", "which", "who", ...)."""
    return turn.vocab.pronouns["interrogative"]


def _query(turn: Turn, patterns: list[str], var: str) -> list:
    """Solve in the speaker's model; when it knows nothing, in the robot's (the robot answers what it knows).

    A question that constrains nothing is not asked to the KB: it gets "I'm not sure what you are asking."."""
    if not patterns:
        raise ResolutionError("I'm not sure what you are asking.")
    found = turn.k.find(patterns, var)
    return found or turn.k.find(patterns, var, models=[turn.k.robot])


def _is_wh(group: NominalGroup, turn: Turn) -> bool:
    """Is the group the questioned one ("what", "which bottle", "how many tapes")?"""
    words = ((group.det or "").lower(), (group.noun or "").lower())
    return any(w in _wh_words(turn) or turn.vocab.pronoun_class(w) == "interrogative" for w in words if w) \
        or ((group.noun or "").lower() in turn.vocab.pronouns.get("indefinite", ()) and not group.det)


def _inner(phrase: str) -> str:
    """A capitalised subject phrase used inside a sentence: "The cup" → "the cup", but "I" and names stay."""
    first = phrase.split(" ", 1)[0]
    return phrase[:1].lower() + phrase[1:] if first in ("The", "A", "An", "It", "You", "Your", "My") else phrase


def _subject_phrase(turn: Turn, group: NominalGroup, ref: Referent) -> str:
    """How to say the group as a subject, capitalised."""
    return capitalise(turn.describer.group(group, ref.id, role="subject"))


def _be(subject_phrase: str, ref: Referent, turn: Turn) -> str:
    """"am", "are" or "is" for a subject."""
    if ref.id == turn.k.speaker:
        return "are"
    if ref.id == turn.k.robot:
        return "am"
    return "are" if len(ref.ids) > 1 else "is"


# ------------------------------------------------------------------ w-questions
def interpret_question(sentence: Sentence, turn: Turn) -> Outcome:
    """Dispatch a w-question on its aim."""
    aim = (sentence.aim or "thing").lower()
    vg = sentence.verbs[0] if sentence.verbs else VerbalGroup(verb="be")
    feature = turn.vocab.feature_aims.get(aim)
    if aim == "place":
        return _where(sentence, vg, turn)
    if feature:
        return _feature(sentence, turn, feature)
    if aim == "quantity":
        return _how_many(sentence, vg, turn)
    if aim == "owner":
        return _owner(sentence, vg, turn)
    return _what(sentence, vg, turn, aim)


def _places(turn: Turn, ident: str) -> list[tuple[str, str]]:
    """(location predicate, place) of one thing, the most specific predicates first (isAt only when alone)."""
    places: list[tuple[str, str]] = []
    for pred in turn.vocab.location_predicates:
        for o in _query(turn, [f"{ident} {pred} ?o"], "?o"):
            if not any(o == known for _, known in places):
                places.append((pred, o))
    specific = [(p, o) for p, o in places if p != turn.vocab.location_root]
    covered = {o for _, o in specific}
    return specific + [(p, o) for p, o in places if p == turn.vocab.location_root and o not in covered]


def _where(sentence: Sentence, vg: VerbalGroup, turn: Turn) -> Outcome:
    """"Where is the other tape?" → "The other tape is on the table and next to the toolbox."; several things
    ("where are the tapes?") are each said with their places."""
    if not sentence.subject:
        return Outcome("failure", "Where is what?")
    group = sentence.subject[0]
    # "where are the bottle and the toolbox?"; "where is the tape next to the toolbox?" (the place describes it)
    refs = [turn.resolve(turn.located(g, vg)) for g in sentence.subject]
    ref = refs[0]
    things = tuple(dict.fromkeys(i for r in refs for i in r.ids))
    say = lambda places: join([f"{location_phrase(p) or 'at'} {turn.describer.name(o)}" for p, o in places])  # noqa: E731
    each = [(i, _places(turn, i)) for i in things]
    ids = list(dict.fromkeys(o for _, places in each for _, o in places))
    mentions = things + tuple(ids)
    who = _subject_phrase(turn, ref.group, ref) if len(refs) == 1 else capitalise(turn.describer.names(things))
    if not ids:
        be = _be(who, ref, turn) if len(refs) == 1 else "are"
        return Outcome("answer", f"I don't know where {_inner(who)} {be}.", answer=[], mentions=things,
                       active=things)
    if len(things) == 1:
        text = f"{who} {_be(who, ref, turn)} {say(each[0][1])}."
    else:
        known = [f"{turn.describer.name(i, 'subject')} is {say(places)}" for i, places in each if places]
        unknown = [i for i, places in each if not places]
        text = capitalise(join(known)) + "." + (f" I don't know where {turn.describer.names(unknown)} "
                                                  f"{'is' if len(unknown) == 1 else 'are'}." if unknown else "")
    return Outcome("answer", text, answer=ids, mentions=mentions, active=mentions, topic_class=ref.cls,
                   topic_noun=group.noun)


def _owner(sentence: Sentence, vg: VerbalGroup, turn: Turn) -> Outcome:
    """"Whose tape is it?" → "It belongs to you."."""
    groups = list(sentence.subject) + list(vg.direct_objects)
    target = next((g for g in groups if not _is_wh(g, turn)), None)
    if target is None:
        # "whose tape is on the table?": the tape the rest of the question describes
        wh = next((g for g in groups if g.noun and g.noun.lower() not in _wh_words(turn)), None)
        if wh is None:
            return Outcome("failure", "Whose what?")
        from dataclasses import replace
        target = replace(wh, det="the", relatives=wh.relatives + ((Sentence(type="statement", verbs=(
            VerbalGroup(verb="be", indirect=vg.indirect),)),) if vg.indirect else ()))
    ref = turn.resolve(target)
    owners = _query(turn, [f"{ref.id} belongsTo ?o"], "?o")
    who = _subject_phrase(turn, ref.group, ref)
    if not owners:
        return Outcome("answer", f"I don't know whose {_inner(who)} is.", answer=[],
                       mentions=ref.ids, active=ref.ids)
    verb = "belong" if len(ref.ids) > 1 or ref.id in (turn.k.speaker, turn.k.robot) else "belongs"
    return Outcome("answer", f"{who} {verb} to {turn.describer.names(owners)}.", answer=list(owners),
                   mentions=ref.ids, active=ref.ids)


def _feature_owner(sentence: Sentence, turn: Turn) -> tuple[Optional[NominalGroup], Optional[str]]:
    """"what is its colour?", "what is the colour of the bottle?": (owner group, feature predicate)."""
    for g in sentence.subject:
        cls = turn.k.find_class(g.noun or "") if g.noun else None
        pred = turn.vocab.adjective_categories.get(cls) if cls else None
        if pred:
            if g.complements:
                return g.complements[0], pred
            owner = turn.vocab.possessive_determiners.get((g.det or "").lower())
            if owner:
                who = {"speaker": "I", "robot": "you"}.get(owner, "it")
                return NominalGroup(noun=who, pronoun=True), pred
    return None, None


def _feature(sentence: Sentence, turn: Turn, predicate: str, group: Optional[NominalGroup] = None) -> Outcome:
    """"What colour is the bottle?" → "The bottle is blue." (colour is not used to disambiguate)."""
    group = group or (sentence.subject[0] if sentence.subject else None)
    if group is None:
        return Outcome("failure", f"The {feature_name(predicate)} of what?")
    if sentence.verbs:
        group = turn.located(group, sentence.verbs[0])     # "what colour are the things next to the toolbox?"
    ref = turn.resolve(group, exclude=(predicate,))
    if len(ref.ids) > 1:
        return _features_of_each(turn, ref, predicate)
    values = _query(turn, [f"{ref.id} {predicate} ?v"], "?v")
    who = _subject_phrase(turn, ref.group, ref)
    if not values:
        return Outcome("answer", f"I don't know what {feature_name(predicate)} "
                                 f"{_inner(who)} {_be(who, ref, turn)}.",
                       answer=[], mentions=ref.ids, active=ref.ids)
    said = join([turn.describer.value(v) for v in values])
    return Outcome("answer", f"{who} {_be(who, ref, turn)} {said}.", answer=list(values), mentions=ref.ids,
                   active=ref.ids, topic_class=ref.cls, topic_noun=group.noun)


def _features_of_each(turn: Turn, ref: Referent, predicate: str) -> Outcome:
    """"What colour are the tapes?" → "The toolbox is red and Lord of the Robots is blue." (each thing)."""
    d = turn.describer
    each = [(i, _query(turn, [f"{i} {predicate} ?v"], "?v")) for i in ref.ids]
    known = [f"{d.name(i, 'subject')} is {join([d.value(v) for v in vs])}" for i, vs in each if vs]
    unknown = [i for i, vs in each if not vs]
    text = capitalise(join(known)) + "." if known else ""
    if unknown:
        be = "is" if len(unknown) == 1 else "are"
        text += (" " if text else "") + f"I don't know what {feature_name(predicate)} {d.names(unknown)} {be}."
    values = list(dict.fromkeys(v for _, vs in each for v in vs))
    return Outcome("answer", capitalise(text), answer=values, mentions=ref.ids, active=ref.ids,
                   topic_class=ref.cls, topic_noun=ref.group.noun)


def _constraints(vg: VerbalGroup, turn: Turn, var: str) -> tuple[list[str], list[str]]:
    """Patterns on ``var`` from a copula's locations ("... is in the box"), and how to say them."""
    patterns, said = [], []
    for ic in vg.indirect:
        pred = turn.vocab.preposition_predicate(ic.prep)
        if not pred:
            continue
        for g in ic.groups:
            ref = turn.resolve(g)
            patterns += [f"{var} {pred} {i}" for i in ref.ids]
            said.append(f"{ic.prep} {turn.describer.group(ref.group, ref.id)}")
    return patterns, said


def _what(sentence: Sentence, vg: VerbalGroup, turn: Turn, aim: str) -> Outcome:
    """what / which / who questions: content, attributes, identity or a relation."""
    verb = (vg.verb or "be").lower()
    owner, pred = _feature_owner(sentence, turn)
    if pred:
        return _feature(sentence, turn, pred, owner)
    wh = next((g for g in sentence.subject if _is_wh(g, turn)), None)
    described = wh if wh is not None and wh.noun and wh.noun.lower() not in _wh_words(turn) else None
    if verb == "be":
        if any(not ic.groups for ic in vg.indirect):
            return _what_is_it_at(sentence, vg, turn, described)
        target = next((g for g in sentence.subject if not _is_wh(g, turn)), None)
        if target is not None and described is None and turn.locations(vg):
            return _identity(turn.located(target, vg), turn, aim)     # "what is the thing on the table?"
        if any(turn.vocab.preposition_predicate(ic.prep) for ic in vg.indirect):
            return _what_is_there(vg, turn, described)
        if described is not None and vg.direct_objects:
            return _which_is(vg, turn, described)
        target = next((g for g in sentence.subject if not _is_wh(g, turn)), None) or \
            next((g for g in vg.direct_objects if not _is_wh(g, turn)), None)
        if target is None:
            return Outcome("failure", "What do you want to know about?")
        return _identity(target, turn, aim)
    rel = turn.vocab.relation_verbs.get(verb)
    if rel:
        return _relation_question(sentence, vg, turn, rel)
    if verb == "do" and vg.modal in ("can", "could") and any(
            turn.vocab.pronoun_class(g.noun) == "robot" for g in sentence.subject):
        # "what can you do?": the action library says it
        verbs = [a.verb for a in turn.library.actions]
        return Outcome("answer", f"I can {join(verbs)}. For instance, tell me \"give me the bottle\".",
                       answer=[])
    return Outcome("failure", "Sorry, I don't know how to answer that kind of question yet.")


def _what_is_there(vg: VerbalGroup, turn: Turn, described: Optional[NominalGroup]) -> Outcome:
    """"What is in the box?" → "Jido-E is in the box."; "which tape is on the table?"."""
    patterns, said = _constraints(vg, turn, "?x")
    desc = turn.resolver().describe(_strip_wh(described), "?x") if described is not None else None
    if desc is not None:
        patterns += desc.patterns
    found = _query(turn, patterns, "?x")
    if desc is not None:
        found = turn.resolver().keep_individuals(desc, found)      # "which things are on the table?"
    place = join(said)
    if not found:
        return Outcome("answer", f"I don't know of anything {place}.", answer=[],
                       mentions=tuple(turn.mentions), active=tuple(turn.mentions))
    text = f"{capitalise(turn.describer.names(found))} {'are' if len(found) > 1 else 'is'} {place}."
    return Outcome("answer", text, answer=list(found), mentions=tuple(found) + tuple(turn.mentions),
                   active=tuple(found) + tuple(turn.mentions))


def _what_is_it_at(sentence: Sentence, vg: VerbalGroup, turn: Turn, described: Optional[NominalGroup]) -> Outcome:
    """A stranded preposition is the asked slot: "what is the toolbox on?" → ``toolbox isOn ?x``;
    "which box is the tape in?" also describes the answer (a box)."""
    stranded = [ic for ic in vg.indirect if not ic.groups]
    preds = [(ic.prep, turn.vocab.preposition_predicate(ic.prep)) for ic in stranded]
    unknown = next((prep for prep, pred in preds if not pred), None)
    if unknown:
        return Outcome("failure", f"Sorry, I only know where things are, not what they are {unknown}.")
    located = next((g for g in tuple(sentence.subject) + tuple(vg.direct_objects) if not _is_wh(g, turn)), None)
    if located is None:
        return Outcome("failure", f"What do you want to know is {stranded[0].prep} something?")
    ref = turn.resolve(located, exclude=tuple(pred for _, pred in preds))
    answer_desc = turn.resolver().describe(_strip_wh(described), "?x").patterns if described is not None else []
    others, _ = _constraints(vg, turn, "?x")        # "which box is the tape in, next to the table?"
    places: list[tuple[str, list]] = []             # (preposition, what the located thing is that way of)
    for prep, pred in preds:
        found: list = []
        for i in ref.ids:
            found += [x for x in _query(turn, [f"{i} {pred} ?x"] + answer_desc + others, "?x")
                      if x not in found and x not in ref.ids]
        if found:
            places.append((prep, found))
    who = _subject_phrase(turn, ref.group, ref)
    be = _be(who, ref, turn)
    mentions = tuple(dict.fromkeys(tuple(ref.ids) + tuple(turn.mentions)))
    if not places:
        asked = f"which {described.noun}" if described is not None and described.noun else "what"
        return Outcome("answer", f"I don't know {asked} {_inner(who)} {be} {' and '.join(p for p, _ in preds)}.",
                       answer=[], mentions=mentions, active=mentions)
    ids = tuple(dict.fromkeys(x for _, found in places for x in found))
    where = join([f"{prep} {turn.describer.names(found)}" for prep, found in places])
    return Outcome("answer", f"{who} {be} {where}.", answer=list(ids), mentions=mentions + ids,
                   active=mentions + ids, topic_class=ref.cls, topic_noun=located.noun)


def _which_is(vg: VerbalGroup, turn: Turn, described: NominalGroup) -> Outcome:
    """"Which bottle is blue?", "which cup is a mug?"."""
    desc = turn.resolver().describe(_strip_wh(described), "?x")
    found = turn.resolver().keep_individuals(desc, _query(turn, desc.patterns + turn.attribute_facts("?x", vg), "?x"))
    if not found:
        return Outcome("answer", f"I don't know any {described.noun} like that.", answer=[])
    text = f"{capitalise(turn.describer.names(found))} {'are' if len(found) > 1 else 'is'} " \
           f"{join(_said_objects(turn, vg))}."
    return Outcome("answer", text, answer=list(found), mentions=tuple(found), active=tuple(found))


def _relation_question(sentence: Sentence, vg: VerbalGroup, turn: Turn, rel: str) -> Outcome:
    """"What do you see?" (the object is asked), "who sees the bottle?" (the subject is asked)."""
    subj = next((g for g in sentence.subject if not _is_wh(g, turn)), None)
    obj = next((g for g in vg.direct_objects + tuple(x for ic in vg.indirect for x in ic.groups)
                if not _is_wh(g, turn)), None)
    d = turn.describer
    agents = (turn.k.speaker, turn.k.robot)
    if subj is not None and obj is None:
        ref = turn.resolve(subj)
        found = _query(turn, [f"{ref.id} {rel} ?x"], "?x")
        if rel == turn.vocab.relation_verbs.get("see"):
            # what is visible in an agent's own model is what it sees (SPARK's isVisible)
            model = [turn.k.robot] if ref.id == turn.k.robot else [ref.id]
            found = sorted(set(found) | set(turn.k.find(["?x isVisible true"], "?x", models=model)))
        who, third = d.name(ref.id, "subject"), ref.id not in agents
        if not found:
            text = f"I don't {relation_verb(rel, False)} anything." if ref.id == turn.k.robot else \
                f"I don't know what {who} {relation_verb(rel, third)}."
            return Outcome("answer", text, answer=[], mentions=ref.ids, active=ref.ids)
        text = f"{capitalise(who)} {relation_verb(rel, third)} {d.names(found)}."
        return Outcome("answer", text, answer=list(found), mentions=tuple(found) + ref.ids,
                       active=tuple(found) + ref.ids)
    if obj is None:
        return Outcome("failure", "I'm not sure what you are asking.")
    if subj is not None and (sentence.aim or "") in ("choice", "thing"):
        return _which_related(subj, obj, turn, rel)
    ref = turn.resolve(obj)
    found = _query(turn, [f"?x {rel} {ref.id}"], "?x")
    what = d.group(ref.group, ref.id)
    if not found:
        return Outcome("answer", f"I don't know who {relation_verb(rel)} {what}.", answer=[], mentions=ref.ids)
    third = len(found) == 1 and found[0] not in agents
    text = f"{capitalise(d.names(found, role='subject'))} {relation_verb(rel, third)} {what}."
    return Outcome("answer", text, answer=list(found), mentions=tuple(found) + ref.ids,
                   active=tuple(found) + ref.ids)


def _said_objects(turn: Turn, vg: VerbalGroup) -> list[str]:
    """The copula's attributes as the speaker said them ("blue", "a mug")."""
    out = []
    for o in vg.direct_objects:
        words = [a for a, _ in o.adjectives] + ([o.noun] if o.noun else [])
        text = " ".join(words)
        out.append(indefinite(text) if o.noun and (o.det or "") in ("a", "an") else text)
    return out


def _which_related(subj: NominalGroup, obj: NominalGroup, turn: Turn, rel: str) -> Outcome:
    """"Which bottles can I see?": the things the group describes that the subject relates to."""
    ref = turn.resolve(subj)
    desc = turn.resolver().describe(_strip_wh(obj), "?x")
    model = [turn.k.robot] if ref.id == turn.k.robot else [ref.id]
    seeing = rel == turn.vocab.relation_verbs.get("see")
    found = [x for x in turn.resolver().keep_individuals(desc, _query(turn, desc.patterns, "?x"))
             if turn.k.exist([f"{ref.id} {rel} {x}"]) or turn.k.exist([f"{ref.id} {rel} {x}"], models=[turn.k.robot])
             or (seeing and turn.k.exist([f"{x} isVisible true"], models=model))]
    who, third = turn.describer.name(ref.id, "subject"), ref.id not in (turn.k.speaker, turn.k.robot)
    noun = turn.describer.class_name(desc.cls) if desc.cls else (obj.noun or "thing")
    if not found:
        return Outcome("answer", f"As far as I know, {who} {relation_verb(rel, third)} no {plural(noun)}.",
                       answer=[], mentions=ref.ids)
    text = f"{capitalise(who)} {relation_verb(rel, third)} {turn.describer.names(found)}."
    return Outcome("answer", text, answer=list(found), mentions=tuple(found), active=tuple(found))


def _strip_wh(group: NominalGroup) -> NominalGroup:
    """"which tape", "how many tapes" → "the tapes" (all of them, to be filtered by the question)."""
    from dataclasses import replace
    det = (group.det or "").lower()
    wh = det in vocabulary().pronouns["interrogative"] or det.startswith("how")
    return replace(group, det="the" if wh else group.det, quantifier="all")


def _identity(group: NominalGroup, turn: Turn, aim: str) -> Outcome:
    """"What is this?" → "It is a banana."; "Who is Tom?" → "Tom is a human."."""
    if (turn.is_indefinite(group) or turn.is_generic(group)) and group.noun and turn.k.find_class(group.noun):
        return _what_kind(group, turn)
    ref = turn.resolve(group)
    d = turn.describer
    classes = [c for c in turn.k.classes_of(ref.id, direct=True) if c != "ActiveConcept"] or \
        [c for c in turn.k.classes_of(ref.id, direct=True, models=[turn.k.robot]) if c != "ActiveConcept"]
    name = turn.k.label(ref.id)
    pronoun = group.pronoun or not group.noun
    who = ("It" if pronoun else capitalise(d.group(group, ref.id, role="subject")))
    if group.proper and not name and group.noun:
        who = group.noun                # "what is OBJ002?": the id as typed, not "the computer is a computer"
    if ref.id == turn.k.speaker:
        who = "You"
    elif ref.id == turn.k.robot:
        who = "I"
    be = "are" if who == "You" else "am" if who == "I" else "is"
    kinds = join([indefinite(d.class_name(c)) for c in sorted(classes)])
    kind_names = {d.class_name(c).lower() for c in classes}
    said = " ".join([a for a, _ in group.adjectives] + [group.noun or ""]).strip().lower()
    if name and (name.lower() in kind_names or name.lower() in (said, who.lower())):
        name = None                     # "the cardboard box" labelled "cardboard box": nothing to add
    if name and not group.proper:
        text = f"{who} {be} {name}" + (f", {kinds}." if kinds else ".")
    elif kinds:
        text = f"{who} {be} {kinds}."
    else:
        return Outcome("answer", f"I don't know what {who.lower() if pronoun else who} {be}.", answer=[],
                       mentions=ref.ids, active=ref.ids)
    return Outcome("answer", text, answer=sorted(classes), mentions=ref.ids, active=ref.ids,
                   topic_class=ref.cls or (sorted(classes)[0] if classes else None), topic_noun=group.noun)


def _what_kind(group: NominalGroup, turn: Turn) -> Outcome:
    """"What is a teacup?" → "A teacup is a tableware." (the direct super-classes)."""
    cls = turn.k.find_class(group.noun)
    d = turn.describer
    supers = [c for c in turn.k.kb.superclassesof(cls, direct=True, models=turn.k.kb_models(turn.k.speaker_model))
              if c not in ("owl:Thing",)]
    if not supers:
        return Outcome("answer", f"I don't know what {indefinite(d.class_name(cls))} is.", answer=[])
    text = f"{capitalise(indefinite(d.class_name(cls)))} is {join([indefinite(d.class_name(c)) for c in supers])}."
    return Outcome("answer", text, answer=sorted(supers), topic_class=cls, topic_noun=group.noun)


def _how_many(sentence: Sentence, vg: VerbalGroup, turn: Turn) -> Outcome:
    """"How many bottles are on the table?" → "There are two bottles on the table."."""
    counted = next((g for g in sentence.subject + vg.direct_objects if g.noun and
                    turn.vocab.pronoun_class(g.noun) not in ("speaker", "robot")), None)
    if counted is None:
        return Outcome("failure", "How many what?")
    desc = turn.resolver().describe(_strip_wh(counted), "?x")
    patterns, said = _constraints(vg, turn, "?x")
    verb = (vg.verb or "be").lower()
    rel = turn.vocab.relation_verbs.get(verb)
    who = None
    found = turn.resolver().keep_individuals(desc, _query(turn, desc.patterns + patterns, "?x"))
    if rel:
        subj = next((g for g in sentence.subject if g is not counted), None)
        if subj is not None:
            # perception lives in the perceiver's model: check the relation in either model
            who = turn.resolve(subj)
            found = [x for x in found if turn.k.exist([f"{who.id} {rel} {x}"])
                     or turn.k.exist([f"{who.id} {rel} {x}"], models=[turn.k.robot])]
    noun = turn.describer.class_name(desc.cls) if desc.cls else (counted.noun or "thing")
    n = len(found)
    things = f"{number_word(n)} {plural(noun) if n != 1 else noun}" if n else f"no {plural(noun)}"
    if who is not None:
        text = f"{capitalise(turn.describer.name(who.id, 'subject'))} " \
               f"{relation_verb(rel, who.id not in (turn.k.speaker, turn.k.robot))} {things}."
    else:
        place = (" " + join(said)) if said else ""
        text = f"There {'is' if n == 1 else 'are'} {things}{place}." if n else \
            f"As far as I know, there are {things}{place}."
    return Outcome("answer", text, answer=list(found), mentions=tuple(found) + tuple(turn.mentions),
                   active=tuple(found), topic_class=desc.cls, topic_noun=counted.noun)


# ------------------------------------------------------------------ polar questions
def interpret_polar(sentence: Sentence, turn: Turn) -> Outcome:
    """Yes / no / I don't know: ``exist`` in the KB, else ``check`` tells whether it is impossible."""
    vg = sentence.verbs[0] if sentence.verbs else VerbalGroup(verb="be")
    verb = (vg.verb or "be").lower()
    stmts: list[str] = []
    rel_sees = turn.vocab.relation_verbs.get(verb) == turn.vocab.relation_verbs.get("see")
    generic = _generic_polar(sentence, vg, turn)
    if generic:
        # "are bananas fruits?", "are teacups tableware?": a question about the taxonomy
        sub, sup = generic
        if sub == sup or sup in turn.k.superclasses(sub):
            return _yes_no(turn, "yes")
        return _yes_no(turn, "no" if turn.k.classes_disjoint(sub, sup) else "unknown")
    if verb == "be":
        if sentence.subject and turn.is_indefinite(sentence.subject[0]) and sentence.subject[0].noun \
                and not any(o.noun for o in vg.direct_objects):
            # "is there a bottle on the table?", "is a bottle on the table?"
            desc = turn.resolver().describe(sentence.subject[0], "?x")
            found = _query(turn, desc.patterns + turn.attribute_facts("?x", vg), "?x")
            return _yes_no(turn, "yes" if found else "unknown", list(found))
        subjects = sentence.subject
        if vg.direct_objects and turn.locations(vg):
            # "are the cups on the table red?": the place says which cups, the attribute is asked
            subjects = tuple(turn.located(g, vg) for g in subjects)
            vg = turn.without_locations(vg)
        exclude = turn.predicates_in(vg)
        for g in subjects:
            ref = turn.resolve(g, exclude)
            for i in ref.ids:
                stmts += turn.attribute_facts(i, vg, exclude)
    else:
        rel = turn.vocab.relation_verbs.get(verb)
        if not rel:
            return Outcome("failure", "Sorry, I can only answer yes/no questions about what I know, "
                                      f"not about '{vg.verb}'.")
        objects = list(vg.direct_objects) + [g for ic in vg.indirect for g in ic.groups]
        for s in sentence.subject:
            sref = turn.resolve(s)
            for o in objects:
                oref = turn.resolve(o)
                stmts += [f"{a} {rel} {b}" for a in sref.ids for b in oref.ids]
    stmts = list(dict.fromkeys(stmts))
    if not stmts:
        return Outcome("failure", "I'm not sure what you are asking.")
    if rel_sees and all(_visible_to(turn, x) for x in stmts):
        return _yes_no(turn, "yes", clauses=[say_fact(turn.describer, x) for x in stmts])
    if rel_sees and any(_visible_to(turn, x, False) for x in stmts):
        return _yes_no(turn, "no", clauses=[say_fact(turn.describer, x, negative=True) for x in stmts])
    # the speaker's perspective first; what the robot knows only when the speaker's model cannot tell
    for models in (turn.k.speaker_model, [turn.k.robot]):
        if turn.k.exist(stmts, models=models):
            return _yes_no(turn, "yes", clauses=[say_fact(turn.describer, x) for x in stmts])
        if not turn.k.check(stmts, models=models):
            return _yes_no(turn, "no", clauses=[_instead(turn, x) for x in stmts])
    return _yes_no(turn, "unknown")


def _generic_polar(sentence: Sentence, vg: VerbalGroup, turn: Turn) -> Optional[tuple[str, str]]:
    """(sub-class, super-class) when a polar copula asks about classes ("are cats animals?")."""
    if (vg.verb or "") != "be" or not sentence.subject:
        return None
    subj = sentence.subject[0]
    if turn.is_generic(subj) and vg.direct_objects and vg.direct_objects[0].noun:
        sub, sup = turn.k.find_class(subj.noun), turn.k.find_class(vg.direct_objects[0].noun)
        return (sub, sup) if sub and sup else None
    return None


def _visible_to(turn: Turn, stmt: str, visible: bool = True) -> bool:
    """"X sees Y" holds when Y is visible in X's own model (SPARK's isVisible), fails when it is not."""
    agent, _, thing = stmt.split(" ", 2)
    model = [turn.k.robot] if agent == turn.k.robot else [agent]
    return turn.k.exist([f"{thing} isVisible {'true' if visible else 'false'}"], models=model)


def _instead(turn: Turn, stmt: str) -> Optional[str]:
    """What holds instead of an impossible fact: "the toolbox is red" for "is the toolbox green?"."""
    s, p, o = stmt.split(" ", 2)
    for models in (turn.k.speaker_model, [turn.k.robot]):
        others = [v for v in turn.k.find([f"{s} {p} ?v"], "?v", models=models) if v != o]
        if others and p != "rdf:type":
            return say_fact(turn.describer, f"{s} {p} {others[0]}")
    return say_fact(turn.describer, stmt, negative=True)


def _yes_no(turn: Turn, answer: str, ids: Sequence[str] = (), clauses: Sequence = ()) -> Outcome:
    """"Yes, the bottle is on the table." / "No, ..." / "I don't know." (open world)."""
    text = {"yes": "Yes.", "no": "No.", "unknown": "I don't know."}[answer]
    if clauses and all(clauses) and answer != "unknown":
        text = f"{text[:-1]}, {join(list(clauses))}."
    mentions = tuple(ids) + tuple(turn.mentions)
    return Outcome("answer", text, answer=answer, mentions=mentions, active=mentions)
