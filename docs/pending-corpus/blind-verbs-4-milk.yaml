# A blind case (issue 10, round 4) kept verbatim but out of corpus/: it wants the action of 'to milk' typed
# Milk, which the common-sense ontology already has as a drink (disjoint with every situation), so such an
# action would make the model inconsistent. The verb's class is MilkAction (dialogs/resolution/verbal.py).
suite: blind-verbs-4
description: >
  Blind cases (round 4, farm scene) for verb grounding: unknown verbs keep their own
  class, phrasal verbs are their own lemma, ability/future are not orders, polite
  "can/could you" questions are orders, "X wants the Y" / "I want to VERB Y" desires,
  and place complements of put-like verbs.
kb:
  all:
    - tomas rdf:type Human
    - lily rdf:type Human
    - anna rdf:type Human
    - tomas rdfs:label "Tomas"
    - lily rdfs:label "Lily"
    - anna rdfs:label "Anna"
    - Cow rdfs:subClassOf Animal
    - Horse rdfs:subClassOf Animal
    - Dog rdfs:subClassOf Animal
    - Container rdfs:subClassOf Artifact
    - Bucket rdfs:subClassOf Container
    - Trough rdfs:subClassOf Container
    - Toolbox rdfs:subClassOf Container
    - Sack rdfs:subClassOf Container
    - Tool rdfs:subClassOf Artifact
    - Pitchfork rdfs:subClassOf Tool
    - Shovel rdfs:subClassOf Tool
    - Funnel rdfs:subClassOf Tool
    - Toy rdfs:subClassOf Artifact
    - Ball rdfs:subClassOf Toy
    - Building rdfs:subClassOf Location
    - Henhouse rdfs:subClassOf Building
    - Barn rdfs:subClassOf Building
    - Shed rdfs:subClassOf Building
    - Workbench rdfs:subClassOf Furniture
cases:
  - id: milk-ability-order-want-to-feed
    description: ability of a third person is no order; unknown verb Milk as order; "I want to feed" gives a Feed desire of the speaker, not Give
    kb:
      all:
        - cow_1 rdf:type Cow
        - cow_1 hasColor black
        - cow_2 rdf:type Cow
        - cow_2 hasColor white
        - cow_1 isIn barn_1
        - cow_2 isIn barn_1
        - barn_1 rdf:type Barn
    turns:
      - say: Tomas can milk the white cow.
        expect:
          absent: ['* desires *']
      - say: Milk the black cow, please.
        expect:
          statements:
            - 'human desires ?s'
            - '?s rdf:type Milk'
            - '?s performedBy myself'
            - '?s actsOnObject cow_1'
      - say: I want to feed the white cow.
        expect:
          statements:
            - 'human desires ?s'
            - '?s rdf:type Feed'
            - '?s actsOnObject cow_2'
          absent: ['* rdf:type Give', '* performedBy myself']

