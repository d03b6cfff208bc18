suite: phenomena-clarification
description: >
  Ambiguity that perspective filters cannot remove: the discrimination
  algorithm (thesis 3.2.3-3.2.4) picks the best discriminant, the robot asks a
  closed (or open) question, the answer is merged into the original sentence
  and resolution runs again (thesis 5.3.3, figure 5.6). Questions are
  deterministic and never about the feature being asked.
speaker: human
cases:
  - id: banana-is-good
    source: thesis figure 5.6
    kb:
      human: [banana_01 rdf:type Banana, banana_01 hasColor yellow, banana_02 rdf:type Banana, banana_02 hasColor green]
    turns:
      - say: The banana is good.
        clarify:
          - question: ^The yellow one or the green one\?$
            answer: The green one.
        expect:
          statements: [banana_02 hasFeature good]
          absent: [banana_01 hasFeature good]

  - id: candidates-are-answers
    kb:
      human: [banana_01 rdf:type Banana, banana_01 hasColor yellow, banana_02 rdf:type Banana, banana_02 hasColor green]
    turns:
      - say: give me the banana
        clarify:
          - question: yellow.*green
            answer: the yellow one
        expect:
          statements: ['human desires ?s', '?s actsOnObject banana_01']
          reply: Alright, I'll give you the yellow banana

  - id: which-box-by-type
    source: thesis 6.2.3 "Which box, the toolbox or the cardboard box?"
    speaker: jerry
    kb:
      jerry: [cardBoardBox rdf:type CardBoardBox, toolbox rdf:type Toolbox, videoTape2 rdf:type VideoTape, videoTape2 isIn cardBoardBox]
    turns:
      - say: What's in the box?
        clarify:
          - question: ^Which box, the (toolbox|cardboard box) or the (toolbox|cardboard box)\?$
            answer: the cardboard box
        expect:
          answer: [videoTape2]

  - id: this-box-with-pointing
    source: thesis 6.2.3, figure 6.10 (pointing resolves the demonstrative)
    speaker: jerry
    kb:
      jerry: [cardBoardBox rdf:type CardBoardBox, toolbox rdf:type Toolbox, videoTape2 rdf:type VideoTape, videoTape2 isIn cardBoardBox, 'videoTape2 rdfs:label "Jido-E"']
    turns:
      - say: What is in this box?
        before:
          add: {jerry: [jerry pointsAt cardBoardBox]}
        expect:
          answer: [videoTape2]
          reply: Jido-E

  - id: the-one-on-the-table
    kb:
      human: [cup_1 rdf:type Cup, cup_1 isOn table_1, cup_2 rdf:type Cup, cup_2 isIn cupboard_1, table_1 rdf:type Table, cupboard_1 rdf:type Cupboard]
    turns:
      - say: give me the cup
        clarify:
          - question: the one on the table|the one in the cupboard
            answer: the one on the table
        expect:
          statements: ['?s actsOnObject cup_1']

  - id: open-question-when-no-discriminant
    kb:
      human: [bottle_1 rdf:type Bottle, bottle_2 rdf:type Bottle]
    turns:
      - say: give me the bottle
        clarify:
          - question: ^Which bottle\? Give me more information\.$
            answer: bottle_2
        expect:
          statements: ['?s actsOnObject bottle_2']

  - id: never-ask-the-feature-asked
    source: thesis 5.3.3 "Which colour is the bottle?"
    kb:
      human: [bottle_1 rdf:type Bottle, bottle_1 hasColor blue, bottle_1 isOn table_1, bottle_2 rdf:type Bottle, bottle_2 hasColor red, bottle_2 isIn box_1, table_1 rdf:type Table, box_1 rdf:type Box]
    turns:
      - say: Which colour is the bottle?
        clarify:
          - question: ^The one on the table or the one in the box\?$
            answer: the one in the box
        expect:
          answer: [red]
          reply: red

  - id: two-rounds
    kb:
      human:
        - cup_1 rdf:type Cup
        - cup_1 hasColor red
        - cup_1 hasSize big
        - cup_2 rdf:type Cup
        - cup_2 hasColor red
        - cup_2 hasSize small
        - cup_3 rdf:type Cup
        - cup_3 hasColor blue
        - cup_3 hasSize small
    turns:
      - say: give me the cup
        clarify:
          - question: red.*blue|blue.*red|big.*small|small.*big
            answer: the red one
          - question: big.*small|small.*big
            answer: the small one
        expect:
          statements: ['?s actsOnObject cup_2']

  - id: deterministic-question
    description: the same ambiguity asks the same question every time
    kb:
      human: [ball_1 rdf:type Ball, ball_1 hasColor red, ball_1 hasSize big, ball_2 rdf:type Ball, ball_2 hasColor blue, ball_2 hasSize small]
    turns:
      - say: give me the ball
        clarify:
          - question: ^The red one or the blue one\?$
            answer: the blue one
        expect:
          statements: ['?s actsOnObject ball_2']

  - id: deterministic-question-again
    description: a fresh dialogue with the same scene asks exactly the same question
    kb:
      human: [ball_1 rdf:type Ball, ball_1 hasColor red, ball_1 hasSize big, ball_2 rdf:type Ball, ball_2 hasColor blue, ball_2 hasSize small]
    turns:
      - say: what size is the ball?
        clarify:
          - question: ^The red one or the blue one\?$
            answer: the red one
        expect:
          answer: [big]
          reply: ^The red ball is big\.$

  - id: answer-by-name
    kb:
      human: [tape_1 rdf:type VideoTape, 'tape_1 rdfs:label "Jido-E"', tape_2 rdf:type VideoTape, 'tape_2 rdfs:label "Casablanca"']
    turns:
      - say: give me the tape
        clarify:
          - question: Jido-E.*Casablanca|Casablanca.*Jido-E
            answer: Casablanca
        expect:
          statements: ['?s actsOnObject tape_2']
          reply: give you Casablanca

  - id: answer-ordinal
    kb:
      human: [banana_01 rdf:type Banana, banana_01 hasColor yellow, banana_02 rdf:type Banana, banana_02 hasColor green]
    turns:
      - say: give me the banana
        clarify:
          - question: yellow.*green
            answer: the second one
        expect:
          statements: ['?s actsOnObject banana_02']

  - id: gives-up-after-nonsense
    kb:
      human: [banana_01 rdf:type Banana, banana_01 hasColor yellow, banana_02 rdf:type Banana, banana_02 hasColor green]
    turns:
      - say: the banana is good
        clarify:
          - question: yellow.*green
            answer: the purple one
          - question: yellow.*green
            answer: the orange one
          - question: yellow.*green
            answer: the black one
        expect:
          understood: false
          reply: don't know which banana

  - id: new-order-drops-the-question
    kb:
      human: [banana_01 rdf:type Banana, banana_01 hasColor yellow, banana_02 rdf:type Banana, banana_02 hasColor green, cup_1 rdf:type Cup]
    turns:
      - say: give me the banana
        clarify:
          - question: yellow.*green
            answer: give me the cup
        expect:
          statements: ['?s actsOnObject cup_1']
          absent: ['* actsOnObject banana_01', '* actsOnObject banana_02']

  - id: several-sentences-one-ambiguous
    kb:
      human: [banana_01 rdf:type Banana, banana_01 hasColor yellow, banana_02 rdf:type Banana, banana_02 hasColor green, table_1 rdf:type Table]
    turns:
      - say: The banana is good. It is on the table.
        clarify:
          - question: yellow.*green
            answer: the green one
        expect:
          statements: [banana_02 hasFeature good, banana_02 isOn table_1]

  - id: do-you-mean-yes
    description: only one candidate can be described; a yes/no question
    kb:
      human: [bottle_1 rdf:type Bottle, bottle_1 isOn table_1, table_1 rdf:type Table, bottle_2 rdf:type Bottle]
    turns:
      - say: give me the bottle
        clarify:
          - question: ^Do you mean the one on the table\?$
            answer: "yes"
        expect:
          statements: ['?s actsOnObject bottle_1']

  - id: do-you-mean-no
    kb:
      human: [bottle_1 rdf:type Bottle, bottle_1 isOn table_1, table_1 rdf:type Table, bottle_2 rdf:type Bottle]
    turns:
      - say: give me the bottle
        clarify:
          - question: ^Do you mean the one on the table\?$
            answer: "no"
        expect:
          statements: ['?s actsOnObject bottle_2']
          absent: ['* actsOnObject bottle_1']

  - id: i-mean-the-green-one
    kb:
      human: [banana_01 rdf:type Banana, banana_01 hasColor yellow, banana_02 rdf:type Banana, banana_02 hasColor green]
    turns:
      - say: Hello. The banana is good.
        clarify:
          - question: ^The yellow one or the green one\?$
            answer: I mean the green one
        expect:
          statements: [banana_02 hasFeature good]
          reply: ^Alright\.$

  - id: negated-answer-picks-the-other
    description: '"not the yellow one" (a negated nominal group) leaves the other candidate'
    kb:
      human: [banana_01 rdf:type Banana, banana_01 hasColor yellow, banana_02 rdf:type Banana, banana_02 hasColor green]
    turns:
      - say: The banana is good.
        clarify:
          - question: yellow.*green
            answer: no, not the yellow one
        expect:
          statements: [banana_02 hasFeature good]
          absent: [banana_01 hasFeature good]

  - id: negated-answer-among-three
    description: a negated answer that leaves two candidates asks again about those two only
    kb:
      human: [cup_1 rdf:type Cup, cup_1 hasColor red, cup_2 rdf:type Cup, cup_2 hasColor blue,
              cup_3 rdf:type Cup, cup_3 hasColor white]
    turns:
      - say: give me the cup
        clarify:
          - question: red.*blue.*white|red.*white.*blue|blue.*red|white.*red
            answer: not the red one
          - question: blue.*white|white.*blue
            answer: the white one
        expect:
          statements: ['human desires ?s', '?s actsOnObject cup_3']
          absent: ['* actsOnObject cup_1', '* actsOnObject cup_2']
