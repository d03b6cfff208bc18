suite: phenomena-information
description: >
  Statements of information become facts in the speaker's model and, when
  consistent, the robot's (thesis 5.3.1): features by adjective category,
  locations, class membership, subclass learning, "there is", "learn that",
  possessive pronouns, relations, negations and inconsistent facts.
speaker: human
cases:
  - id: colour-adjective-statement
    kb:
      human: [car_1 rdf:type Cup]
    turns:
      - say: The cup is red.
        expect:
          statements: [car_1 hasColor red]
          holds: {myself: [car_1 hasColor red]}

  - id: unknown-adjective-is-hasFeature
    source: thesis 5.3.1 "the sight is beautiful"
    kb:
      human: [cup_1 rdf:type Cup]
    turns:
      - say: the cup is dirty
        expect:
          statements: [cup_1 hasFeature dirty]

  - id: location-on
    kb:
      human: [bottle_1 rdf:type Bottle, table_1 rdf:type Table]
    turns:
      - say: The bottle is on the table.
        expect:
          statements: [bottle_1 isOn table_1]
          holds: {human: [bottle_1 isAt table_1]}

  - id: location-next-to
    kb:
      human: [bottle_1 rdf:type Bottle, table_1 rdf:type Table]
    turns:
      - say: the bottle is next to the table
        expect:
          statements: [bottle_1 isNextTo table_1]

  - id: location-in-sloppy
    kb:
      human: [tape_1 rdf:type VideoTape, box_1 rdf:type CardBoardBox]
    turns:
      - say: the tape is in the cardboard box
        expect:
          statements: [tape_1 isIn box_1]

  - id: is-a-type
    kb:
      human: [toto rdf:type Agent]
    turns:
      - say: Toto is a robot.
        expect:
          statements: [toto rdf:type Robot]

  - id: subclass-learning
    source: thesis 3.2.3, 6.2.2 Odd One Out
    turns:
      - say: Bananas are fruits.
        expect:
          statements: [Banana rdfs:subClassOf Fruit]

  - id: subclass-of-a-new-class
    turns:
      - say: Cats are animals.
        expect:
          statements: [Cat rdfs:subClassOf Animal]
          holds: {human: [Cat rdfs:subClassOf Animal]}

  - id: learn-that-this-is
    source: thesis 5.3.3 "Learn that this is a banana" while pointing
    kb:
      human: [obj_42 rdf:type PhysicalObject, human pointsAt obj_42]
    turns:
      - say: Learn that this is a banana.
        expect:
          statements: [obj_42 rdf:type Banana]

  - id: learn-creates-individuals
    source: thesis 5.3.3 "Learn that..." creates new concepts
    turns:
      - say: Learn that the zorglub is on the table.
        before:
          add: {human: [table_1 rdf:type Table]}
        expect:
          statements: ['?z rdf:type Zorglub', '?z isOn table_1']

  - id: there-is-a-new-object
    kb:
      human: [table_1 rdf:type Table]
    turns:
      - say: there is a cup on the table
        expect:
          statements: ['?c rdf:type Cup', '?c isOn table_1']
      - say: give it to me
        expect:
          statements: ['?s actsOnObject ?c', '?s rdf:type Give']

  - id: possessive-pronoun
    kb:
      human: [tape_1 rdf:type VideoTape]
    turns:
      - say: the tape is mine
        expect:
          statements: [tape_1 belongsTo human]

  - id: relation-verb-statement
    kb:
      human: [bottle_1 rdf:type Bottle]
    turns:
      - say: I see the bottle.
        expect:
          statements: [human sees bottle_1]

  - id: negation-retracts
    kb:
      all: [bottle_1 rdf:type Bottle, table_1 rdf:type Table, bottle_1 isOn table_1]
    turns:
      - say: the bottle is not on the table
        expect:
          removed: [bottle_1 isOn table_1]
          absent: [bottle_1 isOn table_1]

  - id: negation-of-unknown-fact
    kb:
      human: [bottle_1 rdf:type Bottle, table_1 rdf:type Table]
    turns:
      - say: The bottle isn't on the table.
        expect:
          absent: [bottle_1 isOn table_1]
          reply: didn't think so

  - id: inconsistent-colour
    source: thesis 6.2.2 Odd One Out (two colours at once rejected)
    kb:
      all: [car_1 rdf:type Cup, car_1 hasColor red]
    turns:
      - say: the cup is blue
        expect:
          understood: false
          reply: already red

  - id: inconsistent-type
    kb:
      all: [banana_01 rdf:type Banana]
    turns:
      - say: the banana is a table
        expect:
          understood: false
          reply: can't be a table

  - id: past-event
    kb:
      human: [bottle_1 rdf:type Bottle]
    turns:
      - say: I gave you the bottle.
        expect:
          statements: ['?e rdf:type Give', '?e performedBy human', '?e actsOnObject bottle_1', '?e receivedBy myself']

  - id: statement-about-the-robot
    kb:
      human: [cup_1 rdf:type Cup]
    turns:
      - say: you have the cup
        expect:
          statements: [myself hasInHand cup_1]

  - id: a-cat-is-an-animal
    turns:
      - say: A kitten is an animal.
        expect:
          statements: [Kitten rdfs:subClassOf Animal]

  - id: learnt-class-is-usable-at-once
    kb:
      human: [obj_7 rdf:type Teapot]
    turns:
      - say: give me the gadget
        expect:
          understood: false
          reply: don't know what a gadget is
      - say: gadgets are artifacts
        expect:
          statements: [Gadget rdfs:subClassOf Artifact]
      - say: learn that this is a gadget
        before:
          add: {human: [human pointsAt obj_7]}
        expect:
          statements: [obj_7 rdf:type Gadget]
      - say: give me the gadget
        expect:
          statements: ['?s actsOnObject obj_7']

  - id: there-are-two
    kb:
      human: [table_1 rdf:type Table]
    turns:
      - say: there are two cups on the table
        expect:
          statements: ['?a rdf:type Cup', '?a isOn table_1', '?b rdf:type Cup', '?b isOn table_1']
      - say: how many cups are on the table?
        expect:
          reply: two cups
