suite: blind-commands
description: >
  Blind cases (workshop / garage scene, robot named Bolt) on commands as people give them
  to service robots: leading vocatives without comma or followed by "please", hand / bring /
  deliver with the speaker as receiver, navigation with hasGoal, follow / guide / find /
  locate with actsOnObject, polite "could you" orders with a destination.
kb:
  all:
    - Human rdfs:subClassOf Agent
    - Robot rdfs:subClassOf Agent
    - Visitor rdfs:subClassOf Human
    - Tool rdfs:subClassOf Artifact
    - Drill rdfs:subClassOf Tool
    - Cutter rdfs:subClassOf Tool
    - Multimeter rdfs:subClassOf Tool
    - Screwdriver rdfs:subClassOf Tool
    - Mallet rdfs:subClassOf Tool
    - Flashlight rdfs:subClassOf Tool
    - Funnel rdfs:subClassOf Tool
    - Ladder rdfs:subClassOf Artifact
    - Hose rdfs:subClassOf Artifact
    - Helmet rdfs:subClassOf Artifact
    - Part rdfs:subClassOf Artifact
    - Tire rdfs:subClassOf Part
    - Battery rdfs:subClassOf Part
    - Container rdfs:subClassOf Artifact
    - Toolbox rdfs:subClassOf Container
    - Crate rdfs:subClassOf Container
    - Bucket rdfs:subClassOf Container
    - Furniture rdfs:subClassOf Artifact
    - Workbench rdfs:subClassOf Furniture
    - Room rdfs:subClassOf Location
    - Basement rdfs:subClassOf Room
    - Storeroom rdfs:subClassOf Room
    - Office rdfs:subClassOf Room
    - Lobby rdfs:subClassOf Room
    - Yard rdfs:subClassOf Location
    - myself rdf:type Robot
    - myself rdfs:label "Bolt"
    - human rdf:type Human
    - lena rdf:type Human
    - lena rdfs:label "Lena"
    - otto rdf:type Human
    - otto rdfs:label "Otto"
    - raj rdf:type Human
    - raj rdfs:label "Raj"
    - visitor_1 rdf:type Visitor
    - basement_1 rdf:type Basement
    - storeroom_1 rdf:type Storeroom
    - office_1 rdf:type Office
    - lobby_1 rdf:type Lobby
    - yard_1 rdf:type Yard
    - workbench_1 rdf:type Workbench
    - drill_1 rdf:type Drill
    - drill_1 hasColor yellow
    - drill_1 isOn workbench_1
    - cutter_1 rdf:type Cutter
    - cutter_1 isOn workbench_1
    - multimeter_1 rdf:type Multimeter
    - multimeter_1 isIn storeroom_1
    - screwdriver_1 rdf:type Screwdriver
    - screwdriver_1 isIn toolbox_1
    - mallet_1 rdf:type Mallet
    - mallet_1 isOn workbench_1
    - funnel_1 rdf:type Funnel
    - funnel_1 isIn bucket_1
    - ladder_1 rdf:type Ladder
    - ladder_1 isIn basement_1
    - hose_1 rdf:type Hose
    - helmet_1 rdf:type Helmet
    - helmet_1 hasColor white
    - tire_1 rdf:type Tire
    - battery_1 rdf:type Battery
    - battery_1 isOn workbench_1
    - toolbox_1 rdf:type Toolbox
    - toolbox_1 hasColor red
    - crate_1 rdf:type Crate
    - bucket_1 rdf:type Bucket
cases:
  - id: vocative-please-fetch
    description: leading robot name followed by "please", no comma, is an order performed by the robot
    turns:
      - say: Bolt please fetch me the multimeter
        expect:
          statements: ['human desires ?s', '?s performedBy myself', '?s actsOnObject multimeter_1']

  - id: vocative-class-hand-me
    description: vocative "Robot" without comma + "hand me X" -> receiver is the speaker
    turns:
      - say: Robot hand me the cutter.
        expect:
          statements: ['human desires ?s', '?s performedBy myself', '?s actsOnObject cutter_1', '?s receivedBy human']

  - id: bring-me
    description: '"bring me X" -> action Bring with the speaker as receiver'
    turns:
      - say: Bring me the funnel.
        expect:
          statements: ['human desires ?s', '?s rdf:type Bring', '?s actsOnObject funnel_1', '?s receivedBy human']

  - id: vocative-bring-sloppy
    description: lower-case vocative, typo "teh" and "pls"; order with the speaker as receiver
    turns:
      - say: bolt bring me teh helmet pls
        expect:
          statements: ['human desires ?s', '?s performedBy myself', '?s actsOnObject helmet_1', '?s receivedBy human']

  - id: deliver-to-me
    description: '"deliver X to me" -> the receiver is the speaker'
    turns:
      - say: deliver the battery to me plz
        expect:
          statements: ['human desires ?s', '?s performedBy myself', '?s actsOnObject battery_1', '?s receivedBy human']

  - id: navigate-to-room
    description: '"navigate to the basement" -> robot action with the basement as hasGoal'
    turns:
      - say: Navigate to the basement.
        expect:
          statements: ['human desires ?s', '?s performedBy myself', '?s hasGoal basement_1']

  - id: go-to-room-sloppy
    description: lower-case "go to the storeroom" without punctuation -> destination as hasGoal
    turns:
      - say: go to the storeroom
        expect:
          statements: ['human desires ?s', '?s performedBy myself', '?s hasGoal storeroom_1']

  - id: vocative-please-navigate
    description: vocative + please + navigation order to the office
    turns:
      - say: Bolt please navigate to the office
        expect:
          statements: ['human desires ?s', '?s performedBy myself', '?s hasGoal office_1']

  - id: follow-person
    description: '"follow Otto" -> Follow with the followed person as actsOnObject'
    turns:
      - say: Follow Otto.
        expect:
          statements: ['human desires ?s', '?s rdf:type Follow', '?s performedBy myself', '?s actsOnObject otto']

  - id: follow-person-sloppy
    description: chat-style "pls follow raj" with lower-case name
    turns:
      - say: pls follow raj
        expect:
          statements: ['human desires ?s', '?s performedBy myself', '?s actsOnObject raj']

  - id: guide-visitor
    description: '"guide the visitor to the lobby" -> guided person as actsOnObject, lobby as hasGoal'
    turns:
      - say: Guide the visitor to the lobby.
        expect:
          statements: ['human desires ?s', '?s performedBy myself', '?s actsOnObject visitor_1', '?s hasGoal lobby_1']

  - id: vocative-guide-named-person
    description: vocative "Robot" without comma, guide a named person to the yard
    turns:
      - say: Robot guide Lena to the yard
        expect:
          statements: ['human desires ?s', '?s performedBy myself', '?s actsOnObject lena', '?s hasGoal yard_1']

  - id: find-object
    description: '"find X" -> robot action with the found object as actsOnObject'
    turns:
      - say: Find the screwdriver.
        expect:
          statements: ['human desires ?s', '?s performedBy myself', '?s actsOnObject screwdriver_1']

  - id: locate-object-sloppy
    description: lower-case "locate the ladder" -> found object as actsOnObject
    turns:
      - say: locate the ladder
        expect:
          statements: ['human desires ?s', '?s performedBy myself', '?s actsOnObject ladder_1']

  - id: could-you-kindly-carry
    description: polite "could you kindly carry X to Y?" is an order with a destination
    turns:
      - say: Could you kindly carry the tire to the yard?
        expect:
          statements: ['human desires ?s', '?s performedBy myself', '?s actsOnObject tire_1', '?s hasGoal yard_1']

  - id: could-u-carry-sloppy
    description: chat-style polite order "could u carry ..." without question mark
    turns:
      - say: could u carry the bucket to the basement
        expect:
          statements: ['human desires ?s', '?s performedBy myself', '?s actsOnObject bucket_1', '?s hasGoal basement_1']

  - id: please-move-to-room
    description: '"please move X to Y" -> Move with the room as hasGoal (table 5.1)'
    turns:
      - say: Please move the crate to the storeroom.
        expect:
          statements: ['human desires ?s', '?s rdf:type Move', '?s actsOnObject crate_1', '?s hasGoal storeroom_1']

  - id: vocative-comma-bring-to-room
    description: vocative with comma, bring an object to a room; the room appears in the situation
    turns:
      - say: Bolt, bring the toolbox to the office.
        expect:
          statements: ['human desires ?s', '?s performedBy myself', '?s actsOnObject toolbox_1', '?s * office_1']

  - id: vocative-hand-ambiguous
    description: vocative + please + "hand me the flashlight" with two flashlights -> colour clarification
    kb:
      all:
        - flashlight_1 rdf:type Flashlight
        - flashlight_1 hasColor yellow
        - flashlight_1 isOn workbench_1
        - flashlight_2 rdf:type Flashlight
        - flashlight_2 hasColor black
        - flashlight_2 isOn workbench_1
    turns:
      - say: Robot please hand me the flashlight
        clarify:
          - question: yellow.*black|black.*yellow
            answer: the black one
        expect:
          statements: ['human desires ?s', '?s actsOnObject flashlight_2', '?s receivedBy human']
          absent: ['* actsOnObject flashlight_1']

  - id: follow-me-then-go
    description: two turns; "follow me" (speaker as actsOnObject), then a navigation order
    turns:
      - say: Follow me.
        expect:
          statements: ['human desires ?s', '?s performedBy myself', '?s actsOnObject human']
      - say: Now go to the basement.
        expect:
          statements: ['human desires ?s', '?s performedBy myself', '?s hasGoal basement_1']

  - id: other-speaker-hand-me
    description: speaker Lena says "Bolt hand me the mallet" -> Lena's desire, Lena as receiver
    speaker: lena
    turns:
      - say: Bolt hand me the mallet
        expect:
          statements: ['lena desires ?s', '?s performedBy myself', '?s actsOnObject mallet_1', '?s receivedBy lena']
          absent: ['* receivedBy human']

  - id: vocative-can-you-locate
    description: vocative without comma + "can you locate X?" -> polite order performed by the robot
    turns:
      - say: Bolt can you locate the drill?
        expect:
          statements: ['human desires ?s', '?s performedBy myself', '?s actsOnObject drill_1']

  - id: fact-then-bring-it
    description: two turns; the hose's place is stated, then "bring it to me" resolves it to the hose
    turns:
      - say: The hose is in the storeroom.
        expect:
          statements: ['hose_1 isIn storeroom_1']
      - say: robot please bring it to me
        expect:
          statements: ['human desires ?s', '?s performedBy myself', '?s actsOnObject hose_1', '?s receivedBy human']

  - id: vocative-give-third-person
    description: vocative without comma, double-object "give Raj the drill" -> Raj is the receiver
    turns:
      - say: Robot give Raj the drill
        expect:
          statements: ['human desires ?s', '?s rdf:type Give', '?s performedBy myself', '?s actsOnObject drill_1', '?s receivedBy raj']

  - id: hand-to-person-please
    description: '"hand X to Otto please" -> Otto is the receiver, not the speaker'
    turns:
      - say: Hand the cutter to Otto please.
        expect:
          statements: ['human desires ?s', '?s actsOnObject cutter_1', '?s receivedBy otto']
          absent: ['* receivedBy human']

  - id: find-bring-go-dialogue
    description: three turns; find an object, bring "it" to the speaker, then navigate to the lobby
    turns:
      - say: Bolt please find the multimeter.
        expect:
          statements: ['human desires ?s', '?s performedBy myself', '?s actsOnObject multimeter_1']
      - say: bring it to me
        expect:
          statements: ['?s performedBy myself', '?s actsOnObject multimeter_1', '?s receivedBy human']
      - say: then go to the lobby
        expect:
          statements: ['?s performedBy myself', '?s hasGoal lobby_1']

  - id: unknown-object-order
    description: an order about an object that does not exist in the scene cannot be grounded
    turns:
      - say: Bolt please bring me the trombone
        expect:
          understood: false
