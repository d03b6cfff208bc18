"""Situations the KB holds, read back for questions (thesis 5.3.2-5.3.3, figure 5.5).

An order leaves ``speaker desires sit`` and the action's thematic roles about
``sit``; perception, an action executive or a scenario may state actions that
happened. "Did you take the dictionary?", "who gave the atlas to Lena?", "what
did you do?" and "what do I want?" are answered from them. The action library
says which role each complement fills (as when an order is grounded), and a
situation is spoken as the action it is ("you asked me to bring you the
drill"), never by its generated id. Only questions in the past leave out the
situations that are only desired: a wish is not a deed.
"""

from __future__ import annotations

from typing import Optional

from action_library import Action as LibraryAction
from dialogs import forms
from dialogs.document import Grounding, Outcome, SaidAction, Speech, Unanswerable, failed
from dialogs.interpretation.outcome import Interpreter, Reading
from dialogs.parser.model import NominalGroup, VerbalGroup
from dialogs.resolution.verbal import ACTION_SUFFIX, complements, role_of
from dialogs.statements import Statement
from dialogs.verbalisation.english import words_of

ACT, ASKED = "?act", "?x"
NAMED = NominalGroup()          # a filler said by its own name, not by the speaker's words
PAST = "past"


def library_action(i: Interpreter, verb: str) -> LibraryAction:
    """The action a verb names: the library's, else the verb's own class (``Drive``)."""
    lib = i.language.actions
    return lib.lookup(verb) or lib.unknown(verb)


def subject_predicate(action: LibraryAction) -> str:
    role = role_of(action, "subject", None)
    return role.predicate if role else "performedBy"


def tense_of(vg: VerbalGroup) -> str:
    """"past" for what was done ("did you take", "has Ben given"), else "present"."""
    return PAST if forms.tense_past_or_perfect(vg) else "present"


# ------------------------------------------------------------------ the action a question describes
def described(r: Reading, i: Interpreter, vg: VerbalGroup, action: LibraryAction):
    """(patterns on ``?act``, predicate of the asked slot ``?x`` or None, failure): "who gave the atlas to Lena?"
    → ``?act rdf:type Give, ?act actsOnObject atlas_1, ?act receivedBy lena`` and ``performedBy``."""
    patterns = [Statement(ACT, "rdf:type", action.concept)]
    asked: Optional[str] = None
    w_question = r.sentence.type == "w_question"
    performer = subject_predicate(action)
    # the passive's subject is the theme ("what was given to Carl?"), its "by" complement the performer
    theme = next((r.predicate for r in action.roles if r.slot == "direct_object"),
                 i.language.actions.fallback_predicate)
    said_subject = theme if vg.passive else performer
    subj = next((r.g(f"subject.{n}") for n in range(len(r.sentence.subject)) if r.g(f"subject.{n}") is not None),
                None)
    if subj is not None:
        if not subj.ok:
            return [], None, failed(subj.cause)
        patterns += [Statement(ACT, said_subject, x) for x in subj.ids]
    elif w_question:
        asked = said_subject                                # "who gave the atlas to Lena?"
    filled = {said_subject}
    found = complements(vg, "verbs.0")
    # "what did Ida give Olaf?": the only object is the receiver, the thing is asked
    dative = w_question and (r.sentence.aim or "").lower() == "thing" and [c[0] for c in found] == ["direct_object"] \
        and role_of(action, "bare_indirect", None) is not None
    for slot, prep, _, key in found:
        g = r.g(key)
        if g is None:
            continue
        if not g.ok:
            return [], None, failed(g.cause)
        if dative and g.ids and all(i.k.is_instance_of(x, i.vocab.agent_class)
                                    for x in g.ids):
            slot = "bare_indirect"
        role = role_of(action, slot, prep)
        pred = role.predicate if role else i.language.actions.fallback_predicate
        if vg.passive and prep in i.vocab.agent_prepositions:
            pred = performer
        filled.add(pred)
        if g.description is not None:                       # "which book did Marco give to Lena?"
            asked = asked or pred
            patterns += [p.bind(g.description.var, ASKED) for p in g.description.patterns]
        else:
            patterns += [Statement(ACT, pred, x) for x in g.ids]
    for ic in vg.indirect:
        if not ic.groups and asked is None:                 # "who does Jonas give the calculator to?"
            role = role_of(action, "indirect", (ic.prep or "").lower())
            asked = role.predicate if role else None
    if w_question and asked is None:
        asked = open_role(i, action, filled, (r.sentence.aim or "").lower() == "person")
    return patterns, asked, None


def open_role(i: Interpreter, action: LibraryAction, filled: set, person: bool) -> Optional[str]:
    """The role a w-question asks when no slot is empty in words: "what did Marco give?" the theme, "whom did
    Marco give the atlas?" the agent that receives it."""
    agent = i.vocab.agent_class
    for role in action.roles:
        if role.slot == "subject" or role.predicate in filled:
            continue
        if person == (role.range == agent) and (person or role.slot == "direct_object"):
            return role.predicate
    fallback = i.language.actions.fallback_predicate
    if not any(r.slot == "direct_object" for r in action.roles) and fallback not in filled:
        return fallback                             # "what did Carl eat?": a verb of its own, its object involved
    return None


def desired(i: Interpreter) -> set:
    """The situations someone desires (orders, wishes), in the speaker's and the robot's models."""
    pattern = [Statement("?d", i.vocab.desire_predicate, "?s")]
    return set(i.k.find(pattern, "?s")) | set(i.k.find(pattern, "?s", models=[i.k.robot]))


def matches(i: Interpreter, patterns: list[Statement], asked: Optional[str], deeds: bool) -> list[dict]:
    """Solutions ``{"act": ..., "x": ...}``, from the speaker's model, else the robot's; ``deeds``: without the
    situations that are only desired."""
    full = patterns + ([Statement(ACT, asked, ASKED)] if asked else [])
    names = [ACT, ASKED] if asked else [ACT]
    rows = i.k.rows(full, names) or i.k.rows(full, names, models=[i.k.robot])
    if deeds and rows:
        wished = desired(i)
        rows = [row for row in rows if row.get("act") not in wished]
    return rows


def search(r: Reading, i: Interpreter, vg: VerbalGroup, asking: bool):
    """(rows, patterns, failure) for the action a question describes: as the action library reads the verb, else
    as a verb of its own (``Drive`` with ``involves``, as the KB may hold it)."""
    verb = vg.verb or ""
    lib = i.language.actions
    readings = [library_action(i, verb)]
    if readings[0].concept != lib.unknown(verb).concept:
        readings.append(lib.unknown(verb))
    rows, patterns, asked = [], [], None
    for action in readings:
        patterns, asked, bad = described(r, i, vg, action)
        if bad is not None:
            return [], [], None, bad
        if asking and asked is None:
            continue
        rows = matches(i, patterns, asked, deeds=tense_of(vg) == PAST)
        if rows:
            break
    return rows, patterns, asked, None


# ------------------------------------------------------------------ a situation said as an action
def said_action(i: Interpreter, sit: str, will: bool = True, verb: Optional[str] = None) -> Optional[SaidAction]:
    """A situation of the KB as the robot says an action (``verb``: the speaker's own, when it names the action)."""
    model = [i.k.robot]
    stmts = [s for s in i.k.about(sit, models=model) if s.s == sit] or \
        [s for s in i.k.about(sit) if s.s == sit]
    if not stmts:
        return None
    types = {s.o for s in stmts if s.p == "rdf:type"}
    lib = i.language.actions
    action = (lib.lookup(verb) or lib.unknown(verb)) if verb else None
    if action is None or action.concept not in types:
        action = next((a for a in lib.actions if a.concept in types), None)
        verb = action.verb if action is not None else None
    if action is None:
        # a verb of its own ("Eat"): its most specific class, not one of the classes every action has
        generic = set(i.k.superclasses(lib.actions[0].concept)) if lib.actions else set()
        classes = i.k.classes_of(sit, direct=True, models=model) or i.k.classes_of(sit, direct=True)
        hidden = set(i.language.phrases.unspeakable_classes)        # "ActiveConcept"
        named = sorted(c for c in classes if ":" not in c and c not in generic and c not in hidden)
        if not named:
            return None
        verb = words_of(named[0].removesuffix(ACTION_SUFFIX) or named[0])   # "MilkAction": to milk
        action = lib.unknown(verb)
    performer_pred = subject_predicate(action)
    performer = next((s.o for s in stmts if s.p == performer_pred), None)
    if performer is None and not any(a.concept in types for a in lib.actions):
        return None                     # not an action: "I want peace"
    parts: dict[tuple, list] = {}
    said = {performer}
    for s in stmts:
        role = next((r for r in action.roles if r.predicate == s.p and r.slot != "subject"), None)
        if role is None or s.o.startswith('"'):
            continue
        slot, prep = role.slot, (role.preps[0] if role.slot == "indirect" and role.preps else None)
        parts.setdefault((slot, prep), []).append(s.o)
        said.add(s.o)
    # "involves" (the roles' super-property) only for what no role says: "Tom drives the truck"
    parts[("direct_object", None)] = parts.get(("direct_object", None), []) + list(dict.fromkeys(
        s.o for s in stmts if s.p == lib.fallback_predicate and s.o not in said and not s.o.startswith('"')))
    parts = {k: v for k, v in parts.items() if v}
    return SaidAction(performer or i.k.robot, verb or action.verb, will,
                      tuple((slot, prep, tuple(ids), NAMED, ()) for (slot, prep), ids in parts.items()))


def said_actions(i: Interpreter, sits, will: bool = True, verb: Optional[str] = None) -> tuple[SaidAction, ...]:
    """The situations as actions, each action said once (two orders to give the same thing are one)."""
    return tuple(dict.fromkeys(a for a in (said_action(i, s, will, verb) for s in dict.fromkeys(sits))
                               if a is not None))


# ------------------------------------------------------------------ questions
def action_question(r: Reading, i: Interpreter, vg: VerbalGroup) -> Outcome:
    """"Who gave the atlas to Lena?", "what did Marco give to Lena?", "who does Jonas give the calculator to?"."""
    rows, patterns, asked, bad = search(r, i, vg, asking=True)
    if bad is not None:
        return bad
    if asked is None:
        return failed(Unanswerable("kind"))
    tense = tense_of(vg)
    said = {p.o for p in patterns}                  # "what did Carl eat?": Carl is involved too, but not asked
    found = list(dict.fromkeys(row["x"] for row in rows if "x" in row and row["x"] not in said))
    acts = said_actions(i, [row["act"] for row in rows], verb=vg.verb)
    if not found or not acts:
        aim = "who" if (r.sentence.aim or "").lower() == "person" else "what"
        return Outcome("answer", Speech("done_none", words=(aim,)), answer=[])
    return Outcome("answer", Speech("done", actions=acts, values=(tense,)), answer=found,
                   mentions=tuple(found), active=tuple(found))


def polar_action(r: Reading, i: Interpreter, vg: VerbalGroup) -> Outcome:
    """"Did you take the dictionary?": yes when the KB holds such an action (a deed, for the past); no when the
    robot is asked about its own past (it knows what it did); else "I don't know"."""
    rows, patterns, _, bad = search(r, i, vg, asking=False)
    if bad is not None:
        return bad
    tense = tense_of(vg)
    mentions = r.mentions
    if rows:
        acts = said_actions(i, [row["act"] for row in rows][:1], verb=vg.verb)
        return Outcome("answer", Speech("polar", values=("yes",), actions=acts, words=(tense,)), answer="yes",
                       mentions=mentions, active=mentions)
    performer = next((s.o for s in patterns if s.p == subject_predicate(library_action(i, vg.verb or ""))), None)
    if tense == PAST and performer == i.k.robot:
        return Outcome("answer", Speech("polar", values=("no",), actions=(asked_action(r, vg, performer),),
                                        words=(tense,)), answer="no", mentions=mentions, active=mentions)
    return Outcome("answer", Speech("polar", values=("unknown",)), answer="unknown", mentions=mentions,
                   active=mentions)


def asked_action(r: Reading, vg: VerbalGroup, performer: str) -> SaidAction:
    """The action a polar question asks about, in the speaker's words ("take the dictionary"), not done."""
    parts = []
    for slot, prep, group, key in complements(vg, "verbs.0"):
        g: Optional[Grounding] = r.g(key)
        if g is not None and g.ids:
            parts.append((slot, prep, g.ids, group, ()))
    return SaidAction(performer, vg.verb or "", False, tuple(parts))


def doings(r: Reading, i: Interpreter, vg: VerbalGroup) -> Outcome:
    """"What did you do?", "what are you doing?", "what did Tom do?": the actions of the subject, those done
    and those asked for, each said as an action."""
    subj = next((r.g(f"subject.{n}") for n in range(len(r.sentence.subject)) if r.g(f"subject.{n}") is not None),
                None)
    if subj is None:
        return failed(Unanswerable("vague"))
    if not subj.ok:
        return failed(subj.cause)
    who = subj.id
    rows = i.k.rows([Statement(ACT, "performedBy", who)], [ACT]) + \
        i.k.rows([Statement(ACT, "performedBy", who)], [ACT], models=[i.k.robot])
    sits = list(dict.fromkeys(row["act"] for row in rows))
    desirers = {}
    if sits:
        for row in i.k.rows([Statement("?d", i.vocab.desire_predicate, ACT)], ["?d", ACT], models=[i.k.robot]):
            desirers.setdefault(row["act"], row["d"])
    done = said_actions(i, [s for s in sits if s not in desirers])
    asked = tuple(dict.fromkeys((desirers[s], a) for s in sits if s in desirers for a in said_actions(i, [s])))
    return Outcome("answer", Speech("doings", ids=(who,), actions=done, each=asked, values=(tense_of(vg),)),
                   answer=[])


def asked(r: Reading, i: Interpreter, vg: VerbalGroup) -> Outcome:
    """"What did I ask you (to do)?", "what did Kim ask for?": the situations the subject desires, said as the
    actions they ask for."""
    subj = next((r.g(f"subject.{n}") for n in range(len(r.sentence.subject)) if r.g(f"subject.{n}") is not None),
                None)
    if subj is None or not subj.ok:
        return failed(subj.cause if subj is not None else Unanswerable("vague"))
    who = subj.id
    pattern = [Statement(who, i.vocab.desire_predicate, "?s")]
    sits = list(dict.fromkeys(list(i.k.find(pattern, "?s")) + list(i.k.find(pattern, "?s", models=[i.k.robot]))))
    acts = said_actions(i, sits)
    return Outcome("answer", Speech("doings", ids=(who,), each=tuple((who, a) for a in acts), values=("asked",)),
                   answer=[])


def wanted(i: Interpreter, subj: Grounding) -> Outcome:
    """"What do I want?", "what does Lena want?": the situations the agent desires, said as actions, and the
    things it desires (answered by their ids)."""
    who = subj.id
    pattern = [Statement(who, i.vocab.desire_predicate, "?s")]
    desires = list(dict.fromkeys(list(i.k.find(pattern, "?s")) + list(i.k.find(pattern, "?s", models=[i.k.robot]))))
    acts, plain = [], []
    involves = i.language.actions.fallback_predicate
    for s in desires:
        said = said_action(i, s)
        if said is not None:
            if said not in acts:
                acts.append(said)
        elif s not in i.k.situations([s], i.vocab.situation_class):
            plain.append(s)
        else:       # a situation with no action: what it involves is what is wanted ("Tom wants the box")
            plain += [st.o for st in i.k.about(s, models=[i.k.robot]) if st.s == s and st.p == involves
                      and st.o != who and st.o not in plain]
    if not acts and not plain:
        return Outcome("answer", Speech("relation_of_none", ids=(who,), predicate=i.vocab.desire_predicate),
                       answer=[])
    return Outcome("answer", Speech("wanted", ids=(who,), actions=tuple(acts), values=tuple(plain),
                                    predicate=i.vocab.desire_predicate), answer=plain,
                   mentions=tuple(plain))
