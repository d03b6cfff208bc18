suite: blind-commands-3
description: >
  Blind cases (round 3), hotel scene. Orders as guests and staff give them to a
  service robot (named Hobbes): leading vocatives without comma or followed by
  "please", deliver/bring/hand me, go/follow/guide/find/move/carry with their
  thematic roles.
speaker: lena
kb:
  all:
    - myself rdf:type Robot
    - myself rdfs:label "Hobbes"
    - lena rdf:type Human
    - lena rdfs:label "Lena"
    - omar rdf:type Human
    - omar rdfs:label "Omar"
    - dmitri rdf:type Human
    - dmitri rdfs:label "Dmitri"
    - Luggage rdfs:subClassOf Artifact
    - Suitcase rdfs:subClassOf Luggage
    - Parcel rdfs:subClassOf Artifact
    - Hairdryer rdfs:subClassOf Artifact
    - Newspaper rdfs:subClassOf Artifact
    - Passport rdfs:subClassOf Artifact
    - Trolley rdfs:subClassOf Artifact
    - Blanket rdfs:subClassOf Artifact
    - Terrace rdfs:subClassOf Location
    - Lobby rdfs:subClassOf Location
    - Spa rdfs:subClassOf Location
    - Entrance rdfs:subClassOf Location
    - Lift rdfs:subClassOf Location
    - lobby_1 rdf:type Lobby
    - terrace_1 rdf:type Terrace
    - spa_1 rdf:type Spa
    - entrance_1 rdf:type Entrance
    - lift_1 rdf:type Lift
cases:
  - id: vocative-name-deliver-me
    description: 'leading robot name without comma, "deliver me X": an order to the robot, the guest receives the parcel'
    kb:
      all:
        - parcel_1 rdf:type Parcel
        - parcel_1 isAt lobby_1
    turns:
      - say: Hobbes deliver me the parcel.
        expect:
          statements:
            - lena desires ?s
            - '?s performedBy myself'
            - '?s actsOnObject parcel_1'
            - '?s receivedBy lena'
          absent: ['* actsOnObject myself']

  - id: vocative-robot-pls-bring-typo
    description: 'chat style "robot pls bring me teh X": vocative "robot" + "pls", a Bring order received by the speaker'
    kb:
      all:
        - hairdryer_1 rdf:type Hairdryer
    turns:
      - say: robot pls bring me teh hairdryer
        expect:
          statements:
            - '?s rdf:type Bring'
            - '?s performedBy myself'
            - '?s actsOnObject hairdryer_1'
            - '?s receivedBy lena'

  - id: want-you-to-go-terrace
    description: '"I want you to go to the terrace": embedded order, the destination is the goal'
    turns:
      - say: I want you to go to the terrace.
        expect:
          statements:
            - lena desires ?s
            - '?s performedBy myself'
            - '?s hasGoal terrace_1'

  - id: follow-guest-chat
    description: '"can u follow dmitri plz": polite question form, the followed person acts as the object of the action'
    turns:
      - say: can u follow dmitri plz
        expect:
          statements:
            - lena desires ?s
            - '?s performedBy myself'
            - '?s actsOnObject dmitri'

  - id: staff-guide-guest-to-spa
    description: 'the receptionist orders the robot to guide a guest to the spa: guided person as object, spa as goal, desire of the receptionist'
    speaker: omar
    turns:
      - say: Hobbes please guide Lena to the spa.
        expect:
          statements:
            - omar desires ?s
            - '?s performedBy myself'
            - '?s actsOnObject lena'
            - '?s hasGoal spa_1'

  - id: find-passport
    description: 'vocative with comma and "could you find X": the object to find acts as object of the action'
    kb:
      all:
        - passport_1 rdf:type Passport
    turns:
      - say: Hobbes, could you find the passport?
        expect:
          statements:
            - '?s performedBy myself'
            - '?s actsOnObject passport_1'

  - id: move-trolley-to-entrance
    description: 'polite "could you please move X to Y": a Move with theme and goal (table 5.1)'
    kb:
      all:
        - trolley_1 rdf:type Trolley
        - trolley_1 isAt lobby_1
    turns:
      - say: Could you please move the trolley to the entrance?
        expect:
          statements:
            - '?s rdf:type Move'
            - '?s performedBy myself'
            - '?s actsOnObject trolley_1'
            - '?s hasGoal entrance_1'

  - id: carry-then-go
    description: 'two orders in a row: carry the grey suitcase to the lift (object picked by its colour, lift as goal), then go to the lobby'
    kb:
      all:
        - suitcase_grey rdf:type Suitcase
        - suitcase_grey hasColor grey
        - suitcase_brown rdf:type Suitcase
        - suitcase_brown hasColor brown
    turns:
      - say: Hobbes carry the grey suitcase to the lift
        expect:
          statements:
            - '?s performedBy myself'
            - '?s actsOnObject suitcase_grey'
            - '?s hasGoal lift_1'
          absent: ['* actsOnObject suitcase_brown']
      - say: then go to the lobby
        expect:
          statements:
            - '?s performedBy myself'
            - '?s hasGoal lobby_1'

  - id: hand-me-ambiguous-blanket
    description: 'vocative + "hand me the blanket" with two blankets: the robot asks which one, then the guest receives the chosen one'
    kb:
      all:
        - blanket_red rdf:type Blanket
        - blanket_red hasColor red
        - blanket_blue rdf:type Blanket
        - blanket_blue hasColor blue
    turns:
      - say: Hobbes hand me the blanket
        clarify:
          - question: red|blue
            answer: The blue one.
        expect:
          statements:
            - '?s performedBy myself'
            - '?s actsOnObject blanket_blue'
            - '?s receivedBy lena'
          absent: ['* actsOnObject blanket_red']

  - id: bring-to-someone-else
    description: 'lower-case "robot please bring X to omar": the receiver is the named staff member, not the speaker'
    kb:
      all:
        - newspaper_1 rdf:type Newspaper
    turns:
      - say: robot please bring the newspaper to omar
        expect:
          statements:
            - '?s performedBy myself'
            - '?s actsOnObject newspaper_1'
            - '?s receivedBy omar'
          absent: ['* receivedBy lena']
