- {text: "Pepper, open the fridge.", why: "leading name with comma, then an order",
   s: [{type: imperative, vocative: "Pepper", verbs: [{verb: open, direct_objects: ["the fridge"]}]}]}
- {text: "Nao bring me the newspaper", why: "sloppy: leading name without comma, order stays imperative",
   s: [{type: imperative, vocative: "Nao", verbs: [{verb: bring, direct_objects: ["the newspaper"],
        indirect: [{prep: null, groups: ["me"]}]}]}]}
- {text: "Max please close the curtains.", why: "name followed by please without comma",
   s: [{type: imperative, vocative: "Max", verbs: [{verb: close, direct_objects: [{det: the, noun: curtain}]}]}]}
- {text: "Please Leo, pour the juice into the glass.", why: "please before the vocative",
   s: [{type: imperative, vocative: "Leo", verbs: [{verb: pour, direct_objects: ["the juice"],
        indirect: [{prep: into, groups: ["the glass"]}]}]}]}
- {text: "Fetch my coat, Oscar.", why: "trailing vocative after the object",
   s: [{type: imperative, vocative: "Oscar", verbs: [{verb: fetch, direct_objects: ["my coat"]}]}]}
- {text: "nurse, bring me some water please", why: "sloppy: lower-case title as vocative, trailing please",
   s: [{type: imperative, vocative: "nurse", verbs: [{verb: bring, direct_objects: ["some water"],
        indirect: [{prep: null, groups: ["me"]}]}]}]}
- {text: "Emma, the bus is leaving.", why: "vocative before a statement; name not merged into the subject",
   s: [{type: statement, vocative: "Emma", subject: ["the bus"], verbs: [{verb: leave, tense: present progressive}]}]}
- {text: "Carlos, where did you park the car?", why: "vocative before a w-question",
   s: [{type: w_question, aim: place, vocative: "Carlos", verbs: [{verb: park, direct_objects: ["the car"]}]}]}
- {text: "Ruby, don't touch the oven.", why: "vocative before a negative order",
   s: [{type: imperative, vocative: "Ruby", verbs: [{verb: touch, negative: true, direct_objects: ["the oven"]}]}]}
- {text: "Read me a story, grandpa.", why: "trailing common-noun vocative after dative and object",
   s: [{type: imperative, vocative: "grandpa", verbs: [{verb: read, direct_objects: ["a story"],
        indirect: [{prep: null, groups: ["me"]}]}]}]}
- {text: "leo please give the keys to the janitor", why: "sloppy: lower-case name + please, no comma or stop",
   s: [{type: imperative, vocative: "leo", verbs: [{verb: give, direct_objects: [{det: the, noun: key}],
        indirect: [{prep: to, groups: ["the janitor"]}]}]}]}
- {text: "Thanks a lot, Marco.", why: "trailing vocative on a gratitude turn",
   s: [{type: gratitude, vocative: "Marco"}]}
