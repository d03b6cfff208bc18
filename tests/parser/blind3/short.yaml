- {text: "Quite tasty.", why: "adverb + adjective reply is one sentence",
   s: [{}]}
- {text: "not really", why: "sloppy: elliptic negative reply is one sentence",
   s: [{}]}
- {text: "The bottom of what?", why: "elliptic echo question",
   s: [{type: w_question}]}
- {text: "so I need to hurry", why: "sloppy: so + clause stays one sentence",
   s: [{verbs: [{verb: need, secondary: ["hurry"]}]}]}
- {text: "Yes, of course.", why: "agreement reply",
   s: [{type: agreement}]}
- {text: "No.", why: "bare no is a disagreement",
   s: [{type: disagreement}]}
- {text: "Thanks a lot!", why: "gratitude",
   s: [{type: gratitude}]}
- {text: "See you tomorrow.", why: "farewell formula, not an order",
   s: [{type: farewell}]}
- {text: "Sorry about that.", why: "apology",
   s: [{type: apology}]}
- {text: "The green one.", why: "bare nominal reply is one sentence, not a question",
   s: [{aim: null}]}
- {text: "me neither", why: "sloppy: elliptic reply is one sentence",
   s: [{}]}
- {text: "What a mess!", why: "exclamation, not a w-question",
   s: [{type: exclamation}]}
