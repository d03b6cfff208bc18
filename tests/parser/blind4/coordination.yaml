- {text: "Get me a wrench, a jack and a torch.", why: "comma list of three direct objects plus bare dative",
   s: [{type: "imperative", verbs: [{verb: "get", direct_objects: ["a wrench", "a jack", {noun: "torch", conjunction: "and"}],
        indirect: [{prep: null, groups: ["me"]}]}]}]}
- {text: "pass me a hammer a chisel and a file", why: "sloppy list without commas as direct objects",
   s: [{type: "imperative", verbs: [{verb: "pass", direct_objects: ["a hammer", "a chisel", "a file"],
        indirect: [{prep: null, groups: ["me"]}]}]}]}
- {text: "The farmer sold three or four goats.", why: "numbers joined by or share the head noun",
   s: [{type: "statement", subject: ["the farmer"], verbs: [{verb: "sell", tense: "past simple",
        direct_objects: [{noun: "goat", quantifier: "digit", number: 3}, {noun: "goat", quantifier: "digit", number: 4, conjunction: "or"}]}]}]}
- {text: "Paint the yellow or orange door.", why: "shared head: two groups each with noun door and its own colour",
   s: [{type: "imperative", verbs: [{verb: "paint",
        direct_objects: [{noun: "door", adjectives: [["yellow", []]]}, {noun: "door", adjectives: [["orange", []]], conjunction: "or"}]}]}]}
- {text: "open the third and seventh locker", why: "sloppy; shared head with two ordinals",
   s: [{type: "imperative", verbs: [{verb: "open",
        direct_objects: [{noun: "locker", ordinal: 3}, {noun: "locker", ordinal: 7, conjunction: "and"}]}]}]}
- {text: "The captain and the cook are sleeping.", why: "coordinated subjects with a progressive verb",
   s: [{type: "statement", subject: ["the captain", {noun: "cook", conjunction: "and"}],
        verbs: [{verb: "sleep", tense: "present progressive", direct_objects: []}]}]}
- {text: "Nadia, you and Ivan will guard the gate.", why: "leading vocative then a coordinated subject",
   s: [{type: "statement", vocative: "Nadia", subject: ["you", "Ivan"],
        verbs: [{verb: "guard", tense: "future simple", direct_objects: ["the gate"]}]}]}
- {text: "Wash the beaker and dry the flask.", why: "coordinated verbs each with its own object",
   s: [{type: "imperative", verbs: [{verb: "wash", direct_objects: ["the beaker"]},
        {verb: "dry", direct_objects: ["the flask"], conjunction: "and"}]}]}
- {text: "The tractor is old, rusty and loud.", why: "adjective list gives one adjective-only group with three adjectives",
   s: [{type: "statement", subject: ["the tractor"], verbs: [{verb: "be", tense: "present simple",
        direct_objects: [{noun: null, adjectives: [["old", []], ["rusty", []], ["loud", []]]}]}]}]}
- {text: "Send the invoice to the mechanic and the dealer.", why: "coordination inside one indirect complement",
   s: [{type: "imperative", verbs: [{verb: "send", direct_objects: ["the invoice"],
        indirect: [{prep: "to", groups: ["the mechanic", "the dealer"]}]}]}]}
- {text: "the pilot and the copilot checked the radio and the compass", why: "sloppy; coordinated subjects and coordinated objects",
   s: [{type: "statement", subject: ["the pilot", "the copilot"], verbs: [{verb: "check", tense: "past simple",
        direct_objects: ["the radio", "the compass"]}]}]}
- {text: "Do you prefer the tenor or the baritone?", why: "objects joined by or in a yes/no question",
   s: [{type: "yes_no_question", subject: ["you"], verbs: [{verb: "prefer",
        direct_objects: ["the tenor", {noun: "baritone", conjunction: "or"}]}]}]}
