suite: blind-places-2
description: >
  Relational place nouns in a hospital ward: left/right/front/back of an
  anchor (the speaker by default), mapped to a place individual with isAt when
  the scene has one, else to isLeftOf / isRightOf / isFrontOf / isBehind on the
  anchor; questions resolve them; unknown places are reported by anchor.
kb:
  all:
    - Furniture rdfs:subClassOf Artifact
    - Bed rdfs:subClassOf Furniture
    - Stool rdfs:subClassOf Furniture
    - Chair rdfs:subClassOf Furniture
    - Cabinet rdfs:subClassOf Furniture
    - Cupboard rdfs:subClassOf Furniture
    - Cart rdfs:subClassOf Furniture
    - Wheelchair rdfs:subClassOf Artifact
    - Container rdfs:subClassOf Artifact
    - Basin rdfs:subClassOf Container
    - Bottle rdfs:subClassOf Container
    - Box rdfs:subClassOf Container
    - Kit rdfs:subClassOf Artifact
    - Device rdfs:subClassOf Artifact
    - Monitor rdfs:subClassOf Device
    - MedicalSupply rdfs:subClassOf Artifact
    - Gauze rdfs:subClassOf MedicalSupply
    - Tableware rdfs:subClassOf Artifact
    - Cup rdfs:subClassOf Tableware
cases:
  - id: wheelchair-behind-bed
    description: '"behind the bed" with no place individual states isBehind on the anchor'
    kb:
      all:
        - wheelchair_1 rdf:type Wheelchair
        - bed_1 rdf:type Bed
    turns:
      - say: The wheelchair is behind the bed.
        expect:
          statements: [wheelchair_1 isBehind bed_1]

  - id: stool-at-my-right-then-ask
    description: 'two sloppy turns; "at my right" states isRightOf the speaker, then "whats at my right" finds it'
    kb:
      all:
        - stool_1 rdf:type Stool
        - bed_1 rdf:type Bed
    turns:
      - say: the stool is at my right
        expect:
          statements: [stool_1 isRightOf human]
      - say: whats at my right
        expect:
          answer: [stool_1]

  - id: cart-on-your-right-place-individual
    description: 'two turns; "on your right" uses the place individual right of the robot (isAt), and the question finds the cart'
    kb:
      all:
        - bay_r rdf:type Location
        - bay_r isRightOf myself
        - cart_1 rdf:type Cart
    turns:
      - say: The cart is on your right.
        expect:
          statements: [cart_1 isAt bay_r]
      - say: What is on your right?
        expect:
          answer: [cart_1]

  - id: what-is-at-my-left-place-individual
    description: '"at my left" in a question resolves through the place individual left of the speaker'
    kb:
      all:
        - zone_l rdf:type Location
        - zone_l isLeftOf human
        - basin_1 rdf:type Basin
        - basin_1 isAt zone_l
        - kit_1 rdf:type Kit
        - kit_1 isOn bed_1
        - bed_1 rdf:type Bed
    turns:
      - say: What is at my left?
        expect:
          answer: [basin_1]

  - id: whats-on-my-left-direct
    description: 'sloppy question; with no place individual the answer is what isLeftOf the speaker'
    kb:
      all:
        - kit_1 rdf:type Kit
        - kit_1 isLeftOf human
        - monitor_1 rdf:type Monitor
        - monitor_1 isRightOf human
    turns:
      - say: whats on my left
        expect:
          answer: [kit_1]

  - id: which-bottle-on-the-right
    description: '"on the right" without anchor is the speaker right; which-question picks one of two bottles'
    kb:
      all:
        - bottle_1 rdf:type Bottle
        - bottle_1 hasColor brown
        - bottle_1 isRightOf human
        - bottle_2 rdf:type Bottle
        - bottle_2 hasColor white
        - bottle_2 isLeftOf human
    turns:
      - say: Which bottle is on the right?
        expect:
          answer: [bottle_1]

  - id: give-me-the-box-on-the-left
    description: '"the box on the left" discriminates two boxes by the speaker left, so the order needs no clarification (chat "plz")'
    kb:
      all:
        - box_1 rdf:type Box
        - box_1 hasColor grey
        - box_1 isLeftOf human
        - box_2 rdf:type Box
        - box_2 hasColor yellow
        - box_2 isRightOf human
    turns:
      - say: plz give me the box on the left
        expect:
          statements:
            - human desires ?a
            - '?a rdf:type Give'
            - '?a actsOnObject box_1'
            - '?a receivedBy human'
          absent: ['* actsOnObject box_2']

  - id: chair-in-front-of-cabinet
    description: '"in front of the cabinet" with no place individual states isFrontOf on the anchor'
    kb:
      all:
        - chair_1 rdf:type Chair
        - cabinet_1 rdf:type Cabinet
    turns:
      - say: The chair is in front of the cabinet.
        expect:
          statements: [chair_1 isFrontOf cabinet_1]

  - id: monitor-behind-me-declared-speaker
    description: '"behind me" from a declared speaker anchors on that speaker (lower case, no punctuation)'
    speaker: nora
    kb:
      all:
        - nora rdf:type Human
        - nora rdfs:label "Nora"
        - monitor_1 rdf:type Monitor
    turns:
      - say: the monitor is behind me
        expect:
          statements: [monitor_1 isBehind nora]
          absent: [monitor_1 isBehind human, monitor_1 isBehind myself]

  - id: gauze-at-back-of-cupboard
    description: '"at the back of the cupboard" (typo "teh") states isBehind on the cupboard'
    kb:
      all:
        - gauze_1 rdf:type Gauze
        - cupboard_1 rdf:type Cupboard
    turns:
      - say: teh gauze is at the back of the cupboard
        expect:
          statements: [gauze_1 isBehind cupboard_1]

  - id: unknown-left-of-robot
    description: 'nothing is known on the robot left; the reply speaks of the left side, never of "what a left is"'
    kb:
      all:
        - basin_1 rdf:type Basin
        - basin_1 isLeftOf human
    turns:
      - say: What is on your left?
        expect:
          reply: '^(?!.*what (a|an|the) left)(?!.*basin).*left'

  - id: which-cup-on-your-left-perspective
    description: 'declared speaker asks about the robot left; the cup on the speaker own left is not an answer'
    speaker: nora
    kb:
      all:
        - nora rdf:type Human
        - nora rdfs:label "Nora"
        - cup_1 rdf:type Cup
        - cup_1 hasColor red
        - cup_1 isLeftOf myself
        - cup_2 rdf:type Cup
        - cup_2 hasColor blue
        - cup_2 isLeftOf nora
    turns:
      - say: Which cup is on your left?
        expect:
          answer: [cup_1]
