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
  - id: it-single-antecedent
    description: '"it" with a single object in the history resolves to it without asking'
    kb:
      all:
        - trowel_1 rdf:type Trowel
        - trowel_1 hasColor orange
    turns:
      - say: The trowel is muddy.
        expect:
          statements:
            - trowel_1 hasFeature muddy
      - say: pls give it to me
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject trowel_1'
            - '?a receivedBy lena'

  - id: it-two-antecedents-asks
    description: '"it" after a sentence mentioning two tools is ambiguous: the robot asks spade or rake'
    kb:
      all:
        - spade_1 rdf:type Spade
        - rake_1 rdf:type Rake
    turns:
      - say: The spade is next to the rake.
        expect:
          statements:
            - spade_1 isNextTo rake_1
      - say: Give it to me.
        clarify:
          - question: spade|rake
            answer: The rake.
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject rake_1'
          absent:
            - '* actsOnObject spade_1'

  - id: this-pot-focused
    description: '"this pot" with two pots and the speaker focusing on one resolves to the focused pot'
    kb:
      all:
        - pot_1 rdf:type Pot
        - pot_1 hasColor red
        - pot_2 rdf:type Pot
        - pot_2 hasColor green
        - lena focusesOn pot_2
    turns:
      - say: Give me this pot.
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject pot_2'
            - '?a receivedBy lena'
          absent:
            - '* actsOnObject pot_1'

  - id: this-one-focused-sloppy
    description: '"this one" with no noun, lowercase, speaker pointing and looking at one jar: resolves to it'
    kb:
      all:
        - jar_1 rdf:type Jar
        - jar_1 hasColor yellow
        - jar_2 rdf:type Jar
        - jar_2 hasColor white
        - lena pointsAt jar_1
        - lena looksAt jar_1
        - lena focusesOn jar_1
    turns:
      - say: this one is empty
        expect:
          statements:
            - jar_1 hasFeature empty
          absent:
            - jar_2 hasFeature empty

  - id: that-history-vs-pointing
    description: '"that" while the speaker points at a sack right after talking about the hose: two plausible antecedents, the robot asks'
    kb:
      all:
        - hose_1 rdf:type Hose
        - hose_1 hasColor green
        - sack_1 rdf:type Sack
        - sack_1 hasColor brown
    turns:
      - say: The hose is tangled.
        expect:
          statements:
            - hose_1 hasFeature tangled
      - before:
          add:
            myself:
              - lena pointsAt sack_1
            lena:
              - lena pointsAt sack_1
        say: can you give me that
        clarify:
          - question: hose|sack
            answer: the sack
        expect:
          statements:
            - '?a actsOnObject sack_1'
            - '?a receivedBy lena'
          absent:
            - '* actsOnObject hose_1'

  - id: same-pot-last-mentioned
    description: '"the same pot" refers to the last mentioned pot even with two pots and a jar mentioned in between'
    kb:
      all:
        - pot_1 rdf:type Pot
        - pot_1 hasSize small
        - pot_2 rdf:type Pot
        - pot_2 hasSize big
        - jar_1 rdf:type Jar
        - jar_1 hasColor green
    turns:
      - say: The small pot is cracked.
        expect:
          statements:
            - pot_1 hasFeature cracked
      - say: The green jar is empty.
        expect:
          statements:
            - jar_1 hasFeature empty
      - say: Give me the same pot.
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject pot_1'
          absent:
            - '* actsOnObject pot_2'

  - id: same-one-to-other-human
    description: '"the same one" after an order on the red trowel refers to that trowel, not the blue one'
    kb:
      all:
        - trowel_1 rdf:type Trowel
        - trowel_1 hasColor red
        - trowel_2 rdf:type Trowel
        - trowel_2 hasColor blue
    turns:
      - say: Give me the red trowel.
        expect:
          statements:
            - '?a actsOnObject trowel_1'
            - '?a receivedBy lena'
      - say: Now give the same one to Omar.
        expect:
          statements:
            - '?b rdf:type Give'
            - '?b actsOnObject trowel_1'
            - '?b receivedBy omar'
          absent:
            - '* actsOnObject trowel_2'

  - id: other-one-of-pair-where
    description: '"where is the other one?" after showing the blue basket refers to the yellow basket (pair)'
    kb:
      all:
        - basket_1 rdf:type Basket
        - basket_1 hasColor blue
        - basket_1 isIn shed_1
        - shed_1 rdf:type Shed
        - basket_2 rdf:type Basket
        - basket_2 hasColor yellow
        - basket_2 isOn bench_1
        - bench_1 rdf:type Bench
    turns:
      - say: Show me the blue basket.
        expect:
          statements:
            - '?a rdf:type Show'
            - '?a actsOnObject basket_1'
      - say: And where is the other one?
        expect:
          reply: bench

  - id: other-one-of-three-asks
    description: '"the other one" after the red bucket when there are three buckets: two candidates, the robot asks'
    kb:
      all:
        - bucket_1 rdf:type Bucket
        - bucket_1 hasColor red
        - bucket_2 rdf:type Bucket
        - bucket_2 hasColor black
        - bucket_3 rdf:type Bucket
        - bucket_3 hasColor white
    turns:
      - say: Give me the red bucket.
        expect:
          statements:
            - '?a actsOnObject bucket_1'
      - say: now give me teh other one
        clarify:
          - question: black|white
            answer: the white one
        expect:
          statements:
            - '?b rdf:type Give'
            - '?b actsOnObject bucket_3'
          absent:
            - '* actsOnObject bucket_2'

  - id: it-fact-two-antecedents-asks
    description: '"it is full" after "the tray is on the wheelbarrow" is ambiguous: the robot asks tray or wheelbarrow'
    kb:
      all:
        - tray_1 rdf:type Tray
        - wheelbarrow_1 rdf:type Wheelbarrow
    turns:
      - say: The tray is on the wheelbarrow.
        expect:
          statements:
            - tray_1 isOn wheelbarrow_1
      - say: it's full
        clarify:
          - question: tray|wheelbarrow
            answer: the wheelbarrow
        expect:
          statements:
            - wheelbarrow_1 hasFeature full
          absent:
            - tray_1 hasFeature full

  - id: it-in-polar-question
    description: '"it" in a polar question (typo "teh") refers to the only object mentioned before; answered from the KB'
    kb:
      all:
        - sprayer_1 rdf:type Sprayer
        - sprayer_1 isIn shed_1
        - shed_1 rdf:type Shed
    turns:
      - say: The sprayer is broken.
        expect:
          statements:
            - sprayer_1 hasFeature broken
      - say: is it in teh shed
        expect:
          answer: 'yes'

