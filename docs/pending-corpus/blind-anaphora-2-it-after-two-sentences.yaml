# A blind case (issue 10, round 2) kept verbatim but out of corpus/: it contradicts a thesis transcript.
# It wants "it" asked about when the last two statements named one thing each; the Moving to London
# dialogue (corpus/thesis-moving-to-london.yaml, turn 'Put it in the toolbox.' after 'And where is the
# other tape?') takes the last one spoken about, as the thesis' resolution step says (section 5.2:
# "the ID of the last object spoken about"). Run it with `dialogs eval docs/pending-corpus/<this file>`.
suite: blind-anaphora-2
description: >
  Blind cases (greenhouse scene) for anaphora. "it", "this", "that", "this one",
  "the same one", "the other one" resolve without asking when exactly one antecedent
  is plausible, and the robot asks when more than one is (recent history, or what the
  speaker points at).
speaker: lena
kb:
  all:
    - Human rdfs:subClassOf Agent
    - 'lena rdf:type Human'
    - 'lena rdfs:label "Lena"'
    - 'omar rdf:type Human'
    - 'omar rdfs:label "Omar"'
    - Tool rdfs:subClassOf Artifact
    - Trowel rdfs:subClassOf Tool
    - Spade rdfs:subClassOf Tool
    - Rake rdfs:subClassOf Tool
    - Hose rdfs:subClassOf Tool
    - Sprayer rdfs:subClassOf Tool
    - Container rdfs:subClassOf Artifact
    - Pot rdfs:subClassOf Container
    - Jar rdfs:subClassOf Container
    - Bucket rdfs:subClassOf Container
    - Basket rdfs:subClassOf Container
    - Sack rdfs:subClassOf Container
    - Tray rdfs:subClassOf Container
    - Wheelbarrow rdfs:subClassOf Artifact
    - Bench rdfs:subClassOf Furniture
    - Shed rdfs:subClassOf Building
cases:
  - id: it-after-two-sentences-asks
    description: '"it" with a jar and a pot mentioned in the last two turns: the robot asks which one before showing it to Omar'
    kb:
      all:
        - jar_1 rdf:type Jar
        - jar_1 hasColor yellow
        - pot_1 rdf:type Pot
        - pot_1 hasSize small
    turns:
      - say: The yellow jar is dusty.
        expect:
          statements:
            - jar_1 hasFeature dusty
      - say: The small pot is dry.
        expect:
          statements:
            - pot_1 hasFeature dry
      - say: show it to omar pls
        clarify:
          - question: jar|pot
            answer: the yellow jar
        expect:
          statements:
            - '?a rdf:type Show'
            - '?a actsOnObject jar_1'
            - '?a receivedBy omar'
          absent:
            - '* actsOnObject pot_1'
