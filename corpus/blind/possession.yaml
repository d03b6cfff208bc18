suite: blind-possession
description: >
  Blind cases for possession in a flat's kitchen: "this is my X", "X is
  yours", "NAME's X", and possessive noun groups resolved through belongsTo
  in subjects, objects, prepositional complements and questions.
kb:
  all:
    - Tableware rdfs:subClassOf Artifact
    - Glass rdfs:subClassOf Tableware
    - Plate rdfs:subClassOf Tableware
    - Bowl rdfs:subClassOf Tableware
    - Teapot rdfs:subClassOf Tableware
    - Tray rdfs:subClassOf Tableware
    - Container rdfs:subClassOf Artifact
    - Jug rdfs:subClassOf Container
    - Thermos rdfs:subClassOf Container
    - Lunchbox rdfs:subClassOf Container
    - Clothing rdfs:subClassOf Artifact
    - Apron rdfs:subClassOf Clothing
    - Utensil rdfs:subClassOf Artifact
    - Knife rdfs:subClassOf Utensil
    - Fork rdfs:subClassOf Utensil
    - Spoon rdfs:subClassOf Utensil
    - Spatula rdfs:subClassOf Utensil
    - Grater rdfs:subClassOf Utensil
    - Appliance rdfs:subClassOf Artifact
    - Blender rdfs:subClassOf Appliance
    - Counter rdfs:subClassOf Furniture
    - Sink rdfs:subClassOf Furniture
    - Drawer rdfs:subClassOf Furniture
    - Sandwich rdfs:subClassOf Food
    - Apple rdfs:subClassOf Food
    - Bread rdfs:subClassOf Food
    - ravi rdf:type Human
    - ravi rdfs:label "Ravi"
    - sofia rdf:type Human
    - sofia rdfs:label "Sofia"
cases:
  - id: this-is-my-focused
    description: '"this is my X" resolves "this" through the speaker''s focus and gives it to the speaker'
    kb:
      all:
        - glass_1 rdf:type Glass
        - human focusesOn glass_1
    turns:
      - say: This is my glass.
        expect:
          statements: [glass_1 belongsTo human]
          absent: [glass_1 belongsTo myself]

  - id: that-is-your-pointed
    description: '"that is your X" picks, among two trays, the one pointed at, and gives it to the robot'
    kb:
      all:
        - tray_1 rdf:type Tray
        - tray_1 hasColor black
        - tray_2 rdf:type Tray
        - tray_2 hasColor yellow
        - human pointsAt tray_2
    turns:
      - say: That is your tray.
        expect:
          statements: [tray_2 belongsTo myself]
          absent: ['tray_1 belongsTo *']

  - id: predicate-mine
    description: '"X is mine" gives X to the speaker'
    kb:
      all:
        - teapot_1 rdf:type Teapot
        - teapot_1 isOn counter_1
        - counter_1 rdf:type Counter
    turns:
      - say: The teapot is mine.
        expect:
          statements: [teapot_1 belongsTo human]

  - id: predicate-yours
    description: '"X is yours" gives X to the robot'
    kb:
      all:
        - blender_1 rdf:type Blender
    turns:
      - say: the blender is yours
        expect:
          statements: [blender_1 belongsTo myself]
          absent: [blender_1 belongsTo human]

  - id: predicate-named-possessive
    description: '"X is NAME''s" gives X to the named agent'
    kb:
      all:
        - apron_1 rdf:type Apron
        - apron_1 hasColor green
    turns:
      - say: The apron is Sofia's.
        expect:
          statements: [apron_1 belongsTo sofia]

  - id: this-is-names-with-before
    description: '"this is NAME''s X" where the focus comes from perception just before the utterance'
    kb:
      all:
        - knife_1 rdf:type Knife
        - knife_1 hasSize small
        - knife_2 rdf:type Knife
        - knife_2 hasSize big
    turns:
      - before:
          add:
            myself: [human focusesOn knife_2]
            human: [human focusesOn knife_2]
        say: this is ravi's knife
        expect:
          statements: [knife_2 belongsTo ravi]
          absent: ['knife_1 belongsTo *']

  - id: his-after-mention
    description: '"his" refers to the only other human, just mentioned in the previous turn'
    kb:
      all:
        - plate_1 rdf:type Plate
        - human focusesOn plate_1
    turns:
      - say: Ravi is hungry.
        expect:
          statements: [ravi hasFeature hungry]
      - say: This is his plate.
        expect:
          statements: [plate_1 belongsTo ravi]
          absent: [plate_1 belongsTo human]

  - id: give-me-my
    description: '"give me my X" picks, among two forks, the one that belongs to the speaker'
    kb:
      all:
        - fork_1 rdf:type Fork
        - fork_1 belongsTo human
        - fork_2 rdf:type Fork
        - fork_2 belongsTo ravi
    turns:
      - say: Give me my fork.
        expect:
          statements:
            - 'human desires ?a'
            - '?a rdf:type Give'
            - '?a actsOnObject fork_1'
            - '?a receivedBy human'
          absent: ['* actsOnObject fork_2']

  - id: give-me-names
    description: '"give me NAME''s X" picks the spatula belonging to that agent'
    kb:
      all:
        - spatula_1 rdf:type Spatula
        - spatula_1 belongsTo sofia
        - spatula_2 rdf:type Spatula
        - spatula_2 belongsTo ravi
    turns:
      - say: Give me Ravi's spatula.
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject spatula_2'
            - '?a receivedBy human'
          absent: ['* actsOnObject spatula_1']

  - id: give-me-your
    description: '"your X" as direct object picks the grater that belongs to the robot'
    kb:
      all:
        - grater_1 rdf:type Grater
        - grater_1 belongsTo myself
        - grater_2 rdf:type Grater
        - grater_2 belongsTo sofia
    turns:
      - say: give me your grater
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject grater_1'
          absent: ['* actsOnObject grater_2']

  - id: where-is-my
    description: a where-question on "my X" answers with the location of the speaker's thermos only
    kb:
      all:
        - thermos_1 rdf:type Thermos
        - thermos_1 belongsTo human
        - thermos_1 isOn counter_1
        - thermos_2 rdf:type Thermos
        - thermos_2 belongsTo sofia
        - thermos_2 isIn sink_1
        - counter_1 rdf:type Counter
        - sink_1 rdf:type Sink
    turns:
      - say: Where is my thermos?
        expect:
          reply: '^(?!.*sink).*counter'

  - id: whats-in-my-sloppy
    description: 'chat-style "whats in my X" resolves the possessive inside the question'
    kb:
      all:
        - lunchbox_1 rdf:type Lunchbox
        - lunchbox_1 belongsTo human
        - lunchbox_2 rdf:type Lunchbox
        - lunchbox_2 belongsTo ravi
        - sandwich_1 rdf:type Sandwich
        - sandwich_1 isIn lunchbox_1
        - apple_1 rdf:type Apple
        - apple_1 isIn lunchbox_2
    turns:
      - say: whats in my lunchbox
        expect:
          answer: [sandwich_1]

  - id: is-this-your
    description: 'polar "is this your X?" with the focus on an object that belongs to the robot answers yes'
    kb:
      all:
        - jug_1 rdf:type Jug
        - jug_1 belongsTo myself
        - human focusesOn jug_1
    turns:
      - say: Is this your jug?
        expect:
          answer: 'yes'

  - id: is-x-mine
    description: 'polar "is X mine?" answers yes from belongsTo the speaker'
    kb:
      all:
        - grater_3 rdf:type Grater
        - grater_3 belongsTo human
    turns:
      - say: Is the grater mine?
        expect:
          answer: 'yes'

  - id: is-x-yours-sloppy
    description: 'sloppy polar "is teh X yours" answers yes from belongsTo the robot'
    kb:
      all:
        - blender_2 rdf:type Blender
        - blender_2 belongsTo myself
    turns:
      - say: is teh blender yours
        expect:
          answer: 'yes'

  - id: put-my
    description: an order whose direct object is "my X", two bowls in the scene
    kb:
      all:
        - bowl_1 rdf:type Bowl
        - bowl_1 belongsTo sofia
        - bowl_2 rdf:type Bowl
        - bowl_2 belongsTo human
        - sink_1 rdf:type Sink
    turns:
      - say: Put my bowl in the sink.
        expect:
          statements:
            - 'human desires ?a'
            - '?a performedBy myself'
            - '?a actsOnObject bowl_2'
          absent: ['* actsOnObject bowl_1']

  - id: my-as-subject
    description: '"my X" as the subject of a statement selects the speaker''s bowl'
    kb:
      all:
        - bowl_3 rdf:type Bowl
        - bowl_3 belongsTo human
        - bowl_4 rdf:type Bowl
        - bowl_4 belongsTo ravi
    turns:
      - say: my bowl is dirty
        expect:
          statements: [bowl_3 hasFeature dirty]
          absent: [bowl_4 hasFeature dirty]

  - id: names-as-subject
    description: '"NAME''s X" as the subject of a colour statement'
    kb:
      all:
        - glass_2 rdf:type Glass
        - glass_2 belongsTo sofia
        - glass_3 rdf:type Glass
        - glass_3 belongsTo human
    turns:
      - say: Sofia's glass is green.
        expect:
          statements: [glass_2 hasColor green]
          absent: [glass_3 hasColor green]

  - id: my-after-preposition
    description: '"my X" after a preposition in a location statement'
    kb:
      all:
        - spoon_1 rdf:type Spoon
        - plate_2 rdf:type Plate
        - plate_2 belongsTo human
        - plate_3 rdf:type Plate
        - plate_3 belongsTo sofia
    turns:
      - say: The spoon is next to my plate.
        expect:
          statements: [spoon_1 isNextTo plate_2]
          absent: [spoon_1 isNextTo plate_3]

  - id: my-in-drawer-sloppy
    description: 'lower-case, no punctuation: "my X" after "in", two drawers'
    kb:
      all:
        - knife_3 rdf:type Knife
        - drawer_1 rdf:type Drawer
        - drawer_1 belongsTo ravi
        - drawer_2 rdf:type Drawer
        - drawer_2 belongsTo human
    turns:
      - say: the knife is in my drawer
        expect:
          statements: [knife_3 isIn drawer_2]
          absent: [knife_3 isIn drawer_1]

  - id: show-me-names
    description: '"show me NAME''s X" fills the Show roles with the right teapot'
    kb:
      all:
        - teapot_2 rdf:type Teapot
        - teapot_2 belongsTo sofia
        - teapot_3 rdf:type Teapot
        - teapot_3 belongsTo myself
    turns:
      - say: show me sofia's teapot
        expect:
          statements:
            - '?a rdf:type Show'
            - '?a actsOnObject teapot_2'
            - '?a receivedBy human'
          absent: ['* actsOnObject teapot_3']

  - id: give-my-to-other
    description: '"give my X to NAME": possessive object and a third-party recipient'
    kb:
      all:
        - glass_4 rdf:type Glass
        - glass_4 belongsTo human
        - glass_5 rdf:type Glass
        - glass_5 belongsTo ravi
    turns:
      - say: Give my glass to Sofia.
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject glass_4'
            - '?a receivedBy sofia'
          absent: ['* actsOnObject glass_5']

  - id: thats-your-chat
    description: 'chat style "thats your X" with pointing; possession goes to the robot'
    kb:
      all:
        - jug_2 rdf:type Jug
        - jug_3 rdf:type Jug
        - human pointsAt jug_3
    turns:
      - say: thats your jug
        expect:
          statements: [jug_3 belongsTo myself]
          absent: ['jug_2 belongsTo *']

  - id: taught-then-used
    description: 'multi-turn: "this is my X" teaches ownership, later "my X" uses it though the focus moved'
    kb:
      all:
        - glass_6 rdf:type Glass
        - glass_6 hasColor white
        - glass_7 rdf:type Glass
        - glass_7 hasColor black
        - human focusesOn glass_6
    turns:
      - say: This is my glass.
        expect:
          statements: [glass_6 belongsTo human]
      - before:
          remove:
            myself: [human focusesOn glass_6]
            human: [human focusesOn glass_6]
          add:
            myself: [human focusesOn glass_7]
            human: [human focusesOn glass_7]
        say: give me my glass pls
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject glass_6'
          absent: ['* actsOnObject glass_7']

  - id: my-still-ambiguous
    description: two forks both belong to the speaker; "my fork" needs a clarification
    kb:
      all:
        - fork_3 rdf:type Fork
        - fork_3 hasColor black
        - fork_3 belongsTo human
        - fork_4 rdf:type Fork
        - fork_4 hasColor white
        - fork_4 belongsTo human
    turns:
      - say: Give me my fork.
        clarify:
          - question: black.*white|white.*black
            answer: The black one.
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject fork_3'
          absent: ['* actsOnObject fork_4']

  - id: which-is-mine
    description: '"which X is mine?" answers with the speaker''s plate'
    kb:
      all:
        - plate_4 rdf:type Plate
        - plate_4 belongsTo ravi
        - plate_5 rdf:type Plate
        - plate_5 belongsTo human
    turns:
      - say: Which plate is mine?
        expect:
          answer: [plate_5]

  - id: what-is-on-names
    description: 'w-question with "NAME''s X" after a preposition'
    kb:
      all:
        - tray_3 rdf:type Tray
        - tray_3 belongsTo ravi
        - tray_4 rdf:type Tray
        - tray_4 belongsTo sofia
        - bread_1 rdf:type Bread
        - bread_1 isOn tray_3
        - apple_2 rdf:type Apple
        - apple_2 isOn tray_4
    turns:
      - say: What is on Ravi's tray?
        expect:
          answer: [bread_1]
