- {text: "Rather bumpy.", why: "elliptic adjective reply is one sentence",
   s: [{}]}
- {text: "not really", why: "sloppy; elliptic negative reply is a disagreement",
   s: [{type: "disagreement"}]}
- {text: "The back of what?", why: "elliptic clarification question on a thing",
   s: [{type: "w_question", aim: "thing"}]}
- {text: "so we missed the train", why: "sloppy; leading so keeps one sentence with its verb",
   s: [{verbs: [{verb: "miss", tense: "past simple", direct_objects: ["the train"]}]}]}
- {text: "Yes, please.", why: "short agreement",
   s: [{type: "agreement"}]}
- {text: "Thank you so much, Rita.", why: "gratitude with a trailing name",
   s: [{type: "gratitude"}]}
- {text: "Sorry about the noise.", why: "apology with a complement",
   s: [{type: "apology"}]}
- {text: "bye everyone", why: "sloppy farewell",
   s: [{type: "farewell"}]}
- {text: "Hello there!", why: "greeting",
   s: [{type: "greeting"}]}
- {text: "In the glovebox.", why: "elliptic place answer is one sentence",
   s: [{}]}
- {text: "Well, I was busy.", why: "leading well keeps one sentence with its subject and verb",
   s: [{subject: ["I"], verbs: [{verb: "be", tense: "past simple"}]}]}
- {text: "No, not at all.", why: "emphatic refusal is one disagreement",
   s: [{type: "disagreement"}]}
