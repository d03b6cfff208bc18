"""Outcomes in English: acknowledgements, answers, failures and social replies.

``say(outcome, describer)`` turns the speech act of an outcome (``Speech.act``)
into the robot's sentence, naming things with the ``Describer`` (labels and
class names, never internal ids). One function per act; the table ``ACTS`` at
the bottom is the closed list of what the robot can say.
"""

from __future__ import annotations

from typing import Callable, Optional

from dialogs import document as d
from dialogs.verbalisation.describer import Describer
from dialogs.verbalisation.english import capitalise, indefinite, inner, join
from dialogs.verbalisation.modes import ACTS as MODE_ACTS


def say(outcome: d.Outcome, describer: Describer) -> str:
    """The sentence for one outcome."""
    return ACTS[outcome.speech.act](outcome.speech, describer)


# ------------------------------------------------------------------ shared phrases
def _who(s: d.Speech, w: Describer) -> str:
    """The thing spoken about as a subject, capitalised: the speaker's words when one thing, else names."""
    if len(s.ids) == 1 and s.group is not None:
        return capitalise(w.group(s.group, s.ids[0], role="subject"))
    return capitalise(w.names(list(s.ids), role="subject"))


def _be(s: d.Speech, w: Describer) -> str:
    if len(s.ids) == 1 and s.ids[0] == w.k.speaker:
        return "are"
    if len(s.ids) == 1 and s.ids[0] == w.k.robot:
        return "am"
    return "are" if len(s.ids) > 1 else "is"


def _places(places, w: Describer, among=()) -> str:
    """"on the table and next to the toolbox", "at your left" (a place individual, by its relation: see
    ``Describer.name``); a place named like one of ``among`` (the thing located) told apart from it ("left of
    the green pot")."""
    return join([f"{w.en.location(p) or 'at'} {w.names([o], among=among) if among else w.name(o)}"
                 for p, o in places])


# ------------------------------------------------------------------ acknowledgements
def _actions(s: d.Speech, w: Describer) -> str:
    """"Alright, I'll give you the banana." / "I won't ..." / "Tom will go to the kitchen"."""
    parts = [_action(a, w) for a in s.actions]
    return "Alright, " + join(parts) + "." if parts else "Alright."


def _action(a: d.SaidAction, w: Describer) -> str:
    if a.performer is None:
        # "I want the drill": a desire whose performer is left open
        who = w.name(a.desirer, "subject")
        verb = "want" if a.desirer in (w.k.speaker, w.k.robot) else "wants"
        things = join([_said(w, ids, g, among) for ids, g, among in a.wanted])
        return f"{who} {verb} {things}".strip()
    who = a.performer
    if who == w.k.robot:
        subject = "I'll" if a.will else "I won't"
    else:
        subject = f"{w.name(who, 'subject')} {'will' if a.will else 'won' + chr(39) + 't'}"
    return f"{subject} {action_words(a, w)}"


def action_words(a: d.SaidAction, w: Describer, verb: Optional[str] = None) -> str:
    """The verb (``verb``: a form of it) and its complements: "give you the banana", "put the cup on the table"."""
    words = [verb or a.verb]
    datives = [p for p in a.parts if p[0] == "bare_indirect"]
    objects = [p for p in a.parts if p[0] == "direct_object"]
    others = [p for p in a.parts if p[0] == "indirect"]
    words += [_said(w, ids, g, among) for _, _, ids, g, among in datives]
    if objects:
        words.append(join([_said(w, ids, g, among) for _, _, ids, g, among in objects]))
    for _, prep, ids, g, among in others:
        words.append(f"{prep} {_said(w, ids, g, among)}" if prep else _said(w, ids, g, among))
    return " ".join(x for x in words if x)


def _said(w: Describer, ids, group, among=()) -> str:
    """A role filler as the robot repeats it: the speaker's words, or, when the context chose it among
    others the words also fit, its distinguishing feature ("the red stapler"); read back from the KB (no
    words of the speaker), named apart from its namesakes."""
    if len(ids) > 1:
        return w.names(list(ids))
    if ids and len(among) > 1:
        return w.distinguished(ids[0], among, group)
    if ids and not (group.noun or group.adjectives or group.pronoun):
        return w.distinct(ids[0])
    return w.group(group, ids[0]) if ids else w.group(group)


def _third(ident, w: Describer) -> bool:
    return ident not in (w.k.speaker, w.k.robot)


def deed(a: d.SaidAction, w: Describer, tense: str = "past") -> str:
    """An action as a fact: "Marco gave Lena the atlas", "Jonas gives Marco the calculator", "I didn't take it"."""
    who = w.name(a.performer, "subject")
    if not a.will:
        aux = "didn't" if tense == "past" else ("doesn't" if _third(a.performer, w) else "don't")
        return f"{who} {aux} {action_words(a, w)}"
    verb = w.en.past(a.verb) if tense == "past" else w.en.present(a.verb, _third(a.performer, w))
    return f"{who} {action_words(a, w, verb)}"


def infinitive(a: d.SaidAction, w: Describer) -> str:
    """An action as what someone wants or asked for: "me to give you the hammer"."""
    return f"{w.name(a.performer, 'object')} to {action_words(a, w)}"


def _fact(s: d.Speech, w: Describer) -> str:
    if s.clash is not None:
        return f"Alright, I'll remember that you think so, but {clash(s.clash, w)}."
    names = {ident: w.distinguished(ident, among) for ident, among in s.each}
    clauses = [w.fact(stmt, negative, names) for stmt, negative in s.facts]
    if clauses and all(clauses):
        return f"Alright, {join(clauses)}."           # the context chose which one: say it
    return "Alright."


def _retract(s: d.Speech, w: Describer) -> str:
    return "Alright, I won't believe that any more." if s.count else "Alright, I didn't think so either."


def clash(c: d.Clash, w: Describer) -> str:
    """Why a statement cannot hold, in words: "the banana is already yellow", "a table can't be a fruit"."""
    subj, p, o = c.statement
    if c.kind == "type":
        if c.other:
            return f"{w.name(subj)} is {indefinite(w.class_name(c.other))}, so it can't be {indefinite(w.class_name(o))}"
        return f"{w.name(subj)} can't be {indefinite(w.class_name(o))}"
    if c.kind == "already":
        where = w.en.location(p)
        value = f"{where} {w.name(c.other)}" if where else w.value(c.other)
        return f"{w.name(subj)} is already {value}"
    if c.kind == "known":
        return f"that contradicts what I know about {w.name(subj)}"
    if c.kind == "denied":
        said = w.fact(c.statement, negative=True)
        return f"I know that {said}" if said else f"that contradicts what I know about {w.name(subj)}"
    return "that contradicts what I know"


# ------------------------------------------------------------------ answers
def _where(s: d.Speech, w: Describer) -> str:
    if len(s.ids) == 1:
        return f"{_who(s, w)} {_be(s, w)} {_places(s.each[0][1], w, s.ids)}."
    known = [f"{w.names([x], role='subject', among=s.ids)} is {_places(places, w, s.ids)}"
             for x, places in s.each if places]
    unknown = [x for x, places in s.each if not places]
    text = capitalise(join(known)) + "."
    if unknown:
        text += f" I don't know where {w.names(unknown)} {'is' if len(unknown) == 1 else 'are'}."
    return text


def _where_unknown(s: d.Speech, w: Describer) -> str:
    who = _who(s, w)
    return f"I don't know where {inner(who)} {_be(s, w) if s.group is not None else 'are'}."


def _owner(s: d.Speech, w: Describer) -> str:
    verb = "belong" if len(s.ids) > 1 or s.ids[0] in (w.k.speaker, w.k.robot) else "belongs"
    return f"{_who(s, w)} {verb} to {w.names(list(s.values))}."


def _owner_unknown(s: d.Speech, w: Describer) -> str:
    return f"I don't know whose {inner(_who(s, w))} is."


def _feature(s: d.Speech, w: Describer) -> str:
    return f"{_who(s, w)} {_be(s, w)} {join([w.value(v) for v in s.values])}."


def _feature_unknown(s: d.Speech, w: Describer) -> str:
    who = _who(s, w)
    return f"I don't know what {w.en.feature(s.predicate)} {inner(who)} {_be(s, w)}."


def _features(s: d.Speech, w: Describer) -> str:
    """"The toolbox is red and Lord of the Robots is blue." (each thing)."""
    ids = [x for x, _ in s.each]
    known = [f"{w.names([x], role='subject', among=ids)} is {join([w.value(v) for v in vs])}" for x, vs in s.each if vs]
    unknown = [x for x, vs in s.each if not vs]
    text = capitalise(join(known)) + "." if known else ""
    if unknown:
        be = "is" if len(unknown) == 1 else "are"
        text += (" " if text else "") + f"I don't know what {w.en.feature(s.predicate)} {w.names(unknown)} {be}."
    return capitalise(text)


def _place_phrase(said, w: Describer) -> str:
    return join([f"{prep} {w.group(group, ident) if ident else w.group(group)}" for prep, group, ident in said])


def _there(s: d.Speech, w: Describer) -> str:
    """"The green binder is at the left." (``each``: the others of the kind asked about, to tell them apart)."""
    names = w.names(list(s.ids), among=list(s.each)) if s.each else w.apart(s.ids)
    return f"{capitalise(names)} {'are' if len(s.ids) > 1 else 'is'} {_place_phrase(s.values, w)}."


def _there_none(s: d.Speech, w: Describer) -> str:
    anyone = "anyone" if s.words and s.words[0] == "person" else "anything"
    return f"I don't know of {anyone} {_place_phrase(s.values, w)}."


def _stranded(s: d.Speech, w: Describer) -> str:
    where = join([f"{prep} {w.names(list(found))}" for prep, found in s.each])
    return f"{_who(s, w)} {_be(s, w)} {where}."


def _stranded_none(s: d.Speech, w: Describer) -> str:
    asked = f"which {s.values[0]}" if s.values else "what"
    return f"I don't know {asked} {inner(_who(s, w))} {_be(s, w)} {' and '.join(s.words)}."


def _which(s: d.Speech, w: Describer) -> str:
    said = [indefinite(text) if article else text for text, article in zip(s.words, s.values)]
    return f"{capitalise(w.apart(s.ids))} {'are' if len(s.ids) > 1 else 'is'} {join(said)}."


def _which_none(s: d.Speech, w: Describer) -> str:
    return f"I don't know any {s.words[0]} like that."


def _featured_none(s: d.Speech, w: Describer) -> str:
    return f"As far as I know, nothing is {s.words[0]}."


def _relation_of(s: d.Speech, w: Describer) -> str:
    who = s.ids[0]
    third = who not in (w.k.speaker, w.k.robot)
    return f"{capitalise(w.name(who, 'subject'))} {w.en.relation(s.predicate, third)} {w.apart(s.values)}."


def _relation_of_none(s: d.Speech, w: Describer) -> str:
    who = s.ids[0]
    if who == w.k.robot:
        return f"I don't {w.en.relation(s.predicate, False)} anything."
    third = who not in (w.k.speaker, w.k.robot)
    return f"I don't know what {w.name(who, 'subject')} {w.en.relation(s.predicate, third)}."


def _relation_of_none_kind(s: d.Speech, w: Describer) -> str:
    who = s.ids[0]
    third = who not in (w.k.speaker, w.k.robot)
    noun = w.class_name(s.words[0]) if s.words and s.words[0] else "thing"
    return f"As far as I know, {w.name(who, 'subject')} {w.en.relation(s.predicate, third)} no {w.en.plural(noun)}."


def _relation_to(s: d.Speech, w: Describer) -> str:
    found = list(s.values)
    third = len(found) == 1 and found[0] not in (w.k.speaker, w.k.robot)
    return f"{capitalise(w.names(found, role='subject'))} {w.en.relation(s.predicate, third)} " \
           f"{w.group(s.group, s.ids[0])}."


def _relation_to_none(s: d.Speech, w: Describer) -> str:
    return f"I don't know who {w.en.relation(s.predicate)} {w.group(s.group, s.ids[0])}."


def _identity(s: d.Speech, w: Describer) -> str:
    """"It is a banana.", "Tom is a human.", "You are Tom, a human."."""
    ident, group, classes = s.ids[0], s.group, list(s.values)
    name = s.words[0] if s.words else None
    if name and name == str(ident):
        name = None                     # "myself" labelled "myself": the label says nothing more
    pronoun = group.pronoun or not group.noun
    who = "It" if pronoun else capitalise(w.group(group, ident, role="subject"))
    if group.proper and not name and group.noun:
        who = group.noun                # "what is OBJ002?": the id as typed, not "the computer is a computer"
    if ident == w.k.speaker:
        who = "You"
    elif ident == w.k.robot:
        who = "I"
    be = "are" if who == "You" else "am" if who == "I" else "is"
    kinds = join([indefinite(w.class_name(c)) for c in classes])
    kind_names = {w.class_name(c).lower() for c in classes}
    said = " ".join([a for a, _ in group.adjectives] + [group.noun or ""]).strip().lower()
    if name and (name.lower() in kind_names or name.lower() in (said, who.lower())):
        name = None                     # "the cardboard box" labelled "cardboard box": nothing to add
    if name and not group.proper:
        return f"{who} {be} {name}" + (f", {kinds}." if kinds else ".")
    if s.each and said and any(k.endswith(said) for k in kind_names):
        return f"{who} {be} a kind of {join([w.class_name(c) for c in s.each], 'and')}."
    if kinds:
        return f"{who} {be} {kinds}."
    return f"I don't know what {who.lower() if pronoun else who} {be}."


def _kind(s: d.Speech, w: Describer) -> str:
    """"A teacup is a tableware." (the direct super-classes)."""
    cls, supers = s.values[0], s.values[1:]
    if not supers:
        return f"I don't know what {indefinite(w.class_name(cls))} is."
    return f"{capitalise(indefinite(w.class_name(cls)))} is {join([indefinite(w.class_name(c)) for c in supers])}."


def _count(s: d.Speech, w: Describer) -> str:
    """"There are two bottles on the table.", "I see two video tapes."."""
    cls, who = s.values
    noun = w.class_name(cls) if cls else s.words[0]
    n = s.count
    things = f"{w.en.number(n)} {w.en.plural(noun) if n != 1 else noun}" if n else f"no {w.en.plural(noun)}"
    if who is not None:
        third = who not in (w.k.speaker, w.k.robot)
        return f"{capitalise(w.name(who, 'subject'))} {w.en.relation(s.predicate, third)} {things}."
    place = (" " + _place_phrase(s.each, w)) if s.each else ""
    if n:
        return f"There {'is' if n == 1 else 'are'} {things}{place}."
    return f"As far as I know, there are {things}{place}."


def _capability(s: d.Speech, w: Describer) -> str:
    return f"I can {join(list(s.words))}. For instance, tell me \"give me the bottle\"."


def _polar(s: d.Speech, w: Describer) -> str:
    value = s.values[0]
    text = {"yes": "Yes.", "no": "No.", "unknown": "I don't know."}[value]
    clauses = w.facts(s.facts, among=s.each) if all(w.fact(stmt, neg) for stmt, neg in s.facts) else [None]
    clauses += [deed(a, w, s.words[0] if s.words else "past") for a in s.actions]
    if clauses and all(clauses) and value != "unknown":
        text = f"{text[:-1]}, {join(clauses)}."
    return text


def _done(s: d.Speech, w: Describer) -> str:
    """"Marco gave Lena the atlas." (the actions that answer a question about actions)."""
    return capitalise(join([deed(a, w, s.values[0]) for a in s.actions])) + "."


def _done_none(s: d.Speech, w: Describer) -> str:
    return f"I don't know {s.words[0]}."


def _doings(s: d.Speech, w: Describer) -> str:
    """"I took the dictionary. You asked me to bring you the drill and to put the washer in the box."."""
    who = s.ids[0]
    texts = []
    if s.actions:
        texts.append(capitalise(join([deed(a, w) for a in s.actions])) + ".")
    by: dict = {}
    for desirer, a in s.each:
        by.setdefault(desirer, []).append(a)
    for desirer, acts in by.items():
        asked = join([("" if n == 0 else "to ") + action_words(a, w) for n, a in enumerate(acts)])
        performer = acts[0].performer
        texts.append(f"{capitalise(w.name(desirer, 'subject'))} asked {w.name(performer, 'object')} to {asked}.")
    if texts:
        return " ".join(texts)
    if s.values and s.values[0] == "asked":
        return f"{capitalise(w.name(who, 'subject'))} {'haven' if who == w.k.speaker else 'hasn'}'t asked me anything."
    if who == w.k.robot:
        return "I haven't done anything yet."
    return f"I don't know what {w.name(who, 'subject')} did."


def _wanted(s: d.Speech, w: Describer) -> str:
    """"You want me to give you the hammer." / "Lena wants the washer and me to bring her the box."."""
    who = s.ids[0]
    verb = w.en.relation(s.predicate, _third(who, w))
    wants = [w.name(x) for x in s.values] + [infinitive(a, w) for a in s.actions]
    return f"{capitalise(w.name(who, 'subject'))} {verb} {join(wants)}."


def _about(s: d.Speech, w: Describer) -> str:
    """"The toolbox is on the table and Lord of the Robots is next to the toolbox." (what a model holds)."""
    who = s.ids[0]
    # "the toolbox is a toolbox" says nothing: a kind already in the thing's name is left out
    facts = [(x, neg) for x, neg in s.facts if x.p != "rdf:type" or
             not w.name(x.s).lower().endswith(w.class_name(x.o).lower())]
    clauses = w.facts(facts, apart=True)
    if not clauses:
        return _about_none(s, w)
    text = capitalise(join(clauses[:w.en.phrases.list_cap])) + "."
    if who != w.k.robot:
        third = _third(who, w)
        text = f"{capitalise(w.name(who, 'subject'))} {w.en.relation(s.predicate, third)} that {inner(text[:-1])}."
    return text


def _about_none(s: d.Speech, w: Describer) -> str:
    who = s.ids[0]
    thing = w.group(s.group, s.ids[1]) if s.group is not None and len(s.ids) > 1 else "it"
    if who == w.k.robot:
        return f"I don't know anything about {thing}."
    return f"I don't know what {w.name(who, 'subject')} {w.en.relation(s.predicate, _third(who, w))} about {thing}."


def _help(s: d.Speech, w: Describer) -> str:
    return w.en.phrases.help_reply


# ------------------------------------------------------------------ social
def _social(s: d.Speech, w: Describer) -> str:
    return w.en.phrases.social_replies.get(s.words[0] if s.words else "", "Alright.")


def _silent(s: d.Speech, w: Describer) -> str:
    return ""


def _learnt(s: d.Speech, w: Describer) -> str:
    return "Alright, I've learnt it."


# ------------------------------------------------------------------ failures
def _failure(s: d.Speech, w: Describer) -> str:
    return failure(s.cause, w)


def failure(cause, w: Describer) -> str:
    """Why the robot could not understand or ground a sentence, in words."""
    say = FAILURES.get(type(cause))
    return say(cause, w) if say else "Sorry, I didn't understand."


def _unknown_concept(c: d.UnknownConcept, w: Describer) -> str:
    return f"I don't know what {indefinite(c.noun)} is."


def _not_found(c: d.NotFound, w: Describer) -> str:
    if c.place is not None:
        return f"I don't know what is at {w.place(c.noun, c.place)}."
    if c.other:
        return f"I don't know any other {c.noun}."
    return f"I don't know any {' '.join(list(c.adjectives) + [c.noun])}."


def _too_vague(c: d.TooVague, w: Describer) -> str:
    noun = c.noun.lower()
    noun = "things" if noun.startswith(("some", "any", "every", "no")) else \
        noun if noun.endswith("s") else w.en.plural(noun)
    return f"That makes {w.en.number(c.count)} {noun}, too many to go through. " \
           "Which ones do you mean? Give me more information."


def _empty_group(c: d.EmptyGroup, w: Describer) -> str:
    if not c.verb:
        return w.en.phrases.empty_group_plain
    order = " ".join([c.verb.capitalize(), *[w.en.swap(o) for o in c.objects]])
    return w.en.phrases.empty_group.format(order=order)


def _too_few(c: d.TooFew, w: Describer) -> str:
    return f"I only know {w.en.number(c.known)} {c.noun if c.known == 1 else w.en.plural(c.noun)}."


def _cannot_act(c: d.CannotAct, w: Describer) -> str:
    """"I can't give you the table: tables are furniture, not graspable objects."."""
    kind = c.kind or c.clash
    return (f"I can't {c.verb} {'you ' if c.dative else ''}{w.name(c.thing)}: "
            f"{w.en.plural(w.class_name(kind))} are {w.class_name(c.clash)}, not {w.en.plural(w.class_name(c.range))}.")


def _not_allowed(c: d.NotAllowed, w: Describer) -> str:
    """"I can't take your word for who Tom is." / "...for what I am"."""
    s, _, o = c.statement
    if c.what == "identity":
        who = o if o not in (w.k.speaker, w.k.robot) and s in (w.k.speaker, w.k.robot) else s
        return f"I can't take your word for who {w.name(who, 'subject') if who != w.k.speaker else 'you'} " \
               f"{'am' if who == w.k.robot else 'are' if who == w.k.speaker else 'is'}."
    return f"I can't take your word for what {w.name(s, 'subject')} " \
           f"{'am' if s == w.k.robot else 'are' if s == w.k.speaker else 'is'}."


def _not_understood(c: d.NotUnderstood, w: Describer) -> str:
    return "Sorry, I didn't understand what you mean" + (f" by \"{c.text}\"." if c.text else ".")


UNANSWERABLE = {
    "vague": "I'm not sure what you are asking.",
    "where": "Where is what?",
    "whose": "Whose what?",
    "feature": "The {feature} of what?",
    "about": "What do you want to know about?",
    "count": "How many what?",
    "preposition": "Sorry, I only know where things are, not what they are {word}.",
    "stranded": "What do you want to know is {word} something?",
    "kind": "Sorry, I don't know how to answer that kind of question yet.",
    "polar_verb": "Sorry, I can only answer yes/no questions about what I know, not about '{word}'.",
}


def _unanswerable(c: d.Unanswerable, w: Describer) -> str:
    text = UNANSWERABLE.get(c.what, UNANSWERABLE["vague"])
    return text.format(word=c.word, feature=w.en.feature(c.word) if c.what == "feature" else c.word)


FAILURES: dict[type, Callable] = {
    d.UnknownConcept: _unknown_concept,
    d.UnknownName: lambda c, w: f"I don't know who or what {c.name} is.",
    d.NotFound: _not_found,
    d.TooVague: _too_vague,
    d.EmptyGroup: _empty_group,
    d.UnclearReference: lambda c, w: f"I'm not sure what \"{c.word}\" refers to.",
    d.TooFew: _too_few,
    d.MissingObject: lambda c, w: f"What do you want me to {c.verb}?",
    d.CannotAct: _cannot_act,
    d.Refused: lambda c, w: f"I can't accept that: {clash(c.clash, w)}.",
    d.NotUnderstood: _not_understood,
    d.NoContent: lambda c, w: "I understood the sentence, but I don't see what it tells me.",
    d.Unanswerable: _unanswerable,
    d.GaveUp: lambda c, w: f"Sorry, I still don't know which {c.noun} you mean, so I'll leave it.",
    d.Unavailable: lambda c, w: "Sorry, I can't reach my knowledge base right now, so I did nothing.",
    d.TooMany: lambda c, w: f"That makes {c.count} new things, more than I can note at once (at most {c.cap}).",
    d.NotAllowed: _not_allowed,
}

ACTS: dict[str, Callable[[d.Speech, Describer], str]] = {
    "actions": _actions, "fact": _fact, "retract": _retract, "learnt": _learnt,
    "where": _where, "where_unknown": _where_unknown, "owner": _owner, "owner_unknown": _owner_unknown,
    "feature": _feature, "feature_unknown": _feature_unknown, "features": _features,
    "there": _there, "there_none": _there_none, "stranded": _stranded, "stranded_none": _stranded_none,
    "which": _which, "which_none": _which_none, "featured_none": _featured_none,
    "relation_of": _relation_of, "relation_of_none": _relation_of_none,
    "relation_of_none_kind": _relation_of_none_kind,
    "relation_to": _relation_to, "relation_to_none": _relation_to_none,
    "identity": _identity, "kind": _kind, "count": _count, "capability": _capability, "polar": _polar,
    "done": _done, "done_none": _done_none, "doings": _doings, "wanted": _wanted, "about": _about,
    "about_none": _about_none, "help": _help,
    "social": _social, "silent": _silent, "failure": _failure,
    **MODE_ACTS,                # the dialogue modes' acts (verbalisation/modes.py)
}


def failure_text(cause: Optional[object], w: Describer) -> str:
    return failure(cause, w) if cause is not None else "Sorry, I didn't understand."
