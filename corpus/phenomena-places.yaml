suite: phenomena-places
description: >
  Relational nouns for places (issue 10): "on my left", "to your right", "in front of the sofa",
  "behind me", "at the back of the shelf", "on Tom's left" name what stands in isLeftOf /
  isRightOf / isFrontOf / isBehind to the anchor (the speaker when none is said); the scene's
  place individual there when it has one ("X isAt P"), else the relation itself; questions,
  relatives and orders read them the same way. A living-room scene of the common-sense ontology.
kb:
  all:
    - myself rdfs:label "Jido"
    - tom rdf:type Human
    - tom rdfs:label "Tom"
    - sofa_1 rdf:type Sofa
    - shelf_1 rdf:type Shelf
    - table_1 rdf:type Table
cases:
  - id: to-my-left-no-place
    kb:
      all: [lamp_1 rdf:type Lamp]
    turns:
      - say: the lamp is to my left
        expect:
          statements: [lamp_1 isLeftOf human]

  - id: on-your-right-no-place
    kb:
      all: [book_1 rdf:type Book]
    turns:
      - say: The book is on your right.
        expect:
          statements: [book_1 isRightOf myself]
          absent: [book_1 isOn myself]

  - id: on-names-left
    kb:
      all: [book_1 rdf:type Book]
    turns:
      - say: the book is on Tom's left
        expect:
          statements: [book_1 isLeftOf tom]

  - id: on-his-right
    kb:
      all: [cup_1 rdf:type Cup]
    turns:
      - say: Tom is tired
      - say: the cup is on his right
        expect:
          statements: [cup_1 isRightOf tom]

  - id: in-front-of-furniture
    kb:
      all: [chair_1 rdf:type Chair]
    turns:
      - say: The chair is in front of the table.
        expect:
          statements: [chair_1 isFrontOf table_1]

  - id: at-the-back-of-with-place
    kb:
      all: [box_1 rdf:type Box, spot_1 rdf:type Location, spot_1 isBehind shelf_1,
            spot_2 rdf:type Location, spot_2 isFrontOf shelf_1]
    turns:
      - say: the box is at the back of the shelf
        expect:
          statements: [box_1 isAt spot_1]
          absent: [box_1 isAt spot_2]

  - id: behind-with-place
    kb:
      all: [box_1 rdf:type Box, spot_1 rdf:type Location, spot_1 isBehind sofa_1]
    turns:
      - say: The box is behind the sofa.
        expect:
          statements: [box_1 isAt spot_1]

  - id: a-thing-behind-is-no-place
    description: an object behind the anchor is not a place to be put at
    kb:
      all: [box_1 rdf:type Box, lamp_1 rdf:type Lamp, lamp_1 isBehind sofa_1]
    turns:
      - say: The box is behind the sofa.
        expect:
          statements: [box_1 isBehind sofa_1]
          absent: [box_1 isAt lamp_1]

  - id: what-is-on-names-right
    kb:
      all: [cup_1 rdf:type Cup, cup_1 isRightOf tom, cup_2 rdf:type Cup, cup_2 isLeftOf tom]
    turns:
      - say: What is on Tom's right?
        expect:
          answer: [cup_1]

  - id: what-is-on-your-left-through-a-place
    description: the things at the place, not the place itself
    kb:
      all: [zone_1 rdf:type Location, zone_1 isLeftOf myself, book_1 rdf:type Book, book_1 isAt zone_1,
            cup_1 rdf:type Cup, cup_1 isLeftOf myself]
    turns:
      - say: what is on your left?
        expect:
          answer: [book_1, cup_1]

  - id: where-names-the-place
    kb:
      all: [zone_1 rdf:type Location, zone_1 isLeftOf human, book_1 rdf:type Book, book_1 isAt zone_1]
    turns:
      - say: Where is the book?
        expect:
          reply: your left
          absent: []

  - id: polar-through-a-place
    kb:
      all: [zone_1 rdf:type Location, zone_1 isRightOf myself, book_1 rdf:type Book, book_1 isAt zone_1]
    turns:
      - say: Is the book on your right?
        expect:
          answer: 'yes'

  - id: polar-opposite-side-answers-no
    kb:
      all: [lamp_1 rdf:type Lamp, lamp_1 isRightOf human]
    turns:
      - say: Is the lamp on my left?
        expect:
          answer: 'no'

  - id: polar-behind-versus-front
    kb:
      all: [chair_1 rdf:type Chair, chair_1 isFrontOf table_1]
    turns:
      - say: is the chair behind the table
        expect:
          answer: 'no'

  - id: told-then-asked
    kb:
      all: [lamp_1 rdf:type Lamp]
    turns:
      - say: The lamp is behind me.
        expect:
          statements: [lamp_1 isBehind human]
      - say: what is behind me?
        expect:
          answer: [lamp_1]
      - say: is the lamp in front of me?
        expect:
          answer: 'no'

  - id: relative-your-left-order
    kb:
      all: [book_1 rdf:type Book, book_1 isLeftOf myself, book_2 rdf:type Book, book_2 isRightOf myself]
    turns:
      - say: give me the book on your left
        expect:
          statements: ['?a rdf:type Give', '?a actsOnObject book_1']
          absent: ['* actsOnObject book_2']

  - id: relative-bare-right-subject
    kb:
      all: [bottle_1 rdf:type Bottle, bottle_1 isRightOf human, bottle_2 rdf:type Bottle, bottle_2 isLeftOf human]
    turns:
      - say: The bottle on the right is empty.
        expect:
          statements: [bottle_1 hasFeature empty]
          absent: [bottle_2 hasFeature empty]

  - id: relative-speaker-not-robot-perspective
    kb:
      all: [cup_1 rdf:type Cup, cup_1 isLeftOf myself, cup_1 isRightOf human,
            cup_2 rdf:type Cup, cup_2 isRightOf myself, cup_2 isLeftOf human]
    turns:
      - say: which cup is on the left?
        expect:
          answer: [cup_2]

  - id: relative-unknown-relation-falls-back
    description: when nothing is known to be on the left, the pointing decides (open world)
    kb:
      all: [cup_1 rdf:type Cup, cup_2 rdf:type Cup, human pointsAt cup_2]
    turns:
      - say: give me that cup on the left
        expect:
          statements: ['?a actsOnObject cup_2']

  - id: put-on-my-left-creates-the-place
    description: an order to a side the scene has no place for makes one, in the relation said
    kb:
      all: [cup_1 rdf:type Cup]
    turns:
      - say: put the cup on my left
        expect:
          statements: ['?a rdf:type Put', '?a actsOnObject cup_1', '?a receivedBy ?p', '?p isLeftOf human']
          reply: put the cup on your left

  - id: move-to-your-right-place
    kb:
      all: [box_1 rdf:type Box, zone_r rdf:type Location, zone_r isRightOf myself]
    turns:
      - say: Move the box to your right.
        expect:
          statements: ['?a rdf:type Move', '?a actsOnObject box_1', '?a hasGoal zone_r']

  - id: nothing-in-front-of-furniture
    kb:
      all: [cup_1 rdf:type Cup, cup_1 isOn table_1]
    turns:
      - say: What is in front of the table?
        expect:
          answer: []
          reply: in front of the table

  - id: nothing-at-your-back
    turns:
      - say: what is at your back
        expect:
          reply: '^(?!.*\ban? back\b).*my back'

  - id: nothing-on-names-left
    turns:
      - say: What is on Tom's left?
        expect:
          reply: "Tom's left"

  - id: sloppy-ur-left
    kb:
      all: [cup_1 rdf:type Cup, cup_1 isLeftOf myself]
    turns:
      - say: whats on ur left
        expect:
          answer: [cup_1]

  - id: thesis-names-still-read
    description: the thesis' leftOf (table 4.2) is the same relation as SPARK's isLeftOf
    kb:
      all: [cup_1 rdf:type Cup, cup_1 leftOf human]
    turns:
      - say: what is on my left?
        expect:
          answer: [cup_1]

  - id: left-side-of-furniture
    kb:
      all: [lamp_1 rdf:type Lamp]
    turns:
      - say: the lamp is on the left side of the sofa
        expect:
          statements: [lamp_1 isLeftOf sofa_1]
      - say: what is on the left hand side of the sofa?
        expect:
          answer: [lamp_1]
          reply: left hand side of the sofa

  - id: right-hand-side-of-the-speaker
    kb:
      all: [pen_1 rdf:type Pen, pen_1 isRightOf human, pen_2 rdf:type Pen, pen_2 isLeftOf human]
    turns:
      - say: give me the pen on the right-hand side
        expect:
          statements: ['?a actsOnObject pen_1']

  - id: bathroom-on-your-left
    kb:
      all:
      - Soap rdfs:subClassOf Artifact
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
      - soap_5 rdf:type Soap
    turns:
    - say: the soap is on your left
      expect:
        statements:
        - soap_5 isLeftOf myself
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)
  - id: bathroom-under-furniture
    kb:
      all:
      - Towel rdfs:subClassOf Artifact
      - Mirror rdfs:subClassOf Furniture
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
      - towel_10 rdf:type Towel
      - mirror_2 rdf:type Mirror
    turns:
    - say: the towel is under the mirror
      expect:
        statements:
        - towel_10 isBelow mirror_2
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)
  - id: bathroom-which-on-my-right-sloppy
    kb:
      all:
      - Brush rdfs:subClassOf Artifact
      - Toothbrush rdfs:subClassOf Brush
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
      - brush_5 rdf:type Toothbrush
      - brush_5 isRightOf human
      - brush_6 rdf:type Toothbrush
      - brush_6 isLeftOf human
    turns:
    - say: which toothbrush is on my right
      expect:
        answer:
        - brush_5
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)
  - id: bathroom-behind-you-place
    kb:
      all:
      - Shampoo rdfs:subClassOf Artifact
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
      - z_1 rdf:type Location
      - z_1 isBehind myself
      - sh_4 rdf:type Shampoo
    turns:
    - say: the shampoo is behind you
      expect:
        statements:
        - sh_4 isAt z_1
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)
  - id: bathroom-whats-in-front-of
    kb:
      all:
      - Soap rdfs:subClassOf Artifact
      - Basin rdfs:subClassOf Furniture
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
      - basin_2 rdf:type Basin
      - soap_6 rdf:type Soap
      - soap_6 isFrontOf basin_2
    turns:
    - say: whats in front of the basin?
      expect:
        answer:
        - soap_6
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)
  - id: bathroom-nothing-on-your-right
    turns:
    - say: what is on your right?
      expect:
        reply: ^(?!.*\ban? right\b).*right
    kb:
      all:
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)
  - id: bathroom-polar-on-names-left
    kb:
      all:
      - Towel rdfs:subClassOf Artifact
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
      - towel_11 rdf:type Towel
      - towel_11 isLeftOf lea
    turns:
    - say: is the towel on Lea's left?
      expect:
        answer: 'yes'
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)
  - id: bathroom-put-on-my-right-place
    kb:
      all:
      - Soap rdfs:subClassOf Artifact
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
      - soap_7 rdf:type Soap
      - z_2 rdf:type Location
      - z_2 isRightOf human
    turns:
    - say: put the soap on my right
      expect:
        statements:
        - ?a receivedBy z_2
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)

  - id: who-is-on-my-left
    kb:
      all:
      - nina rdf:type Human
      - nina rdfs:label "Nina"
      - nina isLeftOf human
    turns:
    - say: who is on my left?
      expect:
        answer:
        - nina
    source: probe of the issue-10 phenomena in a flat (not blind)
  - id: is-anything-behind
    kb:
      all:
      - Wallet rdfs:subClassOf Artifact
      - sofa_1 rdf:type Sofa
      - wallet_2 rdf:type Wallet
      - wallet_2 isBehind sofa_1
    turns:
    - say: is anything behind the sofa?
      expect:
        answer: 'yes'
    source: probe of the issue-10 phenomena in a flat (not blind)
  - id: what-is-behind-a-person
    kb:
      all:
      - Key rdfs:subClassOf Artifact
      - nina rdf:type Human
      - nina rdfs:label "Nina"
      - key_3 rdf:type Key
      - key_3 isBehind nina
    turns:
    - say: what is behind Nina?
      expect:
        answer:
        - key_3
    source: probe of the issue-10 phenomena in a flat (not blind)
  - id: polar-your-thing-on-my-left
    kb:
      all:
      - cup_5 rdf:type Cup
      - cup_5 belongsTo myself
      - cup_5 isLeftOf human
    turns:
    - say: is your cup on my left
      expect:
        answer: 'yes'
    source: probe of the issue-10 phenomena in a flat (not blind)
  - id: in-front-of-you-place-then-where
    kb:
      all:
      - Bag rdfs:subClassOf Container
      - bag_2 rdf:type Bag
      - z_9 rdf:type Location
      - z_9 isFrontOf myself
    turns:
    - say: the bag is in front of you
      expect:
        statements:
        - bag_2 isAt z_9
    - say: where is the bag?
      expect:
        reply: front of me
    source: probe of the issue-10 phenomena in a flat (not blind)

  - id: to-the-right-of-furniture
    kb:
      all:
      - Remote rdfs:subClassOf Artifact
      - remote_1 rdf:type Remote
    turns:
    - say: the remote is to the right of the sofa
      expect:
        statements:
        - remote_1 isRightOf sofa_1
    source: probe of the issue-10 phenomena in a living room (not blind)
  - id: whats-behind-me-sloppy
    kb:
      all:
      - Cushion rdfs:subClassOf Artifact
      - cushion_1 rdf:type Cushion
      - cushion_1 isBehind human
    turns:
    - say: whats behind me
      expect:
        answer:
        - cushion_1
    source: probe of the issue-10 phenomena in a living room (not blind)
  - id: order-on-names-left-lower-case
    kb:
      all:
      - Plant rdfs:subClassOf Artifact
      - kai rdf:type Human
      - kai rdfs:label "Kai"
      - plant_1 rdf:type Plant
      - plant_2 rdf:type Plant
      - plant_1 isLeftOf kai
      - plant_2 isRightOf kai
    turns:
    - say: hand me the plant on kai's left
      expect:
        statements:
        - ?a actsOnObject plant_1
    source: probe of the issue-10 phenomena in a living room (not blind)
  - id: in-front-of-with-place-then-asked
    kb:
      all:
      - Rug rdfs:subClassOf Artifact
      - sofa_1 rdf:type Sofa
      - rug_1 rdf:type Rug
      - spot_1 rdf:type Location
      - spot_1 isFrontOf sofa_1
    turns:
    - say: the rug is in front of the sofa
      expect:
        statements:
        - rug_1 isAt spot_1
    - say: what is in front of the sofa?
      expect:
        answer:
        - rug_1
    source: probe of the issue-10 phenomena in a living room (not blind)
