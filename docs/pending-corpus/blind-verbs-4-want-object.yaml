# A blind case (issue 10, round 4) kept verbatim but out of corpus/: it wants no Give in the situation
# 'i want the pitchfork' desires. The thesis' aperitif dialogue (corpus/thesis-aperitif-time.yaml, "i'd like a
# coke") makes it a Give received by the speaker, with its performer left open; we follow the thesis.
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
  - id: want-object-no-giver
    description: '"i want the pitchfork" (lower case) is a desire of the speaker involving the pitchfork, with no invented robot performer or Give'
    kb:
      all:
        - pitchfork_1 rdf:type Pitchfork
        - pitchfork_1 isIn barn_1
        - barn_1 rdf:type Barn
    turns:
      - say: i want the pitchfork
        expect:
          statements:
            - 'human desires ?s'
            - '?s * pitchfork_1'
          absent: ['* performedBy myself', '* rdf:type Give']

