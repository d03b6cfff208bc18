suite: thesis-learning
description: >
  Knowledge acquisition through dialogue: Point & Learn with Bert (thesis
  figure 6.4: a new object shown to the robot gets a type) and Odd One Out with
  Rosie (figure 6.6: the human describes an unknown object through concepts
  until one the robot knows, e.g. Mug → Tableware), plus "Learn that..." of
  5.3.3 and concept learning of 3.2.3.
speaker: human
cases:
  - id: point-and-learn-this-is-a-cup
    source: thesis figure 6.4 (5001 rdf:type Cup), the object pointed at
    kb:
      all: [obj_5001 isMoving true]
      human: [human pointsAt obj_5001]
    turns:
      - say: Learn that this is a cup.
        expect:
          statements: [obj_5001 rdf:type Cup]
          holds:
            myself: [obj_5001 rdf:type Cup]

  - id: point-and-learn-plain-statement
    source: thesis figure 6.4, without "learn that"
    kb:
      human: [human focusesOn obj_5001]
    turns:
      - say: This is a cup.
        expect:
          statements: [obj_5001 rdf:type Cup]

  - id: odd-one-out-rosies-mug
    source: thesis figure 6.6 (OBJ001 rdf:type Mug, Mug rdfs:subClassOf Tableware)
    kb:
      human: [human focusesOn OBJ001]
    turns:
      - say: Learn that this is a mug.
        expect:
          statements: [OBJ001 rdf:type Mug]
      - say: Mugs are tableware.
        expect:
          statements: [Mug rdfs:subClassOf Tableware]
          holds:
            myself: [OBJ001 rdf:type Tableware]

  - id: odd-one-out-laptop-is-a-computer
    source: thesis figure 6.6 ("my laptop" → Computer → Artifact)
    kb:
      human: [human focusesOn OBJ002]
    turns:
      - say: This is a computer.
        expect:
          statements: [OBJ002 rdf:type Computer]
      - say: Computers are artifacts.
        expect:
          statements: [Computer rdfs:subClassOf Artifact]
          holds:
            myself: [OBJ002 rdf:type Artifact]

  - id: odd-one-out-new-concept
    source: thesis figure 6.6 with a concept the common-sense ontology does not know (as Mug was for Rosie)
    kb:
      human: [human focusesOn OBJ003]
    turns:
      - say: Learn that this is a teacup.
        expect:
          statements: [OBJ003 rdf:type Teacup]
      - say: Teacups are tableware.
        expect:
          statements: [Teacup rdfs:subClassOf Tableware]
          holds:
            myself: [OBJ003 rdf:type Tableware]
            human: [OBJ003 rdf:type Tableware]

  - id: learnt-class-used-for-resolution
    source: "thesis 6.2.2 (Odd One Out): once learnt, the object is reasoned about through its category"
    kb:
      all: [OBJ004 rdf:type Teacup]
    turns:
      - say: Teacups are tableware.
        expect:
          statements: [Teacup rdfs:subClassOf Tableware]
      - say: Give me the tableware.
        expect:
          statements:
            - ?act rdf:type Give
            - ?act actsOnObject OBJ004

  - id: odd-one-out-what-is-a-teacup
    source: "thesis figure 6.6 ('What is a Mug?' → 'Tableware'): once taught, the robot can tell what the concept is"
    kb:
      all: [OBJ003 rdf:type Teacup]
    turns:
      - say: Teacups are tableware.
        expect:
          statements: [Teacup rdfs:subClassOf Tableware]
      - say: What is a teacup?
        expect:
          answer: [Tableware]
          reply: tableware

  - id: are-teacups-tableware
    source: thesis 3.2.3 / figure 6.6, a class-level polar question in the plural
    kb:
      all: [Teacup rdfs:subClassOf Tableware]
    turns:
      - say: Are teacups tableware?
        expect:
          answer: "yes"

  - id: odd-one-out-the-laptop-is-a-computer
    source: "thesis figure 6.6 (my laptop → Computer → Artifact), asked about by the object's id"
    kb:
      all: [OBJ002 rdf:type Laptop, OBJ001 rdf:type Mug]
    turns:
      - say: What kind of object is OBJ002?
        expect:
          answer: [Laptop]
      - say: Is OBJ002 a computer?
        expect:
          answer: "yes"
