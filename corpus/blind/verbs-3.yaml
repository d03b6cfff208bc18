suite: blind-verbs-3
description: >
  Blind cases (round 3) for verb grounding in a car workshop: unknown and phrasal
  verbs keep their own class, statements (present, future, ability) are not orders,
  polite questions are orders, "want" desires, look-for and put with a place.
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
    - Funnel rdfs:subClassOf Tool
    - Container rdfs:subClassOf Artifact
    - Tray rdfs:subClassOf Container
    - CarPart rdfs:subClassOf Artifact
    - Tyre rdfs:subClassOf CarPart
    - Battery rdfs:subClassOf CarPart
    - Gearbox rdfs:subClassOf CarPart
    - Exhaust rdfs:subClassOf CarPart
    - Vehicle rdfs:subClassOf Artifact
    - Car rdfs:subClassOf Vehicle
    - Furniture rdfs:subClassOf Artifact
    - Workbench rdfs:subClassOf Furniture
    - Workbench rdfs:subClassOf PhysicalSupport
    - Shelf rdfs:subClassOf Furniture
    - Shelf rdfs:subClassOf PhysicalSupport
    - Rack rdfs:subClassOf Furniture
    - bench_1 rdf:type Workbench
    - shelf_1 rdf:type Shelf
    - rack_1 rdf:type Rack
cases:
  - id: tow-the-red-car
    description: an unknown imperative verb (tow) keeps its own class, with the robot as performer, and is not mapped to Move
    kb:
      all:
        - car_1 rdf:type Car
        - car_1 hasColor red
        - car_2 rdf:type Car
        - car_2 hasColor white
    turns:
      - say: Tow the red car.
        expect:
          statements:
            - kai desires ?s
            - '?s rdf:type Tow'
            - '?s performedBy myself'
            - '?s actsOnObject car_1'
          absent: ['* rdf:type Move', '* actsOnObject car_2']

  - id: pls-pump-up-tyre
    description: a phrasal verb in a sloppy order (pls, no punctuation) is its own lemma PumpUp, not Pump
    kb:
      all:
        - tyre_1 rdf:type Tyre
        - tyre_1 isOn rack_1
    turns:
      - say: pls pump up the tyre
        expect:
          statements:
            - '?s rdf:type PumpUp'
            - '?s performedBy myself'
            - '?s actsOnObject tyre_1'
          absent: ['* rdf:type Pump']

  - id: rosa-tidies-up-then-order
    description: a third-person present statement with a phrasal verb is not an order; the same verb as imperative is
    turns:
      - say: Rosa tidies up the workbench.
        expect:
          statements:
            - '?s rdf:type TidyUp'
            - '?s performedBy rosa'
            - '?s actsOnObject bench_1'
          absent: ['* desires *']
      - say: Tidy up the shelf, please.
        expect:
          statements:
            - kai desires ?s
            - '?s rdf:type TidyUp'
            - '?s performedBy myself'
            - '?s actsOnObject shelf_1'

  - id: i-can-carry-vs-can-u-carry
    description: ability ("i can carry", sloppy) is not an order, while "can u carry ...?" is a polite order to the robot
    kb:
      all:
        - gearbox_1 rdf:type Gearbox
        - gearbox_1 isNextTo bench_1
    turns:
      - say: i can carry the gearbox
        expect:
          absent: ['* desires *', '* performedBy myself']
      - say: can u carry the gearbox?
        expect:
          statements:
            - kai desires ?s
            - '?s performedBy myself'
            - '?s actsOnObject gearbox_1'

  - id: dev-will-replace-battery
    description: a future statement about another agent's action keeps the verb class and is not a desire
    kb:
      all:
        - battery_1 rdf:type Battery
        - battery_1 isOn shelf_1
    turns:
      - say: Dev will replace the battery.
        expect:
          statements:
            - '?s rdf:type Replace'
            - '?s performedBy dev'
            - '?s actsOnObject battery_1'
          absent: ['* desires *']

  - id: rosa-takes-jack
    description: '"take" said of Rosa is a statement about her action, not a Give and not an order'
    kb:
      all:
        - jack_1 rdf:type Jack
        - jack_1 isOn rack_1
    turns:
      - say: Rosa takes the jack.
        expect:
          statements:
            - '?s performedBy rosa'
            - '?s actsOnObject jack_1'
          absent: ['* rdf:type Give', '* desires *']

  - id: i-want-green-spanner
    description: '"I want the X" is a desire of the speaker for a situation involving X, without inventing the robot as performer'
    kb:
      all:
        - spanner_1 rdf:type Spanner
        - spanner_1 hasColor green
        - spanner_2 rdf:type Spanner
        - spanner_2 hasColor grey
    turns:
      - say: I want the green spanner.
        expect:
          statements:
            - kai desires ?s
            - '?s * spanner_1'
          absent: ['* performedBy myself', '* * spanner_2']

  - id: rosa-wants-which-funnel
    description: a sloppy third-person want with an ambiguous object asks which one, then records Rosa's desire
    kb:
      all:
        - funnel_1 rdf:type Funnel
        - funnel_1 hasColor yellow
        - funnel_2 rdf:type Funnel
        - funnel_2 hasColor black
    turns:
      - say: rosa wants the funnel
        clarify:
          - question: yellow|black
            answer: the black one
        expect:
          statements:
            - rosa desires ?s
            - '?s * funnel_2'
          absent: ['* performedBy myself', '* * funnel_1', 'kai desires *']

  - id: i-want-to-weld-exhaust
    description: '"i want to VERB X" (sloppy, typo) is a desire whose situation is of the verb class with X as object'
    kb:
      all:
        - exhaust_1 rdf:type Exhaust
        - exhaust_1 isOn bench_1
    turns:
      - say: i want to weld teh exhaust
        expect:
          statements:
            - kai desires ?s
            - '?s rdf:type Weld'
            - '?s actsOnObject exhaust_1'
          absent: ['* performedBy myself']

  - id: look-for-tray-then-put-it
    description: '"look for" is not "look at"; then "put it on the workbench" puts the tray (anaphora) with the workbench as place'
    kb:
      all:
        - tray_1 rdf:type Tray
        - tray_1 hasColor black
    turns:
      - say: Look for the tray.
        expect:
          statements:
            - kai desires ?s
            - '?s performedBy myself'
            - '?s * tray_1'
          absent: ['* rdf:type Look']
      - say: Put it on the workbench.
        expect:
          statements:
            - kai desires ?s
            - '?s performedBy myself'
            - '?s actsOnObject tray_1'
            - '?s * bench_1'
