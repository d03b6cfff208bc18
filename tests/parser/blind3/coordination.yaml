- {text: "Bring a colander, a grater and a funnel to the counter.", why: "list with commas as direct objects, plus an indirect",
   s: [{type: imperative, verbs: [{verb: bring, direct_objects: ["a colander", "a grater", "a funnel"],
        indirect: [{prep: "to", groups: ["the counter"]}]}]}]}
- {text: "pack a tent a lantern and a compass", why: "list without commas, lower case, no final mark",
   s: [{type: imperative, verbs: [{verb: pack, direct_objects: ["a tent", "a lantern", "a compass"]}]}]}
- {text: "We need three or four chairs.", why: "shared head with two numbers joined by or",
   s: [{type: statement, verbs: [{verb: need, direct_objects: [
        {noun: chair, quantifier: digit, number: 3},
        {noun: chair, quantifier: digit, number: 4, conjunction: "or"}]}]}]}
- {text: "Hand me the yellow or green folder.", why: "shared head, two adjectives joined by or give two groups",
   s: [{type: imperative, verbs: [{verb: hand, indirect: [{prep: null, groups: ["me"]}], direct_objects: [
        {noun: folder, adjectives: [[yellow, []]]},
        {noun: folder, adjectives: [[green, []]], conjunction: "or"}]}]}]}
- {text: "Open the third and sixth drawer.", why: "shared head with two ordinals",
   s: [{type: imperative, verbs: [{verb: open, direct_objects: [
        {noun: drawer, ordinal: 3},
        {noun: drawer, ordinal: 6, conjunction: "and"}]}]}]}
- {text: "Lena, Marco and I will paint the fence.", why: "coordinated subject starting with a name, not a vocative",
   s: [{type: statement, vocative: null, subject: ["Lena", "Marco", "I"],
        verbs: [{verb: paint, tense: future simple, direct_objects: ["the fence"]}]}]}
- {text: "The plumber and the electrician arrived.", why: "two common-noun subjects joined by and",
   s: [{type: statement, subject: ["the plumber", {noun: electrician, det: the, conjunction: "and"}],
        verbs: [{verb: arrive, tense: past simple}]}]}
- {text: "Rinse the pans and stack the plates.", why: "coordinated verbs, each with its own object",
   s: [{type: imperative, verbs: [{verb: rinse, direct_objects: ["the pan"]},
        {verb: stack, direct_objects: ["the plate"], conjunction: "and"}]}]}
- {text: "The sofa is soft, wide and comfortable.", why: "adjective list after be is one adjective-only group",
   s: [{type: statement, subject: ["the sofa"], verbs: [{verb: be, direct_objects: [
        {noun: null, adjectives: [[soft, []], [wide, []], [comfortable, []]]}]}]}]}
- {text: "Milo or Ines can drive the van.", why: "subjects joined by or, with a modal",
   s: [{type: statement, subject: ["Milo", {noun: Ines, proper: true, conjunction: "or"}],
        verbs: [{verb: drive, modal: can, direct_objects: ["the van"]}]}]}
- {text: "the soup is hot and salty", why: "sloppy: two adjectives after be in one adjective-only group",
   s: [{type: statement, verbs: [{verb: be, direct_objects: [{noun: null, adjectives: [[hot, []], [salty, []]]}]}]}]}
- {text: "she is talking with the doctor and the nurse", why: "sloppy: coordinated groups inside one indirect complement",
   s: [{type: statement, verbs: [{verb: talk, tense: present progressive,
        indirect: [{prep: "with", groups: ["the doctor", "the nurse"]}]}]}]}
