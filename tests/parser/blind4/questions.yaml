- {text: "To whom did you lend the drill?", why: "fronted to whom asks a person",
   s: [{type: "w_question", aim: "person", subject: ["you"], verbs: [{verb: "lend", tense: "past simple",
        direct_objects: ["the drill"]}]}]}
- {text: "Who would you sell the mare to?", why: "stranded preposition, who asks a person, would is conditional",
   s: [{type: "w_question", aim: "person", subject: ["you"], verbs: [{verb: "sell", modal: "would", tense: "conditional",
        direct_objects: ["the mare"]}]}]}
- {text: "What kind of engine does the boat have?", why: "what kind of X asks a classification",
   s: [{type: "w_question", aim: "classification", subject: ["the boat"], verbs: [{verb: "have"}]}]}
- {text: "what type of soil do carrots like", why: "sloppy; what type of X without question mark",
   s: [{type: "w_question", aim: "classification", verbs: [{verb: "like"}]}]}
- {text: "How about a ride on the tractor?", why: "how about is an invitation",
   s: [{type: "w_question", aim: "invitation"}]}
- {text: "how often do you feed the pigs", why: "sloppy; how often asks a frequency",
   s: [{type: "w_question", aim: "frequency", subject: ["you"], verbs: [{verb: "feed", direct_objects: [{noun: "pig"}]}]}]}
- {text: "How far is the lighthouse?", why: "how far asks a distance",
   s: [{type: "w_question", aim: "distance", subject: ["the lighthouse"], verbs: [{verb: "be"}]}]}
- {text: "how long did the patients wait", why: "sloppy; how long asks a duration",
   s: [{type: "w_question", aim: "duration", subject: [{noun: "patient"}], verbs: [{verb: "wait", tense: "past simple"}]}]}
- {text: "What is the new conductor like?", why: "what is X like is a w-question",
   s: [{type: "w_question"}]}
- {text: "What do you feel about the rehearsal?", why: "what do you feel about X asks an opinion",
   s: [{type: "w_question", aim: "opinion", subject: ["you"], verbs: [{verb: "feel"}]}]}
- {text: "Could you hold the rope.", why: "yes/no question ending with a full stop",
   s: [{type: "yes_no_question", subject: ["you"], verbs: [{verb: "hold", modal: "could", tense: "conditional",
        direct_objects: ["the rope"]}]}]}
- {text: "When the bell rang, the pupils left the classroom.", why: "leading subordinate clause, still a statement",
   s: [{type: "statement", subject: [{noun: "pupil"}], verbs: [{verb: "leave", tense: "past simple",
        direct_objects: ["the classroom"]}]}]}
