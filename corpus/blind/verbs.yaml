suite: blind-verbs
description: >
  Blind cases (workshop / garage scene) on verb grounding: a verb maps to a known action
  class only when it means that action; unknown verbs and phrasal verbs keep their own
  (capitalised lemma) class with performedBy / actsOnObject; ability and tense are not
  orders; polite questions are orders; "X wants ..." is a desire of X.
kb:
  all:
    - Human rdfs:subClassOf Agent
    - Robot rdfs:subClassOf Agent
    - Tool rdfs:subClassOf Artifact
    - Wrench rdfs:subClassOf Tool
    - Hammer rdfs:subClassOf Tool
    - Screwdriver rdfs:subClassOf Tool
    - Drill rdfs:subClassOf Tool
    - Grinder rdfs:subClassOf Tool
    - Clamp rdfs:subClassOf Tool
    - Part rdfs:subClassOf Artifact
    - Tire rdfs:subClassOf Part
    - Battery rdfs:subClassOf Part
    - Container rdfs:subClassOf Artifact
    - Container rdfs:subClassOf PhysicalSupport
    - Toolbox rdfs:subClassOf Container
    - Crate rdfs:subClassOf Container
    - Bucket rdfs:subClassOf Container
    - Vehicle rdfs:subClassOf Artifact
    - Van rdfs:subClassOf Vehicle
    - Car rdfs:subClassOf Vehicle
    - Forklift rdfs:subClassOf Vehicle
    - Motorbike rdfs:subClassOf Vehicle
    - Furniture rdfs:subClassOf Artifact
    - Furniture rdfs:subClassOf PhysicalSupport
    - PhysicalSupport rdfs:subClassOf Location
    - Shelf rdfs:subClassOf Furniture
    - Workbench rdfs:subClassOf Furniture
    - Lamp rdfs:subClassOf Artifact
    - Charger rdfs:subClassOf Artifact
    - Room rdfs:subClassOf Location
    - Garage rdfs:subClassOf Room
    - Hallway rdfs:subClassOf Room
    - Office rdfs:subClassOf Room
    - myself rdf:type Robot
    - human rdf:type Human
    - lena rdf:type Human
    - lena rdfs:label "Lena"
    - raj rdf:type Human
    - raj rdfs:label "Raj"
    - garage_1 rdf:type Garage
    - hallway_1 rdf:type Hallway
    - office_1 rdf:type Office
    - shelf_1 rdf:type Shelf
    - shelf_1 isIn garage_1
    - workbench_1 rdf:type Workbench
    - workbench_1 isIn garage_1
    - hammer_1 rdf:type Hammer
    - hammer_1 hasColor black
    - hammer_1 isOn workbench_1
    - screwdriver_1 rdf:type Screwdriver
    - screwdriver_1 hasColor yellow
    - screwdriver_1 isIn toolbox_1
    - drill_1 rdf:type Drill
    - drill_1 hasColor green
    - drill_1 isOn workbench_1
    - grinder_1 rdf:type Grinder
    - grinder_1 isOn shelf_1
    - clamp_1 rdf:type Clamp
    - clamp_1 isOn workbench_1
    - tire_1 rdf:type Tire
    - tire_1 isNextTo van_1
    - battery_1 rdf:type Battery
    - battery_1 isOn shelf_1
    - toolbox_1 rdf:type Toolbox
    - toolbox_1 hasColor red
    - toolbox_1 isOn workbench_1
    - crate_1 rdf:type Crate
    - crate_1 isAt garage_1
    - bucket_1 rdf:type Bucket
    - bucket_1 isAt garage_1
    - van_1 rdf:type Van
    - van_1 hasColor white
    - van_1 isIn garage_1
    - car_1 rdf:type Car
    - car_1 hasColor blue
    - car_1 isIn garage_1
    - forklift_1 rdf:type Forklift
    - forklift_1 hasColor orange
    - motorbike_1 rdf:type Motorbike
    - lamp_1 rdf:type Lamp
    - lamp_1 isOn workbench_1
    - charger_1 rdf:type Charger
    - charger_1 isOn shelf_1
cases:
  - id: drive-is-not-go
    description: '"drive" keeps its own class Drive (not Move/Go), robot drives the forklift'
    turns:
      - say: Drive the forklift to the hallway.
        expect:
          statements: ['human desires ?s', '?s rdf:type Drive', '?s performedBy myself', '?s actsOnObject forklift_1']
          absent: ['* rdf:type Move', '* rdf:type Go']

  - id: drive-sloppy
    description: sloppy imperative with unknown verb "drive" and typo "teh"
    turns:
      - say: drive teh car
        expect:
          statements: ['human desires ?s', '?s rdf:type Drive', '?s actsOnObject car_1']
          absent: ['* rdf:type Move']

  - id: take-is-not-give
    description: '"take the hammer" is an order acting on the hammer, with no Give and no receiver'
    turns:
      - say: Take the hammer.
        expect:
          statements: ['human desires ?s', '?s performedBy myself', '?s actsOnObject hammer_1']
          absent: ['* rdf:type Give', '* receivedBy *']

  - id: take-synonym-of-get
    description: thesis 5.3.2 sets "take" as a synonym of "get" -> action class Get
    turns:
      - say: Take the battery.
        expect:
          statements: ['?s rdf:type Get', '?s performedBy myself', '?s actsOnObject battery_1']
          absent: ['* rdf:type Give']

  - id: look-for-is-not-look-at
    description: '"look for" is a different action than "look at": no Look class, the screwdriver is involved'
    turns:
      - say: Look for the screwdriver.
        expect:
          statements: ['human desires ?s', '?s performedBy myself', '?s * screwdriver_1']
          absent: ['* rdf:type Look']

  - id: look-at-is-look
    description: '"look at" is the thesis action Look, involving the drill'
    turns:
      - say: look at the drill
        expect:
          statements: ['human desires ?s', '?s rdf:type Look', '?s performedBy myself', '?s * drill_1']

  - id: phrasal-switch-off
    description: phrasal verb "switch off" is its own lemma SwitchOff acting on the grinder
    turns:
      - say: Switch off the grinder.
        expect:
          statements: ['human desires ?s', '?s rdf:type SwitchOff', '?s performedBy myself', '?s actsOnObject grinder_1']
          absent: ['* rdf:type Switch']

  - id: phrasal-switch-on-sloppy
    description: chat-style "pls" with phrasal verb "switch on" -> SwitchOn on the lamp
    turns:
      - say: pls switch on the lamp
        expect:
          statements: ['?s rdf:type SwitchOn', '?s performedBy myself', '?s actsOnObject lamp_1']

  - id: phrasal-plug-in
    description: phrasal verb "plug in" -> PlugIn acting on the charger
    turns:
      - say: Plug in the charger, please.
        expect:
          statements: ['human desires ?s', '?s rdf:type PlugIn', '?s actsOnObject charger_1']

  - id: phrasal-put-away-is-not-put
    description: '"put away" is its own lemma PutAway, not the thesis action Put'
    turns:
      - say: Put away the clamp.
        expect:
          statements: ['?s rdf:type PutAway', '?s performedBy myself', '?s actsOnObject clamp_1']
          absent: ['* rdf:type Put']

  - id: phrasal-fill-up
    description: lower-case phrasal verb "fill up" -> FillUp acting on the bucket
    turns:
      - say: fill up the bucket
        expect:
          statements: ['human desires ?s', '?s rdf:type FillUp', '?s actsOnObject bucket_1']

  - id: unknown-verb-wash
    description: unknown verb "wash" keeps class Wash with performedBy / actsOnObject
    turns:
      - say: Wash the car.
        expect:
          statements: ['human desires ?s', '?s rdf:type Wash', '?s performedBy myself', '?s actsOnObject car_1']

  - id: unknown-verb-inflate
    description: unknown verb "inflate" with a trailing "please" keeps class Inflate
    turns:
      - say: Inflate the tire please.
        expect:
          statements: ['human desires ?s', '?s rdf:type Inflate', '?s actsOnObject tire_1']

  - id: ability-first-person
    description: '"I can lift the battery" states an ability, it is not an order to the robot'
    turns:
      - say: I can lift the battery.
        expect:
          absent: ['* desires *', '* performedBy myself']

  - id: ability-third-person
    description: '"Lena can repair the motorbike" states an ability of Lena, no desire'
    turns:
      - say: lena can repair the motorbike
        expect:
          absent: ['* desires *', '* performedBy myself']

  - id: future-third-person
    description: future tense "Raj will wash the van" is not a desire addressed to the robot
    turns:
      - say: Raj will wash the van.
        expect:
          absent: ['* desires *', '* performedBy myself']

  - id: future-first-person-sloppy
    description: lower-case future statement about the speaker's own action, no desire
    turns:
      - say: i will drive the forklift later
        expect:
          absent: ['* desires *', '* performedBy myself']

  - id: polite-order-can-you
    description: '"can you inflate the tire?" is a polite order performed by the robot'
    turns:
      - say: Can you inflate the tire?
        expect:
          statements: ['human desires ?s', '?s rdf:type Inflate', '?s performedBy myself', '?s actsOnObject tire_1']

  - id: polite-order-could-u
    description: chat-style polite order "could u wash the car" without question mark
    turns:
      - say: could u wash the car
        expect:
          statements: ['human desires ?s', '?s rdf:type Wash', '?s performedBy myself', '?s actsOnObject car_1']

  - id: want-object-no-giver
    description: '"I want the drill" is a desire of the speaker involving the drill, robot not made the performer'
    turns:
      - say: I want the drill.
        expect:
          statements: ['human desires ?s', '?s * drill_1']
          absent: ['* performedBy myself']

  - id: third-party-wants-object
    description: '"Lena wants the toolbox" is a desire of Lena, not of the speaker, with no robot performer'
    turns:
      - say: Lena wants the toolbox.
        expect:
          statements: ['lena desires ?s', '?s * toolbox_1']
          absent: ['human desires *', '* performedBy myself']

  - id: want-to-verb
    description: '"i want to sand the workbench" -> desired situation of class Sand on the workbench'
    turns:
      - say: i want to sand the workbench
        expect:
          statements: ['human desires ?s', '?s rdf:type Sand', '?s actsOnObject workbench_1']
          absent: ['* performedBy myself']

  - id: want-you-to-verb
    description: '"I want you to polish the motorbike" -> robot performs Polish on the motorbike'
    turns:
      - say: I want you to polish the motorbike.
        expect:
          statements: ['human desires ?s', '?s rdf:type Polish', '?s performedBy myself', '?s actsOnObject motorbike_1']

  - id: put-in-container
    description: put-like verb with an "in" complement; hammer is the theme and the toolbox appears in the situation
    turns:
      - say: Put the hammer in the toolbox.
        expect:
          statements: ['human desires ?s', '?s rdf:type Put', '?s actsOnObject hammer_1', '?s * toolbox_1']

  - id: place-on-support
    description: '"place X on Y": the drill is the theme and the shelf appears in the situation'
    turns:
      - say: place the drill on the shelf
        expect:
          statements: ['human desires ?s', '?s performedBy myself', '?s actsOnObject drill_1', '?s * shelf_1']

  - id: move-with-goal
    description: '"move" is the thesis action Move, destination as hasGoal (table 5.1)'
    turns:
      - say: Move the crate to the hallway.
        expect:
          statements: ['?s rdf:type Move', '?s performedBy myself', '?s actsOnObject crate_1', '?s hasGoal hallway_1']

  - id: give-to-third-person
    description: '"give X to Raj" is Give with Raj as receiver (contrast with take)'
    turns:
      - say: Give the screwdriver to Raj.
        expect:
          statements: ['?s rdf:type Give', '?s actsOnObject screwdriver_1', '?s receivedBy raj']

  - id: fact-then-phrasal-anaphora
    description: two turns; a fact about the drill, then "switch it off" with the pronoun resolved to the drill
    turns:
      - say: The drill is hot.
        expect:
          statements: ['drill_1 hasFeature hot']
      - say: switch it off
        expect:
          statements: ['human desires ?s', '?s rdf:type SwitchOff', '?s actsOnObject drill_1']

  - id: take-ambiguous-wrench
    description: '"take the wrench" with two wrenches: clarification by colour, no Give created'
    kb:
      all:
        - wrench_1 rdf:type Wrench
        - wrench_1 hasColor red
        - wrench_1 isOn workbench_1
        - wrench_2 rdf:type Wrench
        - wrench_2 hasColor blue
        - wrench_2 isOn workbench_1
    turns:
      - say: take the wrench
        clarify:
          - question: red.*blue|blue.*red
            answer: the blue one
        expect:
          statements: ['?s performedBy myself', '?s actsOnObject wrench_2']
          absent: ['* rdf:type Give', '* actsOnObject wrench_1']

  - id: third-party-want-to-then-polite-order
    description: two turns; Lena's desire to drive the van (no robot performer), then a polite order on "it"
    turns:
      - say: Lena wants to drive the van.
        expect:
          statements: ['lena desires ?s', '?s rdf:type Drive', '?s actsOnObject van_1']
          absent: ['* performedBy myself']
      - say: Can you wash it?
        expect:
          statements: ['human desires ?s', '?s rdf:type Wash', '?s performedBy myself', '?s actsOnObject van_1']

  - id: ability-then-order
    description: two turns; an ability statement creates no desire, the following imperative does
    turns:
      - say: I can repair the forklift.
        expect:
          absent: ['* desires *']
      - say: please repair it
        expect:
          statements: ['human desires ?s', '?s rdf:type Repair', '?s performedBy myself', '?s actsOnObject forklift_1']
