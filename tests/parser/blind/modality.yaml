# Tense, modality, passive and negation.
- {text: "You should call the plumber.", why: "should gives conditional tense",
   s: [{type: statement, verbs: [{verb: call, modal: should, tense: conditional, negative: false,
        direct_objects: ["the plumber"]}]}]}
- {text: "Marta could have been a pilot.", why: "could have been: modal could, conditional, verb be",
   s: [{type: statement, subject: ["Marta"], verbs: [{verb: be, modal: could, tense: conditional}]}]}
- {text: "The tower shouldn't be built near the river.", why: "negative passive with should",
   s: [{type: statement, subject: ["the tower"], verbs: [{verb: build, modal: should, tense: conditional,
        negative: true, passive: true, indirect: [{prep: "near", groups: ["the river"]}]}]}]}
- {text: "We might visit the aquarium on Saturday.", why: "might gives conditional",
   s: [{type: statement, verbs: [{verb: visit, modal: might, tense: conditional, direct_objects: ["the aquarium"]}]}]}
- {text: "I would like a slice of cake.", why: "would gives conditional; noun complement not in the group string",
   s: [{type: statement, subject: ["I"], verbs: [{verb: like, modal: would, tense: conditional,
        direct_objects: [{det: a, noun: slice, complements: ["cake"]}]}]}]}
- {text: "The cake might be eaten by the dog.", why: "passive with might",
   s: [{type: statement, verbs: [{verb: eat, modal: might, tense: conditional, passive: true}]}]}
- {text: "The baby can walk.", why: "modal can",
   s: [{type: statement, subject: ["the baby"], verbs: [{verb: walk, modal: can, negative: false}]}]}
- {text: "All visitors must wear a badge.", why: "modal must with a plural subject",
   s: [{type: statement, subject: [{noun: visitor}], verbs: [{verb: wear, modal: must, direct_objects: ["a badge"]}]}]}
- {text: "May I borrow your stapler?", why: "modal may in a yes/no question",
   s: [{type: yes_no_question, subject: ["I"], verbs: [{verb: borrow, modal: may, direct_objects: ["your stapler"]}]}]}
- {text: "Shall we dance?", why: "modal shall",
   s: [{type: yes_no_question, verbs: [{verb: dance, modal: shall}]}]}
- {text: "I will be waiting at the gate.", why: "future progressive",
   s: [{type: statement, verbs: [{verb: wait, tense: future progressive, modal: null,
        indirect: [{prep: "at", groups: ["the gate"]}]}]}]}
- {text: "The nurse will check your blood pressure.", why: "future simple with will",
   s: [{type: statement, subject: ["the nurse"], verbs: [{verb: check, tense: future simple, negative: false}]}]}
- {text: "I'll cook tonight.", why: "contracted will gives future simple",
   s: [{type: statement, verbs: [{verb: cook, tense: future simple}]}]}
- {text: "The workers are repairing the roof.", why: "present progressive",
   s: [{type: statement, verbs: [{verb: repair, tense: present progressive, direct_objects: ["the roof"]}]}]}
- {text: "Grandpa was reading the newspaper.", why: "past progressive",
   s: [{type: statement, verbs: [{verb: read, tense: past progressive, direct_objects: ["the newspaper"]}]}]}
- {text: "Sofia has lost her umbrella.", why: "present perfect with irregular participle",
   s: [{type: statement, subject: ["Sofia"], verbs: [{verb: lose, tense: present perfect, direct_objects: ["her umbrella"]}]}]}
- {text: "We had finished the exam.", why: "past perfect",
   s: [{type: statement, verbs: [{verb: finish, tense: past perfect, direct_objects: ["the exam"]}]}]}
- {text: "The parcel was delivered yesterday.", why: "passive past simple",
   s: [{type: statement, subject: ["the parcel"], verbs: [{verb: deliver, tense: past simple, passive: true}]}]}
- {text: "The letters were not signed.", why: "negative passive past with 'not'",
   s: [{type: statement, verbs: [{verb: sign, tense: past simple, passive: true, negative: true}]}]}
- {text: "The soup isn't salty.", why: "negative be with contraction",
   s: [{type: statement, subject: ["the soup"], verbs: [{verb: be, tense: present simple, negative: true,
        direct_objects: [{noun: null, adjectives: [["salty", []]]}]}]}]}
- {text: "I don't eat mushrooms.", why: "negative do-support",
   s: [{type: statement, verbs: [{verb: eat, tense: present simple, negative: true,
        direct_objects: [{noun: mushroom}]}]}]}
- {text: "The shuttle won't stop here.", why: "won't gives negative future",
   s: [{type: statement, verbs: [{verb: stop, tense: future simple, negative: true}]}]}
- {text: "They haven't paid the bill.", why: "negative present perfect",
   s: [{type: statement, verbs: [{verb: pay, tense: present perfect, negative: true, direct_objects: ["the bill"]}]}]}
- {text: "She couldn't find the exit.", why: "negative could is conditional",
   s: [{type: statement, verbs: [{verb: find, modal: could, tense: conditional, negative: true,
        direct_objects: ["the exit"]}]}]}
- {text: "You mustn't run in the corridor.", why: "negative must",
   s: [{type: statement, verbs: [{verb: run, modal: must, negative: true,
        indirect: [{prep: "in", groups: ["the corridor"]}]}]}]}
- {text: "Hugo never drinks soda.", why: "never marks negation",
   s: [{type: statement, subject: ["Hugo"], verbs: [{verb: drink, tense: present simple, negative: true}]}]}
- {text: "Don't touch the wires.", why: "negative imperative",
   s: [{type: imperative, verbs: [{verb: touch, tense: imperative, negative: true,
        direct_objects: [{det: the, noun: wire}]}]}]}
- {text: "Would you help me?", why: "would in a question gives conditional",
   s: [{type: yes_no_question, verbs: [{verb: help, modal: would, tense: conditional}]}]}
- {text: "i cant open the jar", why: "sloppy: cant without apostrophe is negative can",
   s: [{type: statement, verbs: [{verb: open, modal: can, negative: true, direct_objects: ["the jar"]}]}]}
- {text: "he doesnt like onions", why: "sloppy: doesnt without apostrophe",
   s: [{type: statement, verbs: [{verb: like, tense: present simple, negative: true,
        direct_objects: [{noun: onion}]}]}]}
- {text: "they didnt come to the party", why: "sloppy: didnt gives negative past simple",
   s: [{type: statement, verbs: [{verb: come, tense: past simple, negative: true,
        indirect: [{prep: "to", groups: ["the party"]}]}]}]}
- {text: "the printer wasnt working", why: "sloppy: negative past progressive",
   s: [{type: statement, subject: ["the printer"], verbs: [{verb: work, tense: past progressive, negative: true}]}]}
- {text: "we will be traveling tomorrow", why: "sloppy: future progressive without punctuation",
   s: [{type: statement, verbs: [{verb: travel, tense: future progressive}]}]}
- {text: "you shouldnt open that drawer", why: "sloppy: shouldnt gives negative conditional",
   s: [{type: statement, verbs: [{verb: open, modal: should, tense: conditional, negative: true,
        direct_objects: ["that drawer"]}]}]}
