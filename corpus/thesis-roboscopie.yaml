suite: thesis-roboscopie
description: >
  The Roboscopie theatre play (thesis 6.2.4): at the end Xavier talks to the
  PR2 ("Stop!", "Look at this phone!", "Everything is fake"); the sentences were
  typed and processed by Dialogs, "this phone" being the RED_PHONE the human
  focuses on. Symbolic facts came from a scenario-specific ontology.
speaker: human
kb:
  all:
    - RED_PHONE rdf:type Phone
    - RED_PHONE hasColor red
    - BLACK_PHONE rdf:type Phone
    - BLACK_PHONE hasColor black
    - LAMP rdf:type Lamp
    - HANGER rdf:type Hanger
    - table rdf:type Table
    - RED_PHONE isOn table
cases:
  - id: look-at-this-phone
    source: thesis 6.2.4 ("look at this phone" → human desires action1, action1 type Look, action1 receivedBy RED_PHONE)
    kb:
      human: [human focusesOn RED_PHONE]
    turns:
      - say: Look at this phone!
        expect:
          statements:
            - human desires ?act
            - ?act rdf:type Look
            - ?act receivedBy RED_PHONE
          absent: ["* receivedBy BLACK_PHONE"]

  - id: look-at-this-phone-pointing
    source: thesis 6.2.4, the focus given by perception just before the sentence (pointsAt ∧ looksAt → focusesOn)
    turns:
      - before:
          add:
            human: [human pointsAt BLACK_PHONE, human looksAt BLACK_PHONE]
        say: look at this phone
        expect:
          statements:
            - ?act rdf:type Look
            - ?act receivedBy BLACK_PHONE

  - id: stop
    source: thesis 6.2.4 (Xavier shouts "Stop!")
    turns:
      - say: Stop!
        expect:
          statements:
            - human desires ?act
            - ?act rdf:type Stop
            - ?act performedBy myself

  - id: this-phone-is-fake
    source: thesis 6.2.4 (Xavier explains the objects are fake)
    kb:
      human: [human focusesOn RED_PHONE]
    turns:
      - say: This phone is fake.
        expect:
          statements: [RED_PHONE hasFeature fake]
          absent: [BLACK_PHONE hasFeature fake]

  - id: look-at-the-lamp
    source: "thesis 6.2.4 (the objects of the stage: a phone, a lamp, a hanger)"
    turns:
      - say: Look at the lamp.
        expect:
          statements:
            - ?act rdf:type Look
            - ?act receivedBy LAMP

  - id: look-at-the-phone-which-one
    source: "thesis 6.2.4 scene without focus: two phones, a closed question on their colour"
    turns:
      - say: Look at the phone.
        clarify:
          - question: red.*black|black.*red
            answer: the red one
        expect:
          statements:
            - ?act rdf:type Look
            - ?act receivedBy RED_PHONE
