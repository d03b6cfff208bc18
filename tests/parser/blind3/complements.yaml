- {text: "Carry the suitcase from the hall to the bedroom.", why: "from + to on one verb",
   s: [{type: imperative, verbs: [{verb: carry, direct_objects: ["the suitcase"],
        indirect: [{prep: "from", groups: ["the hall"]}, {prep: "to", groups: ["the bedroom"]}]}]}]}
- {text: "We will meet the client in the lobby at noon.", why: "place and time complements on one verb",
   s: [{type: statement, verbs: [{verb: meet, tense: future simple, direct_objects: ["the client"],
        indirect: [{prep: "in", groups: ["the lobby"]}, {prep: "at", groups: ["noon"]}]}]}]}
- {text: "She went to the market with him.", why: "with + object pronoun",
   s: [{type: statement, verbs: [{verb: go, tense: past simple, direct_objects: [],
        indirect: [{prep: "to", groups: ["the market"]}, {prep: "with", groups: ["him"]}]}]}]}
- {text: "I waited in the corridor for a while.", why: "for a while is an indirect, not an object",
   s: [{type: statement, verbs: [{verb: wait, direct_objects: [],
        indirect: [{prep: "in", groups: ["the corridor"]}, {prep: "for", groups: ["a while"]}]}]}]}
- {text: "The two alarms rang at the same moment.", why: "at the same moment; numbered subject",
   s: [{type: statement, subject: [{noun: alarm, quantifier: digit, number: 2}],
        verbs: [{verb: ring, tense: past simple, direct_objects: [],
        indirect: [{prep: "at", groups: ["the same moment"]}]}]}]}
- {text: "The kids built the treehouse on their own.", why: "on their own is not an object",
   s: [{type: statement, verbs: [{verb: build, direct_objects: ["the treehouse"], indirect: [{prep: "on"}]}]}]}
- {text: "the bakery opens at 7 am", why: "sloppy: clock time is adverbial, not a direct object",
   s: [{type: statement, subject: ["the bakery"], verbs: [{verb: open, direct_objects: []}]}]}
- {text: "We are visiting the museum tomorrow morning.", why: "tomorrow morning is not a second object",
   s: [{type: statement, verbs: [{verb: visit, tense: present progressive, direct_objects: ["the museum"]}]}]}
- {text: "i bought this kettle two weeks ago", why: "sloppy: two weeks ago is time, not an object",
   s: [{type: statement, verbs: [{verb: buy, tense: past simple, direct_objects: ["this kettle"]}]}]}
- {text: "Put the tea towel in the drawer.", why: "compound noun kept whole",
   s: [{type: imperative, verbs: [{verb: put, direct_objects: ["the tea towel"],
        indirect: [{prep: "in", groups: ["the drawer"]}]}]}]}
- {text: "The fire alarm is ringing in the kitchen.", why: "compound noun as subject",
   s: [{type: statement, subject: ["the fire alarm"], verbs: [{verb: ring, tense: present progressive,
        indirect: [{prep: "in", groups: ["the kitchen"]}]}]}]}
- {text: "leave the shopping bags next to the front door", why: "sloppy: plural compound noun, two-word preposition",
   s: [{type: imperative, verbs: [{verb: leave, direct_objects: ["the shopping bag"],
        indirect: [{prep: "next to", groups: ["the front door"]}]}]}]}
