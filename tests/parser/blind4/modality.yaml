- {text: "The bridge should be repaired.", why: "should + passive is conditional",
   s: [{type: "statement", subject: ["the bridge"], verbs: [{verb: "repair", modal: "should", tense: "conditional",
        passive: true, negative: false}]}]}
- {text: "The shed could have been painted.", why: "could have been + participle: conditional passive",
   s: [{type: "statement", subject: ["the shed"], verbs: [{verb: "paint", modal: "could", tense: "conditional",
        passive: true, negative: false}]}]}
- {text: "The greenhouse shouldn't be built here.", why: "negated should with passive",
   s: [{type: "statement", subject: ["the greenhouse"], verbs: [{verb: "build", modal: "should", tense: "conditional",
        passive: true, negative: true}]}]}
- {text: "Would you hold the ladder?", why: "would in a question gives conditional",
   s: [{type: "yes_no_question", subject: ["you"], verbs: [{verb: "hold", modal: "would", tense: "conditional",
        direct_objects: ["the ladder"]}]}]}
- {text: "You might lose the key.", why: "might gives conditional",
   s: [{type: "statement", subject: ["you"], verbs: [{verb: "lose", modal: "might", tense: "conditional",
        negative: false, direct_objects: ["the key"]}]}]}
- {text: "The crew will be sailing at dawn.", why: "future progressive",
   s: [{type: "statement", subject: ["the crew"], verbs: [{verb: "sail", tense: "future progressive", negative: false}]}]}
- {text: "The surgeons had already closed the wound.", why: "past perfect with an adverb in between",
   s: [{type: "statement", subject: [{noun: "surgeon"}], verbs: [{verb: "close", tense: "past perfect",
        negative: false, direct_objects: ["the wound"]}]}]}
- {text: "We were loading the crates when the storm hit.", why: "past progressive main verb with a when clause",
   s: [{type: "statement", subject: ["we"], verbs: [{verb: "load", tense: "past progressive",
        direct_objects: [{noun: "crate"}]}]}]}
- {text: "The engine isn't running.", why: "negated present progressive with isn't",
   s: [{type: "statement", subject: ["the engine"], verbs: [{verb: "run", tense: "present progressive", negative: true}]}]}
- {text: "dont touch the centrifuge", why: "sloppy negative imperative without apostrophe",
   s: [{type: "imperative", verbs: [{verb: "touch", negative: true, direct_objects: ["the centrifuge"]}]}]}
- {text: "the ferry wont leave before noon", why: "sloppy won't without apostrophe: negative future",
   s: [{type: "statement", subject: ["the ferry"], verbs: [{verb: "leave", tense: "future simple", negative: true}]}]}
- {text: "my uncle never drives the combine", why: "sloppy; never makes the verb negative",
   s: [{type: "statement", subject: ["my uncle"], verbs: [{verb: "drive", tense: "present simple", negative: true,
        direct_objects: ["the combine"]}]}]}
