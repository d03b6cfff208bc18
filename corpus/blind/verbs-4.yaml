suite: blind-verbs-4
description: >
  Blind cases (round 4, farm scene) for verb grounding: unknown verbs keep their own
  class, phrasal verbs are their own lemma, ability/future are not orders, polite
  "can/could you" questions are orders, "X wants the Y" / "I want to VERB Y" desires,
  and place complements of put-like verbs.
kb:
  all:
    - tomas rdf:type Human
    - lily rdf:type Human
    - anna rdf:type Human
    - tomas rdfs:label "Tomas"
    - lily rdfs:label "Lily"
    - anna rdfs:label "Anna"
    - Cow rdfs:subClassOf Animal
    - Horse rdfs:subClassOf Animal
    - Dog rdfs:subClassOf Animal
    - Container rdfs:subClassOf Artifact
    - Bucket rdfs:subClassOf Container
    - Trough rdfs:subClassOf Container
    - Toolbox rdfs:subClassOf Container
    - Sack rdfs:subClassOf Container
    - Tool rdfs:subClassOf Artifact
    - Pitchfork rdfs:subClassOf Tool
    - Shovel rdfs:subClassOf Tool
    - Funnel rdfs:subClassOf Tool
    - Toy rdfs:subClassOf Artifact
    - Ball rdfs:subClassOf Toy
    - Building rdfs:subClassOf Location
    - Henhouse rdfs:subClassOf Building
    - Barn rdfs:subClassOf Building
    - Shed rdfs:subClassOf Building
    - Workbench rdfs:subClassOf Furniture
cases:
  - id: phrasal-fill-up-trough
    description: phrasal verb "fill up" (sloppy lower case, no punctuation) is its own class FillUp, not Fill
    kb:
      all:
        - trough_1 rdf:type Trough
        - trough_1 isNextTo barn_1
        - barn_1 rdf:type Barn
    turns:
      - say: fill up the trough
        expect:
          statements:
            - 'human desires ?s'
            - '?s rdf:type FillUp'
            - '?s performedBy myself'
            - '?s actsOnObject trough_1'
          absent: ['* rdf:type Fill']

  - id: ability-then-polite-order-carry
    description: '"I can carry X" states an ability (no desire); "Can you carry X?" is a polite order for the robot'
    speaker: anna
    kb:
      all:
        - sack_1 rdf:type Sack
        - sack_1 isOn workbench_1
        - workbench_1 rdf:type Workbench
    turns:
      - say: I can carry the sack.
        expect:
          absent: ['* desires *']
      - say: Can you carry the sack?
        expect:
          statements:
            - 'anna desires ?s'
            - '?s performedBy myself'
            - '?s actsOnObject sack_1'

  - id: future-ride-not-move
    description: future tense "tomas will ride teh white horse" (typo) is a statement about a Ride by tomas, neither a desire nor a Move
    kb:
      all:
        - horse_1 rdf:type Horse
        - horse_1 hasColor white
        - horse_2 rdf:type Horse
        - horse_2 hasColor brown
    turns:
      - say: tomas will ride teh white horse
        expect:
          statements:
            - '?s rdf:type Ride'
            - '?s performedBy tomas'
          absent: ['* desires *', '* rdf:type Move']

  - id: third-person-wants-then-give-it
    description: '"Lily wants the red bucket" is lily''s desire (not the speaker''s, no robot performer); then "Give it to Lily." is a Give order'
    kb:
      all:
        - bucket_1 rdf:type Bucket
        - bucket_1 hasColor red
        - bucket_2 rdf:type Bucket
        - bucket_2 hasColor green
        - bucket_1 isNextTo trough_1
        - trough_1 rdf:type Trough
    turns:
      - say: Lily wants the red bucket.
        expect:
          statements:
            - 'lily desires ?s'
            - '?s * bucket_1'
          absent: ['human desires *', '* performedBy myself']
      - say: Give it to Lily.
        expect:
          statements:
            - 'human desires ?s'
            - '?s performedBy myself'
            - '?s actsOnObject bucket_1'
            - '?s receivedBy lily'

  - id: want-to-lock-up-henhouse
    description: '"I want to lock up X": the desired situation is the phrasal verb LockUp acting on X, not performed by the robot'
    speaker: lily
    kb:
      all:
        - henhouse_1 rdf:type Henhouse
        - henhouse_1 isNextTo barn_1
        - barn_1 rdf:type Barn
    turns:
      - say: I want to lock up the henhouse.
        expect:
          statements:
            - 'lily desires ?s'
            - '?s rdf:type LockUp'
            - '?s actsOnObject henhouse_1'
          absent: ['* performedBy myself', '* rdf:type Lock']

  - id: polite-put-funnel-in-toolbox
    description: 'chat-style polite order "could u put ... in the toolbox pls": a robot action on the funnel whose situation also mentions the toolbox'
    kb:
      all:
        - funnel_1 rdf:type Funnel
        - funnel_1 isOn workbench_1
        - workbench_1 rdf:type Workbench
        - toolbox_1 rdf:type Toolbox
        - toolbox_1 isOn workbench_1
    turns:
      - say: could u put the funnel in the toolbox pls
        expect:
          statements:
            - 'human desires ?s'
            - '?s performedBy myself'
            - '?s actsOnObject funnel_1'
            - '?s * toolbox_1'

  - id: throw-is-not-give
    description: '"Throw the ball to the dog!" keeps its own class Throw and is not mapped to Give despite the recipient'
    kb:
      all:
        - ball_1 rdf:type Ball
        - ball_1 hasColor yellow
        - dog_1 rdf:type Dog
    turns:
      - say: Throw the ball to the dog!
        expect:
          statements:
            - 'human desires ?s'
            - '?s rdf:type Throw'
            - '?s performedBy myself'
            - '?s actsOnObject ball_1'
          absent: ['* rdf:type Give']

  - id: scrub-ambiguous-shovel
    description: unknown verb Scrub on an ambiguous shovel; the robot asks red or blue, and the desire acts on the chosen one only
    kb:
      all:
        - shovel_1 rdf:type Shovel
        - shovel_1 hasColor red
        - shovel_2 rdf:type Shovel
        - shovel_2 hasColor blue
        - shovel_1 isIn shed_1
        - shovel_2 isIn shed_1
        - shed_1 rdf:type Shed
    turns:
      - say: Scrub the shovel.
        clarify:
          - question: red|blue
            answer: The blue one.
        expect:
          statements:
            - 'human desires ?s'
            - '?s rdf:type Scrub'
            - '?s performedBy myself'
            - '?s actsOnObject shovel_2'
          absent: ['* actsOnObject shovel_1']
