suite: phenomena-resolution
description: >
  Nominal group resolution (thesis 5.2, algorithms 5.2.1-5.2.3): pronouns,
  demonstratives, "other", "one", proper nouns, compound nouns, adjectives by
  category, possessives, relative clauses, perspective filters (visibility,
  focus, history), and unknown words.
speaker: human
cases:
  - id: adjective-colour-resolves
    source: thesis figure 5.4
    kb:
      human: [banana_01 rdf:type Banana, banana_01 hasColor yellow]
    turns:
      - say: The yellow banana is big!
        expect:
          statements: [banana_01 hasSize big]

  - id: me-is-the-speaker
    source: thesis figure 5.5
    kb:
      human: [banana_01 rdf:type Banana, banana_01 hasColor yellow]
    turns:
      - say: Give me the banana.
        expect:
          statements: ['human desires ?s', '?s rdf:type Give', '?s performedBy myself', '?s actsOnObject banana_01', '?s receivedBy human']
          reply: give you the banana

  - id: you-is-the-robot
    kb:
      human: [bottle_1 rdf:type Bottle]
    turns:
      - say: Do you see the bottle?
        before:
          add: {myself: [myself sees bottle_1]}
        expect:
          answer: "yes"

  - id: other-speaker-name
    speaker: tom
    kb:
      tom: [cup_1 rdf:type Cup]
    turns:
      - say: Give me the cup
        expect:
          statements: ['tom desires ?s', '?s receivedBy tom', '?s actsOnObject cup_1']

  - id: it-is-the-last-topic
    kb:
      human: [bottle_1 rdf:type Bottle, table_1 rdf:type Table]
    turns:
      - say: The bottle is on the table.
        expect:
          statements: [bottle_1 isOn table_1]
      - say: Give it to me.
        expect:
          statements: ['?s rdf:type Give', '?s actsOnObject bottle_1', '?s receivedBy human']

  - id: it-after-a-question
    source: thesis 5.3.2 anaphora "give me the banana, I like it"
    kb:
      human: [banana_01 rdf:type Banana]
    turns:
      - say: Give me the banana, I like it.
        expect:
          statements: ['?s actsOnObject banana_01', human likes banana_01]

  - id: it-without-history
    kb:
      human: [bottle_1 rdf:type Bottle]
    turns:
      - say: Give it to me.
        expect:
          understood: false
          reply: not sure what

  - id: this-is-what-the-speaker-points-at
    source: thesis 5.1.1 "give me this bowl"
    kb:
      human: [bowl_1 rdf:type Bowl, bowl_2 rdf:type Bowl, human pointsAt bowl_2]
    turns:
      - say: Robi, give me this bowl.
        expect:
          statements: ['?s actsOnObject bowl_2']
          absent: ['?s actsOnObject bowl_1']

  - id: this-is-what-the-speaker-focuses-on
    kb:
      human: [bowl_1 rdf:type Bowl, bowl_2 rdf:type Bowl, human focusesOn bowl_1]
    turns:
      - say: give me this bowl
        expect:
          statements: ['?s actsOnObject bowl_1']

  - id: demonstrative-pronoun-alone
    kb:
      human: [banana_01 rdf:type Banana, human pointsAt banana_01]
    turns:
      - say: What is this?
        expect:
          answer: [Banana]
          reply: banana

  - id: other-tape
    source: thesis 6.2.3, algorithm 5.2.3
    kb:
      human:
        - videoTape1 rdf:type VideoTape
        - videoTape1 isOn table
        - videoTape2 rdf:type VideoTape
        - videoTape2 isIn cardBoardBox
        - cardBoardBox rdf:type CardBoardBox
    turns:
      - say: Where is the video tape in the box?
        expect:
          answer: [cardBoardBox]
      - say: And where is the other tape?
        expect:
          answer: [table]
          reply: other tape is on the table

  - id: other-without-other
    kb:
      human: [videoTape1 rdf:type VideoTape]
    turns:
      - say: where is the video tape?
      - say: where is the other video tape?
        expect:
          understood: false
          reply: other

  - id: green-one-substitutes-the-noun
    kb:
      human:
        - bottle_1 rdf:type Bottle
        - bottle_1 hasColor green
        - bottle_2 rdf:type Bottle
        - bottle_2 hasColor blue
        - cup_1 rdf:type Cup
        - cup_1 hasColor green
    turns:
      - say: What colour is the cup?
        expect:
          answer: [green]
      - say: Where is the blue bottle?
      - say: Give me the green one.
        expect:
          statements: ['?s actsOnObject bottle_1']

  - id: proper-noun-by-label
    kb:
      human: [videoTape2 rdf:type VideoTape, 'videoTape2 rdfs:label "Jido-E"', videoTape2 isIn cardBoardBox]
    turns:
      - say: Where is Jido-E?
        expect:
          answer: [cardBoardBox]

  - id: proper-noun-by-id
    kb:
      human: [toto rdf:type Robot]
    turns:
      - say: Go to Toto
        expect:
          statements: ['?s rdf:type Go', '?s hasGoal toto', 'human desires ?s']

  - id: unknown-proper-noun
    turns:
      - say: Give me Zorglub.
        expect:
          understood: false
          reply: don't know

  - id: compound-noun
    kb:
      human: [videoTape1 rdf:type VideoTape]
    turns:
      - say: give me the video tape
        expect:
          statements: ['?s actsOnObject videoTape1']

  - id: plural-and-case-insensitive-noun
    kb:
      human: [banana_01 rdf:type Banana, banana_02 rdf:type Banana, banana_01 isOn table_1, banana_02 isOn table_1, table_1 rdf:type Table]
    turns:
      - say: How many BANANAS are on the table?
        expect:
          answer: [banana_01, banana_02]
          reply: two bananas

  - id: size-adjective
    kb:
      human: [box_1 rdf:type Box, box_1 hasSize big, box_2 rdf:type Box, box_2 hasSize small]
    turns:
      - say: give me the small box
        expect:
          statements: ['?s actsOnObject box_2']

  - id: unknown-adjective-is-a-feature
    kb:
      human: [cup_1 rdf:type Cup, cup_1 hasFeature dirty, cup_2 rdf:type Cup]
    turns:
      - say: Clean the dirty cup.
        expect:
          statements: ['?s rdf:type Clean', '?s actsOnObject cup_1']

  - id: possessive-my
    kb:
      human: [bottle_1 rdf:type Bottle, bottle_2 rdf:type Bottle, bottle_2 belongsTo human]
    turns:
      - say: give me my bottle
        expect:
          statements: ['?s actsOnObject bottle_2']

  - id: relative-clause
    kb:
      human: [tape_1 rdf:type VideoTape, tape_1 isOn table_1, tape_2 rdf:type VideoTape, tape_2 isIn box_1, table_1 rdf:type Table, box_1 rdf:type Box]
    turns:
      - say: Give me the tape that is on the table.
        expect:
          statements: ['?s actsOnObject tape_1']

  - id: reduced-relative
    kb:
      human: [tape_1 rdf:type VideoTape, tape_1 isOn table_1, tape_2 rdf:type VideoTape, tape_2 isIn box_1, table_1 rdf:type Table, box_1 rdf:type Box]
    turns:
      - say: give me the tape in the box
        expect:
          statements: ['?s actsOnObject tape_2']

  - id: visible-to-the-speaker
    source: thesis 6.2.3 implicit disambiguation (table 6.3)
    speaker: tom
    kb:
      tom: [videoTape1 rdf:type VideoTape, videoTape1 isVisible true, videoTape2 rdf:type VideoTape, videoTape2 isVisible false]
    turns:
      - say: Jido, can you give me the video tape?
        expect:
          statements: ['tom desires ?s', '?s actsOnObject videoTape1']
          absent: ['?s actsOnObject videoTape2']

  - id: seen-by-the-speaker
    kb:
      human: [cup_1 rdf:type Cup, cup_2 rdf:type Cup, human sees cup_2]
    turns:
      - say: give me the cup
        expect:
          statements: ['?s actsOnObject cup_2']

  - id: just-mentioned
    kb:
      human: [cup_1 rdf:type Cup, cup_1 hasColor red, cup_2 rdf:type Cup, cup_2 hasColor blue]
    turns:
      - say: what colour is the cup?
        clarify:
          - question: ^Which cup\? Give me more information\.$
            answer: the blue one
        expect:
          answer: [blue]
      - say: give me the cup
        expect:
          statements: ['?s actsOnObject cup_2']

  - id: unknown-noun
    turns:
      - say: give me the zorglub
        expect:
          understood: false
          reply: I don't know what a zorglub is

  - id: unknown-noun-in-statement
    kb:
      human: [bottle_1 rdf:type Bottle]
    turns:
      - say: the bottle is a flibbertigibbet
        expect:
          understood: false
          reply: don't know what a flibbertigibbet is

  - id: nothing-matches
    kb:
      human: [bottle_1 rdf:type Bottle, bottle_1 hasColor blue]
    turns:
      - say: give me the red bottle
        expect:
          understood: false
          reply: red bottle

  - id: quantifier-number
    kb:
      human: [cup_1 rdf:type Cup, cup_2 rdf:type Cup, cup_3 rdf:type Cup, human sees cup_2, human sees cup_3]
    turns:
      - say: give me two cups
        expect:
          statements: ['?s actsOnObject cup_2', '?s actsOnObject cup_3']
          absent: ['* actsOnObject cup_1']

  - id: quantifier-too-many
    kb:
      human: [cup_1 rdf:type Cup]
    turns:
      - say: give me three cups
        expect:
          understood: false
          reply: only know one cup

  - id: its-possessive
    kb:
      human: [box_1 rdf:type Box, box_1 hasColor red, lid_1 rdf:type PhysicalObject]
    turns:
      - say: where is the box?
      - say: what is its colour?
        expect:
          answer: [red]
          reply: red

  - id: coordinated-groups
    kb:
      human: [banana_01 rdf:type Banana, cup_1 rdf:type Cup, table_1 rdf:type Table]
    turns:
      - say: the banana and the cup are on the table
        expect:
          statements: [banana_01 isOn table_1, cup_1 isOn table_1]

  - id: them-is-the-last-plural-group
    kb:
      human: [cup_1 rdf:type Cup, cup_1 hasColor red, cup_2 rdf:type Cup, cup_2 hasColor red, table_1 rdf:type Table]
    turns:
      - say: give me all the red cups
      - say: put them on the table
        expect:
          statements: ['?s rdf:type Put', '?s actsOnObject cup_1', '?s actsOnObject cup_2', '?s receivedBy table_1']

  - id: multi-word-name
    source: thesis 6.2.3 (tapes named by the users)
    kb:
      human: [tape_1 rdf:type VideoTape, 'tape_1 rdfs:label "Lord of the Robots"', box_1 rdf:type CardBoardBox]
    turns:
      - say: put Lord of the Robots in the box
        expect:
          statements: ['?s rdf:type Put', '?s actsOnObject tape_1', '?s receivedBy box_1']
          absent: ['?s involves *']

  - id: multi-word-name-typed-in-lower-case
    source: thesis 6.2.3 (tapes named by the users); the parser splits "lord" + "of the robots"
    kb:
      human: [tape_1 rdf:type VideoTape, 'tape_1 rdfs:label "Lord of the Robots"', tape_2 rdf:type VideoTape, box_1 rdf:type CardBoardBox, robot_1 rdf:type Robot]
    turns:
      - say: put lord of the robots in the box
        expect:
          statements: ['?s rdf:type Put', '?s actsOnObject tape_1', '?s receivedBy box_1']
          absent: ['?s actsOnObject tape_2']

  - id: article-alone-is-asked-about
    source: "\"give me the\": a group without noun, adjective or complement constrains nothing"
    kb:
      human: [cup_1 rdf:type Cup, cup_2 rdf:type Cup, tape_1 rdf:type VideoTape]
    turns:
      - say: give me the
        expect:
          understood: false
          reply: '^Give you what\?$'
