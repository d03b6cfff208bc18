suite: modes-point-and-learn
description: >
  The Point & Learn mode (thesis 6.2.2, figure 6.4; issue 14): the speaker
  points at an object the robot cannot classify (perception: "tom pointsAt
  obj_12", "obj_12 rdf:type Object") and says what it is. An unknown class is
  asked about ("What is a samovar?" -> "a kind of container") and learnt with
  the instance; the object can then be asked for by its new name. The `before`
  key of a turn carries the pointing and what perception sees.
speaker: tom
kb:
  all:
    - table rdf:type Table
    - cup_1 rdf:type Cup
    - cup_1 isOn table
cases:
  - id: known-class-learnt-at-once
    source: issue 14 (this is a teapot), thesis figure 6.4 ([5001 rdf:type Cup]); teapots are in the ontology
    mode: point-and-learn
    opening: show me something
    turns:
      - before:
          add:
            all: [obj_12 rdf:type Object, obj_12 isOn table]
            tom: [tom pointsAt obj_12]
        say: this is a teapot
        expect:
          statements: [obj_12 rdf:type Teapot]
          holds:
            myself: [obj_12 rdf:type Tableware]
      - say: give me the teapot
        expect:
          statements: ["?act rdf:type Give", "?act actsOnObject obj_12"]

  - id: unknown-class-asked-then-learnt
    source: "issue 14: 'What is a teapot?' -> 'a kind of container', the class and the instance added, confirmed"
    mode: point-and-learn
    turns:
      - before:
          add:
            all: [obj_12 rdf:type Object, obj_12 isOn table]
            tom: [tom pointsAt obj_12]
        say: this is a samovar
        clarify:
          - question: ^what is a samovar\?$
            answer: a kind of container
        expect:
          statements: [obj_12 rdf:type Samovar, Samovar rdfs:subClassOf Container]
          holds:
            myself: [obj_12 rdf:type Container]
            tom: [obj_12 rdf:type Container]
          reply: now I know.*samovar is a kind of container
      - say: give me the samovar
        expect:
          statements: ["?act rdf:type Give", "?act actsOnObject obj_12"]
          reply: samovar

  - id: unknown-class-of-an-unknown-class
    source: "thesis figure 6.6 (Rosie: 'What is a Computer?' -> 'Artifact'): asked until a known class is reached"
    mode: point-and-learn
    turns:
      - before:
          add:
            all: [obj_12 rdf:type Object]
            tom: [tom pointsAt obj_12]
        say: this is a samovar
        clarify:
          - question: what is a samovar
            answer: it is a kind of zorglub
          - question: what is a zorglub
            answer: a container
        expect:
          statements: [Samovar rdfs:subClassOf Zorglub, Zorglub rdfs:subClassOf Container]
          holds:
            myself: [obj_12 rdf:type Container]

  - id: what-is-this-asked-back
    source: "thesis figure 6.4 (Bert: '[does not know the object] How is it called?'), asked when the speaker asks"
    mode: point-and-learn
    turns:
      - before:
          add:
            all: [obj_12 rdf:type Object, obj_12 isOn table]
            tom: [tom pointsAt obj_12]
        say: what is this?
        clarify:
          - question: I don't know\. what is it\?
            answer: a teapot
        expect:
          statements: [obj_12 rdf:type Teapot]
          reply: it is a teapot

  - id: known-object-is-answered
    source: "Point & Learn: an object the robot knows is not asked about"
    mode: point-and-learn
    turns:
      - before:
          add:
            tom: [tom pointsAt cup_1]
        say: what is this?
        expect:
          answer: [Cup]
          reply: cup

  - id: the-pointing-moves-on
    source: "Point & Learn with two objects: the gesture of each turn grounds 'this'"
    mode: point-and-learn
    kb:
      all: [obj_12 rdf:type Object, obj_13 rdf:type Object]
    turns:
      - before:
          add:
            tom: [tom pointsAt obj_12]
        say: this is a samovar
        clarify:
          - question: samovar
            answer: a container
        expect:
          statements: [obj_12 rdf:type Samovar]
      - before:
          remove:
            tom: [tom pointsAt obj_12]
          add:
            tom: [tom pointsAt obj_13]
        say: this is a samovar too
        expect:
          statements: [obj_13 rdf:type Samovar]
          absent: ["* rdfs:subClassOf *"]

  - id: dont-know-leaves-the-class-unplaced
    source: "Point & Learn: the speaker cannot say what a samovar is; the object keeps its new class"
    mode: point-and-learn
    turns:
      - before:
          add:
            all: [obj_12 rdf:type Object]
            tom: [tom pointsAt obj_12]
        say: this is a samovar
        clarify:
          - question: samovar
            answer: I don't know
        expect:
          statements: [obj_12 rdf:type Samovar]
          absent: ["Samovar rdfs:subClassOf *"]
          reply: never mind

  - id: a-new-request-drops-the-question
    source: "Point & Learn: the speaker moves on instead of answering; the robot answers that"
    mode: point-and-learn
    turns:
      - before:
          add:
            all: [obj_12 rdf:type Object]
            tom: [tom pointsAt obj_12]
        say: this is a samovar
        clarify:
          - question: samovar
            answer: where is the cup?
        expect:
          answer: [table]
          reply: ^the cup is on the table\.$
      - say: a samovar is a container
        expect:
          statements: [Samovar rdfs:subClassOf Container]

  - id: learn-that-asks-too
    source: "thesis 5.3.3 ('Learn that...' creates a concept) within Point & Learn: the new class is asked about"
    mode: point-and-learn
    turns:
      - before:
          add:
            all: [obj_12 rdf:type Object]
            tom: [tom pointsAt obj_12]
        say: learn that this is a samovar
        clarify:
          - question: ^what is a samovar\?$
            answer: a kind of container
        expect:
          statements: [obj_12 rdf:type Samovar, Samovar rdfs:subClassOf Container]

  - id: a-placed-class-is-not-asked-about
    source: "Point & Learn: 'a samovar is a container' says what it is already"
    mode: point-and-learn
    turns:
      - say: a samovar is a container
        expect:
          statements: [Samovar rdfs:subClassOf Container]
