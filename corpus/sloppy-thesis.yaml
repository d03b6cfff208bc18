suite: sloppy-thesis
description: >
  The thesis examples as people actually type them into a chat window: lower
  case, no punctuation, contractions without apostrophes, "pls", typos, short
  elliptic answers (the Aperitif Time pre-study found such inputs were what
  broke the original system). The scene is the living room of "Moving to
  London" (thesis 6.2.3), plus the bananas of chapter 5.
speaker: tom
kb:
  all:
    - myself rdfs:label "Jido"
    - tom rdf:type Human
    - jerry rdf:type Human
    - table rdf:type Table
    - cardBoardBox rdf:type CardBoardBox
    - cardBoardBox rdfs:label "cardboard box"
    - cardBoardBox isVisible true
    - toolbox rdf:type Toolbox
    - toolbox rdfs:label "toolbox"
    - toolbox isVisible true
    - toolbox isOn table
    - videoTape1 rdf:type VideoTape
    - videoTape1 rdfs:label "Lord of the Robots"
    - videoTape1 isOn table
    - videoTape1 isNextTo toolbox
    - videoTape1 isVisible true
    - videoTape2 rdf:type VideoTape
    - videoTape2 rdfs:label "Jido-E"
    - videoTape2 isIn cardBoardBox
  myself: [videoTape2 isVisible true]
  tom: [videoTape2 isVisible false]
  jerry: [videoTape2 isVisible true]
cases:
  - id: lowercase-no-punctuation-give
    source: thesis 6.2.3, "Jido, can you give me the video tape" typed sloppily
    turns:
      - say: jido can you give me the video tape
        expect:
          statements:
            - tom desires ?act
            - ?act rdf:type Give
            - ?act actsOnObject videoTape1
            - ?act receivedBy tom

  - id: pls-give-me-the-tape
    source: thesis 6.2.3, "give me..." with "pls" and the short label "tape"
    turns:
      - say: give me the tape pls
        expect:
          statements:
            - ?act rdf:type Give
            - ?act actsOnObject videoTape1

  - id: whats-in-the-box
    source: thesis 6.2.3, "What's in the box?" without apostrophe nor question mark
    speaker: jerry
    turns:
      - say: whats in the box
        clarify:
          - question: toolbox.*cardboard box|cardboard box.*toolbox
            answer: cardboard box
        expect:
          answer: [videoTape2]
          reply: Jido-E

  - id: whats-in-the-box-answer-the-cardboard-one
    source: thesis 6.2.3, elliptic answer "the cardboard one"
    speaker: jerry
    turns:
      - say: what is in the box
        clarify:
          - question: toolbox.*cardboard box|cardboard box.*toolbox
            answer: the cardboard one
        expect:
          answer: [videoTape2]

  - id: and-the-other-one
    source: thesis 6.2.3, "And where is the other tape?" typed in lower case without question mark
    speaker: jerry
    turns:
      - say: whats in the cardboard box
        expect:
          answer: [videoTape2]
      - say: and where is the other tape
        expect:
          reply: on the table|next to the toolbox

  - id: give-me-that-thing-on-the-left-pls
    source: thesis 5.1.1 ("this" = what the speaker focuses on), sloppy and vague
    turns:
      - before:
          add:
            tom: [tom pointsAt videoTape1, tom looksAt videoTape1]
        say: give me that thing on the left pls
        expect:
          statements:
            - ?act rdf:type Give
            - ?act actsOnObject videoTape1
            - ?act receivedBy tom

  - id: shouting-caps
    source: thesis 6.2.3, the order typed in capitals
    turns:
      - say: GIVE ME THE VIDEO TAPE!!!
        expect:
          statements:
            - ?act rdf:type Give
            - ?act actsOnObject videoTape1

  - id: extra-spaces-and-please
    source: thesis 6.2.3 ("please..." is a desire too)
    turns:
      - say: "  please   give me    the video tape  "
        expect:
          statements:
            - tom desires ?act
            - ?act actsOnObject videoTape1

  - id: where-is-the-tape-no-question-mark
    source: thesis 6.2.3 (Tom only sees the tape on the table)
    turns:
      - say: where is the tape
        expect:
          reply: table

  - id: banana-yellow-lowercase
    source: thesis figure 5.4 in lower case without the exclamation mark
    kb:
      tom: [banana_01 rdf:type Banana, banana_01 hasColor yellow]
    turns:
      - say: the yellow banana is big
        expect:
          statements: [banana_01 hasSize big]

  - id: banana-answer-just-the-colour
    source: thesis figure 5.6 answered with a bare adjective
    kb:
      tom:
        - banana_01 rdf:type Banana
        - banana_01 hasColor yellow
        - banana_02 rdf:type Banana
        - banana_02 hasColor green
    turns:
      - say: the banana is good
        clarify:
          - question: yellow.*green|green.*yellow
            answer: green
        expect:
          statements: [banana_02 hasFeature good]

  - id: typo-in-the-noun-is-not-guessed
    source: "failure case: a misspelt noun ('vidoe') must not be grounded to something random"
    turns:
      - say: give me the vidoe tape
        expect:
          understood: false
          absent: ["* rdf:type Give"]

  - id: gibberish
    source: failure case
    turns:
      - say: asdf qwerty zxcv
        expect:
          understood: false

  - id: nothing-like-that-here
    source: "failure case: no such object in the scene (algorithm 5.2.1, 'Couldn't resolve the group!')"
    turns:
      - say: give me the red banana
        expect:
          understood: false
          absent: ["* rdf:type Give"]

  - id: give-me-the-table
    source: "failure case: table 5.1 range check (give needs something graspable; a table is furniture)"
    turns:
      - say: give me the table
        expect:
          understood: false
          reply: table
          absent: ["* actsOnObject table"]

  - id: thanks-after-an-order
    source: thesis 6.2.3, social turn after an order
    turns:
      - say: can you give me the video tape?
        expect:
          statements: ["?act actsOnObject videoTape1"]
      - say: thx
        expect:
          absent: ["* rdf:type Give"]

  - id: wheres-jido-e
    source: thesis 6.2.3, a label as a name, no apostrophe, lower case
    turns:
      - say: wheres jido-e
        expect:
          answer: [cardBoardBox]

  - id: gimme-the-tape
    source: thesis 6.2.3, "give me..." as typed in a chat
    turns:
      - say: gimme the tape
        expect:
          statements:
            - tom desires ?act
            - ?act rdf:type Give
            - ?act actsOnObject videoTape1
            - ?act receivedBy tom

  - id: can-u-give-me-the-tape
    source: thesis 6.2.3, "u" for "you"
    turns:
      - say: can u give me the tape
        expect:
          statements:
            - ?act rdf:type Give
            - ?act performedBy myself
            - ?act actsOnObject videoTape1

  - id: i-want-the-tape
    source: thesis 6.2.3 (goal verbs want/need as desires)
    turns:
      - say: i want the tape
        expect:
          statements:
            - tom desires ?act
            - ?act actsOnObject videoTape1

  - id: give-the-tape-to-jerry
    source: thesis 6.2.3 (Tom and Jerry packing together), a recipient other than the speaker
    turns:
      - say: give the tape to jerry
        expect:
          statements:
            - tom desires ?act
            - ?act rdf:type Give
            - ?act actsOnObject videoTape1
            - ?act receivedBy jerry
          reply: "to Jerry"

  - id: where-are-the-tapes
    source: thesis 6.2.3, a plural question about both tapes (Tom knows the second one is in the box)
    turns:
      - say: where are the tapes
        expect:
          reply: (table.*box|box.*table)

  - id: hello-jido
    source: thesis 6.2.3, a greeting with the robot's name
    turns:
      - say: hello jido
        expect:
          absent: ["* rdf:type Give"]

  - id: thanks-jido
    source: thesis 6.2.3, thanks with the robot's name
    turns:
      - say: thanks jido
        expect:
          reply: welcome

  - id: can-you-see-jido-e
    source: thesis 6.2.3, the tape's label typed in lower case
    turns:
      - say: can you see jido-e?
        expect:
          answer: "yes"
