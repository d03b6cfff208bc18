suite: blind-negation-3
description: >
  Blind cases (round 3) for negation in a car workshop: negated colours, classes,
  identities, places and actions, negative relative clauses, and polar questions
  answered from the negated knowledge.
speaker: kai
kb:
  all:
    - kai rdf:type Human
    - kai rdfs:label "Kai"
    - rosa rdf:type Human
    - rosa rdfs:label "Rosa"
    - dev rdf:type Human
    - dev rdfs:label "Dev"
    - Tool rdfs:subClassOf Artifact
    - Spanner rdfs:subClassOf Tool
    - Jack rdfs:subClassOf Tool
    - Drill rdfs:subClassOf Tool
    - Ratchet rdfs:subClassOf Tool
    - Container rdfs:subClassOf Artifact
    - Canister rdfs:subClassOf Container
    - Crate rdfs:subClassOf Container
    - Toolbox rdfs:subClassOf Container
    - CarPart rdfs:subClassOf Artifact
    - Tyre rdfs:subClassOf CarPart
    - Battery rdfs:subClassOf CarPart
    - Vehicle rdfs:subClassOf Artifact
    - Car rdfs:subClassOf Vehicle
    - Van rdfs:subClassOf Vehicle
    - Furniture rdfs:subClassOf Artifact
    - Workbench rdfs:subClassOf Furniture
    - Shelf rdfs:subClassOf Furniture
    - Rack rdfs:subClassOf Furniture
    - bench_1 rdf:type Workbench
    - shelf_1 rdf:type Shelf
    - rack_1 rdf:type Rack
cases:
  - id: jack-said-red-then-not-red
    description: a colour asserted in the dialogue is retracted by "isnt ADJ" and the polar question then answers no
    kb:
      all:
        - jack_1 rdf:type Jack
        - jack_1 isNextTo bench_1
    turns:
      - say: The jack is red.
        expect:
          statements: [jack_1 hasColor red]
      - say: the jack isnt red
        expect:
          removed: [jack_1 hasColor red]
          absent: [jack_1 hasColor red]
      - say: Is the jack red?
        expect:
          answer: 'no'

  - id: canister-known-green-denied
    description: a colour known from the initial KB is retracted by a negated statement; the later polar question answers no
    kb:
      all:
        - canister_1 rdf:type Canister
        - canister_1 hasColor green
        - canister_1 isOn shelf_1
    turns:
      - say: The canister is not green.
        expect:
          removed: [canister_1 hasColor green]
      - say: Is the canister green?
        expect:
          answer: 'no'

  - id: crate-on-shelf-not-a-toolbox
    description: '"X is not a CLASS" puts X in ComplementOfCLASS; then "is X a CLASS?" answers no'
    kb:
      all:
        - crate_1 rdf:type Crate
        - crate_1 isOn shelf_1
        - crate_2 rdf:type Crate
        - crate_2 isNextTo rack_1
    turns:
      - say: The crate on the shelf is not a toolbox.
        expect:
          statements: [crate_1 rdf:type ComplementOfToolbox]
          absent: [crate_2 rdf:type ComplementOfToolbox]
      - say: Is the crate on the shelf a toolbox?
        expect:
          answer: 'no'

  - id: tyres-arent-tools
    description: '"CLASSes are not CLASS2es" (sloppy, plural) gives a subclass of the complement; an instance then is not a CLASS2'
    kb:
      all:
        - tyre_1 rdf:type Tyre
        - tyre_1 isOn rack_1
    turns:
      - say: tyres arent tools
        expect:
          statements: [Tyre rdfs:subClassOf ComplementOfTool]
      - say: Is the tyre a tool?
        expect:
          answer: 'no'

  - id: named-cars-and-robot-differ
    description: '"X is not Y" between two labelled vehicles, then "you are not NAME", give owl:differentFrom'
    kb:
      all:
        - van_1 rdf:type Van
        - van_1 rdfs:label "Herbie"
        - car_2 rdf:type Car
        - car_2 rdfs:label "Bessie"
    turns:
      - say: Herbie is not Bessie.
        expect:
          statements: [van_1 owl:differentFrom car_2]
      - speaker: rosa
        say: You are not Dev.
        expect:
          statements: [myself owl:differentFrom dev]

  - id: battery-not-on-workbench
    description: '"X is not on Y" retracts the known X isOn Y'
    kb:
      all:
        - battery_1 rdf:type Battery
        - battery_1 isOn bench_1
    turns:
      - say: The battery is not on the workbench.
        expect:
          removed: [battery_1 isOn bench_1]
          absent: [battery_1 isOn bench_1]

  - id: drill-not-in-toolbox-typo
    description: sloppy "teh drill isnt in the toolbox" retracts isIn; a later w-question lists only what is still in the box
    kb:
      all:
        - toolbox_1 rdf:type Toolbox
        - toolbox_1 isOn bench_1
        - drill_1 rdf:type Drill
        - drill_1 isIn toolbox_1
        - ratchet_1 rdf:type Ratchet
        - ratchet_1 isIn toolbox_1
    turns:
      - say: teh drill isnt in the toolbox
        expect:
          removed: [drill_1 isIn toolbox_1]
      - say: What is in the toolbox?
        expect:
          answer: [ratchet_1]

  - id: dev-doesnt-repair-van
    description: '"A doesnt VERB B" (sloppy) retracts the known matching action'
    kb:
      all:
        - van_3 rdf:type Van
        - van_3 hasColor white
        - fix_1 rdf:type Repair
        - fix_1 performedBy dev
        - fix_1 actsOnObject van_3
    turns:
      - say: dev doesnt repair the van
        expect:
          removed: ['fix_1 * *']

  - id: spanner-that-is-not-red
    description: a negative relative clause filters two spanners down to one, so the order needs no clarification
    kb:
      all:
        - spanner_1 rdf:type Spanner
        - spanner_1 hasColor red
        - spanner_1 isOn bench_1
        - spanner_2 rdf:type Spanner
        - spanner_2 hasColor black
        - spanner_2 isOn bench_1
    turns:
      - say: Can you give me the spanner that is not red?
        expect:
          statements:
            - kai desires ?s
            - '?s rdf:type Give'
            - '?s performedBy myself'
            - '?s actsOnObject spanner_2'
          absent: ['* actsOnObject spanner_1']

  - id: tyre-that-isnt-on-rack
    description: a negative place relative clause (sloppy, no punctuation) picks the tyre that is elsewhere
    kb:
      all:
        - tyre_1 rdf:type Tyre
        - tyre_1 isOn rack_1
        - tyre_2 rdf:type Tyre
        - tyre_2 isOn bench_1
    turns:
      - say: the tyre that isnt on the rack is dirty
        expect:
          statements: [tyre_2 hasFeature dirty]
          absent: [tyre_1 hasFeature dirty]
