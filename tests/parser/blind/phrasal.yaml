# Phrasal / prepositional verbs keep their particle; go + activity keeps the gerund;
# let / make / help govern a secondary verb.
- {text: "Please switch off the heater.", why: "phrasal verb with particle before the object",
   s: [{type: imperative, verbs: [{verb: switch off, direct_objects: ["the heater"]}]}]}
- {text: "Switch the lights on.", why: "particle after the object still joins the verb",
   s: [{type: imperative, verbs: [{verb: switch on, direct_objects: [{det: the, noun: light}]}]}]}
- {text: "Turn the music down.", why: "separated particle",
   s: [{type: imperative, verbs: [{verb: turn down, direct_objects: ["the music"]}]}]}
- {text: "Pick up your toys.", why: "pick up with a possessive plural object",
   s: [{type: imperative, verbs: [{verb: pick up, direct_objects: [{det: your, noun: toy}]}]}]}
- {text: "Put on your coat.", why: "put on",
   s: [{type: imperative, verbs: [{verb: put on, direct_objects: ["your coat"]}]}]}
- {text: "take off your shoes", why: "sloppy: take off",
   s: [{type: imperative, verbs: [{verb: take off, direct_objects: [{det: your, noun: shoe}]}]}]}
- {text: "Throw away the old newspapers.", why: "throw away with an adjective on the object",
   s: [{type: imperative, verbs: [{verb: throw away, direct_objects: [
        {det: the, noun: newspaper, adjectives: [["old", []]]}]}]}]}
- {text: "Fill in the form.", why: "fill in",
   s: [{type: imperative, verbs: [{verb: fill in, direct_objects: ["the form"]}]}]}
- {text: "Can you set up the projector?", why: "phrasal verb in a question with can",
   s: [{type: yes_no_question, verbs: [{verb: set up, modal: can, direct_objects: ["the projector"]}]}]}
- {text: "Don't give up now.", why: "intransitive phrasal verb, negative imperative",
   s: [{type: imperative, verbs: [{verb: give up, negative: true, direct_objects: []}]}]}
- {text: "The receptionist hung up.", why: "hang up in the past, no object",
   s: [{type: statement, subject: ["the receptionist"], verbs: [{verb: hang up, tense: past simple}]}]}
- {text: "The plane took off at dawn.", why: "take off intransitive with a time complement",
   s: [{type: statement, subject: ["the plane"], verbs: [{verb: take off, tense: past simple,
        indirect: [{prep: "at", groups: ["dawn"]}]}]}]}
- {text: "Come back soon!", why: "come back",
   s: [{type: imperative, verbs: [{verb: come back}]}]}
- {text: "wake up", why: "sloppy: bare intransitive phrasal verb",
   s: [{type: imperative, verbs: [{verb: wake up, direct_objects: []}]}]}
- {text: "My sister looks after the twins.", why: "prepositional verb look after keeps its particle",
   s: [{type: statement, subject: ["my sister"], verbs: [{verb: look after, tense: present simple,
        direct_objects: [{det: the, noun: twin}]}]}]}
- {text: "I ran into Paolo at the bakery.", why: "run into: object is the verb's, plus a place complement",
   s: [{type: statement, verbs: [{verb: run into, tense: past simple, direct_objects: ["Paolo"],
        indirect: [{prep: "at", groups: ["the bakery"]}]}]}]}
- {text: "We went hiking last weekend.", why: "go + activity keeps the gerund",
   s: [{type: statement, verbs: [{verb: go hiking, tense: past simple}]}]}
- {text: "Sara went skiing in March.", why: "go skiing with a time complement",
   s: [{type: statement, subject: ["Sara"], verbs: [{verb: go skiing, tense: past simple}]}]}
- {text: "Will you go cycling tomorrow?", why: "go cycling in a future question",
   s: [{type: yes_no_question, verbs: [{verb: go cycling, tense: future simple}]}]}
- {text: "they often go jogging in the park", why: "sloppy: go jogging in the present",
   s: [{type: statement, verbs: [{verb: go jogging, tense: present simple}]}]}
- {text: "Let me know the results.", why: "let governs a secondary verb",
   s: [{type: imperative, verbs: [{verb: let, secondary: [{verb: know}]}]}]}
- {text: "let me try", why: "sloppy: let with a bare secondary verb",
   s: [{type: imperative, verbs: [{verb: let, secondary: [{verb: try}]}]}]}
- {text: "Help me carry the suitcase.", why: "help governs a secondary verb with its own object",
   s: [{type: imperative, verbs: [{verb: help, secondary: [{verb: carry, direct_objects: ["the suitcase"]}]}]}]}
- {text: "help her find the station", why: "sloppy: help + pronoun + secondary verb",
   s: [{type: imperative, verbs: [{verb: help, secondary: [{verb: find, direct_objects: ["the station"]}]}]}]}
- {text: "The clown made the children laugh.", why: "make governs a secondary verb",
   s: [{type: statement, subject: ["the clown"], verbs: [{verb: make, tense: past simple, secondary: [{verb: laugh}]}]}]}
- {text: "did you find out the truth", why: "sloppy: phrasal verb in an unmarked question",
   s: [{type: yes_no_question, verbs: [{verb: find out, tense: past simple, direct_objects: ["the truth"]}]}]}
- {text: "Please calm down.", why: "calm down after please",
   s: [{type: imperative, verbs: [{verb: calm down}]}]}
