suite: blind-verbs-5
description: >
  Blind cases (round 5, group verbs) in a theatre / concert hall: verbs map to an
  action class only when they mean that action; unknown and phrasal verbs keep
  their own lemma as class; ability and future tense are not orders; "can you ...?"
  is a polite order; "X wants the N" and "I want to V N" are desires of X / of the
  speaker; put-like verbs carry their place complement.
speaker: marco
kb:
  all:
    - 'marco rdf:type Human'
    - 'marco rdfs:label "Marco"'
    - 'lucia rdf:type Human'
    - 'lucia rdfs:label "Lucia"'
    - 'ines rdf:type Human'
    - 'ines rdfs:label "Ines"'
    - 'MusicalInstrument rdfs:subClassOf Artifact'
    - 'Violin rdfs:subClassOf MusicalInstrument'
    - 'Harp rdfs:subClassOf MusicalInstrument'
    - 'Tambourine rdfs:subClassOf MusicalInstrument'
    - 'Mouthpiece rdfs:subClassOf Artifact'
    - 'Baton rdfs:subClassOf Artifact'
    - 'Metronome rdfs:subClassOf Artifact'
    - 'Accessory rdfs:subClassOf Artifact'
    - 'Crown rdfs:subClassOf Accessory'
    - 'Tiara rdfs:subClassOf Accessory'
    - 'Costume rdfs:subClassOf Artifact'
    - 'Prop rdfs:subClassOf Artifact'
    - 'Banner rdfs:subClassOf Prop'
    - 'Lamp rdfs:subClassOf Artifact'
    - 'Spotlight rdfs:subClassOf Lamp'
    - 'Furniture rdfs:subClassOf Artifact'
    - 'Furniture rdfs:subClassOf PhysicalSupport'
    - 'Stool rdfs:subClassOf Furniture'
    - 'Container rdfs:subClassOf Artifact'
    - 'Container rdfs:subClassOf PhysicalSupport'
    - 'Trunk rdfs:subClassOf Container'
    - 'Stage rdfs:subClassOf Location'
    - 'DressingRoom rdfs:subClassOf Location'
    - 'stage_1 rdf:type Stage'
    - 'dressing_room_1 rdf:type DressingRoom'
    - 'violin_1 rdf:type Violin'
    - 'violin_1 isIn dressing_room_1'
    - 'harp_1 rdf:type Harp'
    - 'harp_1 isOn stage_1'
    - 'harp_1 hasColor gold'
    - 'tambourine_1 rdf:type Tambourine'
    - 'tambourine_1 isOn stool_1'
    - 'mouthpiece_1 rdf:type Mouthpiece'
    - 'baton_1 rdf:type Baton'
    - 'baton_1 isOn stage_1'
    - 'metronome_1 rdf:type Metronome'
    - 'crown_1 rdf:type Crown'
    - 'crown_1 isIn trunk_1'
    - 'tiara_1 rdf:type Tiara'
    - 'tiara_1 isIn dressing_room_1'
    - 'banner_1 rdf:type Banner'
    - 'banner_1 hasColor red'
    - 'spotlight_1 rdf:type Spotlight'
    - 'stool_1 rdf:type Stool'
    - 'stool_1 isIn dressing_room_1'
    - 'trunk_1 rdf:type Trunk'
    - 'trunk_1 isOn stage_1'
cases:
  - id: want-you-to-tune-violin
    description: '"I want you to V N" with a verb unknown to the robot keeps its own class (Tune), performed by the robot'
    turns:
      - say: I want you to tune the violin.
        expect:
          statements: ['marco desires ?s', '?s rdf:type Tune', '?s performedBy myself', '?s actsOnObject violin_1']

  - id: sloppy-switch-on-spotlight
    description: sloppy phrasal-verb order "switch on" is its own class SwitchOn, not a bare Switch
    turns:
      - say: pls switch on teh spotlight
        expect:
          statements: ['marco desires ?s', '?s rdf:type SwitchOn', '?s performedBy myself', '?s actsOnObject spotlight_1']
          absent: ['* rdf:type Switch']

  - id: future-rollup-then-polite-order
    description: '"Ines will roll up the banner" is a future action, no desire; then Ines asks "can you roll up the banner?", a polite order'
    turns:
      - say: Ines will roll up the banner.
        expect:
          absent: ['* desires *', '* performedBy myself']
      - speaker: ines
        say: Can you roll up the banner?
        expect:
          statements: ['ines desires ?s', '?s rdf:type RollUp', '?s performedBy myself', '?s actsOnObject banner_1']

  - id: sloppy-ability-lift-then-order
    description: '"i can lift the harp" is an ability statement, not an order; "can u lift it?" is a polite order on the harp (anaphora)'
    turns:
      - say: i can lift the harp
        expect:
          absent: ['* desires *', '* performedBy myself']
      - say: can u lift it?
        expect:
          statements: ['marco desires ?s', '?s rdf:type Lift', '?s performedBy myself', '?s actsOnObject harp_1']

  - id: third-person-wants-crown-then-give
    description: '"Ines wants the crown" is a desire of Ines involving the crown, with no robot performer invented; then an explicit Give to Ines'
    turns:
      - say: Ines wants the crown.
        expect:
          statements: ['ines desires ?s', '?s * crown_1']
          absent: ['* performedBy myself', 'marco desires *']
      - say: Give the crown to Ines, please.
        expect:
          statements: ['marco desires ?s', '?s rdf:type Give', '?s performedBy myself', '?s actsOnObject crown_1', '?s receivedBy ines']

  - id: want-to-iron-costume-clarify
    description: '"I want to iron the costume" is a desired Iron situation on the costume; two costumes, so the robot asks which one'
    kb:
      all:
        - 'costume_1 rdf:type Costume'
        - 'costume_1 hasColor red'
        - 'costume_2 rdf:type Costume'
        - 'costume_2 hasColor green'
    turns:
      - say: I want to iron the costume.
        clarify:
          - question: red|green
            answer: The green one.
        expect:
          statements: ['marco desires ?s', '?s rdf:type Iron', '?s actsOnObject costume_2']
          absent: ['* actsOnObject costume_1', '* performedBy myself']

  - id: place-tiara-on-stool
    description: put-like verb "place" with an "on" place complement, said by another speaker; the stool appears in the desired situation
    speaker: lucia
    turns:
      - say: Place the tiara on the stool.
        expect:
          statements: ['lucia desires ?s', '?s performedBy myself', '?s actsOnObject tiara_1', '?s * stool_1']

  - id: sloppy-put-mouthpiece-in-trunk
    description: sloppy polite "can u put ... in teh trunk?" is an order whose situation has the mouthpiece and the trunk
    turns:
      - say: can u put the mouthpiece in teh trunk?
        expect:
          statements: ['marco desires ?s', '?s performedBy myself', '?s actsOnObject mouthpiece_1', '?s * trunk_1']

  - id: sloppy-take-is-not-give
    description: '"take the tambourine" is a robot action on the tambourine but not a Give and has no recipient; then "give it to Lucia" is a Give'
    turns:
      - say: take the tambourine
        expect:
          statements: ['marco desires ?s', '?s performedBy myself', '?s actsOnObject tambourine_1']
          absent: ['* rdf:type Give', '* receivedBy *']
      - say: Give it to Lucia.
        expect:
          statements: ['marco desires ?s', '?s rdf:type Give', '?s actsOnObject tambourine_1', '?s receivedBy lucia']
