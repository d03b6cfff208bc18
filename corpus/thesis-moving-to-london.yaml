suite: thesis-moving-to-london
description: >
  "Moving to London" (thesis 6.2.3, figures 5.1 and 6.10, table 6.3): Tom and
  Jerry pack their living room while Jido watches. Two video tapes (one on the
  table, one inside the cardboard box), a cardboard box and a toolbox. The
  robot's model and Tom's follow table 6.3 (Tom cannot see the tape in the
  box); Jerry, who just came in, sees the table, both boxes and the tape on the
  table, and does not know where the other tape is.
speaker: tom
kb:
  all:
    - myself rdfs:label "Jido"
    - tom rdf:type Human
    - tom rdfs:label "Tom"
    - jerry rdf:type Human
    - jerry rdfs:label "Jerry"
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
  myself:
    - videoTape2 rdf:type VideoTape
    - videoTape2 rdfs:label "Jido-E"
    - videoTape2 isIn cardBoardBox
    - videoTape2 isVisible true
  tom:
    - videoTape2 rdf:type VideoTape
    - videoTape2 rdfs:label "Jido-E"
    - videoTape2 isIn cardBoardBox
    - videoTape2 isVisible false
  jerry: []
cases:
  - id: tom-give-me-the-video-tape
    source: thesis 6.2.3, implicit disambiguation through visual perspective taking (table 6.3)
    description: Two tapes exist, but only the one on the table is visible to Tom, so no question is asked.
    turns:
      - say: Jido, can you give me the video tape
        expect:
          statements:
            - tom desires ?act
            - ?act rdf:type Give
            - ?act performedBy myself
            - ?act actsOnObject videoTape1
            - ?act receivedBy tom
          absent: ["* actsOnObject videoTape2"]

  - id: jerry-whats-in-the-box
    source: thesis 6.2.3, explicit disambiguation through verbal interaction (figure 6.10)
    speaker: jerry
    turns:
      - say: What's in the box?
        clarify:
          - question: which box.*(toolbox.*cardboard box|cardboard box.*toolbox)
            answer: The cardboard box.
        expect:
          answer: [videoTape2]
          reply: Jido-E
          absent: [videoTape2 isIn cardBoardBox]

  - id: jerry-points-at-this-box
    source: thesis 6.2.3, figure 6.10 (Jerry points at the cardboard box and looks at it; pointsAt ∧ looksAt → focusesOn)
    speaker: jerry
    turns:
      - before:
          add:
            jerry: [jerry pointsAt cardBoardBox, jerry looksAt cardBoardBox]
        say: What's in this box?
        expect:
          answer: [videoTape2]
          reply: Jido-E is in the cardboard box
          holds:
            jerry: [jerry focusesOn cardBoardBox]

  - id: jerry-points-while-asking-about-the-box
    source: "thesis 6.2.3, figure 6.10: the gesture (pointsAt ∧ looksAt → focusesOn) resolves 'the box' without a question"
    speaker: jerry
    turns:
      - before:
          add:
            jerry: [jerry pointsAt cardBoardBox, jerry looksAt cardBoardBox]
        say: What's in the box?
        expect:
          answer: [videoTape2]
          reply: Jido-E

  - id: jerry-where-is-the-other-tape
    source: thesis 6.2.3 ("And where is the other tape?" → "The other tape is on the table and next to the toolbox.")
    speaker: jerry
    turns:
      - say: What's in the box?
        clarify:
          - question: toolbox.*cardboard box|cardboard box.*toolbox
            answer: the cardboard box
        expect:
          answer: [videoTape2]
      - say: And where is the other tape?
        expect:
          reply: on the table and next to the toolbox|next to the toolbox and on the table

  - id: robot-perspective-would-be-ambiguous
    source: "thesis 6.2.3: from the robot's perspective (both tapes visible) the same order is ambiguous"
    description: Jerry is told where the second tape is and can see it, so he has to say which tape he means.
    speaker: jerry
    kb:
      jerry:
        - videoTape2 rdf:type VideoTape
        - videoTape2 rdfs:label "Jido-E"
        - videoTape2 isIn cardBoardBox
        - videoTape2 isVisible true
    turns:
      - say: Jido, can you give me the video tape?
        clarify:
          - question: Jido-E|Lord of the Robots|table|box
            answer: the one on the table
        expect:
          statements:
            - jerry desires ?act
            - ?act actsOnObject videoTape1
            - ?act receivedBy jerry
          absent: ["* actsOnObject videoTape2"]

  - id: tom-where-is-jido-e
    source: "thesis 6.2.3: labels as familiar names ('Jido-E')"
    turns:
      - say: Jido, where is Jido-E?
        expect:
          answer: [cardBoardBox]
          reply: Jido-E is in the cardboard box

  - id: tom-where-is-the-video-tape
    source: thesis 6.2.3 (Tom only sees the tape on the table)
    turns:
      - say: Where is the video tape?
        expect:
          reply: on the table

  - id: tom-what-is-on-the-table
    source: thesis 6.2.3 scene, "What is on the table?" (5.3.3)
    turns:
      - say: What is on the table?
        expect:
          answer: [toolbox, videoTape1]
          reply: Lord of the Robots|video tape

  - id: tom-is-the-tape-on-the-table
    source: thesis 6.2.3 scene, polar question on Tom's beliefs
    turns:
      - say: Is the video tape on the table?
        expect:
          answer: yes

  - id: tom-the-toolbox-is-next-to-the-box
    source: thesis 6.2.3 scene, a statement of information (5.3.1) in Tom's model
    turns:
      - say: The toolbox is next to the cardboard box.
        expect:
          statements: [toolbox isNextTo cardBoardBox]
          holds:
            tom: [toolbox isNextTo cardBoardBox]

  - id: tom-give-me-the-jido-e-tape
    source: thesis 6.2.3 (labels as names "familiar to the users")
    turns:
      - say: Give me Jido-E.
        expect:
          statements:
            - ?act rdf:type Give
            - ?act actsOnObject videoTape2
            - ?act receivedBy tom

  - id: tom-put-the-tape-in-the-box
    source: thesis 6.2.3 (packing), table 5.1 put
    turns:
      - say: Put the video tape in the cardboard box.
        expect:
          statements:
            - tom desires ?act
            - ?act rdf:type Put
            - ?act actsOnObject videoTape1
            - ?act receivedBy cardBoardBox

  - id: jido-what-do-you-see
    source: "thesis 6.2.3, table 6.3: the robot's own model (both tapes visible to the robot)"
    turns:
      - say: Jido, what do you see?
        expect:
          answer: [cardBoardBox, toolbox, videoTape1, videoTape2]
          reply: Jido-E

  - id: tom-what-can-i-see
    source: "thesis 6.2.3, table 6.3: visual perspective taking (Tom cannot see the tape in the box)"
    turns:
      - say: What can I see?
        expect:
          answer: [cardBoardBox, toolbox, videoTape1]

  - id: can-tom-see-jido-e
    source: "thesis 6.2.3, table 6.3: videoTape2 isVisible false in Tom's model"
    speaker: jerry
    turns:
      - say: Can Tom see Jido-E?
        expect:
          answer: "no"

  - id: tom-do-i-see-the-video-tape
    source: "thesis 6.2.3, table 6.3: the tape on the table is visible to Tom"
    turns:
      - say: Do I see the video tape?
        expect:
          answer: "yes"

  - id: tom-is-jido-e-in-the-cardboard-box
    source: thesis 6.2.3 (Tom packed the tape himself; a polar question on his beliefs)
    turns:
      - say: Is Jido-E in the cardboard box?
        expect:
          answer: "yes"

  - id: tom-take-the-tape-from-the-box
    source: "thesis 6.2.3 (packing): the source tells which tape; Tom knows the hidden tape is in the box (table 6.3)"
    turns:
      - say: Take the tape from the cardboard box.
        expect:
          statements:
            - tom desires ?act
            - ?act rdf:type Get
            - ?act actsOnObject videoTape2
            - ?act hasSource cardBoardBox
          absent: ["* actsOnObject videoTape1"]

  - id: jerry-whole-conversation
    source: "thesis 6.2.3, Jerry's questions continued: anaphora across turns ('it' = the last concept spoken about)"
    speaker: jerry
    turns:
      - say: What's in the box?
        clarify:
          - question: toolbox.*cardboard box|cardboard box.*toolbox
            answer: the cardboard box
        expect:
          answer: [videoTape2]
      - say: Give it to me.
        expect:
          statements:
            - jerry desires ?act
            - ?act rdf:type Give
            - ?act actsOnObject videoTape2
            - ?act receivedBy jerry
      - say: And where is the other tape?
        expect:
          reply: on the table and next to the toolbox
      - say: Put it in the toolbox.
        expect:
          statements:
            - ?act rdf:type Put
            - ?act actsOnObject videoTape1
            - ?act receivedBy toolbox

  - id: tom-the-toolbox-is-big-is-it
    source: thesis 6.2.3 scene, a fact told then asked back (5.3.1 and 5.3.3)
    turns:
      - say: The toolbox is big.
        expect:
          statements: [toolbox hasSize big]
      - say: Is the toolbox big?
        expect:
          answer: "yes"

  - id: jerry-give-me-the-box-on-the-table
    source: "thesis algorithm 5.2.2: a noun complement narrows the description (the box that is on the table)"
    speaker: jerry
    turns:
      - say: Give me the box on the table.
        expect:
          statements:
            - ?act rdf:type Give
            - ?act actsOnObject toolbox
            - ?act receivedBy jerry
          absent: ["* actsOnObject cardBoardBox"]

  - id: jerry-what-is-the-toolbox-on
    source: "thesis 5.3.3: a w-question on the object of a spatial relation"
    speaker: jerry
    turns:
      - say: What is the toolbox on?
        expect:
          answer: [table]
          reply: table

  - id: give-me-tom-is-refused
    source: "thesis 5.3.2: a role filler that cannot be an artifact ('give' needs something graspable) is refused"
    speaker: jerry
    turns:
      - say: Give me Tom.
        expect:
          understood: false
          reply: Tom
          absent: ["* rdf:type Give"]
