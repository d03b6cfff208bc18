suite: thesis-aperitif-time
description: >
  "Aperitif Time" (thesis 6.2.3): the PR2 prepares a tray with the drinks the
  human asks for; "Give me the juice" can refer either to the orange juice or to
  the apple juice. Drinks: two juice bottles, a can of coke, a minibottle of
  wine, a tray on the table.
speaker: human
kb:
  all:
    - orange_juice rdf:type OrangeJuice
    - orange_juice rdfs:label "orange juice"
    - apple_juice rdf:type AppleJuice
    - apple_juice rdfs:label "apple juice"
    - coke_can rdf:type SodaCan
    - coke_can rdfs:label "coke"
    - wine_bottle rdf:type Wine
    - wine_bottle rdfs:label "wine"
    - tray_1 rdf:type Tray
    - table_1 rdf:type Table
    - tray_1 isOn table_1
    - orange_juice isOn table_1
    - apple_juice isOn table_1
    - coke_can isOn table_1
    - wine_bottle isOn table_1
cases:
  - id: give-me-the-juice-orange
    source: thesis 6.2.3, "Give me the juice" (orange or apple juice)
    turns:
      - say: Give me the juice.
        clarify:
          - question: orange.*apple|apple.*orange
            answer: The orange juice.
        expect:
          statements:
            - human desires ?act
            - ?act rdf:type Give
            - ?act performedBy myself
            - ?act actsOnObject orange_juice
            - ?act receivedBy human
          absent: ["* actsOnObject apple_juice"]

  - id: give-me-the-juice-apple
    source: thesis 6.2.3, "Give me the juice", the other answer
    turns:
      - say: Give me the juice.
        clarify:
          - question: orange.*apple|apple.*orange
            answer: the apple juice
        expect:
          statements:
            - ?act rdf:type Give
            - ?act actsOnObject apple_juice
          absent: ["* actsOnObject orange_juice"]

  - id: give-me-the-juice-perspective
    source: thesis 6.2.3 ("verbal commands that take into account the human perspective")
    description: The orange juice is hidden from the human (behind the can), so no question is needed.
    kb:
      human:
        - orange_juice isVisible false
        - apple_juice isVisible true
    turns:
      - say: Give me the juice.
        expect:
          statements:
            - ?act rdf:type Give
            - ?act actsOnObject apple_juice
            - ?act receivedBy human
          absent: ["* actsOnObject orange_juice"]

  - id: bring-me-the-wine
    source: thesis 6.2.3 (drinks asked for the aperitif), desire with "I would like you to"
    turns:
      - say: I would like you to bring me the wine.
        expect:
          statements:
            - human desires ?act
            - ?act rdf:type Bring
            - ?act performedBy myself
            - ?act actsOnObject wine_bottle
            - ?act receivedBy human

  - id: put-the-coke-on-the-tray
    source: thesis 6.2.3 (preparing the tray), table 5.1 put
    turns:
      - say: Can you put the coke on the tray?
        expect:
          statements:
            - human desires ?act
            - ?act rdf:type Put
            - ?act actsOnObject coke_can
            - ?act receivedBy tray_1

  - id: what-is-on-the-tray
    source: thesis 6.2.3 (the tray being prepared)
    kb:
      all:
        - coke_can isOn tray_1
    turns:
      - say: What is on the tray?
        expect:
          answer: [coke_can]
          reply: coke

  - id: give-me-a-beer-there-is-none
    source: thesis 6.2.3 (a drink that is not there)
    turns:
      - say: Give me the beer.
        expect:
          understood: false
          absent: ["* rdf:type Give"]

  - id: give-me-the-juice-the-orange-one
    source: "thesis 6.2.3, 'Give me the juice' answered elliptically ('orange' is also a colour)"
    turns:
      - say: give me the juice
        clarify:
          - question: orange.*apple|apple.*orange
            answer: the orange one
        expect:
          statements:
            - ?act actsOnObject orange_juice
          absent: ["* actsOnObject apple_juice"]

  - id: id-like-a-coke
    source: thesis 6.2.3 (the drinks the human desires), "I'd like..."
    turns:
      - say: i'd like a coke
        expect:
          statements:
            - human desires ?act
            - ?act rdf:type Give
            - ?act actsOnObject coke_can
            - ?act receivedBy human

  - id: can-i-have-the-wine
    source: "thesis 6.2.3: a request phrased as a question about the speaker ('Can I have...?')"
    turns:
      - say: Can I have the wine?
        expect:
          statements:
            - human desires ?act
            - ?act actsOnObject wine_bottle
            - ?act receivedBy human
