suite: phenomena-questions
description: >
  Questions are KB queries in the speaker's model, answered with labels
  (thesis 5.3.3): where (the most specific location predicates), what / which /
  who, feature questions, how many, and polar questions answered yes, no or
  "I don't know" under the open-world assumption.
speaker: human
kb:
  human:
    - tape_1 rdf:type VideoTape
    - 'tape_1 rdfs:label "Jido-E"'
    - tape_1 isIn box_1
    - box_1 rdf:type CardBoardBox
    - tape_2 rdf:type VideoTape
    - tape_2 isOn table_1
    - tape_2 isNextTo toolbox_1
    - table_1 rdf:type Table
    - toolbox_1 rdf:type Toolbox
    - bottle_1 rdf:type Bottle
    - bottle_1 hasColor blue
    - bottle_1 isOn table_1
cases:
  - id: where-is-with-location-not-the-location
    source: known failure of the original Dialogs ("where is X?" answered "the location")
    turns:
      - say: where is the bottle?
        expect:
          answer: [table_1]
          reply: ^The bottle is on the table\.$

  - id: where-several-places
    source: thesis 6.2.3 "The other tape is on the table and next to the toolbox."
    turns:
      - say: where is the video tape on the table?
        expect:
          answer: [table_1, toolbox_1]
          reply: on the table and next to the toolbox

  - id: where-uses-labels
    turns:
      - say: Where is Jido-E?
        expect:
          answer: [box_1]
          reply: ^Jido-E is in the cardboard box\.$

  - id: where-unknown
    kb:
      human: [cup_1 rdf:type Cup]
    turns:
      - say: where is the cup?
        expect:
          answer: []
          reply: I don't know where the cup is

  - id: what-is-in-the-box
    source: thesis 6.2.3 "What's in the box?" answered with the label
    turns:
      - say: What's in the cardboard box?
        expect:
          answer: [tape_1]
          reply: Jido-E

  - id: what-is-on-the-table
    source: thesis 5.3.3 "What is on the table?" -> find ?var [?var isOn table1]
    turns:
      - say: what is on the table?
        expect:
          answer: [tape_2, bottle_1]
          reply: and

  - id: which-is-on-the-table
    turns:
      - say: which tape is on the table?
        expect:
          answer: [tape_2]

  - id: stranded-preposition-what-is-x-on
    source: thesis 5.3.3, a w-question on the object of a spatial relation ("what is the toolbox on?")
    description: The stranded preposition is the asked slot, X isOn ?answer; the located group is the subject.
    turns:
      - say: What is the bottle on?
        expect:
          answer: [table_1]
          reply: ^The bottle is on the table\.$

  - id: stranded-preposition-which-describes-the-answer
    description: '"which box" both asks the slot of "in" and describes the answer; "the tape on the table" is no box.'
    kb:
      human: [tape_2 isNextTo box_2, box_2 rdf:type Toolbox]
    turns:
      - say: Which box is Jido-E in?
        expect:
          answer: [box_1]
          reply: ^Jido-E is in the cardboard box\.$
      - say: what is the other tape next to?
        expect:
          answer: [toolbox_1, box_2]
          reply: next to

  - id: stranded-preposition-of-a-relation-verb
    description: '"belong to" is the relation belongsTo; its stranded "to" is the asked slot'
    kb:
      human: [tom rdf:type Human, 'tom rdfs:label "Tom"']
    turns:
      - say: the bottle belongs to Tom
        expect:
          statements: [bottle_1 belongsTo tom]
      - say: Who does the bottle belong to?
        expect:
          answer: [tom]
          reply: ^The bottle belongs to Tom\.$

  - id: stranded-preposition-with-nothing-located
    description: '"what is in?" locates nothing: a question back, no KB query, nothing added'
    turns:
      - say: What is in?
        expect:
          understood: false

  - id: what-is-this
    kb:
      human: [human pointsAt bottle_1]
    turns:
      - say: what is this?
        expect:
          answer: [Bottle]
          reply: ^It is a bottle\.$

  - id: what-is-a-labelled-thing
    turns:
      - say: what is Jido-E?
        expect:
          answer: [VideoTape]
          reply: video tape

  - id: what-do-you-see
    kb:
      myself: [myself sees bottle_1, myself sees tape_2]
    turns:
      - say: what do you see?
        expect:
          answer: [bottle_1, tape_2]
          reply: ^I see the bottle and the video tape\.$

  - id: who-sees
    kb:
      human: [tom rdf:type Human, 'tom rdfs:label "Tom"', tom sees bottle_1]
    turns:
      - say: who sees the bottle?
        expect:
          answer: [tom]
          reply: Tom sees the bottle

  - id: who-is
    kb:
      human: [tom rdf:type Human, 'tom rdfs:label "Tom"']
    turns:
      - say: Who is Tom?
        expect:
          answer: [tom]
          reply: Tom is a human

  - id: what-colour
    turns:
      - say: what colour is the bottle?
        expect:
          answer: [blue]
          reply: ^The bottle is blue\.$

  - id: what-is-its-colour
    turns:
      - say: where is the bottle?
      - say: what is its colour?
        expect:
          answer: [blue]

  - id: what-colour-unknown
    turns:
      - say: what color is the cardboard box?
        expect:
          answer: []
          reply: I don't know what colour the cardboard box is

  - id: how-many
    turns:
      - say: how many tapes are there?
        expect:
          answer: [tape_1, tape_2]
          reply: two video tapes

  - id: how-many-on
    turns:
      - say: How many video tapes are on the table?
        expect:
          answer: [tape_2]
          reply: ^There is one video tape on the table\.$

  - id: how-many-do-you-see
    kb:
      myself: [myself sees bottle_1, myself sees tape_2, myself sees tape_1]
    turns:
      - say: how many tapes do you see?
        expect:
          answer: [tape_1, tape_2]
          reply: ^I see two video tapes\.$

  - id: polar-yes
    turns:
      - say: is the bottle on the table?
        expect:
          answer: "yes"
          reply: ^Yes

  - id: polar-unknown-open-world
    turns:
      - say: is the bottle next to the toolbox?
        expect:
          answer: unknown
          reply: I don't know

  - id: polar-no-when-impossible
    turns:
      - say: is the bottle a table?
        expect:
          answer: "no"

  - id: polar-type-yes
    turns:
      - say: is Jido-E a video tape?
        expect:
          answer: "yes"

  - id: can-you-reach
    source: brief "can you reach this tape?" (open world)
    kb:
      human: [human pointsAt tape_2]
    turns:
      - say: can you reach this tape?
        expect:
          answer: unknown
          absent: ['* desires *']
      - say: can you reach this tape?
        before:
          add: {myself: [myself reaches tape_2]}
        expect:
          answer: "yes"

  - id: is-there
    turns:
      - say: is there a bottle on the table?
        expect:
          answer: "yes"

  - id: questions-add-nothing-but-active-concepts
    turns:
      - say: where is the bottle?
        expect:
          absent: ['* isOn *', '* desires *', '* hasColor *']
          holds: {myself: [bottle_1 rdf:type ActiveConcept]}

  - id: whose-is-it
    kb:
      human: [tape_2 belongsTo human]
    turns:
      - say: whose tape is on the table?
      - say: whose tape is it?
        expect:
          answer: [human]
          reply: belongs to you

  - id: where-am-i
    kb:
      human: [human isNextTo table_1]
    turns:
      - say: where am I?
        expect:
          answer: [table_1]
          reply: ^You are next to the table\.$

  - id: what-can-you-do
    description: the answer comes from the action library
    turns:
      - say: what can you do?
        expect:
          reply: ^I can get, put, give
          absent: ['* desires *']

  - id: namesakes-told-apart
    kb:
      human: [bottle_2 rdf:type Bottle, bottle_2 hasColor red, bottle_2 isOn table_1]
    turns:
      - say: what is on the table?
        expect:
          answer: [tape_2, bottle_1, bottle_2]
          reply: the blue bottle.*the red bottle|the red bottle.*the blue bottle

  - id: visible-is-a-perspective-fact
    kb:
      human: [bottle_1 isVisible false]
      myself: [bottle_1 rdf:type Bottle, bottle_1 isVisible true]
    turns:
      - say: is the bottle visible?
        expect:
          answer: "no"

  - id: which-things-can-i-see
    kb:
      human: [tape_2 isVisible true, tape_1 isVisible false]
    turns:
      - say: which tapes can I see?
        expect:
          answer: [tape_2]

  - id: what-is-a-class
    turns:
      - say: what is a banana?
        expect:
          answer: [Fruit]
          reply: ^A banana is a fruit\.$

  - id: class-level-polar-question
    turns:
      - say: are bananas fruits?
        expect:
          answer: "yes"
      - say: are bananas tables?
        expect:
          answer: "no"

  - id: feature-of-generic-things-described-by-a-place
    source: issue 5 follow-up, "the things" next to the toolbox once marked the whole ontology as active
    kb:
      human: [tape_2 hasColor black]
    turns:
      - say: what colour are the things next to the toolbox?
        expect:
          answer: [black]
          reply: black
          statements: [tape_2 rdf:type ActiveConcept]
          absent: [VideoTape rdf:type ActiveConcept, black rdf:type ActiveConcept,
                   bottle_1 rdf:type ActiveConcept, human rdf:type ActiveConcept]

  - id: identity-of-the-thing-described-by-a-place
    turns:
      - say: what is the thing next to the toolbox?
        expect:
          answer: [VideoTape]
          reply: video tape
          absent: [Toolbox rdf:type ActiveConcept, table_1 rdf:type ActiveConcept]

  - id: polar-subject-described-by-a-place
    source: the place says which bottle; the attribute is what is asked
    kb:
      human: [bottle_2 rdf:type Bottle, bottle_2 hasColor red, bottle_2 isIn box_1]
    turns:
      - say: is the bottle on the table blue?
        expect:
          answer: "yes"

  - id: generic-things-are-individuals-not-colours
    kb:
      human: [tape_1 hasColor black]
    turns:
      - say: what colour are the things in the cardboard box?
        expect:
          answer: [black]
          absent: [Color rdf:type ActiveConcept, black rdf:type ActiveConcept]

  - id: too-many-things-asks-for-more
    source: an unconstrained group over a crowded scene is not listed
    kb:
      human: [ball_1 rdf:type Ball, ball_2 rdf:type Ball, ball_3 rdf:type Ball, ball_4 rdf:type Ball,
              ball_5 rdf:type Ball, ball_6 rdf:type Ball, ball_7 rdf:type Ball, ball_8 rdf:type Ball,
              ball_9 rdf:type Ball, ball_10 rdf:type Ball, ball_11 rdf:type Ball, ball_12 rdf:type Ball]
    turns:
      - say: what colour are the things?
        expect:
          understood: false
          reply: too many .*more information
