- {text: "Drive the tractor from the barn to the field.", why: "two indirect complements on one verb",
   s: [{type: "imperative", verbs: [{verb: "drive", direct_objects: ["the tractor"],
        indirect: [{prep: "from", groups: ["the barn"]}, {prep: "to", groups: ["the field"]}]}]}]}
- {text: "The ship sails to Lisbon at dawn.", why: "place then time complement",
   s: [{type: "statement", subject: ["the ship"], verbs: [{verb: "sail", tense: "present simple", direct_objects: [],
        indirect: [{prep: "to", groups: ["Lisbon"]}, {prep: "at", groups: ["dawn"]}]}]}]}
- {text: "The actress rehearsed with him for an hour.", why: "with + pronoun and for + duration",
   s: [{type: "statement", subject: ["the actress"], verbs: [{verb: "rehearse", tense: "past simple", direct_objects: [],
        indirect: [{prep: "with", groups: ["him"]}, {prep: "for", groups: ["an hour"]}]}]}]}
- {text: "The goalkeeper and the referee shouted at the same time.", why: "at the same time is no direct object",
   s: [{type: "statement", subject: ["the goalkeeper", "the referee"], verbs: [{verb: "shout", tense: "past simple",
        direct_objects: []}]}]}
- {text: "The interns solved the puzzle on their own.", why: "on their own does not become an object",
   s: [{type: "statement", subject: [{noun: "intern"}], verbs: [{verb: "solve", tense: "past simple",
        direct_objects: ["the puzzle"]}]}]}
- {text: "the parade starts at 10 am", why: "sloppy; clock time is not a direct object",
   s: [{type: "statement", subject: ["the parade"], verbs: [{verb: "start", tense: "present simple", direct_objects: []}]}]}
- {text: "We will harvest the barley tomorrow morning.", why: "tomorrow morning is adverbial time, not an object",
   s: [{type: "statement", subject: ["we"], verbs: [{verb: "harvest", tense: "future simple",
        direct_objects: ["the barley"]}]}]}
- {text: "the vet came three days ago", why: "sloppy; three days ago is time, not a direct object",
   s: [{type: "statement", subject: ["the vet"], verbs: [{verb: "come", tense: "past simple", direct_objects: []}]}]}
- {text: "Hand me the spark plug.", why: "compound noun kept as one group",
   s: [{type: "imperative", verbs: [{verb: "hand", direct_objects: ["the spark plug"],
        indirect: [{prep: null, groups: ["me"]}]}]}]}
- {text: "Put the oil filter on the workbench.", why: "compound noun object with a place complement",
   s: [{type: "imperative", verbs: [{verb: "put", direct_objects: ["the oil filter"],
        indirect: [{prep: "on", groups: ["the workbench"]}]}]}]}
- {text: "The farmer bought two milk churns last week.", why: "plural compound: noun is the whole compound with the last word lemmatised; last week is time",
   s: [{type: "statement", subject: ["the farmer"], verbs: [{verb: "buy", tense: "past simple",
        direct_objects: [{noun: "milk churn", adjectives: [], quantifier: "digit", number: 2}]}]}]}
- {text: "bring the patient from the ward to the lab at noon", why: "sloppy; three indirect complements on one verb",
   s: [{type: "imperative", verbs: [{verb: "bring", direct_objects: ["the patient"],
        indirect: [{prep: "from", groups: ["the ward"]}, {prep: "to", groups: ["the lab"]}, {prep: "at", groups: ["noon"]}]}]}]}
