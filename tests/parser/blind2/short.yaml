- {text: "pretty good", why: "sloppy: elliptic evaluation, one sentence", s: [{}]}
- {text: "not really", why: "sloppy: elliptic negative reply, one sentence", s: [{}]}
- {text: "The handle of what?", why: "elliptic echo question about a thing",
   s: [{type: w_question, aim: thing}]}
- {text: "so i need to go home", why: "sloppy: leading 'so' does not split the turn; need + secondary verb",
   s: [{verbs: [{verb: need, secondary: [{verb: go}]}]}]}
- {text: "Yes, of course.", why: "agreement reply", s: [{type: agreement}]}
- {text: "No, not at all.", why: "disagreement reply", s: [{type: disagreement}]}
- {text: "Which one?", why: "elliptic choice question", s: [{type: w_question, aim: choice}]}
- {text: "How many?", why: "elliptic quantity question", s: [{type: w_question, aim: quantity}]}
- {text: "In the second drawer.", why: "bare place answer, one sentence", s: [{}]}
- {text: "Okay. Thanks a lot!", why: "two short sentences: agreement then gratitude",
   s: [{type: agreement}, {type: gratitude}]}
- {text: "the small one", why: "sloppy: bare NG answer, one sentence", s: [{}]}
- {text: "When exactly?", why: "elliptic time question", s: [{type: w_question, aim: time}]}
