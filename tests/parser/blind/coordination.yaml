# Coordination: lists, shared heads, coordinated subjects / verbs / adjectives, every slot.
- {text: "Put a fork, a spoon and a knife on the tray.", why: "comma list of three direct objects plus a place complement",
   s: [{type: imperative, verbs: [{verb: put, direct_objects: ["a fork", "a spoon", "a knife"],
        indirect: [{prep: "on", groups: ["the tray"]}]}]}]}
- {text: "pack a scarf a swimsuit and a hat", why: "sloppy: list without commas as direct objects",
   s: [{type: imperative, verbs: [{verb: pack, direct_objects: ["a scarf", "a swimsuit", "a hat"]}]}]}
- {text: "I need three or four chairs.", why: "two numbers joined by or sharing the head noun",
   s: [{type: statement, subject: ["I"], verbs: [{verb: need, direct_objects: [
        {quantifier: digit, number: 3, noun: chair},
        {quantifier: digit, number: 4, noun: chair, conjunction: "or"}]}]}]}
- {text: "Hand me the yellow or orange folder.", why: "shared head with two adjectives gives two groups",
   s: [{type: imperative, verbs: [{verb: hand,
        direct_objects: [{noun: folder, adjectives: [["yellow", []]]},
                         {noun: folder, adjectives: [["orange", []]], conjunction: "or"}],
        indirect: [{prep: null, groups: ["me"]}]}]}]}
- {text: "Open the third and sixth drawer.", why: "shared head with two ordinals",
   s: [{type: imperative, verbs: [{verb: open, direct_objects: [
        {noun: drawer, ordinal: 3}, {noun: drawer, ordinal: 6, conjunction: "and"}]}]}]}
- {text: "Check the first, second and fourth wheel.", why: "three ordinals in a comma list sharing one head",
   s: [{type: imperative, verbs: [{verb: check, direct_objects: [
        {noun: wheel, ordinal: 1}, {noun: wheel, ordinal: 2}, {noun: wheel, ordinal: 4, conjunction: "and"}]}]}]}
- {text: "Priya and Lucas will set the table.", why: "two coordinated proper-noun subjects",
   s: [{type: statement, subject: ["Priya", {noun: Lucas, conjunction: "and"}],
        verbs: [{verb: set, tense: future simple, direct_objects: ["the table"]}]}]}
- {text: "Maya, will you and Sam wash the dishes?", why: "vocative then a coordinated subject inside a question",
   s: [{type: yes_no_question, vocative: "Maya", subject: ["you", "Sam"],
        verbs: [{verb: wash, direct_objects: [{det: the, noun: dish}]}]}]}
- {text: "Lucas, Priya and I are painting the fence.", why: "comma list of three subjects ending with a pronoun",
   s: [{type: statement, subject: ["Lucas", "Priya", "I"],
        verbs: [{verb: paint, tense: present progressive, direct_objects: ["the fence"]}]}]}
- {text: "Teo, Ines and Paolo played chess yesterday.", why: "three coordinated subjects, past tense",
   s: [{type: statement, subject: ["Teo", "Ines", "Paolo"], verbs: [{verb: play, tense: past simple}]}]}
- {text: "The doctor and the nurse examined the patient.", why: "two common-noun subjects",
   s: [{type: statement, subject: ["the doctor", {det: the, noun: nurse, conjunction: "and"}],
        verbs: [{verb: examine, tense: past simple, direct_objects: ["the patient"]}]}]}
- {text: "the cat the dog and the parrot are sleeping", why: "sloppy: subject list without commas",
   s: [{type: statement, subject: ["the cat", "the dog", "the parrot"],
        verbs: [{verb: sleep, tense: present progressive}]}]}
- {text: "lisa and her brother cooked dinner", why: "sloppy: lower-case name coordinated with a possessive group",
   s: [{type: statement, subject: ["lisa", "her brother"], verbs: [{verb: cook, tense: past simple}]}]}
- {text: "Wash the pan and dry the saucers.", why: "two coordinated imperative verbs with their own objects",
   s: [{type: imperative, verbs: [
        {verb: wash, direct_objects: ["the pan"]},
        {verb: dry, direct_objects: [{det: the, noun: saucer}], conjunction: "and"}]}]}
- {text: "Nadia peeled the potatoes and boiled the carrots.", why: "coordinated past verbs sharing a subject",
   s: [{type: statement, subject: ["Nadia"], verbs: [
        {verb: peel, tense: past simple, direct_objects: [{det: the, noun: potato}]},
        {verb: boil, tense: past simple, direct_objects: [{det: the, noun: carrot}], conjunction: "and"}]}]}
- {text: "Take the big crate but leave the small one.", why: "verbs coordinated with but",
   s: [{type: imperative, verbs: [
        {verb: take, direct_objects: ["the big crate"]},
        {verb: leave, conjunction: "but"}]}]}
- {text: "The kettle is hot, heavy and noisy.", why: "adjective list after be is one adjective-only group",
   s: [{type: statement, subject: ["the kettle"], verbs: [{verb: be, direct_objects: [
        {noun: null, adjectives: [["hot", []], ["heavy", []], ["noisy", []]]}]}]}]}
- {text: "the parcel is small and light", why: "sloppy: two coordinated adjectives, one group",
   s: [{type: statement, subject: ["the parcel"], verbs: [{verb: be, direct_objects: [
        {noun: null, adjectives: [["small", []], ["light", []]]}]}]}]}
- {text: "The garden is quiet, sunny and very green.", why: "adjective list where the last adjective has an adverb",
   s: [{type: statement, verbs: [{verb: be, direct_objects: [
        {noun: null, adjectives: [["quiet", []], ["sunny", []], ["green", ["very"]]]}]}]}]}
- {text: "Give the tickets to Omar and Leila.", why: "coordination inside an indirect complement",
   s: [{type: imperative, verbs: [{verb: give, direct_objects: [{det: the, noun: ticket}],
        indirect: [{prep: "to", groups: ["Omar", {noun: Leila, conjunction: "and"}]}]}]}]}
- {text: "Show the map to the driver or the guide.", why: "indirect complement with or",
   s: [{type: imperative, verbs: [{verb: show, direct_objects: ["the map"],
        indirect: [{prep: "to", groups: ["the driver", {det: the, noun: guide, conjunction: "or"}]}]}]}]}
- {text: "Do you want tea or juice?", why: "mass nouns coordinated with or in a question",
   s: [{type: yes_no_question, subject: ["you"], verbs: [{verb: want,
        direct_objects: ["tea", {noun: juice, conjunction: "or"}]}]}]}
- {text: "Karim bought a lamp, a rug and two cushions.", why: "list mixing singular groups and a counted plural",
   s: [{type: statement, subject: ["Karim"], verbs: [{verb: buy, tense: past simple, direct_objects: [
        "a lamp", "a rug", {quantifier: digit, number: 2, noun: cushion, conjunction: "and"}]}]}]}
- {text: "crack two or three eggs into the bowl", why: "sloppy: numbers with or sharing the head, plus a complement",
   s: [{type: imperative, verbs: [{verb: crack, direct_objects: [
        {quantifier: digit, number: 2, noun: egg}, {quantifier: digit, number: 3, noun: egg, conjunction: "or"}],
        indirect: [{prep: "into", groups: ["the bowl"]}]}]}]}
- {text: "I met Ana, Bruno and Carla at the station.", why: "list of proper nouns as direct objects before a complement",
   s: [{type: statement, verbs: [{verb: meet, tense: past simple, direct_objects: ["Ana", "Bruno", "Carla"],
        indirect: [{prep: "at", groups: ["the station"]}]}]}]}
- {text: "bring me the salt and the pepper please", why: "sloppy: two direct objects with a dative and trailing please",
   s: [{type: imperative, verbs: [{verb: bring, direct_objects: ["the salt", "the pepper"],
        indirect: [{prep: null, groups: ["me"]}]}]}]}
- {text: "I will call the bank and the landlord.", why: "two direct objects after a future verb",
   s: [{type: statement, verbs: [{verb: call, tense: future simple,
        direct_objects: ["the bank", {noun: landlord, conjunction: "and"}]}]}]}
