suite: blind-negation-2
description: >
  Negation in a hospital ward: negated colour / class / identity / location
  statements retract what they contradict and make later polar questions
  answer "no"; negative relatives filter candidates.
kb:
  all:
    - MedicalSupply rdfs:subClassOf Artifact
    - Syringe rdfs:subClassOf MedicalSupply
    - Glove rdfs:subClassOf MedicalSupply
    - Gauze rdfs:subClassOf MedicalSupply
    - Mask rdfs:subClassOf MedicalSupply
    - MedicalDevice rdfs:subClassOf Artifact
    - Thermometer rdfs:subClassOf MedicalDevice
    - Container rdfs:subClassOf Artifact
    - Pouch rdfs:subClassOf Container
    - Bottle rdfs:subClassOf Container
    - Drawer rdfs:subClassOf Container
    - Tray rdfs:subClassOf Artifact
    - Blanket rdfs:subClassOf Artifact
    - Pillow rdfs:subClassOf Artifact
    - Furniture rdfs:subClassOf Artifact
    - Bed rdfs:subClassOf Furniture
    - Trolley rdfs:subClassOf Furniture
    - Shelf rdfs:subClassOf Furniture
    - kim rdf:type Human
    - kim rdfs:label "Kim"
    - paul rdf:type Human
    - paul rdfs:label "Paul"
cases:
  - id: blanket-not-red-retracts
    description: '"X is not COLOUR" retracts the asserted colour, then "is X COLOUR?" answers no'
    kb:
      all:
        - blanket_1 rdf:type Blanket
        - blanket_1 hasColor red
        - blanket_1 isOn bed_1
        - bed_1 rdf:type Bed
    turns:
      - say: The blanket is not red.
        expect:
          removed: [blanket_1 hasColor red]
          absent: [blanket_1 hasColor red]
      - say: Is the blanket red?
        expect:
          answer: 'no'

  - id: mask-not-green-no-prior-colour
    description: 'negated colour with no prior colour (sloppy typing), later polar question answers no'
    kb:
      all:
        - mask_1 rdf:type Mask
        - mask_1 isOn trolley_1
        - trolley_1 rdf:type Trolley
    turns:
      - say: the mask is not green
        expect:
          absent: [mask_1 hasColor green]
      - say: is the mask green
        expect:
          answer: 'no'

  - id: gauze-assert-then-negate
    description: 'three turns; a colour asserted in the dialogue is retracted by its negation, then polar question says no'
    kb:
      all:
        - gauze_1 rdf:type Gauze
        - gauze_1 isOn shelf_1
        - shelf_1 rdf:type Shelf
    turns:
      - say: The gauze is white.
        expect:
          statements: [gauze_1 hasColor white]
      - say: The gauze isn't white.
        expect:
          removed: [gauze_1 hasColor white]
          absent: [gauze_1 hasColor white]
      - say: Is the gauze white?
        expect:
          answer: 'no'

  - id: pouch-not-a-syringe
    description: '"X is not a CLASS" types X with the complement class, then "is X a CLASS?" answers no'
    kb:
      all:
        - pouch_1 rdf:type Pouch
        - pouch_1 isOn tray_1
        - tray_1 rdf:type Tray
        - syringe_1 rdf:type Syringe
        - syringe_1 isOn tray_1
    turns:
      - say: The pouch is not a syringe.
        expect:
          statements: [pouch_1 rdf:type ComplementOfSyringe]
          absent: [pouch_1 rdf:type Syringe]
      - say: Is the pouch a syringe?
        expect:
          answer: 'no'

  - id: gloves-are-not-syringes
    description: 'generic negative "CLASSes are not CLASS2es" (sloppy) makes the class a subclass of the complement; polar question on an instance says no'
    kb:
      all:
        - glove_1 rdf:type Glove
        - glove_1 isIn drawer_1
        - drawer_1 rdf:type Drawer
        - syringe_1 rdf:type Syringe
    turns:
      - say: gloves arent syringes
        expect:
          statements: [Glove rdfs:subClassOf ComplementOfSyringe]
          absent: [Glove rdfs:subClassOf Syringe]
      - say: is the glove a syringe
        expect:
          answer: 'no'

  - id: kim-is-not-paul
    description: '"X is not Y" between two named agents states owl:differentFrom'
    turns:
      - say: Kim is not Paul.
        expect:
          statements: [kim owl:differentFrom paul]
          absent: [kim owl:sameAs paul]

  - id: i-am-not-you-chat
    description: 'declared speaker, chat style "u"; "I am not you" states speaker differentFrom the robot'
    speaker: ana
    kb:
      all:
        - ana rdf:type Human
        - ana rdfs:label "Ana"
    turns:
      - say: i am not u
        expect:
          statements: [ana owl:differentFrom myself]
          absent: [ana owl:sameAs myself]

  - id: tray-not-on-trolley
    description: '"X is not on Y" retracts the asserted isOn; a later w-question no longer lists X'
    kb:
      all:
        - tray_1 rdf:type Tray
        - tray_1 isOn trolley_1
        - trolley_1 rdf:type Trolley
        - syringe_1 rdf:type Syringe
        - syringe_1 isOn trolley_1
    turns:
      - say: The tray is not on the trolley.
        expect:
          removed: [tray_1 isOn trolley_1]
          absent: [tray_1 isOn trolley_1]
      - say: What is on the trolley?
        expect:
          answer: [syringe_1]

  - id: thermometer-not-in-drawer-typo
    description: '"X isnt in Y" with a typo ("teh") retracts the asserted isIn'
    kb:
      all:
        - thermometer_1 rdf:type Thermometer
        - thermometer_1 isIn drawer_1
        - drawer_1 rdf:type Drawer
    turns:
      - say: teh thermometer isnt in the drawer
        expect:
          removed: [thermometer_1 isIn drawer_1]
          absent: [thermometer_1 isIn drawer_1]

  - id: kim-does-not-give-syringe
    description: '"A doesn''t VERB B" retracts the matching known action'
    kb:
      all:
        - syringe_1 rdf:type Syringe
        - syringe_1 isOn tray_1
        - tray_1 rdf:type Tray
        - give_kim_1 rdf:type Give
        - give_kim_1 performedBy kim
        - give_kim_1 actsOnObject syringe_1
        - give_kim_1 receivedBy paul
    turns:
      - say: Kim doesn't give the syringe to Paul.
        expect:
          removed: ['give_kim_1 * *']
          absent: ['* actsOnObject syringe_1']

  - id: bottle-that-is-not-blue
    description: 'negative relative clause filters two bottles down to one, so the order needs no clarification (chat "plz")'
    kb:
      all:
        - bottle_1 rdf:type Bottle
        - bottle_1 hasColor blue
        - bottle_1 isOn shelf_1
        - bottle_2 rdf:type Bottle
        - bottle_2 hasColor green
        - bottle_2 isOn shelf_1
        - shelf_1 rdf:type Shelf
    turns:
      - say: plz give me the bottle that is not blue
        expect:
          statements:
            - human desires ?a
            - '?a rdf:type Give'
            - '?a actsOnObject bottle_2'
            - '?a receivedBy human'
          absent: ['* actsOnObject bottle_1']

  - id: pillow-that-isnt-white-is-dirty
    description: 'negative relative in the subject of a statement picks the only non-white pillow'
    kb:
      all:
        - pillow_1 rdf:type Pillow
        - pillow_1 hasColor white
        - pillow_1 isOn bed_1
        - pillow_2 rdf:type Pillow
        - pillow_2 hasColor pink
        - pillow_2 isOn bed_1
        - bed_1 rdf:type Bed
    turns:
      - say: The pillow that isn't white is dirty.
        expect:
          statements: [pillow_2 hasFeature dirty]
          absent: [pillow_1 hasFeature dirty]
