# Several indirect complements on one verb, time phrases (not direct objects), compound nouns.
# Compound nouns are checked only through the group string "det adjectives noun", written
# whole ("the tennis ball"); the noun field itself (head "ball" vs "tennis ball") is not checked.
- {text: "Carry the lamp from the bedroom to the hall.", why: "from and to complements on one verb",
   s: [{type: imperative, verbs: [{verb: carry, direct_objects: ["the lamp"],
        indirect: [{prep: "from", groups: ["the bedroom"]}, {prep: "to", groups: ["the hall"]}]}]}]}
- {text: "Move the shoe rack from the hallway to the attic.", why: "compound object and two complements",
   s: [{type: imperative, verbs: [{verb: move, direct_objects: ["the shoe rack"],
        indirect: [{prep: "from", groups: ["the hallway"]}, {prep: "to", groups: ["the attic"]}]}]}]}
- {text: "I will go to the bank at midday.", why: "place then time complement",
   s: [{type: statement, verbs: [{verb: go, tense: future simple, direct_objects: [],
        indirect: [{prep: "to", groups: ["the bank"]}, {prep: "at", groups: ["midday"]}]}]}]}
- {text: "Omar went to the gym with her.", why: "to-complement then with + pronoun",
   s: [{type: statement, subject: ["Omar"], verbs: [{verb: go, tense: past simple,
        indirect: [{prep: "to", groups: ["the gym"]}, {prep: "with", groups: ["her"]}]}]}]}
- {text: "Walk with me to the pharmacy.", why: "with-complement before a to-complement",
   s: [{type: imperative, verbs: [{verb: walk,
        indirect: [{prep: "with", groups: ["me"]}, {prep: "to", groups: ["the pharmacy"]}]}]}]}
- {text: "Stay here for a minute.", why: "for a minute is a complement, here an adverb",
   s: [{type: imperative, verbs: [{verb: stay, direct_objects: [],
        indirect: [{prep: "for", groups: ["a minute"]}]}]}]}
- {text: "The surgeon talked with the family for an hour.", why: "with and for complements",
   s: [{type: statement, subject: ["the surgeon"], verbs: [{verb: talk, tense: past simple,
        indirect: [{prep: "with", groups: ["the family"]}, {prep: "for", groups: ["an hour"]}]}]}]}
- {text: "They laughed at the same time.", why: "at the same time: adjective same inside the complement",
   s: [{type: statement, verbs: [{verb: laugh, tense: past simple,
        indirect: [{prep: "at", groups: ["the same time"]}]}]}]}
- {text: "The kids built the hut on their own.", why: "on their own is a complement, not an object",
   s: [{type: statement, verbs: [{verb: build, tense: past simple, direct_objects: ["the hut"],
        indirect: [{prep: "on"}]}]}]}
- {text: "Send the report to Dana before Friday.", why: "to-complement and before + day name",
   s: [{type: imperative, verbs: [{verb: send, direct_objects: ["the report"],
        indirect: [{prep: "to", groups: ["Dana"]}, {prep: "before", groups: ["Friday"]}]}]}]}
- {text: "The meeting starts at 8 pm.", why: "clock time is adverbial, not a direct object",
   s: [{type: statement, subject: ["the meeting"], verbs: [{verb: start, tense: present simple, direct_objects: []}]}]}
- {text: "We will visit the castle tomorrow evening.", why: "tomorrow evening is not a second direct object",
   s: [{type: statement, verbs: [{verb: visit, tense: future simple, direct_objects: ["the castle"]}]}]}
- {text: "Karim repaired the printer ten days ago.", why: "ten days ago is time, not an object",
   s: [{type: statement, subject: ["Karim"], verbs: [{verb: repair, tense: past simple, direct_objects: ["the printer"]}]}]}
- {text: "Lucia moved to Rome three years ago.", why: "ago phrase is not a direct object",
   s: [{type: statement, subject: ["Lucia"], verbs: [{verb: move, tense: past simple, direct_objects: []}]}]}
- {text: "i saw the dentist this afternoon", why: "sloppy: this afternoon is time, not a second object",
   s: [{type: statement, verbs: [{verb: see, tense: past simple, direct_objects: ["the dentist"]}]}]}
- {text: "i met her at the station yesterday", why: "sloppy: pronoun object, place complement, time adverb",
   s: [{type: statement, verbs: [{verb: meet, tense: past simple, direct_objects: ["her"],
        indirect: [{prep: "at", groups: ["the station"]}]}]}]}
- {text: "put the tennis ball in the basket", why: "sloppy: compound noun object kept whole",
   s: [{type: imperative, verbs: [{verb: put, direct_objects: ["the tennis ball"],
        indirect: [{prep: "in", groups: ["the basket"]}]}]}]}
- {text: "Dry the wine glass with a paper tissue.", why: "compound nouns in object and complement",
   s: [{type: imperative, verbs: [{verb: dry, direct_objects: ["the wine glass"],
        indirect: [{prep: "with", groups: ["a paper tissue"]}]}]}]}
- {text: "Leave the car key next to the front gate.", why: "compound noun and multi-word preposition next to",
   s: [{type: imperative, verbs: [{verb: leave, direct_objects: ["the car key"],
        indirect: [{prep: "next to", groups: ["the front gate"]}]}]}]}
- {text: "the bus stop is in front of the school", why: "sloppy: compound subject, in front of",
   s: [{type: statement, subject: ["the bus stop"], verbs: [{verb: be,
        indirect: [{prep: "in front of", groups: ["the school"]}]}]}]}
- {text: "The phone charger is under the sofa.", why: "compound subject, under-complement",
   s: [{type: statement, subject: ["the phone charger"], verbs: [{verb: be,
        indirect: [{prep: "under", groups: ["the sofa"]}]}]}]}
- {text: "The cat jumped onto the dining table.", why: "compound noun inside a complement",
   s: [{type: statement, subject: ["the cat"], verbs: [{verb: jump, tense: past simple,
        indirect: [{prep: "onto", groups: ["the dining table"]}]}]}]}
- {text: "The fire alarm rang at midnight.", why: "compound subject, time complement",
   s: [{type: statement, subject: ["the fire alarm"], verbs: [{verb: ring, tense: past simple,
        indirect: [{prep: "at", groups: ["midnight"]}]}]}]}
- {text: "give the water bottle to the runner", why: "sloppy: compound object and to-complement",
   s: [{type: imperative, verbs: [{verb: give, direct_objects: ["the water bottle"],
        indirect: [{prep: "to", groups: ["the runner"]}]}]}]}
- {text: "The book of my brother is on the table.", why: "of-complement of the noun, not of the verb",
   s: [{type: statement, subject: [{det: the, noun: book, complements: ["my brother"]}],
        verbs: [{verb: be, indirect: [{prep: "on", groups: ["the table"]}]}]}]}
- {text: "Kim's bag is heavy.", why: "possessor as noun complement",
   s: [{type: statement, subject: [{noun: bag, complements: ["Kim"]}], verbs: [{verb: be}]}]}
