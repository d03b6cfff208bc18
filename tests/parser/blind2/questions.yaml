- {text: "To whom did you send the invitation?", why: "fronted 'to whom' asks a person",
   s: [{type: w_question, aim: person, verbs: [{verb: send, tense: past simple, direct_objects: ["the invitation"]}]}]}
- {text: "Who would you lend your bike to?", why: "stranded preposition, would gives conditional",
   s: [{type: w_question, aim: person, verbs: [{verb: lend, modal: would, tense: conditional, direct_objects: ["your bike"]}]}]}
- {text: "What kind of music do you like?", why: "what kind of X: classification",
   s: [{type: w_question, aim: classification, verbs: [{verb: like}]}]}
- {text: "what type of tea do you drink", why: "sloppy: what type of X without mark: classification",
   s: [{type: w_question, aim: classification, verbs: [{verb: drink}]}]}
- {text: "How about a walk in the park?", why: "how about: invitation",
   s: [{type: w_question, aim: invitation}]}
- {text: "how often do you go to the gym", why: "sloppy: how often: frequency",
   s: [{type: w_question, aim: frequency, verbs: [{verb: go}]}]}
- {text: "How far is the airport?", why: "how far: distance",
   s: [{type: w_question, aim: distance, subject: ["the airport"], verbs: [{verb: be}]}]}
- {text: "How long did the concert last?", why: "how long: duration; 'last' is the verb",
   s: [{type: w_question, aim: duration, subject: ["the concert"], verbs: [{verb: last, tense: past simple}]}]}
- {text: "What is your hometown like?", why: "what is X like: main verb is be, not like",
   s: [{type: w_question, verbs: [{verb: be}]}]}
- {text: "What do you think about the new schedule?", why: "asking for an opinion",
   s: [{type: w_question, aim: opinion, verbs: [{verb: think}]}]}
- {text: "So, would you hold this ladder for me.", why: "sloppy: yes/no question after 'so', ending with a full stop",
   s: [{type: yes_no_question, verbs: [{verb: hold, modal: would, tense: conditional, direct_objects: ["this ladder"]}]}]}
- {text: "When Paolo called, I was cooking dinner.", why: "leading subordinate clause: the sentence is a statement",
   s: [{type: statement, subject: ["I"], verbs: [{verb: cook, tense: past progressive, direct_objects: [{noun: dinner}]}]}]}
