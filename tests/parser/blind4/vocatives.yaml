- {text: "Kiro, bring me the screwdriver.", why: "leading name with comma then an order",
   s: [{type: "imperative", vocative: "Kiro", verbs: [{verb: "bring", direct_objects: ["the screwdriver"],
        indirect: [{prep: null, groups: ["me"]}]}]}]}
- {text: "Lina fetch the ladder", why: "sloppy; leading name without comma",
   s: [{type: "imperative", vocative: "Lina", verbs: [{verb: "fetch", direct_objects: ["the ladder"]}]}]}
- {text: "Nao, please open the curtain.", why: "vocative, comma and please before the order",
   s: [{type: "imperative", vocative: "Nao", verbs: [{verb: "open", direct_objects: ["the curtain"]}]}]}
- {text: "Bix please lower the curtain", why: "sloppy; name then please without comma",
   s: [{type: "imperative", vocative: "Bix", verbs: [{verb: "lower", direct_objects: ["the curtain"]}]}]}
- {text: "Put the lamb in the pen, Tobias.", why: "trailing vocative after an order with a place",
   s: [{type: "imperative", vocative: "Tobias", verbs: [{verb: "put", direct_objects: ["the lamb"],
        indirect: [{prep: "in", groups: ["the pen"]}]}]}]}
- {text: "Captain, the radar is broken.", why: "title as vocative before a statement",
   s: [{type: "statement", vocative: {det: null}, subject: ["the radar"]}]}
- {text: "Doctor, can you check my pulse?", why: "title vocative before a yes/no question",
   s: [{type: "yes_no_question", vocative: {det: null}, subject: ["you"],
        verbs: [{verb: "check", modal: "can", direct_objects: ["my pulse"]}]}]}
- {text: "Rufus, where did you park the truck?", why: "vocative before a w-question",
   s: [{type: "w_question", aim: "place", vocative: "Rufus", subject: ["you"],
        verbs: [{verb: "park", tense: "past simple", direct_objects: ["the truck"]}]}]}
- {text: "please sweep the stage Mila", why: "sloppy; please first, trailing vocative without comma",
   s: [{type: "imperative", vocative: "Mila", verbs: [{verb: "sweep", direct_objects: ["the stage"]}]}]}
- {text: "Sven, don't drop the tray.", why: "vocative before a negative order",
   s: [{type: "imperative", vocative: "Sven", verbs: [{verb: "drop", negative: true, direct_objects: ["the tray"]}]}]}
- {text: "Show me your ticket, Otto.", why: "trailing vocative after a bare dative and object",
   s: [{type: "imperative", vocative: "Otto", verbs: [{verb: "show", direct_objects: ["your ticket"],
        indirect: [{prep: null, groups: ["me"]}]}]}]}
- {text: "Juno, the guests are arriving.", why: "vocative before a progressive statement",
   s: [{type: "statement", vocative: "Juno", subject: [{det: "the", noun: "guest"}],
        verbs: [{verb: "arrive", tense: "present progressive"}]}]}
