"""Questions answered from the speaker's and the robot's models (issue 10), on a scene of their own.

Features ("what is green?"), the scene ("what is here?"), knowing ("do you know Ida?", "what tools do you
know?"), people ("who is Ida?"), actions the KB holds ("did you take the rake?", "who gave the rake to Ida?",
"what did you do?"), desires ("what do I want?"), sides ("which flower pot is on the left?") and the help reply.
Real parser, real embedded KB.
"""

import re

import pytest

GENERATED = re.compile(r"_[0-9a-f]{6}\b")

SCENE = [
    "Gardener rdfs:subClassOf Human", "Visitor rdfs:subClassOf Human", "Gardener owl:disjointWith Visitor",
    "Rake rdfs:subClassOf Tool", "Shovel rdfs:subClassOf Tool", "FlowerPot rdfs:subClassOf Container",
    "Bench rdfs:subClassOf Furniture", "Shed rdfs:subClassOf Building",
    "ida rdf:type Gardener", 'ida rdfs:label "Ida"', "olaf rdf:type Visitor", 'olaf rdfs:label "Olaf"',
    "rake_1 rdf:type Rake", "rake_1 hasColor green", "rake_1 isIn shed_1",
    "shovel_1 rdf:type Shovel", "shovel_1 hasFeature rusty", "shovel_1 isNextTo bench_1",
    "pot_1 rdf:type FlowerPot", "pot_1 hasColor blue", "pot_1 isOn bench_1",
    "pot_2 rdf:type FlowerPot", "pot_2 hasColor green", "pot_2 isOn bench_1", "pot_1 isLeftOf pot_2",
    "bench_1 rdf:type Bench", "shed_1 rdf:type Shed",
    "myself sees pot_1", "myself sees shovel_1",
]


@pytest.fixture
def garden(kb):
    kb.add(SCENE)
    kb.add(SCENE, models=["human"])
    return kb


def ask(session, text):
    r = session.handle(text)
    assert not GENERATED.search(r.text), r.text
    return r


@pytest.mark.parametrize("text,answer", [
    ("what is green?", ["pot_2", "rake_1"]),
    ("What is rusty", ["shovel_1"]),
    ("which flower pot is green?", ["pot_2"]),
    ("what is purple?", []),
])
def test_what_is_adjective_lists_the_things_that_are(session_for, garden, text, answer):
    r = ask(session_for(), text)
    assert r.kind == "answer" and sorted(r.answer) == answer


def test_what_is_a_class_stays_a_definition(session_for, garden):
    r = ask(session_for(), "what is a rake?")
    assert r.answer == ["Tool"] and "tool" in r.text


def test_what_is_here_says_what_is_seen(session_for, garden):
    r = ask(session_for(), "what is here?")
    assert sorted(r.answer) == ["pot_1", "shovel_1"] and r.text.startswith("I see")


def test_what_is_here_from_the_speakers_own_view_first(session_for, garden):
    garden.add(["human sees rake_1"], models=["human"])
    r = ask(session_for(), "What is there?")
    assert r.answer == ["rake_1"] and r.text.startswith("You see")


@pytest.mark.parametrize("text,answer", [("do you know Ida?", "yes"), ("Do you know the shovel?", "yes"),
                                         ("do you know the zorglub?", "no")])
def test_do_you_know_is_answered_from_the_robots_model(session_for, garden, text, answer):
    assert ask(session_for(), text).answer == answer


def test_knowing_a_class_lists_the_robots_instances_only(session_for, garden):
    garden.add(["hoe_1 rdf:type Tool"], models=["human"])          # only the speaker knows this one
    r = ask(session_for(), "What tools do you know?")
    assert sorted(r.answer) == ["rake_1", "shovel_1"]
    assert sorted(ask(session_for(), "which humans do you know?").answer) == ["ida", "olaf"]


def test_what_do_you_know_about_says_the_facts(session_for, garden):
    r = ask(session_for(), "what do you know about the shovel?")
    assert "rusty" in r.text and "next to the bench" in r.text


def test_who_is_answers_the_person(session_for, garden):
    r = ask(session_for(), "Who is Ida?")
    assert r.answer == ["ida"] and "gardener" in r.text
    assert ask(session_for(), "is olaf a gardener").answer == "no"


@pytest.fixture
def deeds(garden):
    acts = ["act_1 rdf:type Give", "act_1 performedBy ida", "act_1 actsOnObject rake_1", "act_1 receivedBy olaf",
            "act_2 rdf:type Get", "act_2 performedBy myself", "act_2 actsOnObject shovel_1"]
    garden.add(acts)
    garden.add(acts, models=["human"])
    return garden


@pytest.mark.parametrize("text,answer,said", [
    ("who gave the rake to Olaf?", ["ida"], "Ida gave Olaf the rake."),
    ("what did Ida give to Olaf?", ["rake_1"], "Ida gave Olaf the rake."),
    ("Who did Ida give the rake to?", ["olaf"], "Ida gave Olaf the rake."),
    ("what did Ida give Olaf?", ["rake_1"], "Ida gave Olaf the rake."),
    ("who took the shovel", ["myself"], "I took the shovel."),
])
def test_w_questions_over_past_actions(session_for, deeds, text, answer, said):
    r = ask(session_for(), text)
    assert r.answer == answer and r.text == said


@pytest.mark.parametrize("text,answer", [("did you take the shovel?", "yes"), ("Did you take the rake?", "no"),
                                         ("did Ida give the rake to Olaf?", "yes"),
                                         ("did Olaf give the rake to Ida?", "unknown")])
def test_polar_questions_over_past_actions(session_for, deeds, text, answer):
    assert ask(session_for(), text).answer == answer


def test_an_order_is_no_deed(session_for, garden):
    s = session_for()
    ask(s, "give me the rake")
    r = ask(s, "did you give me the rake?")
    assert r.answer == "no"
    assert ask(s, "what did you do?").text == "You asked me to give you the rake."
    assert ask(s, "what do I want?").text == "You want me to give you the rake."


def test_a_verb_of_its_own_is_read_back(session_for, garden):
    garden.add(["act_3 rdf:type Prune", "act_3 performedBy ida", "act_3 involves pot_1"], models=["human"])
    r = ask(session_for(), "what did Ida prune?")
    assert r.answer == ["pot_1"] and r.text == "Ida pruned the blue flower pot."


@pytest.mark.parametrize("text,answer,said", [("which flower pot is on the left?", ["pot_1"], "blue"),
                                              ("Which flower pot is at the right", ["pot_2"], "green")])
def test_which_is_at_a_side_is_the_end_of_the_row(session_for, garden, text, answer, said):
    r = ask(session_for(), text)
    assert r.answer == answer and said in r.text


def test_where_names_each_relation_and_sides(session_for, garden):
    r = ask(session_for(), "where is the blue flower pot?")
    assert "on the bench" in r.text and "left of the green flower pot" in r.text
    assert "at the location" not in r.text


def test_where_says_a_side_place_as_a_side(session_for, garden):
    garden.add(["spot_1 rdf:type Location", "spot_1 leftOf human", "shovel_1 isAt spot_1"], models=["human"])
    r = ask(session_for(), "where is the shovel")
    assert "at your left" in r.text and "next to the bench" in r.text


def test_help_alone_gets_the_help_reply_help_me_is_an_order(session_for, garden):
    r = ask(session_for(), "help")
    assert r.kind == "social" and "ask" in r.text and not r.added
    assert "Help" in str(ask(session_for(), "help me").added)


def test_no_situation_is_a_candidate_or_an_answer_of_another_session(session_for, garden):
    ask(session_for("human"), "give me the green pot")
    other = session_for("olaf")
    garden.add(SCENE, models=["olaf"])
    for text in ("what do you know?", "what is green?", "what does human want?"):
        r = ask(other, text)
        assert not any(GENERATED.search(str(a)) for a in (r.answer or []))
    r = ask(other, "give me something")
    assert not any(GENERATED.search(x.split()[2]) for x in r.added.get("olaf", []) if "actsOnObject" in x)


@pytest.mark.parametrize("text,answer", [
    ("do you know where the rake is?", ["shed_1"]),
    ("Can you tell me what you see?", ["pot_1", "shovel_1"]),
    ("do you know who Ida is", ["ida"]),
])
def test_an_embedded_question_is_asked_for_itself(session_for, garden, text, answer):
    assert sorted(ask(session_for(), text).answer) == answer


@pytest.mark.parametrize("text", ["tell me about the shovel", "describe the shovel", "can you describe the shovel?"])
def test_a_description_request_says_what_is_known(session_for, garden, text):
    r = ask(session_for(), text)
    assert r.kind == "answer" and "rusty" in r.text and not [x for x in r.added.get("human", [])
                                                            if "desires" in x]


def test_telling_someone_else_stays_an_order(session_for, garden):
    assert "desires" in str(ask(session_for(), "tell Ida about the shovel").added)


def test_passive_and_perfect_questions_over_actions(session_for, deeds):
    assert ask(session_for(), "what was given to Olaf?").answer == ["rake_1"]
    assert ask(session_for(), "what has Ida given to Olaf?").text == "Ida gave Olaf the rake."


def test_what_is_visible_is_what_the_speaker_sees(session_for, garden):
    garden.add(["human sees pot_2"], models=["human"])
    assert ask(session_for(), "what is visible?").answer == ["pot_2"]


def test_who_is_somewhere_and_who_is_here_are_agents(session_for, garden):
    garden.add(["ida isIn shed_1", "myself sees ida"])
    garden.add(["ida isIn shed_1", "myself sees ida"], models=["human"])
    assert ask(session_for(), "who is in the shed?").answer == ["ida"]
    assert ask(session_for(), "who is here?").answer == ["ida"]


def test_which_one_after_a_kind_was_spoken_of(session_for, garden):
    s = session_for()
    ask(s, "where is the blue flower pot?")
    assert ask(s, "which one is green?").answer == ["pot_2"]


def test_lower_case_names_in_questions(session_for, garden):
    garden.add(["ida rdf:type Gardener"], models=["olaf"])
    assert ask(session_for(), "does olaf know ida?").answer == "yes"
    assert ask(session_for(), "is olaf a gardener").answer == "no"
    assert ask(session_for(), "who is olaf").answer == ["olaf"]


def test_chained_places_answer_the_nearest(session_for, garden):
    garden.add(["box_1 rdf:type Box", "box_1 isIn shed_1", "trowel_1 rdf:type Tool", "trowel_1 isIn box_1"],
               models=["human"])
    assert ask(session_for(), "where is the tool in the box?").answer == ["box_1"]
    assert sorted(ask(session_for(), "what is in the shed?").answer) == ["box_1", "rake_1"]


def test_a_class_named_with_an_ordinal_word(session_for, garden):
    """"the first aid kit": the parser reads "first" as an ordinal; the KB's FirstAidKit names the thing."""
    garden.add(["FirstAidKit rdfs:subClassOf Container", "kit_1 rdf:type FirstAidKit", "kit_1 isIn shed_1",
                "kit_2 rdf:type FirstAidKit", "kit_2 isNextTo bench_1", "kit_2 hasColor red"], models=["human"])
    r = ask(session_for(), "where is the red first aid kit?")
    assert r.answer == ["bench_1"] and r.text == "The red first aid kit is next to the bench."
    r = ask(session_for(), "what is the first aid kit in the shed?")
    assert r.text == "The first aid kit is a kind of container."


def test_what_did_i_ask_says_the_orders(session_for, garden):
    s = session_for()
    assert ask(s, "what did I ask you?").text == "You haven't asked me anything."
    ask(s, "give me the rake")
    assert ask(s, "what did I ask you to do?").text == "You asked me to give you the rake."
