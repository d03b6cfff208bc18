suite: blind-possession-2
description: >
  Possession in a hospital ward: "this/that is my/your ...", "... is mine/yours"
  state belongsTo for the right agent; possessive noun phrases ("my", "your",
  "his", "Omar's") resolve through belongsTo in any role.
kb:
  all:
    - Container rdfs:subClassOf Artifact
    - Jug rdfs:subClassOf Container
    - Bottle rdfs:subClassOf Container
    - Drawer rdfs:subClassOf Container
    - Device rdfs:subClassOf Artifact
    - Charger rdfs:subClassOf Device
    - Phone rdfs:subClassOf Device
    - Scanner rdfs:subClassOf Device
    - Clothing rdfs:subClassOf Artifact
    - Sweater rdfs:subClassOf Clothing
    - Blanket rdfs:subClassOf Artifact
    - Pillow rdfs:subClassOf Artifact
    - Clipboard rdfs:subClassOf Artifact
    - Tray rdfs:subClassOf Artifact
    - MedicalDevice rdfs:subClassOf Artifact
    - Stethoscope rdfs:subClassOf MedicalDevice
    - MedicalSupply rdfs:subClassOf Artifact
    - Syringe rdfs:subClassOf MedicalSupply
    - Tableware rdfs:subClassOf Artifact
    - Mug rdfs:subClassOf Tableware
    - Furniture rdfs:subClassOf Artifact
    - Nightstand rdfs:subClassOf Furniture
    - Chair rdfs:subClassOf Furniture
    - Bed rdfs:subClassOf Furniture
    - Shelf rdfs:subClassOf Furniture
cases:
  - id: this-is-my-jug
    description: 'demonstrative "this" resolved by the speaker focus; "my" gives belongsTo the speaker'
    kb:
      all:
        - jug_1 rdf:type Jug
        - jug_1 hasColor white
        - jug_1 isOn nightstand_1
        - jug_2 rdf:type Jug
        - jug_2 hasColor blue
        - jug_2 isOn nightstand_1
        - nightstand_1 rdf:type Nightstand
        - human focusesOn jug_2
    turns:
      - say: This is my jug.
        expect:
          statements: [jug_2 belongsTo human]
          absent: [jug_1 belongsTo human]

  - id: thats-yours-pointing
    description: 'sloppy "thats yours" with pointing/looking perceived just before; owner is the robot'
    kb:
      all:
        - charger_1 rdf:type Charger
        - charger_1 hasColor black
        - charger_1 isOn nightstand_1
        - charger_2 rdf:type Charger
        - charger_2 hasColor white
        - charger_2 isOn nightstand_1
        - nightstand_1 rdf:type Nightstand
    turns:
      - before:
          add:
            human: [human pointsAt charger_1, human looksAt charger_1]
            myself: [human pointsAt charger_1, human looksAt charger_1]
        say: thats yours
        expect:
          statements: [charger_1 belongsTo myself]
          absent: [charger_2 belongsTo myself, '* belongsTo human']

  - id: sweater-is-mine-declared-speaker
    description: '"X is mine" said by a declared speaker gives belongsTo that speaker, not the default human'
    speaker: lea
    kb:
      all:
        - lea rdf:type Human
        - lea rdfs:label "Lea"
        - sweater_1 rdf:type Sweater
        - sweater_1 isOn chair_1
        - chair_1 rdf:type Chair
    turns:
      - say: The sweater is mine.
        expect:
          statements: [sweater_1 belongsTo lea]
          absent: [sweater_1 belongsTo human, sweater_1 belongsTo myself]

  - id: give-me-your-scanner
    description: '"your scanner" as direct object picks the scanner owned by the robot among two (chat "plz")'
    kb:
      all:
        - lea rdf:type Human
        - lea rdfs:label "Lea"
        - scanner_1 rdf:type Scanner
        - scanner_1 belongsTo myself
        - scanner_1 isOn shelf_1
        - scanner_2 rdf:type Scanner
        - scanner_2 belongsTo lea
        - scanner_2 isOn shelf_1
        - shelf_1 rdf:type Shelf
    turns:
      - say: plz give me your scanner
        expect:
          statements:
            - human desires ?a
            - '?a rdf:type Give'
            - '?a actsOnObject scanner_1'
            - '?a receivedBy human'
          absent: ['* actsOnObject scanner_2']

  - id: give-me-my-blanket
    description: '"my blanket" picks the blanket belonging to the speaker among two, without clarification'
    kb:
      all:
        - hugo rdf:type Human
        - hugo rdfs:label "Hugo"
        - blanket_1 rdf:type Blanket
        - blanket_1 belongsTo human
        - blanket_1 isOn chair_1
        - blanket_2 rdf:type Blanket
        - blanket_2 belongsTo hugo
        - blanket_2 isOn bed_1
        - chair_1 rdf:type Chair
        - bed_1 rdf:type Bed
    turns:
      - say: Give me my blanket.
        expect:
          statements:
            - human desires ?a
            - '?a actsOnObject blanket_1'
            - '?a receivedBy human'
          absent: ['* actsOnObject blanket_2']

  - id: give-omars-stethoscope-to-lea
    description: 'saxon genitive "Omar''s" resolves the object through belongsTo; recipient is another named agent'
    kb:
      all:
        - omar rdf:type Human
        - omar rdfs:label "Omar"
        - lea rdf:type Human
        - lea rdfs:label "Lea"
        - stethoscope_1 rdf:type Stethoscope
        - stethoscope_1 belongsTo lea
        - stethoscope_1 isOn tray_1
        - stethoscope_2 rdf:type Stethoscope
        - stethoscope_2 belongsTo omar
        - stethoscope_2 isOn tray_1
        - tray_1 rdf:type Tray
    turns:
      - say: Give Omar's stethoscope to Lea.
        expect:
          statements:
            - human desires ?a
            - '?a performedBy myself'
            - '?a actsOnObject stethoscope_2'
            - '?a receivedBy lea'
          absent: ['* actsOnObject stethoscope_1']

  - id: his-pillow-after-mention
    description: 'two turns; "his" refers to the only other human just mentioned and picks his pillow (chat "pls")'
    kb:
      all:
        - hugo rdf:type Human
        - hugo rdfs:label "Hugo"
        - pillow_1 rdf:type Pillow
        - pillow_1 hasColor white
        - pillow_1 isOn chair_1
        - pillow_2 rdf:type Pillow
        - pillow_2 hasColor blue
        - pillow_2 belongsTo hugo
        - pillow_2 isOn bed_1
        - chair_1 rdf:type Chair
        - bed_1 rdf:type Bed
    turns:
      - say: Hugo is hungry.
        expect:
          statements: [hugo hasFeature hungry]
      - say: pls give me his pillow
        expect:
          statements:
            - human desires ?a
            - '?a actsOnObject pillow_2'
            - '?a receivedBy human'
          absent: ['* actsOnObject pillow_1']

  - id: where-is-my-phone
    description: '"my phone" inside a where-question resolves through belongsTo and answers its support'
    kb:
      all:
        - lea rdf:type Human
        - lea rdfs:label "Lea"
        - phone_1 rdf:type Phone
        - phone_1 belongsTo human
        - phone_1 isOn nightstand_1
        - phone_2 rdf:type Phone
        - phone_2 belongsTo lea
        - phone_2 isIn drawer_1
        - nightstand_1 rdf:type Nightstand
        - drawer_1 rdf:type Drawer
    turns:
      - say: Where is my phone?
        expect:
          answer: [nightstand_1]

  - id: is-this-omars-clipboard
    description: 'polar question mixing a demonstrative (speaker focus) and a saxon genitive; answers yes'
    kb:
      all:
        - omar rdf:type Human
        - omar rdfs:label "Omar"
        - lea rdf:type Human
        - lea rdfs:label "Lea"
        - clipboard_1 rdf:type Clipboard
        - clipboard_1 belongsTo omar
        - clipboard_1 isOn bed_1
        - clipboard_2 rdf:type Clipboard
        - clipboard_2 belongsTo lea
        - clipboard_2 isOn shelf_1
        - bed_1 rdf:type Bed
        - shelf_1 rdf:type Shelf
        - human focusesOn clipboard_1
    turns:
      - say: Is this Omar's clipboard?
        expect:
          answer: 'yes'

  - id: whats-on-my-tray
    description: 'sloppy w-question; "my tray" after a preposition resolves through belongsTo'
    kb:
      all:
        - lea rdf:type Human
        - lea rdfs:label "Lea"
        - tray_1 rdf:type Tray
        - tray_1 belongsTo human
        - tray_2 rdf:type Tray
        - tray_2 belongsTo lea
        - syringe_1 rdf:type Syringe
        - syringe_1 isOn tray_1
        - mug_1 rdf:type Mug
        - mug_1 isOn tray_2
    turns:
      - say: whats on my tray
        expect:
          answer: [syringe_1]

  - id: leas-mug-is-empty
    description: 'saxon genitive in the subject of a statement picks the owned mug; feature goes to hasFeature'
    kb:
      all:
        - lea rdf:type Human
        - lea rdfs:label "Lea"
        - omar rdf:type Human
        - omar rdfs:label "Omar"
        - mug_1 rdf:type Mug
        - mug_1 belongsTo lea
        - mug_1 isOn nightstand_1
        - mug_2 rdf:type Mug
        - mug_2 belongsTo omar
        - mug_2 isOn nightstand_1
        - nightstand_1 rdf:type Nightstand
    turns:
      - say: Lea's mug is empty.
        expect:
          statements: [mug_1 hasFeature empty]
          absent: [mug_2 hasFeature empty]

  - id: this-bottle-is-mine-then-colour
    description: 'two turns; "this bottle is mine" (focus perceived before) then "my bottle" in a colour question'
    kb:
      all:
        - bottle_1 rdf:type Bottle
        - bottle_1 hasColor green
        - bottle_1 isOn shelf_1
        - bottle_2 rdf:type Bottle
        - bottle_2 hasColor orange
        - bottle_2 isOn shelf_1
        - shelf_1 rdf:type Shelf
    turns:
      - before:
          add:
            human: [human focusesOn bottle_2]
            myself: [human focusesOn bottle_2]
        say: This bottle is mine.
        expect:
          statements: [bottle_2 belongsTo human]
          absent: [bottle_1 belongsTo human]
      - say: what color is my bottle
        expect:
          answer: [orange]
          reply: orange
