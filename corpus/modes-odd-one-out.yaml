suite: modes-odd-one-out
description: >
  The Odd One Out mode (thesis 6.2.2, figures 6.5-6.6; issue 14): the robot
  asks what each object it perceives but cannot classify is ("What is this
  white thing on the table?"), places a new class along the taxonomy with
  yes/no questions from the kinds of the objects it knows ("Is it a kind of
  tableware?"), then says which object is odd. Perception (`before`, or the
  case's kb) gives the segmented clusters as mere Objects with a colour.
speaker: human
kb:
  all:
    - table rdf:type Table
    - cup_1 rdf:type Cup
    - cup_1 isOn table
    - plate_1 rdf:type Plate
    - plate_1 isOn table
    - OBJ001 rdf:type Object
    - OBJ001 hasColor white
    - OBJ001 isOn table
  myself:
    - table isVisible true
    - cup_1 isVisible true
    - plate_1 isVisible true
    - OBJ001 isVisible true
cases:
  - id: rosie-mug-and-laptop
    source: "thesis figure 6.6 (Rosie: the white cluster is a mug, the black one a laptop: 'These objects are odd: my laptop')"
    mode: odd-one-out
    opening: ^what is this white thing on the table\?$
    kb:
      all: [OBJ002 rdf:type Object, OBJ002 hasColor black, OBJ002 isOn table]
      myself: [OBJ002 isVisible true]
    turns:
      - say: a mug
        clarify:
          - question: ^what is this black thing on the table\?$
            answer: my laptop
        expect:
          statements: [OBJ001 rdf:type Mug, OBJ002 rdf:type Laptop]
          reply: ^alright, it is a laptop\. .*the odd one out is the laptop.*tableware
          holds:
            myself: [OBJ001 rdf:type Tableware]

  - id: a-new-class-placed-along-the-taxonomy
    source: "issue 14: 'Is it a kind of tableware?' until the robot can place it (common ancestors of the known objects)"
    mode: odd-one-out
    opening: white thing
    turns:
      - say: it is a teacup
        clarify:
          - question: ^is it a kind of tableware\?$
            answer: "yes"
          - question: ^is it a kind of cup\?$
            answer: "no"
          - question: ^is it a kind of drinking vessel\?$
            answer: yes, it is
        expect:
          statements: [OBJ001 rdf:type Teacup, Teacup rdfs:subClassOf DrinkingVessel]
          holds:
            myself: [OBJ001 rdf:type Tableware]
          reply: a teacup is a kind of drinking vessel
      - say: give me the teacup
        expect:
          statements: ["?act actsOnObject OBJ001"]

  - id: the-speaker-names-the-kind
    source: "thesis figure 6.6 ('What is a Mug?' -> 'Tableware'): the kind may be said instead of yes or no"
    mode: odd-one-out
    turns:
      - say: a samovar
        clarify:
          - question: tableware
            answer: no, it is a kind of container
        expect:
          statements: [Samovar rdfs:subClassOf Container]
          absent: ["Samovar rdfs:subClassOf Tableware"]
          holds:
            myself: [OBJ001 rdf:type Container]

  - id: a-kind-it-does-not-know-either
    source: "thesis figure 6.6 ('my laptop' -> Computer -> 'What is a Computer?' -> Artifact), with two new classes"
    mode: odd-one-out
    turns:
      - say: a samovar
        clarify:
          - question: ^is it a kind of tableware\?$
            answer: it's a kind of zorglub
          - question: ^is a zorglub a kind of tableware\?$
            answer: "yes"
          - question: cup
            answer: "no"
          - question: drinking vessel
            answer: "no"
          - question: plate
            answer: "no"
        expect:
          statements: [Samovar rdfs:subClassOf Zorglub, Zorglub rdfs:subClassOf Tableware]
          holds:
            myself: [OBJ001 rdf:type Tableware]

  - id: the-breakfast-table-expects-tableware-and-food
    source: "thesis 6.2.2: 'objects that are neither Tableware or Food' are odd (the expected option)"
    mode: {name: odd-one-out, expected: [Tableware, Food]}
    kb:
      all: [banana_1 rdf:type Banana, banana_1 isOn table, OBJ002 rdf:type Object, OBJ002 isOn table]
      myself: [banana_1 isVisible true, OBJ002 isVisible true]
    turns:
      - say: a mug
        clarify:
          - question: what is this thing on the table
            answer: a laptop
        expect:
          reply: these objects are odd:? the laptop\.

  - id: everything-known-at-once
    source: "Odd One Out when perception gives no unknown object: the verdict straight away"
    mode: odd-one-out
    opening: I know every object here\. The odd one out is the laptop
    kb:
      all: [OBJ001 rdf:type Mug, laptop_1 rdf:type Laptop, laptop_1 isOn table]
      myself: [laptop_1 isVisible true]
    turns:
      - say: what is on the table?
        expect:
          answer: [cup_1, plate_1, OBJ001, laptop_1]

  - id: an-object-comes-into-view
    source: "thesis 6.2.2: the supervision updates ORO whenever an object enters the field of view"
    mode: odd-one-out
    turns:
      - before:
          add:
            all: [OBJ005 rdf:type Object, OBJ005 hasColor red, OBJ005 isOn table]
            myself: [OBJ005 isVisible true]
        say: a mug
        clarify:
          - question: red thing on the table
            answer: an apple
        expect:
          statements: [OBJ001 rdf:type Mug, OBJ005 rdf:type Apple]
          reply: the odd one out is the apple

  - id: a-question-in-the-middle
    source: "Odd One Out: the speaker asks something first; the robot answers, then asks again"
    mode: odd-one-out
    turns:
      - say: where is the cup?
        clarify:
          - question: ^what is this white thing on the table\?$
            answer: a mug
        expect:
          statements: [OBJ001 rdf:type Mug]
