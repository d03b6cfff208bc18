suite: blind-corrections-2
description: >
  Blind cases (garden scene) for naming the referent chosen by context (visibility,
  last mention, focus) with its distinguishing feature, and for corrections
  ("no, the other one", "no, the yellow one", "I meant the basket") that undo the
  previous turn and redo it with the corrected referent.
speaker: lena
kb:
  all:
    - Human rdfs:subClassOf Agent
    - 'lena rdf:type Human'
    - 'lena rdfs:label "Lena"'
    - 'omar rdf:type Human'
    - 'omar rdfs:label "Omar"'
    - Tool rdfs:subClassOf Artifact
    - Spade rdfs:subClassOf Tool
    - Rake rdfs:subClassOf Tool
    - Hose rdfs:subClassOf Tool
    - Container rdfs:subClassOf Artifact
    - Pot rdfs:subClassOf Container
    - Jar rdfs:subClassOf Container
    - Bucket rdfs:subClassOf Container
    - Basket rdfs:subClassOf Container
    - Sack rdfs:subClassOf Container
    - Bag rdfs:subClassOf Container
    - Tray rdfs:subClassOf Container
    - Wheelbarrow rdfs:subClassOf Artifact
    - Shelf rdfs:subClassOf Furniture
cases:
  - id: visible-sack-named
    description: two sacks, the speaker sees only the brown one; the order goes to it and the reply says "brown"
    kb:
      all:
        - sack_1 rdf:type Sack
        - sack_1 hasColor white
        - sack_2 rdf:type Sack
        - sack_2 hasColor brown
      myself:
        - lena sees sack_2
        - sack_1 isVisible true
        - sack_2 isVisible true
      lena:
        - lena sees sack_2
        - sack_1 isVisible false
        - sack_2 isVisible true
    turns:
      - say: Give me the sack, please.
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject sack_2'
            - '?a receivedBy lena'
          absent:
            - '* actsOnObject sack_1'
          reply: brown

  - id: last-mentioned-bag-named
    description: '"the bag" with two bags resolves to the bag just mentioned and the reply names it "orange"'
    kb:
      all:
        - bag_1 rdf:type Bag
        - bag_1 hasColor green
        - bag_2 rdf:type Bag
        - bag_2 hasColor orange
    turns:
      - say: The orange bag is torn.
        expect:
          statements:
            - bag_2 hasFeature torn
      - say: give me the bag
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject bag_2'
          absent:
            - '* actsOnObject bag_1'
          reply: orange

  - id: visible-pot-then-other-one
    description: the pot chosen by visibility is named ("red"); "no, the other one" undoes the order and redoes it on the blue pot
    kb:
      all:
        - pot_1 rdf:type Pot
        - pot_1 hasColor red
        - pot_2 rdf:type Pot
        - pot_2 hasColor blue
      myself:
        - lena sees pot_1
      lena:
        - lena sees pot_1
        - pot_1 isVisible true
        - pot_2 isVisible false
    turns:
      - say: Give me the pot.
        expect:
          statements:
            - '?a actsOnObject pot_1'
            - '?a receivedBy lena'
          reply: red
      - say: No, the other one.
        expect:
          removed:
            - '* actsOnObject pot_1'
          statements:
            - '* actsOnObject pot_2'
          absent:
            - '* actsOnObject pot_1'

  - id: history-rake-then-colour-correction
    description: the rake chosen by last mention is named ("green"); "no, the yellow one" moves the order to the yellow rake
    kb:
      all:
        - rake_1 rdf:type Rake
        - rake_1 hasColor green
        - rake_2 rdf:type Rake
        - rake_2 hasColor yellow
    turns:
      - say: The green rake is rusty.
        expect:
          statements:
            - rake_1 hasFeature rusty
      - say: Give me the rake.
        expect:
          statements:
            - '?a actsOnObject rake_1'
          reply: green
      - say: No, the yellow one.
        expect:
          removed:
            - '* actsOnObject rake_1'
          statements:
            - '* actsOnObject rake_2'

  - id: i-meant-the-basket
    description: '"I meant the basket" right after an order on the sack replaces the sack by the basket'
    kb:
      all:
        - sack_1 rdf:type Sack
        - basket_1 rdf:type Basket
    turns:
      - say: Give me the sack.
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject sack_1'
      - say: I meant the basket.
        expect:
          removed:
            - '* actsOnObject sack_1'
          statements:
            - '* actsOnObject basket_1'

  - id: fact-other-one-correction
    description: a fact about "the jar" goes to the jar just mentioned (reply says "blue"); "no, the other one" moves the fact to the white jar
    kb:
      all:
        - jar_1 rdf:type Jar
        - jar_1 hasColor blue
        - jar_2 rdf:type Jar
        - jar_2 hasColor white
        - shelf_1 rdf:type Shelf
    turns:
      - say: The blue jar is on the shelf.
        expect:
          statements:
            - jar_1 isOn shelf_1
      - say: The jar is cracked.
        expect:
          statements:
            - jar_1 hasFeature cracked
          reply: blue
      - say: No, the other one.
        expect:
          removed:
            - jar_1 hasFeature cracked
          statements:
            - jar_2 hasFeature cracked
          absent:
            - jar_1 hasFeature cracked

  - id: correction-after-clarification
    description: after a clarification chose the yellow basket, "no, the blue one" undoes it and gives the blue basket
    kb:
      all:
        - basket_1 rdf:type Basket
        - basket_1 hasColor yellow
        - basket_2 rdf:type Basket
        - basket_2 hasColor blue
    turns:
      - say: Give me the basket.
        clarify:
          - question: yellow|blue
            answer: The yellow one.
        expect:
          statements:
            - '?a actsOnObject basket_1'
      - say: No, the blue one.
        expect:
          removed:
            - '* actsOnObject basket_1'
          statements:
            - '* actsOnObject basket_2'

  - id: visible-spade-sloppy-correction
    description: lowercase order resolved by what the speaker sees (reply "black"), then "no the blue one" without comma corrects it
    kb:
      all:
        - spade_1 rdf:type Spade
        - spade_1 hasColor black
        - spade_2 rdf:type Spade
        - spade_2 hasColor blue
      myself:
        - lena sees spade_1
      lena:
        - lena sees spade_1
        - spade_1 isVisible true
        - spade_2 isVisible false
    turns:
      - say: give me the spade
        expect:
          statements:
            - '?a actsOnObject spade_1'
          reply: black
      - say: no the blue one
        expect:
          removed:
            - '* actsOnObject spade_1'
          statements:
            - '* actsOnObject spade_2'

  - id: visible-hose-show-chat
    description: chat-style "can u show me the hose" with two hoses, one visible to the speaker; the reply names it "green"
    kb:
      all:
        - hose_1 rdf:type Hose
        - hose_1 hasColor green
        - hose_2 rdf:type Hose
        - hose_2 hasColor red
      myself:
        - lena sees hose_1
      lena:
        - lena sees hose_1
        - hose_1 isVisible true
        - hose_2 isVisible false
    turns:
      - say: can u show me the hose
        expect:
          statements:
            - '?a rdf:type Show'
            - '?a actsOnObject hose_1'
          absent:
            - '* actsOnObject hose_2'
          reply: green

  - id: focused-tray-named
    description: '"this tray" resolved by the speaker''s focus is named in the reply with its colour ("white")'
    kb:
      all:
        - tray_1 rdf:type Tray
        - tray_1 hasColor white
        - tray_2 rdf:type Tray
        - tray_2 hasColor black
        - lena focusesOn tray_1
    turns:
      - say: Give me this tray.
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject tray_1'
          reply: white

  - id: i-meant-fact-sloppy
    description: lowercase "i meant the bucket" right after a fact about the wheelbarrow moves the fact to the bucket
    kb:
      all:
        - wheelbarrow_1 rdf:type Wheelbarrow
        - bucket_1 rdf:type Bucket
    turns:
      - say: the wheelbarrow is empty
        expect:
          statements:
            - wheelbarrow_1 hasFeature empty
      - say: i meant the bucket
        expect:
          removed:
            - wheelbarrow_1 hasFeature empty
          statements:
            - bucket_1 hasFeature empty

  - id: show-to-omar-size-correction
    description: showing "the pot" to Omar picks the small pot just mentioned (reply "small"); "no, the big one" redoes it with the big pot
    kb:
      all:
        - pot_1 rdf:type Pot
        - pot_1 hasSize small
        - pot_2 rdf:type Pot
        - pot_2 hasSize big
    turns:
      - say: The small pot is dry.
        expect:
          statements:
            - pot_1 hasFeature dry
      - say: Show the pot to Omar.
        expect:
          statements:
            - '?a actsOnObject pot_1'
            - '?a receivedBy omar'
          reply: small
      - say: no, the big one
        expect:
          removed:
            - '* actsOnObject pot_1'
          statements:
            - '* actsOnObject pot_2'
