# Vocatives: leading (with or without comma, with please), trailing; orders after a vocative are imperative.
- {text: "Rex, fetch the newspaper.", why: "leading name with comma then an order",
   s: [{type: imperative, vocative: "Rex", verbs: [{verb: fetch, direct_objects: ["the newspaper"]}]}]}
- {text: "Otto bring me the hammer", why: "sloppy: leading name without comma",
   s: [{type: imperative, vocative: "Otto", verbs: [{verb: bring, direct_objects: ["the hammer"],
        indirect: [{prep: null, groups: ["me"]}]}]}]}
- {text: "Kiri, please water the plants.", why: "name, comma, please, order",
   s: [{type: imperative, vocative: "Kiri", verbs: [{verb: water, direct_objects: [{det: the, noun: plant}]}]}]}
- {text: "Ada please turn on the radio", why: "name then please without comma, phrasal order",
   s: [{type: imperative, vocative: "Ada", verbs: [{verb: turn on, direct_objects: ["the radio"]}]}]}
- {text: "waiter please bring the bill", why: "sloppy: lower-case title then please",
   s: [{type: imperative, vocative: {noun: waiter}, verbs: [{verb: bring, direct_objects: ["the bill"]}]}]}
- {text: "captain raise the sails", why: "sloppy: lower-case title without comma",
   s: [{type: imperative, vocative: {noun: captain}, verbs: [{verb: raise, direct_objects: [{det: the, noun: sail}]}]}]}
- {text: "Pass me the salt, Lena.", why: "trailing vocative is not a second object",
   s: [{type: imperative, vocative: "Lena", verbs: [{verb: pass, direct_objects: ["the salt"],
        indirect: [{prep: null, groups: ["me"]}]}]}]}
- {text: "Close the window please, Ravi.", why: "trailing please then vocative",
   s: [{type: imperative, vocative: "Ravi", verbs: [{verb: close, direct_objects: ["the window"]}]}]}
- {text: "Sit here, Bruno.", why: "trailing vocative after an adverb",
   s: [{type: imperative, vocative: "Bruno", verbs: [{verb: sit, direct_objects: []}]}]}
- {text: "Tell me a story, grandma.", why: "trailing lower-case family title not part of the object list",
   s: [{type: imperative, vocative: {noun: grandma}, verbs: [{verb: tell, direct_objects: ["a story"],
        indirect: [{prep: null, groups: ["me"]}]}]}]}
- {text: "Iris, don't forget your scarf.", why: "vocative before a negative order",
   s: [{type: imperative, vocative: "Iris", verbs: [{verb: forget, negative: true, direct_objects: ["your scarf"]}]}]}
- {text: "Felix give the ball to your sister", why: "sloppy: name without comma, order with to-complement",
   s: [{type: imperative, vocative: "Felix", verbs: [{verb: give, direct_objects: ["the ball"],
        indirect: [{prep: "to", groups: ["your sister"]}]}]}]}
- {text: "Leo, wash your hands and eat your soup.", why: "vocative before two coordinated orders",
   s: [{type: imperative, vocative: "Leo", verbs: [
        {verb: wash, direct_objects: [{det: your, noun: hand}]},
        {verb: eat, direct_objects: ["your soup"], conjunction: "and"}]}]}
- {text: "Zora, can you open the garage?", why: "vocative before a yes/no question",
   s: [{type: yes_no_question, vocative: "Zora", subject: ["you"], verbs: [{verb: open, modal: can,
        direct_objects: ["the garage"]}]}]}
- {text: "Anton, could you pass the bread?", why: "vocative before a polite question",
   s: [{type: yes_no_question, vocative: "Anton", verbs: [{verb: pass, modal: could, tense: conditional}]}]}
- {text: "Milo where are my keys", why: "sloppy: vocative before an unmarked w-question",
   s: [{type: w_question, aim: place, vocative: "Milo"}]}
- {text: "Juno, what time is it?", why: "vocative before a w-question",
   s: [{type: w_question, vocative: "Juno"}]}
- {text: "Nico, I need your help.", why: "vocative before a statement",
   s: [{type: statement, vocative: "Nico", subject: ["I"], verbs: [{verb: need, direct_objects: ["your help"]}]}]}
- {text: "Bring me the tray.", why: "plain order has no vocative",
   s: [{type: imperative, vocative: null, verbs: [{verb: bring, direct_objects: ["the tray"]}]}]}
- {text: "Hana opened the gate.", why: "a leading name that is the subject is not a vocative",
   s: [{type: statement, vocative: null, subject: ["Hana"], verbs: [{verb: open, tense: past simple,
        direct_objects: ["the gate"]}]}]}
- {text: "Petra, Jonas is waiting downstairs.", why: "vocative followed by another name as subject",
   s: [{type: statement, vocative: "Petra", subject: ["Jonas"], verbs: [{verb: wait, tense: present progressive}]}]}
- {text: "Sami please sweep the floor", why: "sloppy: name please order, no punctuation",
   s: [{type: imperative, vocative: "Sami", verbs: [{verb: sweep, direct_objects: ["the floor"]}]}]}
- {text: "Hand me the scissors please Greta", why: "sloppy: trailing please and vocative without commas",
   s: [{type: imperative, vocative: "Greta", verbs: [{verb: hand, indirect: [{prep: null, groups: ["me"]}]}]}]}
