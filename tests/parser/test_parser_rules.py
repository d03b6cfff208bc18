"""The places where spaCy's parse is wrong in a way that matters, and the rule that fixes each.

Each test names spaCy's reading of the raw sentence (what the rule is for) and
asserts our structure.
"""

from __future__ import annotations

import pytest

from dialogs.parser.analysis import _misread_imperative


def _raw(nlp, text):
    return {t.text: (t.tag_, t.dep_) for t in nlp(text)}


def test_vocative_is_not_the_subject(nlp, parse):
    # spaCy: Jido/NNP/nsubj of "give"
    assert _raw(nlp, "Jido, give me the bottle.")["Jido"][1] == "nsubj"
    s = parse("Jido, give me the bottle.").sentences[0]
    assert s.type == "imperative" and s.subject == () and s.vocative.noun == "Jido"


def test_vocative_without_comma(parse):
    s = parse("jido give me the bottle").sentences[0]
    assert s.type == "imperative" and s.subject == () and s.vocative.noun == "jido"


def test_subject_name_is_not_a_vocative(parse):
    s = parse("Tom gives me the bottle.").sentences[0]
    assert s.type == "statement" and s.vocative is None and s.subject[0].noun == "Tom"


@pytest.mark.parametrize("text,verb", [("Point at the box.", "point"), ("Turn left.", "turn"),
                                       ("Clean the table.", "clean"), ("Jido, point at the box", "point")])
def test_imperatives_tagged_as_nouns_are_reparsed(nlp, parse, lexicon, text, verb):
    doc = nlp(text)
    start = 2 if text.startswith("Jido") else 0
    assert _misread_imperative([t for t in doc[start:] if not t.is_punct], lexicon)
    s = parse(text).sentences[0]
    assert s.type == "imperative" and s.verbs[0].verb == verb and s.verbs[0].tense == "imperative"


def test_well_parsed_imperatives_are_not_reparsed(nlp, lexicon):
    for text in ("Give me the bottle", "look at this phone", "Stop", "Do you like tea?"):
        assert not _misread_imperative([t for t in nlp(text) if not t.is_punct], lexicon), text


def test_dative_pronoun_read_as_direct_object(nlp, parse):
    # spaCy: "me" is a second dobj of "pass"
    assert _raw(nlp, "Pass me the salt")["me"][1] == "dobj"
    v = parse("Pass me the salt").sentences[0].verbs[0]
    assert [g.noun for g in v.direct_objects] == ["salt"]
    assert v.indirect[0].prep is None and v.indirect[0].groups[0].noun == "me"


def test_location_of_the_object_of_give(parse):
    # "give me the bottle on the table": the place describes the bottle
    v = parse("give me the bottle on the table").sentences[0].verbs[0]
    assert [i.prep for i in v.indirect] == [None]
    rel = v.direct_objects[0].relatives[0]
    assert rel.verbs[0].verb == "be" and rel.verbs[0].indirect[0].prep == "on"


def test_location_of_put_belongs_to_the_verb(nlp, parse):
    # spaCy: "on" attached to "bottle" in "Place the bottle on the table"
    doc = nlp("Place the bottle on the table")
    assert doc[3].head.text == "bottle"
    v = parse("Place the bottle on the table").sentences[0].verbs[0]
    assert v.indirect[0].prep == "on" and v.direct_objects[0].relatives == ()


def test_there_is_location_belongs_to_the_verb(parse):
    s = parse("There is a bottle on the table").sentences[0]
    assert s.subject[0].noun == "bottle" and s.subject[0].relatives == ()
    assert s.verbs[0].indirect[0].prep == "on"


def test_do_you_like_with_like_tagged_as_preposition(nlp, parse):
    assert _raw(nlp, "Do you like tea?")["like"][0] == "IN"
    s = parse("Do you like tea?").sentences[0]
    assert s.type == "yes_no_question" and s.verbs[0].verb == "like"


def test_run_on_sentences_are_split(parse):
    types = [s.type for s in parse("give me the banana, I like it").sentences]
    assert types == ["imperative", "statement"]
    types = [s.type for s in parse("give me the bottle then put the cup on the table").sentences]
    assert types == ["imperative", "imperative"]


def test_capitalised_one_word_answers_are_common_nouns(parse):
    for word in ("Mug", "Bottle.", "Tableware", "Computer"):
        g = parse(word).sentences[0].subject[0]
        assert g.proper is False and g.noun == word.rstrip(".").lower()
    assert parse("Jido").sentences[0].subject[0].proper is True


def test_render_tree_figure_5_3(parse):
    from dialogs.parser.render import render

    text = render(parse("remember that I want you to give me my nice blue bottle."))
    expected_order = [">> IMPERATIVE", "VP: remember", "SUBSENTENCE (aim: that)", "NP: I", "VP: want",
                      "direct objects:", "NP: you", "secondary VP: give", "NP: my nice blue bottle",
                      "indirect objects:", "NP: me"]
    pos = [text.index(e) for e in expected_order]
    assert pos == sorted(pos)


def test_generic_plural_tagged_as_proper_noun_at_start(nlp, lexicon):
    # the small model sometimes tags a capitalised sentence-initial plural NNPS ("Bananas are fruits");
    # the rule must read it as the generic common noun. The tags are forced to reproduce that reading.
    from spacy.tokens import Doc

    from dialogs.parser.analysis import analyse

    words = ["Bananas", "are", "fruits", "."]
    doc = Doc(nlp.vocab, words=words, spaces=[True, True, False, False],
              tags=["NNPS", "VBP", "NNS", "."], pos=["PROPN", "AUX", "NOUN", "PUNCT"],
              lemmas=["Bananas", "be", "fruit", "."], heads=[1, 1, 1, 1], deps=["nsubj", "ROOT", "attr", "punct"])
    s = analyse(doc, lexicon)[0]
    assert s.type == "statement"
    assert (s.subject[0].noun, s.subject[0].proper, s.subject[0].quantifier) == ("banana", False, "all")
    assert s.verbs[0].direct_objects[0].noun == "fruit"


def test_repair_keeps_words_and_text(parse):
    # the surrogate parses ("like" -> "enjoy", ids -> a name) never show in the output text
    r = parse("does Tom like bottle_2?")
    s = r.sentences[0]
    assert s.text == "does Tom like bottle_2?"
    assert s.verbs[0].verb == "like" and s.verbs[0].direct_objects[0].noun == "bottle_2"


def test_noun_lemma_unknown_to_english_keeps_the_word_as_typed(nlp, parse):
    # spaCy: "atlas" tagged NNS with the lemma "atla", which English does not know
    assert nlp("Is the atlas on the shelf?")[2].lemma_ == "atla"
    g = parse("Is the atlas on the shelf?").sentences[0].subject[0]
    assert g.noun == "atlas" and g.quantifier == "one"
    assert parse("give me the atlases").sentences[0].verbs[0].direct_objects[0].noun == "atlas"


@pytest.mark.parametrize("text,subject,obj", [("is marco a librarian", "marco", "librarian"), ("is olaf a gardener", "olaf", "gardener"),
                                              ("is lena a student", "lena", "student"),
                                              ("is priya a human", "priya", "human")])
def test_lower_case_name_after_the_opening_copula_is_the_subject(nlp, parse, text, subject, obj):
    # spaCy: the name is a verb ("marco/VB ROOT"), an attribute or an adjective
    assert nlp(text)[1].dep_ != "nsubj"
    s = parse(text).sentences[0]
    assert s.type == "yes_no_question" and s.subject[0].noun == subject
    assert s.verbs[0].verb == "be" and s.verbs[0].direct_objects[0].noun == obj


@pytest.mark.parametrize("text,noun,adjective", [("is the box heavy?", "box", "heavy"),
                                                 ("is the cardboard box heavy?", "cardboard box", "heavy")])
def test_adjective_after_its_noun_in_a_copula_question_is_the_predicate(nlp, parse, text, noun, adjective):
    # spaCy: "heavy/amod" of the subject noun, so the question would have no predicate
    assert any(t.dep_ == "amod" and t.i > t.head.i for t in nlp(text))
    s = parse(text).sentences[0]
    assert s.subject[0].noun == noun and not s.subject[0].adjectives
    assert s.verbs[0].direct_objects[0].adjectives[0][0] == adjective


def test_lower_case_which_is_the_determiner_of_the_asked_noun(nlp, parse):
    # spaCy: "which/dobj" and "humans/nsubj", a second subject beside "you"
    raw = _raw(nlp, "which humans do you know?")
    assert raw["which"][1] == "dobj" and raw["humans"][1] == "nsubj"
    s = parse("which humans do you know?").sentences[0]
    assert s.subject[0].noun == "you"
    g = s.verbs[0].direct_objects[0]
    assert g.det == "which" and g.noun == "human"


@pytest.mark.parametrize("text,tense", [("what did carl eat?", "past simple"), ("which mug is white", None)])
def test_lower_case_names_and_wh_words_keep_their_roles(parse, text, tense):
    # spaCy: "carl/compound" of "eat" with "did" hung on it; "which/dep" of "is" beside "mug/nsubj"
    s = parse(text).sentences[0]
    assert s.subject and s.subject[0].noun in ("carl", "mug")
    if tense:
        assert s.verbs[0].tense == tense
    else:
        assert s.subject[0].det == "which"


@pytest.mark.parametrize("text,subject,verb", [("what did Ida wash?", "Ida", "wash"),
                                               ("what did Olaf fix?", "Olaf", "fix"),
                                               ("what did Ida prune?", "Ida", "prune")])
def test_a_word_with_the_auxiliary_do_is_a_verb(nlp, parse, text, subject, verb):
    # spaCy: "wash/NN" with "Ida/compound"; or "did/ROOT" with the subject "Ida prune"
    assert any(t.lower_ == verb and t.pos_ == "NOUN" for t in nlp(text))
    s = parse(text).sentences[0]
    assert s.subject[0].noun == subject and s.verbs[0].verb == verb and s.verbs[0].tense == "past simple"


def test_who_read_as_the_determiner_of_the_subject(nlp, parse):
    # spaCy: "Who/det" of "Ida", and "did" hung on "Ida"
    assert _raw(nlp, "Who did Ida give the rake to?")["Who"][1] == "det"
    s = parse("Who did Ida give the rake to?").sentences[0]
    assert s.subject[0].noun == "Ida" and s.subject[0].det is None and s.verbs[0].tense == "past simple"
    assert s.verbs[0].indirect[0].prep == "to" and not s.verbs[0].indirect[0].groups


def test_an_adjective_of_a_compound_noun_is_the_groups(nlp, parse):
    # spaCy: "blue/amod" of "flower", itself a compound of "pot"
    assert _raw(nlp, "where is the blue flower pot?")["blue"][1] == "amod"
    g = parse("where is the blue flower pot?").sentences[0].subject[0]
    assert g.noun == "flower pot" and g.adjectives == (("blue", ()),)


@pytest.mark.parametrize("text,subject", [("does carl know ben?", "carl"), ("what did carl eat?", "carl")])
def test_a_lower_case_word_english_does_not_know_is_parsed_as_a_name(nlp, parse, text, subject):
    # spaCy: "carl/compound", "know/compound" of "ben/ROOT": no verb at all
    s = parse(text).sentences[0]
    assert s.subject[0].noun == subject and s.verbs and s.verbs[0].verb in ("know", "eat")


def test_a_third_person_verb_read_as_a_compound_plural_with_a_time(nlp, parse):
    # spaCy: "bell/compound" of "rings/NNS", the root; no verb at all
    assert _raw(nlp, "The bell rings at noon.")["rings"] == ("NNS", "ROOT")
    s = parse("The bell rings at noon.").sentences[0]
    assert s.subject[0].noun == "bell" and s.verbs[0].verb == "ring" and s.verbs[0].tense == "present simple"
    assert [i.prep for i in s.verbs[0].indirect] == ["at"]
    # a group has no time: with a place only, the compound plural stays one group
    assert _raw(nlp, "The coffee cups on the table.")["cups"] == ("NNS", "ROOT")
    s = parse("The coffee cups on the table.").sentences[0]
    assert s.fragment == "nominal" and s.subject[0].noun == "coffee cup" and not s.verbs


@pytest.mark.parametrize("text", ["the train arrives at 11 am", "the store opens at 7 am"])
def test_the_word_after_the_number_of_a_clock_time_is_the_groups(nlp, parse, text):
    # spaCy: "am" hung on the verb (punct) or beside the number as a second object of "at"
    doc = nlp(text)
    assert doc[-1].head.i != doc[-2].i
    v = parse(text).sentences[0].verbs[0]
    assert v.direct_objects == () and v.indirect[0].prep == "at"
    g = v.indirect[0].groups
    assert len(g) == 1 and g[0].noun == "am" and g[0].number == int(doc[-2].text)


def test_a_name_then_you_and_a_list_is_the_addressee(nlp, parse):
    # spaCy: "Omar/nsubj" with "you/conj" and "Lina/conj": one subject list of three
    raw = _raw(nlp, "Omar, you and Lina will cook tonight.")
    assert raw["Omar"][1] == "nsubj" and raw["you"][1] == "conj"
    s = parse("Omar, you and Lina will cook tonight.").sentences[0]
    assert s.vocative.noun == "Omar" and [g.noun for g in s.subject] == ["you", "Lina"]
    assert s.subject[0].conjunction is None and s.subject[1].conjunction == "and"
    s = parse("Omar, Lina and you will cook tonight.").sentences[0]
    assert s.vocative is None and [g.noun for g in s.subject] == ["Omar", "Lina", "you"]


@pytest.mark.parametrize("text,vocative", [("wash the car Leo", "Leo"), ("put the box on the shelf Tom", "Tom"),
                                           ("follow me Leo", "Leo"), ("follow Leo", None),
                                           ("give the plate Leo", None), ("name the kitten Rex", None),
                                           ("clean the garage Friday", None)])
def test_a_trailing_name_without_comma_closing_a_complete_order(nlp, parse, text, vocative):
    # spaCy: the name hung on the verb (npadvmod or a second dobj); it is addressed after a complete order,
    # but the object of "follow", the recipient of a verb of giving, a name given, a date are not
    last = nlp(text)[-1]
    assert last.head.dep_ == "ROOT" and last.dep_ in ("npadvmod", "dobj")
    s = parse(text).sentences[0]
    assert s.type == "imperative" and (s.vocative.noun if s.vocative else None) == vocative
    if vocative:
        v = s.verbs[0]
        assert vocative.lower() not in v.adverbs and all(g.noun != vocative for g in v.direct_objects)


@pytest.mark.parametrize("text,kind", [("Thanks for the tea.", "gratitude"), ("Sorry for the wait.", "apology"),
                                       ("Thank you for your patience.", "gratitude"),
                                       ("Hello from the garden!", "greeting")])
def test_a_social_phrase_with_its_complement_is_one_turn(nlp, parse, text, kind):
    # spaCy: the preposition hung on the social word
    doc = nlp(text)
    assert any(t.dep_ == "prep" and t.head.i <= 1 for t in doc)
    sentences = parse(text).sentences
    assert [s.type for s in sentences] == [kind]
