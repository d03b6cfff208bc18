# Questions: aims, odd marks, and statements that begin with a subordinate clause.
- {text: "To whom did Sara lend her bike?", why: "fronted to whom asks a person",
   s: [{type: w_question, aim: person, subject: ["Sara"], verbs: [{verb: lend, tense: past simple,
        direct_objects: ["her bike"]}]}]}
- {text: "Who would you send a postcard to?", why: "stranded preposition, would gives conditional",
   s: [{type: w_question, aim: person, verbs: [{verb: send, modal: would, tense: conditional,
        direct_objects: ["a postcard"]}]}]}
- {text: "Who broke the vase?", why: "subject question about a person",
   s: [{type: w_question, aim: person, verbs: [{verb: break, tense: past simple, direct_objects: ["the vase"]}]}]}
- {text: "What kind of music does Omar like?", why: "what kind of is classification",
   s: [{type: w_question, aim: classification, subject: ["Omar"], verbs: [{verb: like}]}]}
- {text: "what type of dog is that", why: "sloppy: what type of, no mark",
   s: [{type: w_question, aim: classification}]}
- {text: "What sort of cheese do you prefer?", why: "what sort of is classification",
   s: [{type: w_question, aim: classification, verbs: [{verb: prefer}]}]}
- {text: "How about a walk in the park?", why: "how about + noun is an invitation",
   s: [{type: w_question, aim: invitation}]}
- {text: "how about going to the beach", why: "sloppy: how about + gerund, no mark",
   s: [{type: w_question, aim: invitation}]}
- {text: "How often do you water the garden?", why: "how often asks frequency",
   s: [{type: w_question, aim: frequency, verbs: [{verb: water, direct_objects: ["the garden"]}]}]}
- {text: "How far is the airport?", why: "how far asks distance",
   s: [{type: w_question, aim: distance, subject: ["the airport"]}]}
- {text: "How long did the surgery last?", why: "how long with a duration verb",
   s: [{type: w_question, aim: duration, verbs: [{verb: last, tense: past simple}]}]}
- {text: "How old is your grandmother?", why: "how old asks age",
   s: [{type: w_question, aim: age, subject: ["your grandmother"]}]}
- {text: "how big is the new stadium", why: "sloppy: how big asks size",
   s: [{type: w_question, aim: size, subject: ["the new stadium"]}]}
- {text: "How soon can you finish the report?", why: "how soon with a modal",
   s: [{type: w_question, verbs: [{verb: finish, modal: can, direct_objects: ["the report"]}]}]}
- {text: "How good is the new dentist?", why: "how good + adjective question",
   s: [{type: w_question, subject: ["the new dentist"]}]}
- {text: "How many eggs do we need?", why: "how many asks quantity",
   s: [{type: w_question, aim: quantity, verbs: [{verb: need}]}]}
- {text: "What is the new office like?", why: "what is X like, a w-question about the office",
   s: [{type: w_question, subject: ["the new office"]}]}
- {text: "What do you feel about the new schedule?", why: "what do you feel about asks an opinion",
   s: [{type: w_question, aim: opinion}]}
- {text: "what do you think of the new menu", why: "sloppy: what do you think of asks an opinion",
   s: [{type: w_question, aim: opinion}]}
- {text: "Whose jacket is this?", why: "whose asks the owner",
   s: [{type: w_question, aim: owner}]}
- {text: "What color is the new tram?", why: "what color asks a color",
   s: [{type: w_question, aim: color, subject: ["the new tram"]}]}
- {text: "Which train goes to Porto?", why: "which asks a choice",
   s: [{type: w_question, aim: choice, verbs: [{verb: go, indirect: [{prep: "to", groups: ["Porto"]}]}]}]}
- {text: "why is the baby crying", why: "sloppy: why asks a reason, present progressive",
   s: [{type: w_question, aim: reason, verbs: [{verb: cry, tense: present progressive}]}]}
- {text: "When does the pharmacy open?", why: "when asks a time",
   s: [{type: w_question, aim: time, subject: ["the pharmacy"], verbs: [{verb: open}]}]}
- {text: "How did you fix the sink?", why: "how asks a manner",
   s: [{type: w_question, aim: manner, verbs: [{verb: fix, tense: past simple, direct_objects: ["the sink"]}]}]}
- {text: "What are you cooking?", why: "what as object asks a thing",
   s: [{type: w_question, aim: thing, verbs: [{verb: cook, tense: present progressive}]}]}
- {text: "Where did you park the van.", why: "w-question ending with a full stop",
   s: [{type: w_question, aim: place, verbs: [{verb: park, tense: past simple, direct_objects: ["the van"]}]}]}
- {text: "So, could you pass the salt.", why: "leading so, question ending with a full stop",
   s: [{type: yes_no_question, verbs: [{verb: pass, modal: could, direct_objects: ["the salt"]}]}]}
- {text: "can you draw the curtains", why: "sloppy: yes/no question without a mark",
   s: [{type: yes_no_question, verbs: [{verb: draw, modal: can, direct_objects: [{det: the, noun: curtain}]}]}]}
- {text: "Are you coming with us.", why: "yes/no question ending with a full stop",
   s: [{type: yes_no_question, verbs: [{verb: come, tense: present progressive}]}]}
- {text: "When Lina called, we were watching a film.", why: "leading when-clause: still a statement",
   s: [{type: statement, subject: ["we"], verbs: [{verb: watch, tense: past progressive,
        direct_objects: ["a film"], subordinates: [{conjunction: "when"}]}]}]}
- {text: "If it rains, we will stay inside.", why: "leading if-clause: a statement with a subordinate",
   s: [{type: statement, subject: ["we"], verbs: [{verb: stay, tense: future simple,
        subordinates: [{conjunction: "if"}]}]}]}
- {text: "Where you go, I go.", why: "leading where-clause is not a w-question",
   s: [{type: statement, subject: ["I"], verbs: [{verb: go, subordinates: [{conjunction: "where"}]}]}]}
- {text: "Because the road was closed, the bus was late.", why: "leading because-clause: still a statement",
   s: [{type: statement, subject: ["the bus"], verbs: [{verb: be, tense: past simple,
        subordinates: [{conjunction: "because"}]}]}]}
