- {text: "To whom did you lend your umbrella?", why: "to whom asks a person",
   s: [{type: w_question, aim: person, verbs: [{verb: lend, tense: past simple, direct_objects: ["your umbrella"]}]}]}
- {text: "Who would you send the invitation to?", why: "who ... to, stranded preposition, conditional",
   s: [{type: w_question, aim: person, verbs: [{verb: send, modal: would, tense: conditional, direct_objects: ["the invitation"]}]}]}
- {text: "What kind of music does your brother like?", why: "what kind of asks a classification",
   s: [{type: w_question, aim: classification, subject: ["your brother"], verbs: [{verb: like}]}]}
- {text: "How about a walk along the river?", why: "how about is an invitation",
   s: [{type: w_question, aim: invitation}]}
- {text: "how often do you clean the aquarium", why: "sloppy: frequency question without mark",
   s: [{type: w_question, aim: frequency, verbs: [{verb: clean, direct_objects: ["the aquarium"]}]}]}
- {text: "How far is the stadium from here?", why: "how far asks a distance",
   s: [{type: w_question, aim: distance, verbs: [{verb: be}]}]}
- {text: "How long did the concert last?", why: "how long asks a duration",
   s: [{type: w_question, aim: duration, subject: ["the concert"], verbs: [{verb: last}]}]}
- {text: "how soon will the pizza arrive", why: "sloppy: how soon, future, no mark",
   s: [{type: w_question, subject: ["the pizza"], verbs: [{verb: arrive, tense: future simple}]}]}
- {text: "What is your new flatmate like?", why: "what is X like is a w-question with be",
   s: [{type: w_question, verbs: [{verb: be}]}]}
- {text: "What do you feel about the new timetable?", why: "what do you feel about asks an opinion",
   s: [{type: w_question, aim: opinion, verbs: [{verb: feel}]}]}
- {text: "So, could you unlock the gate.", why: "yes/no question ending with a full stop, after so",
   s: [{type: yes_no_question, verbs: [{verb: unlock, modal: could, tense: conditional, direct_objects: ["the gate"]}]}]}
- {text: "When the guests left, we washed the dishes.", why: "statement starting with a subordinate when-clause",
   s: [{type: statement, aim: null, verbs: [{verb: wash, tense: past simple, direct_objects: ["the dish"]}]}]}
