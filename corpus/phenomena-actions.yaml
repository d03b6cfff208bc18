suite: phenomena-actions
description: >
  Orders and desires become `speaker desires ?sit` situations with thematic
  roles from the action library (thesis 5.3.2, table 5.1): synonyms, roles by
  position and preposition, polite forms, goal verbs, range checks, unknown
  verbs, and no desire leaking into the next turn.
speaker: human
kb:
  human:
    - banana_01 rdf:type Banana
    - table_1 rdf:type Table
    - tape_1 rdf:type VideoTape
    - tape_1 isOn table_1
    - box_1 rdf:type CardBoardBox
cases:
  - id: give-figure-5-5
    source: thesis figure 5.5
    turns:
      - say: Give me the banana.
        expect:
          statements: ['human desires ?s', '?s performedBy myself', '?s actsOnObject banana_01', '?s receivedBy human', '?s rdf:type Give']
          reply: ^Alright, I'll give you the banana\.$

  - id: synonym-pick
    turns:
      - say: pick the tape
        expect:
          statements: ['?s rdf:type Get', '?s actsOnObject tape_1']

  - id: synonym-take
    turns:
      - say: Take the banana
        expect:
          statements: ['?s rdf:type Get', '?s actsOnObject banana_01']

  - id: put-on-with-recipient
    turns:
      - say: put the tape in the box
        expect:
          statements: ['?s rdf:type Put', '?s actsOnObject tape_1', '?s receivedBy box_1']
          reply: ^Alright, I'll put the tape in the box\.$

  - id: place-synonym
    turns:
      - say: place the banana on the table
        expect:
          statements: ['?s rdf:type Put', '?s receivedBy table_1']

  - id: move-to-goal
    turns:
      - say: move the box next to the table
        expect:
          statements: ['?s rdf:type Move', '?s actsOnObject box_1', '?s hasGoal table_1']

  - id: show-me
    turns:
      - say: show me the tape
        expect:
          statements: ['?s rdf:type Show', '?s actsOnObject tape_1', '?s receivedBy human']

  - id: hide
    turns:
      - say: hide the banana
        expect:
          statements: ['?s rdf:type Hide', '?s actsOnObject banana_01']

  - id: look-at-roboscopie
    source: thesis 6.2.4 Roboscopie "look at this phone"
    kb:
      human: [RED_PHONE rdf:type Phone, human focusesOn RED_PHONE, phone_2 rdf:type Phone]
    turns:
      - say: Look at this phone!
        expect:
          statements: ['human desires ?s', '?s rdf:type Look', '?s receivedBy RED_PHONE']

  - id: bring
    turns:
      - say: bring me the tape
        expect:
          statements: ['?s rdf:type Bring', '?s actsOnObject tape_1', '?s receivedBy human']

  - id: point-at
    turns:
      - say: point at the box
        expect:
          statements: ['?s rdf:type Point', '?s hasGoal box_1']

  - id: follow-me
    turns:
      - say: follow me
        expect:
          statements: ['?s rdf:type Follow', '?s actsOnObject human']

  - id: stop
    source: thesis 6.2.4 Roboscopie "Stop!"
    turns:
      - say: Stop!
        expect:
          statements: ['human desires ?s', '?s rdf:type Stop', '?s performedBy myself']

  - id: open-and-close
    turns:
      - say: open the box. close the box.
        expect:
          statements: ['?a rdf:type Open', '?a actsOnObject box_1', '?b rdf:type Close', '?b actsOnObject box_1']

  - id: clean-the-table
    source: thesis 6.2.3 "Cleaning the table"
    turns:
      - say: clean the table
        expect:
          statements: ['?s rdf:type Clean', '?s actsOnObject table_1']

  - id: throw-in
    turns:
      - say: throw the banana in the box
        expect:
          statements: ['?s rdf:type Throw', '?s actsOnObject banana_01', '?s hasGoal box_1']

  - id: help-me
    turns:
      - say: help me
        expect:
          statements: ['?s rdf:type Help', '?s receivedBy human']

  - id: can-you-polite
    source: thesis 6.2.3 "Jido, can you give me the video tape"
    turns:
      - say: Jido, can you give me the video tape?
        expect:
          statements: ['human desires ?s', '?s rdf:type Give', '?s actsOnObject tape_1']

  - id: please
    turns:
      - say: please give me the banana
        expect:
          statements: ['human desires ?s', '?s rdf:type Give', '?s actsOnObject banana_01']

  - id: i-want-you-to
    turns:
      - say: I want you to take the tape.
        expect:
          statements: ['human desires ?s', '?s rdf:type Get', '?s performedBy myself', '?s actsOnObject tape_1']

  - id: i-would-like
    source: thesis 6.2.3 Aperitif Time
    kb:
      human: [juice_1 rdf:type OrangeJuice]
    turns:
      - say: I'd like the juice.
        expect:
          statements: ['human desires ?s', '?s actsOnObject juice_1', '?s receivedBy human']

  - id: i-need
    turns:
      - say: I need the tape
        expect:
          statements: ['human desires ?s', '?s actsOnObject tape_1']

  - id: go-to-toto-works
    source: known failure of the original Dialogs ("Go to Toto" produced nothing)
    kb:
      human: [toto rdf:type Robot]
    turns:
      - say: Go to Toto
        expect:
          statements: ['human desires ?s', '?s rdf:type Go', '?s hasGoal toto', '?s performedBy myself']
      - say: I want you to go to Toto.
        expect:
          statements: ['human desires ?s', '?s rdf:type Go', '?s hasGoal toto']

  - id: no-desire-leak
    source: known failure of the original Dialogs (a desire leaked into the next turn)
    turns:
      - say: give me the banana
        expect:
          statements: ['?s actsOnObject banana_01']
      - say: the tape is on the table
        expect:
          absent: ['* desires *', '* actsOnObject banana_01']
      - say: take the tape
        expect:
          statements: ['?s actsOnObject tape_1']
          absent: ['* actsOnObject banana_01', '* rdf:type Give']

  - id: range-check-refuses
    source: "table 5.1 ranges (open world: refused only when incompatible)"
    turns:
      - say: give me the table
        expect:
          understood: false
          reply: "I can't give you the table: tables are furniture, not graspable objects"

  - id: range-open-world
    description: an object of unknown kind is not refused
    kb:
      human: [thing_7 rdfs:label "the gizmo"]
    turns:
      - say: give me thing_7
        expect:
          statements: ['?s actsOnObject thing_7']

  - id: unknown-verb-still-represented
    description: a verb the library does not know keeps its own class; its direct object is the theme
      (actsOnObject, thesis 5.3.2), which involves it (actsOnObject is a sub-property of involves)
    turns:
      - say: kick the box
        expect:
          statements: ['human desires ?s', '?s rdf:type Kick', '?s actsOnObject box_1', '?s performedBy myself']
          holds: {myself: ['?s involves box_1', '?s rdf:type Kick']}

  - id: negative-order
    turns:
      - say: don't give me the banana
        expect:
          absent: ['* desires *']
          reply: won't give you the banana

  - id: two-orders-in-one-input
    turns:
      - say: take the tape and give me the banana
        expect:
          statements: ['?a rdf:type Get', '?a actsOnObject tape_1', '?b rdf:type Give', '?b actsOnObject banana_01']

  - id: all-the-objects
    source: thesis 3.2.3 "Give me all red objects"
    kb:
      human: [cup_1 rdf:type Cup, cup_1 hasColor red, cup_2 rdf:type Cup, cup_2 hasColor red, cup_3 rdf:type Cup, cup_3 hasColor blue]
    turns:
      - say: give me all the red cups
        expect:
          statements: ['?s actsOnObject cup_1', '?s actsOnObject cup_2']
          absent: ['* actsOnObject cup_3']

  - id: it-within-the-sentence
    source: thesis 6.2.3 Clean the table ("you take the black video tape and you throw it in the trashbin")
    kb:
      human: [bin_1 rdf:type TrashBin]
    turns:
      - say: take the tape and throw it in the bin
        expect:
          statements: ['?a rdf:type Get', '?a actsOnObject tape_1', '?b rdf:type Throw', '?b actsOnObject tape_1', '?b hasGoal bin_1']

  - id: remember-that-i-want
    source: thesis figure 5.3
    turns:
      - say: remember that I want you to give me the banana
        expect:
          statements: ['human desires ?s', '?s rdf:type Give', '?s actsOnObject banana_01', '?s receivedBy human']

  - id: order-without-object
    turns:
      - say: give
        expect:
          understood: false
          reply: What do you want me to give

  - id: elliptic-order-with-please
    turns:
      - say: the banana please
        expect:
          statements: ['human desires ?s', '?s rdf:type Give', '?s actsOnObject banana_01', '?s receivedBy human']

  - id: can-i-have
    turns:
      - say: can I have the tape?
        expect:
          statements: ['human desires ?s', '?s rdf:type Give', '?s actsOnObject tape_1', '?s receivedBy human']

  - id: source-narrows-the-theme
    description: the tape in the box, even if another tape is in view
    kb:
      human: [tape_2 rdf:type VideoTape, tape_2 isIn box_1, tape_1 isVisible true]
    turns:
      - say: take the tape from the box
        expect:
          statements: ['?s rdf:type Get', '?s actsOnObject tape_2', '?s hasSource box_1']

  - id: topicalised-order
    description: "sloppy order with the object first: the cup, put it ..."
    turns:
      - say: the banana, put it in the box
        expect:
          statements: ['human desires ?s', '?s rdf:type Put', '?s actsOnObject banana_01', '?s receivedBy box_1']
