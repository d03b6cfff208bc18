suite: sloppy-aperitif-roboscopie
description: >
  Sloppy inputs in the scenes of "Aperitif Time" (thesis 6.2.3: drinks, a tray)
  and Roboscopie (6.2.4: phones on a stage). The Aperitif pre-study found that
  ill-formed and elliptic sentences were what the original system could not
  deal with; these are such inputs, with what a user means by them.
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
    - coke_can isOn tray_1
    - RED_PHONE rdf:type Phone
    - RED_PHONE hasColor red
    - BLACK_PHONE rdf:type Phone
    - BLACK_PHONE hasColor black
cases:
  - id: stop-in-capitals
    source: thesis 6.2.4 (Xavier shouts "Stop!")
    turns:
      - say: STOP
        expect:
          statements: ["human desires ?act", "?act rdf:type Stop", "?act performedBy myself"]

  - id: stop-it
    source: thesis 6.2.4, "Stop!" as people also say it
    turns:
      - say: stop it!
        expect:
          statements: ["human desires ?act", "?act rdf:type Stop", "?act performedBy myself"]

  - id: look-at-this-phone-exclamations
    source: thesis 6.2.4 ("look at this phone"), extra punctuation, no capital
    kb:
      human: [human focusesOn RED_PHONE]
    turns:
      - say: look at this phone!!
        expect:
          statements: ["?act rdf:type Look", "?act receivedBy RED_PHONE"]

  - id: look-at-that
    source: "thesis 6.2.4: a bare demonstrative, the focus tells what it is"
    kb:
      human: [human focusesOn BLACK_PHONE]
    turns:
      - say: look at that
        expect:
          statements: ["?act rdf:type Look", "?act receivedBy BLACK_PHONE"]

  - id: plz-bring-me-wine
    source: thesis 6.2.3, "plz" and a bare noun
    turns:
      - say: plz bring me wine
        expect:
          statements: ["human desires ?act", "?act rdf:type Bring", "?act actsOnObject wine_bottle", "?act receivedBy human"]

  - id: give-me-teh-wine
    source: thesis 6.2.3, the usual "teh" typo
    turns:
      - say: give me teh wine
        expect:
          statements: ["?act rdf:type Give", "?act actsOnObject wine_bottle"]

  - id: wheres-the-coke
    source: thesis 6.2.3, "where's" without apostrophe nor question mark
    turns:
      - say: wheres the coke
        expect:
          reply: on the tray

  - id: whats-on-the-tray
    source: thesis 6.2.3 (the tray being prepared)
    turns:
      - say: what's on the tray
        expect:
          answer: [coke_can]

  - id: the-orange-juice-pls
    source: thesis 6.2.3, "Give me the juice" answered with "pls"
    turns:
      - say: give me the juice
        clarify:
          - question: orange.*apple|apple.*orange
            answer: the orange juice pls
        expect:
          statements: ["?act actsOnObject orange_juice"]
          absent: ["* actsOnObject apple_juice"]

  - id: put-the-wine-on-the-tray-pls
    source: thesis 6.2.3 (preparing the tray)
    turns:
      - say: put the wine on the tray pls
        expect:
          statements: ["?act rdf:type Put", "?act actsOnObject wine_bottle", "?act receivedBy tray_1"]

  - id: juice-please-elliptic
    source: "thesis 6.2.3: an elliptic order of the kind the Aperitif pre-study collected"
    turns:
      - say: Juice please.
        clarify:
          - question: orange.*apple|apple.*orange
            answer: orange
        expect:
          statements: ["human desires ?act", "?act actsOnObject orange_juice", "?act receivedBy human"]

  - id: a-drink-that-is-not-there
    source: "failure case: no beer in the scene"
    turns:
      - say: beer pls
        expect:
          understood: false
          absent: ["* rdf:type Give"]
