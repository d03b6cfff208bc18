# Issue 10: the parses negation, possession and relational places need, with words other than the blind
# cases' (corpus/blind/). Each repairs a spaCy misreading (dialogs/parser/repair.py, build.py).
- {text: "is the cup orange?", why: "the subject hung on a colour word that is also a noun",
   s: [{type: yes_no_question, subject: ["the cup"], verbs: [{verb: be, direct_objects: [{noun: null, adjectives: [[orange, []]]}]}]}]}
- {text: "is the kettle black", s: [{type: yes_no_question, subject: ["the kettle"], verbs: [{verb: be, direct_objects: [{noun: null, adjectives: [[black, []]]}]}]}]}
- {text: "Is the sink white?", s: [{type: yes_no_question, subject: ["the sink"], verbs: [{verb: be, direct_objects: [{noun: null, adjectives: [[white, []]]}]}]}]}
- {text: "is the box orange", why: "no question mark: the last word is left hanging",
   s: [{type: yes_no_question, subject: ["the box"], verbs: [{verb: be, direct_objects: [{noun: null, adjectives: [[orange, []]]}]}]}]}
- {text: "is the cup red?", why: "red tagged as a past participle",
   s: [{type: yes_no_question, subject: ["the cup"], verbs: [{verb: be, direct_objects: [{noun: null, adjectives: [[red, []]]}]}]}]}
- {text: "mugs are not glasses", why: "the plural noun is no root",
   s: [{type: statement, subject: [{noun: mug, quantifier: all}], verbs: [{verb: be, negative: true, passive: false, direct_objects: [{noun: glass, quantifier: all}]}]}]}
- {text: "What is on the shelf that is not red?", why: "a negative relative hung on the wh-word",
   s: [{type: w_question, verbs: [{verb: be, indirect: [{prep: "on", groups: [{noun: shelf, relatives: [{verbs: [{verb: be, negative: true}]}]}]}]}]}]}
- {text: "The pen is Tom's.", why: "a possessive predicate: no head noun, the possessor as complement",
   s: [{type: statement, subject: ["the pen"], verbs: [{verb: be, direct_objects: [{noun: null, complements: [{noun: Tom, proper: true}]}]}]}]}
- {text: "is the phone Ann's?", s: [{type: yes_no_question, subject: ["the phone"], verbs: [{verb: be, direct_objects: [{noun: null, complements: ["Ann"]}]}]}]}
- {text: "Is this Tom's book?", s: [{type: yes_no_question, subject: [{noun: this, pronoun: true}], verbs: [{verb: be, direct_objects: [{noun: book, complements: ["Tom"]}]}]}]}
- {text: "is Ann's cup red", s: [{type: yes_no_question, subject: [{noun: cup, complements: ["Ann"]}], verbs: [{verb: be, direct_objects: [{noun: null, adjectives: [[red, []]]}]}]}]}
- {text: "the lamp is on Tom's left", why: "the possessed direction word is the preposition's object",
   s: [{type: statement, verbs: [{verb: be, indirect: [{prep: "on", groups: [{noun: left, complements: ["Tom"]}]}]}]}]}
- {text: "which mug is on my left?", why: "lower-case which is the determiner",
   s: [{type: w_question, aim: choice, subject: [{det: which, noun: mug}], verbs: [{verb: be, indirect: [{prep: "on", groups: ["my left"]}]}]}]}
- {text: "the stool is at the back of the sink", s: [{type: statement, verbs: [{verb: be, indirect: [{prep: at the back of, groups: ["the sink"]}]}]}]}
- {text: "is that pen Tom's?", s: [{type: yes_no_question, subject: ["that pen"], verbs: [{verb: be, direct_objects: [{noun: null, complements: ["Tom"]}]}]}]}
- {text: "is Tom hungry?", s: [{type: yes_no_question, subject: [{noun: Tom}], verbs: [{verb: be, direct_objects: [{noun: null, adjectives: [[hungry, []]]}]}]}]}
- {text: "the ball is no longer on the bench", s: [{type: statement, verbs: [{verb: be, negative: true, indirect: [{prep: "on", groups: ["the bench"]}]}]}]}
- {text: "is mine red", s: [{type: yes_no_question, subject: [{noun: mine, pronoun: true}], verbs: [{verb: be, direct_objects: [{noun: null, adjectives: [[red, []]]}]}]}]}
- {text: "the vase is broken", why: "a present passive without agent is a state (a feature)",
   s: [{type: statement, subject: ["the vase"], verbs: [{verb: be, passive: false, direct_objects: [{noun: null, adjectives: [[broken, []]]}]}]}]}
- {text: "the box was opened by Tom", s: [{type: statement, verbs: [{verb: open, passive: true}]}]}
- {text: "Is the soap wet?", s: [{type: yes_no_question, subject: ["the soap"], verbs: [{verb: be, direct_objects: [{noun: null, adjectives: [[wet, []]]}]}]}]}
- {text: "which toothbrush is on my right", s: [{type: w_question, subject: [{det: which, noun: toothbrush}]}]}
- {text: "is the towel on Lea's left?", s: [{type: yes_no_question, verbs: [{verb: be, indirect: [{prep: "on", groups: [{noun: left, complements: ["Lea"]}]}]}]}]}
- {text: "the mug is not red but green", why: "the contrast keeps its conjunction",
   s: [{type: statement, verbs: [{verb: be, negative: true, direct_objects: [{adjectives: [[red, []]]}, {adjectives: [[green, []]], conjunction: but}]}]}]}
- {text: "the cup is not a bowl but a plate", s: [{verbs: [{verb: be, negative: true, direct_objects: ["a bowl", {noun: plate, conjunction: but}]}]}]}
- {text: "bring me kai's remote", s: [{type: imperative, verbs: [{verb: bring, direct_objects: [{noun: remote, complements: [{noun: kai}]}], indirect: [{prep: null, groups: ["me"]}]}]}]}
- {text: "is the blue cushion kai's", s: [{type: yes_no_question, subject: ["the blue cushion"], verbs: [{verb: be, direct_objects: [{noun: null, complements: [{noun: kai}]}]}]}]}
- {text: "hand me the plant on kai's left", s: [{type: imperative, verbs: [{verb: hand, direct_objects: [{noun: plant, relatives: [{verbs: [{verb: be, indirect: [{prep: "on", groups: [{noun: left, complements: [{noun: kai}]}]}]}]}]}]}]}]}
- {text: "Escort Tom to the door.", why: "a capitalised verb before a name is read as the name's first word: the order it is",
   s: [{type: imperative, verbs: [{verb: escort, direct_objects: ["Tom"], indirect: [{prep: to, groups: ["the door"]}]}]}]}
- {text: "Lead Ana to the lift", s: [{type: imperative, verbs: [{verb: lead, direct_objects: ["Ana"], indirect: [{prep: to}]}]}]}
- {text: "Mark Twain.", why: "a name alone stays a name", s: [{type: statement, verbs: []}]}
- {text: "who did yuki sell the bike to", why: "'who' a second subject of the verb: the questioned complement, the stranded 'to' its preposition",
   s: [{type: w_question, aim: person, subject: ["yuki"], verbs: [{verb: sell, direct_objects: ["the bike"], indirect: [{prep: to, groups: []}]}]}]}
- {text: "Who did the baker send the bread to?", s: [{type: w_question, aim: person, subject: ["the baker"], verbs: [{verb: send, direct_objects: ["the bread"], indirect: [{prep: to, groups: []}]}]}]}
- {text: "Haul the blue trailer.", why: "a capitalised verb read as a name, the group after it an apposition",
   s: [{type: imperative, verbs: [{verb: haul, direct_objects: ["the blue trailer"]}]}]}
- {text: "Rose Tyler.", why: "a name whose first word is also a verb's past stays a name", s: [{type: statement, verbs: []}]}
- {text: "Fold up the blanket, please.", why: "the group after a particle is the object, not an adverbial noun",
   s: [{type: imperative, verbs: [{verb: fold up, direct_objects: ["the blanket"]}]}]}
- {text: "Wake up the next morning", why: "unless it is a time", s: [{verbs: [{verb: wake up, direct_objects: []}]}]}
- {text: "take the light one", why: "an adjective English also has as a noun, then 'one': one group headed by 'one'",
   s: [{type: imperative, verbs: [{verb: take, direct_objects: [{det: the, noun: one, adjectives: [[light, []]]}]}]}]}
- {text: "hand me the orange one please", s: [{verbs: [{verb: hand, direct_objects: ["the orange one"]}]}]}
