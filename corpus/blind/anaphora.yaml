suite: blind-anaphora
description: >
  Blind cases (issue 10, group anaphora). Office / library scene with a service robot,
  the default speaker `human` and two colleagues, Lena and Marco. Pronouns and
  demonstratives ("it", "this", "that", "this one", "the same one", "the other one")
  are resolved without asking when exactly one antecedent is plausible, and the robot
  asks (or confirms) when several are (dialogue history vs. what the speaker points at or
  focuses on). "The same X" is the last mentioned X; "the other one" is the other of a pair.
kb:
  all:
    - 'Human rdfs:subClassOf Agent'
    - 'Book rdfs:subClassOf Artifact'
    - 'Atlas rdfs:subClassOf Book'
    - 'Dictionary rdfs:subClassOf Book'
    - 'Notebook rdfs:subClassOf Artifact'
    - 'Folder rdfs:subClassOf Artifact'
    - 'Binder rdfs:subClassOf Artifact'
    - 'Pen rdfs:subClassOf Artifact'
    - 'Marker rdfs:subClassOf Artifact'
    - 'Ruler rdfs:subClassOf Artifact'
    - 'Stapler rdfs:subClassOf Artifact'
    - 'Calculator rdfs:subClassOf Artifact'
    - 'Cable rdfs:subClassOf Artifact'
    - 'Laptop rdfs:subClassOf Artifact'
    - 'Envelope rdfs:subClassOf Artifact'
    - 'Crate rdfs:subClassOf Artifact'
    - 'Tray rdfs:subClassOf Artifact'
    - 'Lamp rdfs:subClassOf Artifact'
    - 'Projector rdfs:subClassOf Artifact'
    - 'Desk rdfs:subClassOf Furniture'
    - 'Shelf rdfs:subClassOf Furniture'
    - 'human rdf:type Human'
    - 'lena rdf:type Human'
    - 'lena rdfs:label "Lena"'
    - 'marco rdf:type Human'
    - 'marco rdfs:label "Marco"'
cases:
  - id: it-single-antecedent-from-history
    description: '"it" right after a sentence about one stapler resolves to that stapler, without asking'
    kb:
      all:
        - 'stapler_1 rdf:type Stapler'
        - 'stapler_1 hasColor black'
    turns:
      - say: The stapler is empty.
        expect:
          statements:
            - 'stapler_1 hasFeature empty'
      - say: Please give it to me.
        expect:
          statements:
            - 'human desires ?a'
            - '?a rdf:type Give'
            - '?a actsOnObject stapler_1'
            - '?a receivedBy human'

  - id: it-after-order-is-the-object
    description: '"it" after an order refers to the object acted upon (the speaker "me" is no "it" antecedent)'
    kb:
      all:
        - 'calculator_1 rdf:type Calculator'
    turns:
      - say: give me the calculator
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject calculator_1'
      - say: it is broken
        expect:
          statements:
            - 'calculator_1 hasFeature broken'

  - id: it-two-objects-in-last-sentence-asks
    description: '"it" after a sentence naming two artifacts (binder, laptop) is ambiguous: the robot asks, then uses the answer'
    kb:
      all:
        - 'binder_1 rdf:type Binder'
        - 'binder_1 hasColor blue'
        - 'laptop_1 rdf:type Laptop'
        - 'laptop_1 hasColor silver'
    turns:
      - say: The blue binder is next to the laptop.
        expect:
          statements:
            - 'binder_1 isNextTo laptop_1'
      - say: Give it to me.
        clarify:
          - question: binder|laptop
            answer: The laptop.
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject laptop_1'
          absent:
            - '* actsOnObject binder_1'

  - id: it-in-polar-question-two-antecedents-asks
    description: '"is it red?" after "the envelope is on the tray": envelope or tray, the robot asks before answering'
    kb:
      all:
        - 'envelope_1 rdf:type Envelope'
        - 'envelope_1 hasColor red'
        - 'tray_1 rdf:type Tray'
        - 'tray_1 hasColor grey'
    turns:
      - say: the envelope is on the tray
        expect:
          statements:
            - 'envelope_1 isOn tray_1'
      - say: is it red?
        clarify:
          - question: envelope|tray
            answer: the envelope
        expect:
          answer: 'yes'

  - id: this-cable-focused-among-two
    description: '"this cable" with two cables resolves to the one the speaker focuses on, without asking'
    kb:
      all:
        - 'cable_1 rdf:type Cable'
        - 'cable_1 hasColor white'
        - 'cable_2 rdf:type Cable'
        - 'cable_2 hasColor orange'
        - 'human focusesOn cable_2'
    turns:
      - say: Give me this cable.
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject cable_2'
          absent:
            - '* actsOnObject cable_1'

  - id: that-book-pointed-at
    description: '"that book" with an atlas and a dictionary resolves to the book the speaker points at (pointing given by perception just before)'
    kb:
      all:
        - 'atlas_1 rdf:type Atlas'
        - 'dictionary_1 rdf:type Dictionary'
    turns:
      - before:
          add:
            myself:
              - 'human pointsAt dictionary_1'
            human:
              - 'human pointsAt dictionary_1'
        say: can you give me that book
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject dictionary_1'
          absent:
            - '* actsOnObject atlas_1'

  - id: it-history-versus-pointing-asks
    description: '"it" when the last mentioned book (dictionary) differs from the one pointed at (atlas): the robot asks'
    kb:
      all:
        - 'atlas_1 rdf:type Atlas'
        - 'dictionary_1 rdf:type Dictionary'
    turns:
      - say: The dictionary is heavy.
        expect:
          statements:
            - 'dictionary_1 hasFeature heavy'
      - before:
          add:
            myself:
              - 'human pointsAt atlas_1'
            human:
              - 'human pointsAt atlas_1'
        say: Give it to me.
        clarify:
          - question: atlas|dictionary
            answer: The atlas.
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject atlas_1'
          absent:
            - '* actsOnObject dictionary_1'

  - id: this-folder-two-focused-asks
    description: '"this folder" while the speaker focuses on two folders: the robot asks which one'
    kb:
      all:
        - 'folder_1 rdf:type Folder'
        - 'folder_1 hasColor red'
        - 'folder_2 rdf:type Folder'
        - 'folder_2 hasColor yellow'
        - 'human focusesOn folder_1'
        - 'human focusesOn folder_2'
    turns:
      - say: Give me this folder.
        clarify:
          - question: red|yellow
            answer: the yellow one
        expect:
          statements:
            - '?a actsOnObject folder_2'
          absent:
            - '* actsOnObject folder_1'

  - id: same-folder-is-last-mentioned-folder
    description: '"the same folder" two turns later is the last mentioned folder, even though a pen was mentioned since'
    kb:
      all:
        - 'folder_1 rdf:type Folder'
        - 'folder_1 hasColor red'
        - 'folder_2 rdf:type Folder'
        - 'folder_2 hasColor yellow'
        - 'pen_1 rdf:type Pen'
        - 'pen_1 hasColor black'
    turns:
      - say: Give me the yellow folder.
        expect:
          statements:
            - '?a actsOnObject folder_2'
      - say: The black pen is empty.
        expect:
          statements:
            - 'pen_1 hasFeature empty'
      - say: Give Marco the same folder.
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject folder_2'
            - '?a receivedBy marco'
          absent:
            - '* actsOnObject folder_1'

  - id: same-one-after-fact
    description: '"the same one" is the cable just talked about, among two cables, without asking'
    kb:
      all:
        - 'cable_1 rdf:type Cable'
        - 'cable_1 hasColor grey'
        - 'cable_2 rdf:type Cable'
        - 'cable_2 hasColor white'
    turns:
      - say: the grey cable is broken
        expect:
          statements:
            - 'cable_1 hasFeature broken'
      - say: give me the same one
        expect:
          statements:
            - '?a actsOnObject cable_1'
          absent:
            - '* actsOnObject cable_2'

  - id: other-one-of-a-pair-of-pens
    description: '"the other one" after giving the red pen is the black pen (pair of that kind)'
    kb:
      all:
        - 'pen_1 rdf:type Pen'
        - 'pen_1 hasColor red'
        - 'pen_2 rdf:type Pen'
        - 'pen_2 hasColor black'
    turns:
      - say: Give me the red pen.
        expect:
          statements:
            - '?a actsOnObject pen_1'
      - say: Give me the other one.
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject pen_2'
          absent:
            - '* actsOnObject pen_1'

  - id: other-laptop-in-a-statement
    description: '"the other laptop" in a statement is the laptop not mentioned before'
    kb:
      all:
        - 'laptop_1 rdf:type Laptop'
        - 'laptop_1 hasColor silver'
        - 'laptop_2 rdf:type Laptop'
        - 'laptop_2 hasColor black'
        - 'desk_1 rdf:type Desk'
        - 'shelf_1 rdf:type Shelf'
    turns:
      - say: The silver laptop is on the desk.
        expect:
          statements:
            - 'laptop_1 isOn desk_1'
      - say: And the other laptop is on the shelf.
        expect:
          statements:
            - 'laptop_2 isOn shelf_1'
          absent:
            - 'laptop_1 isOn shelf_1'

  - id: other-one-after-clarification
    description: 'after the speaker chose the red folder in a clarification, "the other one" is the yellow folder'
    kb:
      all:
        - 'folder_1 rdf:type Folder'
        - 'folder_1 hasColor red'
        - 'folder_2 rdf:type Folder'
        - 'folder_2 hasColor yellow'
    turns:
      - say: Give me the folder.
        clarify:
          - question: red|yellow
            answer: The red one.
        expect:
          statements:
            - '?a actsOnObject folder_1'
      - say: give marco the other one
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject folder_2'
            - '?a receivedBy marco'

  - id: other-one-without-a-second-one
    description: '"the other one" when there is only one stapler cannot be grounded (thesis algorithm 5.2.3)'
    kb:
      all:
        - 'stapler_1 rdf:type Stapler'
    turns:
      - say: Give me the stapler.
        expect:
          statements:
            - '?a actsOnObject stapler_1'
      - say: Give me the other one.
        expect:
          understood: false

  - id: this-one-focused-statement
    description: '"this one" with no noun and no history resolves to the notebook the speaker focuses on'
    kb:
      all:
        - 'notebook_1 rdf:type Notebook'
        - 'notebook_1 hasColor green'
        - 'notebook_2 rdf:type Notebook'
        - 'notebook_2 hasColor blue'
        - 'human focusesOn notebook_2'
    turns:
      - say: This one is full.
        expect:
          statements:
            - 'notebook_2 hasFeature full'
          absent:
            - 'notebook_1 hasFeature full'

  - id: this-is-the-current-speakers-focus
    description: 'Lena says "this folder": her focus counts, not what Marco focuses on; no question'
    speaker: lena
    kb:
      all:
        - 'folder_1 rdf:type Folder'
        - 'folder_1 hasColor red'
        - 'folder_2 rdf:type Folder'
        - 'folder_2 hasColor yellow'
        - 'lena focusesOn folder_2'
        - 'marco focusesOn folder_1'
    turns:
      - say: Give me this folder.
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject folder_2'
            - '?a receivedBy lena'
          absent:
            - '* actsOnObject folder_1'

  - id: it-focus-agrees-with-history
    description: '"it" when the last mentioned pen is also the one focused on: a single antecedent, no question'
    kb:
      all:
        - 'pen_1 rdf:type Pen'
        - 'pen_1 hasColor red'
        - 'pen_2 rdf:type Pen'
        - 'pen_2 hasColor blue'
    turns:
      - say: The red pen is empty.
        expect:
          statements:
            - 'pen_1 hasFeature empty'
      - before:
          add:
            myself:
              - 'human focusesOn pen_1'
            human:
              - 'human focusesOn pen_1'
        say: Give it to me.
        expect:
          statements:
            - '?a actsOnObject pen_1'
          absent:
            - '* actsOnObject pen_2'

  - id: this-cable-noun-excludes-history
    description: '"this cable" after talking about the atlas: the noun excludes the atlas, the focused cable is taken'
    kb:
      all:
        - 'atlas_1 rdf:type Atlas'
        - 'cable_1 rdf:type Cable'
        - 'cable_1 hasColor white'
        - 'cable_2 rdf:type Cable'
        - 'cable_2 hasColor orange'
    turns:
      - say: The atlas is old.
        expect:
          statements:
            - 'atlas_1 hasFeature old'
      - before:
          add:
            myself:
              - 'human focusesOn cable_2'
            human:
              - 'human focusesOn cable_2'
        say: give me this cable
        expect:
          statements:
            - '?a actsOnObject cable_2'
          absent:
            - '* actsOnObject atlas_1'
            - '* actsOnObject cable_1'

  - id: it-in-w-question
    description: '"whats in it" after talking about the red crate asks for the content of that crate'
    kb:
      all:
        - 'crate_1 rdf:type Crate'
        - 'crate_1 hasColor red'
        - 'crate_2 rdf:type Crate'
        - 'crate_2 hasColor green'
        - 'ruler_1 rdf:type Ruler'
        - 'ruler_1 isIn crate_1'
        - 'marker_1 rdf:type Marker'
        - 'marker_1 isIn crate_1'
        - 'calculator_1 rdf:type Calculator'
        - 'calculator_1 isIn crate_2'
    turns:
      - say: the red crate is heavy
        expect:
          statements:
            - 'crate_1 hasFeature heavy'
      - say: whats in it
        expect:
          answer: [ruler_1, marker_1]

  - id: that-single-antecedent-polite-order
    description: '"can you give that to Marco?" after a sentence about the projector gives the projector'
    kb:
      all:
        - 'projector_1 rdf:type Projector'
    turns:
      - say: The projector is dusty.
        expect:
          statements:
            - 'projector_1 hasFeature dusty'
      - say: Can you give that to Marco?
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject projector_1'
            - '?a receivedBy marco'

  - id: same-one-sloppy
    description: '"pls give teh same one to marco" (typos, chat style) is the small envelope just given'
    kb:
      all:
        - 'envelope_1 rdf:type Envelope'
        - 'envelope_1 hasSize small'
        - 'envelope_2 rdf:type Envelope'
        - 'envelope_2 hasSize big'
    turns:
      - say: give me the small envelope
        expect:
          statements:
            - '?a actsOnObject envelope_1'
      - say: pls give teh same one to marco
        expect:
          statements:
            - '?a actsOnObject envelope_1'
            - '?a receivedBy marco'
          absent:
            - '* actsOnObject envelope_2'

  - id: it-pointed-no-history-polar
    description: '"is it broken?" with no history and the speaker pointing at one of two lamps: that lamp, no question'
    kb:
      all:
        - 'lamp_1 rdf:type Lamp'
        - 'lamp_1 hasFeature broken'
        - 'lamp_2 rdf:type Lamp'
        - 'human pointsAt lamp_1'
    turns:
      - say: Is it broken?
        expect:
          answer: 'yes'
