suite: blind-anaphora-3
description: >
  Blind cases (round 3), hotel scene. Anaphora ("it", "this", "that one",
  "this one", "the other one", "the same one / the same tray"): ask when more
  than one plausible antecedent exists (history, focus, pointing), resolve
  silently when exactly one does.
kb:
  all:
    - Luggage rdfs:subClassOf Artifact
    - Suitcase rdfs:subClassOf Luggage
    - Umbrella rdfs:subClassOf Artifact
    - Bathrobe rdfs:subClassOf Artifact
    - Towel rdfs:subClassOf Artifact
    - Tray rdfs:subClassOf Artifact
    - Teapot rdfs:subClassOf Artifact
    - Cup rdfs:subClassOf Artifact
    - Vase rdfs:subClassOf Artifact
    - Key rdfs:subClassOf Artifact
    - Pillow rdfs:subClassOf Artifact
    - Lamp rdfs:subClassOf Artifact
    - Brochure rdfs:subClassOf Artifact
    - Map rdfs:subClassOf Artifact
    - Desk rdfs:subClassOf Furniture
    - Rack rdfs:subClassOf Furniture
    - Counter rdfs:subClassOf Furniture
    - Spa rdfs:subClassOf Location
    - Lobby rdfs:subClassOf Location
    - Lift rdfs:subClassOf Location
cases:
  - id: it-umbrella-or-suitcase-asks
    description: '"it" after a sentence naming two artifacts (umbrella, suitcase) is ambiguous for "bring it to me": the robot must ask'
    kb:
      all:
        - umbrella_1 rdf:type Umbrella
        - suitcase_1 rdf:type Suitcase
        - lobby_1 rdf:type Lobby
        - umbrella_1 isAt lobby_1
        - suitcase_1 isAt lobby_1
    turns:
      - say: The umbrella is next to the suitcase.
        expect:
          statements: [umbrella_1 isNextTo suitcase_1]
      - say: Please bring it to me.
        clarify:
          - question: umbrella|suitcase
            answer: The umbrella.
        expect:
          statements:
            - human desires ?s
            - '?s performedBy myself'
            - '?s actsOnObject umbrella_1'
            - '?s receivedBy human'
          absent: ['* actsOnObject suitcase_1']

  - id: this-key-focused-by-staff
    description: '"this key" with two keys, the speaker (a receptionist) focusing on one of them: resolves to the focused key without asking'
    speaker: omar
    kb:
      all:
        - omar rdf:type Human
        - omar rdfs:label "Omar"
        - key_red rdf:type Key
        - key_red hasColor red
        - key_green rdf:type Key
        - key_green hasColor green
        - omar focusesOn key_green
    turns:
      - say: This key is broken.
        expect:
          statements: [key_green hasFeature broken]
          absent: [key_red hasFeature broken]

  - id: it-history-tray-vs-pointed-vase
    description: '"give it to me" while the tray was just mentioned and the speaker now points at the vase: two plausible antecedents, the robot must confirm or ask'
    kb:
      all:
        - tray_1 rdf:type Tray
        - vase_1 rdf:type Vase
        - desk_1 rdf:type Desk
    turns:
      - say: The tray is on the desk.
        expect:
          statements: [tray_1 isOn desk_1]
      - before:
          add:
            myself: [human pointsAt vase_1, human looksAt vase_1, human focusesOn vase_1]
            human: [human pointsAt vase_1, human looksAt vase_1, human focusesOn vase_1]
        say: Give it to me.
        clarify:
          - question: vase|tray
            answer: The vase.
        expect:
          statements:
            - '?s actsOnObject vase_1'
            - '?s receivedBy human'
          absent: ['* actsOnObject tray_1']

  - id: other-one-towel-where
    description: '"the other one" after talking about the white towel is the blue towel (pair of towels); where-question answered from its location'
    kb:
      all:
        - towel_white rdf:type Towel
        - towel_white hasColor white
        - towel_blue rdf:type Towel
        - towel_blue hasColor blue
        - rack_1 rdf:type Rack
        - towel_blue isOn rack_1
    turns:
      - say: The white towel is wet.
        expect:
          statements: [towel_white hasFeature wet]
      - say: wheres the other one
        expect:
          answer: [rack_1]

  - id: same-tray-after-question
    description: '"the same tray" refers to the tray of the previous question (black one), although two trays exist'
    kb:
      all:
        - tray_black rdf:type Tray
        - tray_black hasColor black
        - tray_red rdf:type Tray
        - tray_red hasColor red
        - teapot_1 rdf:type Teapot
        - teapot_1 isOn tray_black
        - cup_1 rdf:type Cup
        - cup_1 isOn tray_red
    turns:
      - say: What is on the black tray?
        expect:
          answer: [teapot_1]
      - say: ok pls bring me the same tray
        expect:
          statements:
            - '?s performedBy myself'
            - '?s actsOnObject tray_black'
            - '?s receivedBy human'
          absent: ['* actsOnObject tray_red']

  - id: same-one-after-clarified-pillow
    description: 'after clarifying "the pillow" as the blue one, "the same one" is the blue pillow again, with no new question'
    kb:
      all:
        - omar rdf:type Human
        - omar rdfs:label "Omar"
        - pillow_blue rdf:type Pillow
        - pillow_blue hasColor blue
        - pillow_white rdf:type Pillow
        - pillow_white hasColor white
    turns:
      - say: Give me the pillow.
        clarify:
          - question: blue|white
            answer: The blue one.
        expect:
          statements:
            - '?s actsOnObject pillow_blue'
            - '?s receivedBy human'
      - say: now give the same one to omar
        expect:
          statements:
            - '?s actsOnObject pillow_blue'
            - '?s receivedBy omar'
          absent: ['* actsOnObject pillow_white']

  - id: it-not-the-guest
    description: '"it" after "the brown suitcase belongs to Dmitri" is the suitcase (a person is not "it", and cannot be carried): no question'
    kb:
      all:
        - dmitri rdf:type Human
        - dmitri rdfs:label "Dmitri"
        - suitcase_brown rdf:type Suitcase
        - suitcase_brown hasColor brown
        - suitcase_grey rdf:type Suitcase
        - suitcase_grey hasColor grey
        - lift_1 rdf:type Lift
    turns:
      - say: The brown suitcase belongs to Dmitri.
        expect:
          statements: ['suitcase_brown * dmitri']
      - say: Could you carry it to the lift?
        expect:
          statements:
            - '?s performedBy myself'
            - '?s actsOnObject suitcase_brown'
          absent: ['* actsOnObject dmitri', '* actsOnObject suitcase_grey']

  - id: this-one-pointed-lamp
    description: '"this one" with no history, the speaker pointing at and looking at one of two lamps: resolves to that lamp without asking'
    kb:
      all:
        - lamp_black rdf:type Lamp
        - lamp_black hasColor black
        - lamp_white rdf:type Lamp
        - lamp_white hasColor white
    turns:
      - before:
          add:
            myself: [human pointsAt lamp_black, human looksAt lamp_black]
            human: [human pointsAt lamp_black, human looksAt lamp_black]
        say: this one is dusty
        expect:
          statements: [lamp_black hasFeature dusty]
          absent: [lamp_white hasFeature dusty]

  - id: that-one-pointing-two-things
    description: '"that one" while the speaker points at both a brochure and a map on the reception counter: the robot must ask which'
    kb:
      all:
        - brochure_1 rdf:type Brochure
        - map_1 rdf:type Map
        - counter_1 rdf:type Counter
        - brochure_1 isOn counter_1
        - map_1 isOn counter_1
    turns:
      - before:
          add:
            myself: [human pointsAt brochure_1, human pointsAt map_1]
            human: [human pointsAt brochure_1, human pointsAt map_1]
        say: Can you give me that one?
        clarify:
          - question: brochure|map
            answer: The map.
        expect:
          statements:
            - '?s actsOnObject map_1'
            - '?s receivedBy human'
          absent: ['* actsOnObject brochure_1']
