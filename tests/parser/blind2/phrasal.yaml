- {text: "Switch off the heater, please.", why: "phrasal verb keeps its particle, object after the particle",
   s: [{type: imperative, verbs: [{verb: switch off, direct_objects: ["the heater"]}]}]}
- {text: "Turn the radio down.", why: "separated particle: object between verb and particle",
   s: [{type: imperative, verbs: [{verb: turn down, direct_objects: ["the radio"]}]}]}
- {text: "My brother gave up chess.", why: "past phrasal verb, lemma with particle",
   s: [{type: statement, subject: ["my brother"], verbs: [{verb: give up, tense: past simple, direct_objects: [{noun: chess}]}]}]}
- {text: "jack woke up early", why: "sloppy: intransitive phrasal verb, irregular past",
   s: [{type: statement, verbs: [{verb: wake up, tense: past simple, direct_objects: []}]}]}
- {text: "Who will look after the baby?", why: "prepositional verb look after in a question",
   s: [{type: w_question, aim: person, verbs: [{verb: look after, tense: future simple, direct_objects: ["the baby"]}]}]}
- {text: "I ran into Carla at the station.", why: "run into keeps its preposition; other complement stays indirect",
   s: [{type: statement, subject: ["I"], verbs: [{verb: run into, tense: past simple, direct_objects: ["Carla"],
        indirect: [{prep: at, groups: ["the station"]}]}]}]}
- {text: "We went fishing on Sunday.", why: "go + activity gerund kept in the verb",
   s: [{type: statement, verbs: [{verb: go fishing, tense: past simple, direct_objects: []}]}]}
- {text: "Let me try.", why: "let + object + bare infinitive as secondary verb",
   s: [{type: imperative, verbs: [{verb: let, direct_objects: ["me"], secondary: [{verb: try}]}]}]}
- {text: "Help me carry these suitcases.", why: "help + object + secondary verb with its own object",
   s: [{type: imperative, verbs: [{verb: help, direct_objects: ["me"],
        secondary: [{verb: carry, direct_objects: [{det: these, noun: suitcase}]}]}]}]}
- {text: "The teacher made them rewrite the essay.", why: "causative make + object + secondary verb",
   s: [{type: statement, subject: ["the teacher"], verbs: [{verb: make, tense: past simple, direct_objects: ["them"],
        secondary: [{verb: rewrite, direct_objects: ["the essay"]}]}]}]}
- {text: "put away your toys", why: "sloppy: phrasal verb put away, plural object",
   s: [{type: imperative, verbs: [{verb: put away, direct_objects: [{det: your, noun: toy}]}]}]}
- {text: "can you fill in this form", why: "sloppy: question without mark, phrasal fill in under can",
   s: [{type: yes_no_question, verbs: [{verb: fill in, modal: can, direct_objects: ["this form"]}]}]}
