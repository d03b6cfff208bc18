- {text: "dont give up now", why: "sloppy: negative imperative of a phrasal verb",
   s: [{type: imperative, verbs: [{verb: "give up", negative: true}]}]}
- {text: "Please turn off the oven.", why: "phrasal verb with its object after the particle",
   s: [{type: imperative, verbs: [{verb: "turn off", direct_objects: ["the oven"]}]}]}
- {text: "He hung up angrily.", why: "intransitive phrasal verb in the past, irregular lemma",
   s: [{type: statement, verbs: [{verb: "hang up", tense: past simple, direct_objects: []}]}]}
- {text: "My neighbour looks after our cat.", why: "prepositional verb keeps its particle; the cat is not an indirect with after",
   s: [{type: statement, verbs: [{verb: "look after", tense: present simple, direct_objects: ["our cat"], indirect: []}]}]}
- {text: "I ran into my old teacher at the station.", why: "run into plus an ordinary indirect complement",
   s: [{type: statement, verbs: [{verb: "run into", tense: past simple, direct_objects: ["my old teacher"],
        indirect: [{prep: "at", groups: ["the station"]}]}]}]}
- {text: "We went skating on the frozen lake.", why: "go + gerund activity kept in the verb",
   s: [{type: statement, verbs: [{verb: "go skating", tense: past simple,
        indirect: [{prep: "on", groups: ["the frozen lake"]}]}]}]}
- {text: "let me know when the taxi arrives", why: "sloppy: let + secondary verb",
   s: [{type: imperative, verbs: [{verb: let, secondary: [{verb: know}]}]}]}
- {text: "The clown made the kids laugh.", why: "make + bare infinitive secondary verb",
   s: [{type: statement, verbs: [{verb: make, tense: past simple, secondary: ["laugh"]}]}]}
- {text: "Help me carry these boxes.", why: "help + secondary verb with its own object",
   s: [{type: imperative, verbs: [{verb: help, secondary: [{verb: carry, direct_objects: [{det: these, noun: box}]}]}]}]}
- {text: "switch on the fan please", why: "sloppy: phrasal verb, trailing please",
   s: [{type: imperative, verbs: [{verb: "switch on", direct_objects: ["the fan"]}]}]}
- {text: "She picked up the keys from the floor.", why: "phrasal verb with object and a from complement",
   s: [{type: statement, verbs: [{verb: "pick up", tense: past simple, direct_objects: [{det: the, noun: key}],
        indirect: [{prep: "from", groups: ["the floor"]}]}]}]}
- {text: "Can you find out the price?", why: "phrasal verb in a yes/no question with can",
   s: [{type: yes_no_question, verbs: [{verb: "find out", modal: can, direct_objects: ["the price"]}]}]}
