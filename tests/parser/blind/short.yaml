# Short and elliptic turns in dialogue. Each of these is one sentence.
- {text: "Quite good.", why: "elliptic evaluation is one sentence",
   s: [{}]}
- {text: "rather boring", why: "sloppy: elliptic evaluation without a mark",
   s: [{}]}
- {text: "Not really.", why: "soft refusal",
   s: [{type: disagreement}]}
- {text: "The bottom of what?", why: "elliptic echo question",
   s: [{type: w_question}]}
- {text: "so I want to stay", why: "leading so stays in the same sentence",
   s: [{verbs: [{verb: want, secondary: [{verb: stay}]}]}]}
- {text: "Well, I have no idea.", why: "leading well stays in the same sentence",
   s: [{verbs: [{verb: have}]}]}
- {text: "Yes.", why: "plain agreement",
   s: [{type: agreement}]}
- {text: "No.", why: "plain disagreement",
   s: [{type: disagreement}]}
- {text: "Sure.", why: "agreement word",
   s: [{type: agreement}]}
- {text: "of course", why: "sloppy: two-word agreement",
   s: [{type: agreement}]}
- {text: "Absolutely!", why: "agreement with exclamation mark",
   s: [{type: agreement}]}
- {text: "nope", why: "sloppy: informal disagreement",
   s: [{type: disagreement}]}
- {text: "Thanks!", why: "gratitude",
   s: [{type: gratitude}]}
- {text: "thank you so much", why: "sloppy: gratitude with intensifier",
   s: [{type: gratitude}]}
- {text: "Sorry.", why: "apology",
   s: [{type: apology}]}
- {text: "Hello!", why: "greeting",
   s: [{type: greeting}]}
- {text: "good evening", why: "sloppy: greeting phrase",
   s: [{type: greeting}]}
- {text: "Goodbye.", why: "farewell",
   s: [{type: farewell}]}
- {text: "Where?", why: "bare where",
   s: [{type: w_question, aim: place}]}
- {text: "When?", why: "bare when",
   s: [{type: w_question, aim: time}]}
- {text: "Who?", why: "bare who",
   s: [{type: w_question, aim: person}]}
- {text: "Why?", why: "bare why",
   s: [{type: w_question, aim: reason}]}
- {text: "How many?", why: "bare how many",
   s: [{type: w_question, aim: quantity}]}
- {text: "Which one?", why: "bare which one",
   s: [{type: w_question, aim: choice}]}
- {text: "The striped one.", why: "elliptic answer naming an object",
   s: [{}]}
- {text: "In the top drawer.", why: "elliptic answer giving a place",
   s: [{}]}
- {text: "Me too.", why: "elliptic agreement with a pronoun",
   s: [{}]}
- {text: "tomorrow maybe", why: "sloppy: elliptic time answer",
   s: [{}]}
- {text: "What a mess!", why: "exclamation",
   s: [{type: exclamation}]}
