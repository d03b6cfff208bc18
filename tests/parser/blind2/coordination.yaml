- {text: "Bring me a hammer, a screwdriver and a wrench.", why: "comma list of three direct objects, last joined by and",
   s: [{type: imperative, verbs: [{verb: bring, direct_objects: ["a hammer", "a screwdriver", {det: a, noun: wrench, conjunction: and}],
        indirect: [{prep: null, groups: ["me"]}]}]}]}
- {text: "put a fork a knife and a spoon on the tray", why: "sloppy: list without commas as direct objects, then a place",
   s: [{type: imperative, verbs: [{verb: put, direct_objects: ["a fork", "a knife", "a spoon"],
        indirect: [{prep: "on", groups: ["the tray"]}]}]}]}
- {text: "We need three or four chairs.", why: "two numbers sharing one head noun, joined by or",
   s: [{type: statement, subject: [{pronoun: true}], verbs: [{verb: need, direct_objects: [
        {noun: chair, quantifier: digit, number: 3},
        {noun: chair, quantifier: digit, number: 4, conjunction: or}]}]}]}
- {text: "Give me the yellow or white scarf.", why: "shared head: two adjectives split into two groups each headed by scarf",
   s: [{type: imperative, verbs: [{verb: give, indirect: [{prep: null, groups: ["me"]}], direct_objects: [
        {noun: scarf, adjectives: [[yellow, []]]},
        {noun: scarf, adjectives: [[white, []]], conjunction: or}]}]}]}
- {text: "Open the third and sixth drawer.", why: "shared head with two ordinals gives two groups",
   s: [{type: imperative, verbs: [{verb: open, direct_objects: [
        {noun: drawer, ordinal: 3},
        {noun: drawer, ordinal: 6, conjunction: and}]}]}]}
- {text: "Paul and Maria are washing the dishes.", why: "two coordinated proper-noun subjects",
   s: [{type: statement, subject: ["Paul", {noun: Maria, proper: true, conjunction: and}],
        verbs: [{verb: wash, tense: present progressive, direct_objects: [{det: the, noun: dish}]}]}]}
- {text: "Emma and you will set the table, Baxter.", why: "coordinated subject with a pronoun, trailing vocative",
   s: [{type: statement, vocative: "Baxter", subject: ["Emma", "you"],
        verbs: [{verb: set, tense: future simple, direct_objects: ["the table"]}]}]}
- {text: "Wash the pan and dry the glasses.", why: "two coordinated verbs, each with its own object",
   s: [{type: imperative, verbs: [
        {verb: wash, direct_objects: ["the pan"]},
        {verb: dry, direct_objects: [{det: the, noun: glass}], conjunction: and}]}]}
- {text: "The blanket is warm, soft and cheap.", why: "adjective list after be: one adjective-only group with three adjectives",
   s: [{type: statement, subject: ["the blanket"], verbs: [{verb: be, direct_objects: [
        {noun: null, adjectives: [[warm, []], [soft, []], [cheap, []]]}]}]}]}
- {text: "Send the report to Sophie and Karim.", why: "coordinated groups inside one indirect complement",
   s: [{type: imperative, verbs: [{verb: send, direct_objects: ["the report"],
        indirect: [{prep: to, groups: ["Sophie", "Karim"]}]}]}]}
- {text: "the nurse and the doctor checked the patient", why: "sloppy: coordinated common-noun subjects, no capital or stop",
   s: [{type: statement, subject: ["the nurse", {det: the, noun: doctor, conjunction: and}],
        verbs: [{verb: check, tense: past simple, direct_objects: ["the patient"]}]}]}
- {text: "do you want tea or coffee", why: "sloppy: question without mark, mass nouns joined by or",
   s: [{type: yes_no_question, subject: ["you"], verbs: [{verb: want, direct_objects: [
        {det: null, noun: tea}, {det: null, noun: coffee, conjunction: or}]}]}]}
