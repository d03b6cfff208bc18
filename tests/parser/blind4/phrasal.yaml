- {text: "Switch off the compressor.", why: "phrasal verb keeps its particle",
   s: [{type: "imperative", verbs: [{verb: "switch off", direct_objects: ["the compressor"]}]}]}
- {text: "switch the projector off", why: "sloppy; particle separated from the verb by the object",
   s: [{type: "imperative", verbs: [{verb: "switch off", direct_objects: ["the projector"]}]}]}
- {text: "She gave up the violin last year.", why: "past phrasal verb lemmatised with particle",
   s: [{type: "statement", subject: ["she"], verbs: [{verb: "give up", tense: "past simple", direct_objects: ["the violin"]}]}]}
- {text: "The vet looks after the lambs.", why: "prepositional verb look after takes the object",
   s: [{type: "statement", subject: ["the vet"], verbs: [{verb: "look after", tense: "present simple",
        direct_objects: [{noun: "lamb"}]}]}]}
- {text: "I ran into the director at the market.", why: "run into plus a separate place complement",
   s: [{type: "statement", subject: ["I"], verbs: [{verb: "run into", tense: "past simple", direct_objects: ["the director"],
        indirect: [{prep: "at", groups: ["the market"]}]}]}]}
- {text: "We went sailing on Sunday.", why: "go + activity keeps the gerund",
   s: [{type: "statement", subject: ["we"], verbs: [{verb: "go sailing", tense: "past simple"}]}]}
- {text: "let me check the oil", why: "sloppy; let + secondary verb with its own object",
   s: [{type: "imperative", verbs: [{verb: "let", secondary: [{verb: "check", direct_objects: ["the oil"]}]}]}]}
- {text: "Help me lift the anvil.", why: "help + bare infinitive as secondary verb",
   s: [{type: "imperative", verbs: [{verb: "help", secondary: [{verb: "lift", direct_objects: ["the anvil"]}]}]}]}
- {text: "The bosun made the sailors scrub the deck.", why: "make + object + bare infinitive secondary",
   s: [{type: "statement", subject: ["the bosun"], verbs: [{verb: "make", tense: "past simple",
        secondary: [{verb: "scrub", direct_objects: ["the deck"]}]}]}]}
- {text: "The old pump broke down.", why: "intransitive phrasal verb in the past",
   s: [{type: "statement", subject: ["the old pump"], verbs: [{verb: "break down", tense: "past simple", direct_objects: []}]}]}
- {text: "Do you want to go skiing?", why: "go + activity as a secondary verb of want",
   s: [{type: "yes_no_question", subject: ["you"], verbs: [{verb: "want", secondary: [{verb: "go skiing"}]}]}]}
- {text: "the kids are setting up the chessboard", why: "sloppy; progressive phrasal verb",
   s: [{type: "statement", subject: [{noun: "kid"}], verbs: [{verb: "set up", tense: "present progressive",
        direct_objects: ["the chessboard"]}]}]}
