- {text: "Carry the lamp from the bedroom to the hall.", why: "two indirect complements, from and to",
   s: [{type: imperative, verbs: [{verb: carry, direct_objects: ["the lamp"],
        indirect: [{prep: from, groups: ["the bedroom"]}, {prep: to, groups: ["the hall"]}]}]}]}
- {text: "Meet me in the lobby at dawn.", why: "place and time complements on one verb",
   s: [{type: imperative, verbs: [{verb: meet, direct_objects: ["me"],
        indirect: [{prep: in, groups: ["the lobby"]}, {prep: at, groups: ["dawn"]}]}]}]}
- {text: "I went to the cinema with him.", why: "to + with complements, pronoun after with",
   s: [{type: statement, subject: ["I"], verbs: [{verb: go, tense: past simple, direct_objects: [],
        indirect: [{prep: to, groups: ["the cinema"]}, {prep: with, groups: ["him"]}]}]}]}
- {text: "Sit on the bench for a while.", why: "place complement and duration 'for a while'",
   s: [{type: imperative, verbs: [{verb: sit, direct_objects: [],
        indirect: [{prep: "on", groups: ["the bench"]}, {prep: for, groups: ["a while"]}]}]}]}
- {text: "The two runners crossed the line at the same moment.", why: "number in subject; 'at the same moment' as complement",
   s: [{type: statement, subject: [{noun: runner, quantifier: digit, number: 2}],
        verbs: [{verb: cross, tense: past simple, direct_objects: ["the line"],
        indirect: [{prep: at, groups: ["the same moment"]}]}]}]}
- {text: "The children built the hut on their own.", why: "'on their own' is not absorbed into the object",
   s: [{type: statement, subject: [{noun: child}], verbs: [{verb: build, tense: past simple, direct_objects: ["the hut"]}]}]}
- {text: "The meeting starts at 10 am.", why: "clock time is not a direct object",
   s: [{type: statement, subject: ["the meeting"], verbs: [{verb: start, tense: present simple, direct_objects: []}]}]}
- {text: "i will call the dentist tomorrow evening", why: "sloppy: 'tomorrow evening' is time, not a second object",
   s: [{type: statement, verbs: [{verb: call, tense: future simple, direct_objects: ["the dentist"]}]}]}
- {text: "We sold the old car three months ago.", why: "'three months ago' is time, not an object",
   s: [{type: statement, verbs: [{verb: sell, tense: past simple, direct_objects: ["the old car"]}]}]}
- {text: "Put the soup bowl in the dishwasher.", why: "compound noun kept whole, headed by its last word",
   s: [{type: imperative, verbs: [{verb: put, direct_objects: [{det: the, noun: soup bowl, adjectives: []}],
        indirect: [{prep: in, groups: ["the dishwasher"]}]}]}]}
- {text: "wash the tea cups", why: "sloppy: plural compound noun, lemma on the last word",
   s: [{type: imperative, verbs: [{verb: wash, direct_objects: [{det: the, noun: tea cup}]}]}]}
- {text: "park the van in front of the fire station", why: "sloppy: multi-word preposition with compound noun",
   s: [{type: imperative, verbs: [{verb: park, direct_objects: ["the van"],
        indirect: [{prep: in front of, groups: ["the fire station"]}]}]}]}
