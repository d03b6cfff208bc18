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

  # ------------------------------------------------------------------ issue 10: a kitchen of its own
  # What the blind cases of corpus/blind/questions.yaml do not cover, in another scene: Anna speaks,
  # Ben (a chef) and Carl (a waiter) are around; the robot sees the kettle, the red mug and Ben.
  - id: q10-what-is-colour
    description: "\"what is red?\" lists the red things, not the category of red"
    speaker: anna
    kb:
      all: &kitchen
        - "Human rdfs:subClassOf Agent"
        - "Chef rdfs:subClassOf Human"
        - "Waiter rdfs:subClassOf Human"
        - "Chef owl:disjointWith Waiter"
        - "Utensil rdfs:subClassOf Artifact"
        - "Mug rdfs:subClassOf Cup"
        - "Kettle rdfs:subClassOf Container"
        - "Pan rdfs:subClassOf Utensil"
        - "Ladle rdfs:subClassOf Utensil"
        - "Counter rdfs:subClassOf Furniture"
        - "Drawer rdfs:subClassOf Container"
        - "anna rdf:type Human"
        - "anna rdfs:label \"Anna\""
        - "ben rdf:type Chef"
        - "ben rdfs:label \"Ben\""
        - "carl rdf:type Waiter"
        - "carl rdfs:label \"Carl\""
        - "mug_1 rdf:type Mug"
        - "mug_1 hasColor red"
        - "mug_1 isOn counter_1"
        - "mug_2 rdf:type Mug"
        - "mug_2 hasColor white"
        - "mug_2 isOn counter_1"
        - "mug_1 isLeftOf mug_2"
        - "counter_1 rdf:type Counter"
        - "kettle_1 rdf:type Kettle"
        - "kettle_1 isNextTo mug_2"
        - "kettle_1 hasFeature hot"
        - "kettle_1 isOn counter_1"
        - "ladle_1 rdf:type Ladle"
        - "ladle_1 isIn drawer_1"
        - "drawer_1 rdf:type Drawer"
        - "pan_1 rdf:type Pan"
        - "pan_1 isBelow counter_1"
        - "pan_1 hasFeature dirty"
        - "myself sees kettle_1"
        - "myself sees mug_1"
        - "anna sees mug_2"
        - "ben sees pan_1"
        - "ben isIn kitchen_1"
        - "kitchen_1 rdf:type Kitchen"
        - "Kitchen rdfs:subClassOf Room"
        - "carl isIn kitchen_1"
        - "mug_1 isIn kitchen_1"
        - "ben hasInHand ladle_1"
        - "myself sees ben"
    turns:
      - say: "what is red?"
        expect: {"answer": ["mug_1"]}

  - id: q10-which-class-is-colour-sloppy
    description: "lower case, no question mark: the white one of the mugs"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "which mug is white"
        expect: {"answer": ["mug_2"]}

  - id: q10-what-is-feature
    description: "a feature with no category (\"hot\") names the things that have it"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "What is hot?"
        expect: {"answer": ["kettle_1"], "reply": "kettle"}

  - id: q10-what-thing-is-feature
    description: "\"what thing is dirty?\": a generic noun and a feature"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "what thing is dirty?"
        expect: {"answer": ["pan_1"]}

  - id: q10-which-class-is-feature
    description: "a super-class noun restricts the things with the feature"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "which utensil is dirty?"
        expect: {"answer": ["pan_1"]}

  - id: q10-what-is-feature-none
    description: "nothing is green: an empty answer, said"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "what is green?"
        expect: {"answer": [], "reply": "nothing is green"}

  - id: q10-what-is-feature-and-place
    description: "a feature and a place together"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "what is hot and on the counter"
        expect: {"answer": ["kettle_1"]}

  - id: q10-what-is-a-class
    description: "\"what is a ladle?\" stays a definition"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "what is a ladle?"
        expect: {"reply": "utensil"}

  - id: q10-what-is-a-class-subclass
    description: "a definition through the scene's taxonomy"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "What is a mug?"
        expect: {"answer": ["Cup"], "reply": "cup"}

  - id: q10-what-is-the-thing
    description: "\"what is the kettle?\" says what kind of thing a kettle is"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "what is the kettle?"
        expect: {"answer": ["Kettle"], "reply": "kind of container"}

  - id: q10-which-one-is-feature
    description: "\"which one\" after talking of mugs is a mug"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "where is the red mug?"
      - say: "which one is white?"
        expect: {"answer": ["mug_2"]}

  - id: q10-polar-on
    description: "a relation asked and held"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "is the kettle on the counter?"
        expect: {"answer": "yes", "reply": "^Yes, the kettle is on the counter"}

  - id: q10-polar-in-sloppy
    description: "no question mark"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "Is the ladle in the drawer"
        expect: {"answer": "yes"}

  - id: q10-polar-under
    description: "\"under\" is isBelow"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "is the pan under the counter?"
        expect: {"answer": "yes"}

  - id: q10-polar-next-to-described
    description: "the object told by its colour"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "Is the kettle next to the white mug?"
        expect: {"answer": "yes"}

  - id: q10-polar-left-of
    description: "a side relation asked, namesakes told apart in the reply"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "is the red mug on the left of the white mug?"
        expect: {"answer": "yes", "reply": "red mug is on the left of the white mug"}

  - id: q10-polar-plural
    description: "two subjects, one clause"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "are the mugs on the counter?"
        expect: {"answer": "yes", "reply": "the red mug and the white mug are on the counter"}

  - id: q10-polar-existential
    description: "\"is there a mug on the counter?\""
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "is there a mug on the counter?"
        expect: {"answer": "yes"}

  - id: q10-polar-anything-in
    description: "\"is anything in the drawer?\": \"anything\" is the subject"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "is anything in the drawer?"
        expect: {"answer": "yes"}

  - id: q10-polar-feature-other-value
    description: "a colour is functional: another colour says no"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "is the red mug white?"
        expect: {"answer": "no"}

  - id: q10-polar-feature-unknown
    description: "nothing known of that feature: open world"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "is the ladle clean?"
        expect: {"answer": "unknown"}

  - id: q10-polar-feature-yes
    description: "lower case, no question mark"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "is the kettle hot"
        expect: {"answer": "yes"}

  - id: q10-polar-class-inferred
    description: "a mug is a cup"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "is the red mug a cup?"
        expect: {"answer": "yes"}

  - id: q10-polar-class-disjoint-lower-name
    description: "a lower-case name; chefs are no waiters"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "is ben a waiter?"
        expect: {"answer": "no"}

  - id: q10-polar-class-yes
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "Is Ben a chef?"
        expect: {"answer": "yes"}

  - id: q10-polar-class-superclass
    description: "a chef is a human"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "is ben a human?"
        expect: {"answer": "yes"}

  - id: q10-polar-know-someone
    description: "Carl is in the robot's model"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "do you know Carl?"
        expect: {"answer": "yes", "reply": "I know Carl"}

  - id: q10-polar-know-thing
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "do you know the kettle?"
        expect: {"answer": "yes"}

  - id: q10-polar-know-nothing-named
    description: "an unknown name is someone the robot does not know"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "do you know the zorglub?"
        expect: {"answer": "no"}

  - id: q10-polar-see
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "do you see the kettle?"
        expect: {"answer": "yes"}

  - id: q10-polar-see-not
    description: "the robot sees other things and not the pan"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "can you see the pan?"
        expect: {"answer": "no"}

  - id: q10-polar-can-someone-see
    description: "another agent's perception"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "can Ben see the pan?"
        expect: {"answer": "yes"}

  - id: q10-polar-see-anything
    description: "\"anything\": yes, with what is seen"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "do you see anything?"
        expect: {"answer": "yes", "reply": "kettle"}

  - id: q10-polar-see-a-class
    description: "an indefinite object"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "do you see a mug?"
        expect: {"answer": "yes", "reply": "red mug"}

  - id: q10-polar-did-you
    description: "a past action of the robot"
    speaker: anna
    kb:
      all: *kitchen
      myself: ["act_9 rdf:type Bring", "act_9 performedBy myself", "act_9 actsOnObject mug_1", "act_9 receivedBy anna"]
      anna: ["act_9 rdf:type Bring", "act_9 performedBy myself", "act_9 actsOnObject mug_1", "act_9 receivedBy anna"]
    turns:
      - say: "did you bring me the red mug?"
        expect: {"answer": "yes", "reply": "brought you the red mug"}

  - id: q10-polar-did-someone
    description: "someone else's past action, another verb of the same action"
    speaker: anna
    kb:
      all: *kitchen
      myself: ["act_8 rdf:type Get", "act_8 performedBy carl", "act_8 actsOnObject pan_1"]
      anna: ["act_8 rdf:type Get", "act_8 performedBy carl", "act_8 actsOnObject pan_1"]
    turns:
      - say: "Did Carl take the pan?"
        expect: {"answer": "yes"}

  - id: q10-polar-did-you-not
    description: "the robot knows what it did"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "did you take the ladle?"
        expect: {"answer": "no", "reply": "didn't take the ladle"}

  - id: q10-polar-did-own-verb
    description: "a verb of its own class"
    speaker: anna
    kb:
      all: *kitchen
      myself: ["act_6 rdf:type Wash", "act_6 performedBy carl", "act_6 involves pan_1"]
      anna: ["act_6 rdf:type Wash", "act_6 performedBy carl", "act_6 involves pan_1"]
    turns:
      - say: "did carl wash the pan?"
        expect: {"answer": "yes", "reply": "washed"}

  - id: q10-what-do-you-see
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "what do you see?"
        expect: {"answer": ["kettle_1", "mug_1", "ben"]}

  - id: q10-what-does-someone-see
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "what does Ben see?"
        expect: {"answer": ["pan_1"]}

  - id: q10-what-can-i-see
    description: "the speaker's own view"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "what can I see?"
        expect: {"answer": ["mug_2"], "reply": "^You see the white mug"}

  - id: q10-which-do-you-see
    description: "a described object of perception"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "which mug do you see?"
        expect: {"answer": ["mug_1"]}

  - id: q10-how-many-do-you-see
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "how many mugs do you see?"
        expect: {"answer": ["mug_1"], "reply": "one mug"}

  - id: q10-what-classes-do-you-know
    description: "instances of a class in the robot's model"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "what utensils do you know?"
        expect: {"answer": ["ladle_1", "pan_1"]}

  - id: q10-which-people-do-you-know
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "which chefs do you know?"
        expect: {"answer": ["ben"]}

  - id: q10-who-do-you-know
    description: "agents of the robot's model"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "who do you know?"
        expect: {"answer": ["anna", "ben", "carl"]}

  - id: q10-what-do-you-know-about
    description: "the facts of the robot's model about a thing"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "what do you know about the kettle?"
        expect: {"reply": "(?=.*on the counter)(?=.*hot)"}

  - id: q10-who-is-name
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "who is Ben?"
        expect: {"answer": ["ben"], "reply": "chef"}

  - id: q10-who-is-lower-name
    description: "a lower-case name the tagger takes for an adjective"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "who is carl"
        expect: {"answer": ["carl"], "reply": "waiter"}

  - id: q10-who-is-contracted
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "who's ben"
        expect: {"answer": ["ben"]}

  - id: q10-where-two-relations
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "where is the kettle?"
        expect: {"reply": "(?=.*on the counter)(?=.*next to)"}

  - id: q10-where-sloppy
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "where's the ladle"
        expect: {"answer": ["drawer_1"], "reply": "in the drawer"}

  - id: q10-where-under
    description: "isBelow said \"under\"; implied places left out"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "where is the pan?"
        expect: {"answer": ["counter_1"], "reply": "^The pan is under the counter\\.$"}

  - id: q10-where-side
    description: "a side relation to a namesake, told apart"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "where is the red mug?"
        expect: {"reply": "(?=.*on the counter)(?=.*left of the white mug)"}

  - id: q10-where-person
    description: "a person's place"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "Where is Ben?"
        expect: {"answer": ["kitchen_1"], "reply": "in the kitchen"}

  - id: q10-which-at-left
    description: "the relational noun \"left\" with no anchor: the end of the row"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "which mug is on the left?"
        expect: {"answer": ["mug_1"], "reply": "red"}

  - id: q10-which-at-right-sloppy
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "which mug is at the right"
        expect: {"answer": ["mug_2"]}

  - id: q10-who-gave
    speaker: anna
    kb:
      all: *kitchen
      myself: ["act_7 rdf:type Give", "act_7 performedBy ben", "act_7 actsOnObject ladle_1", "act_7 receivedBy carl"]
      anna: ["act_7 rdf:type Give", "act_7 performedBy ben", "act_7 actsOnObject ladle_1", "act_7 receivedBy carl"]
    turns:
      - say: "who gave the ladle to Carl?"
        expect: {"answer": ["ben"], "reply": "Ben gave Carl the ladle"}

  - id: q10-what-did-give
    speaker: anna
    kb:
      all: *kitchen
      myself: ["act_7 rdf:type Give", "act_7 performedBy ben", "act_7 actsOnObject ladle_1", "act_7 receivedBy carl"]
      anna: ["act_7 rdf:type Give", "act_7 performedBy ben", "act_7 actsOnObject ladle_1", "act_7 receivedBy carl"]
    turns:
      - say: "what did Ben give to Carl?"
        expect: {"answer": ["ladle_1"]}

  - id: q10-who-did-give-to
    description: "a stranded \"to\""
    speaker: anna
    kb:
      all: *kitchen
      myself: ["act_7 rdf:type Give", "act_7 performedBy ben", "act_7 actsOnObject ladle_1", "act_7 receivedBy carl"]
      anna: ["act_7 rdf:type Give", "act_7 performedBy ben", "act_7 actsOnObject ladle_1", "act_7 receivedBy carl"]
    turns:
      - say: "who did Ben give the ladle to?"
        expect: {"answer": ["carl"]}

  - id: q10-what-did-give-dative
    description: "the only object is the receiver"
    speaker: anna
    kb:
      all: *kitchen
      myself: ["act_7 rdf:type Give", "act_7 performedBy ben", "act_7 actsOnObject ladle_1", "act_7 receivedBy carl"]
      anna: ["act_7 rdf:type Give", "act_7 performedBy ben", "act_7 actsOnObject ladle_1", "act_7 receivedBy carl"]
    turns:
      - say: "what did Ben give Carl?"
        expect: {"answer": ["ladle_1"]}

  - id: q10-who-took
    speaker: anna
    kb:
      all: *kitchen
      myself: ["act_8 rdf:type Get", "act_8 performedBy carl", "act_8 actsOnObject pan_1"]
      anna: ["act_8 rdf:type Get", "act_8 performedBy carl", "act_8 actsOnObject pan_1"]
    turns:
      - say: "who took the pan?"
        expect: {"answer": ["carl"]}

  - id: q10-what-did-take-lower
    description: "a lower-case name"
    speaker: anna
    kb:
      all: *kitchen
      myself: ["act_8 rdf:type Get", "act_8 performedBy carl", "act_8 actsOnObject pan_1"]
      anna: ["act_8 rdf:type Get", "act_8 performedBy carl", "act_8 actsOnObject pan_1"]
    turns:
      - say: "what did carl take?"
        expect: {"answer": ["pan_1"]}

  - id: q10-what-did-you-give
    speaker: anna
    kb:
      all: *kitchen
      myself: ["act_9 rdf:type Bring", "act_9 performedBy myself", "act_9 actsOnObject mug_1", "act_9 receivedBy anna"]
      anna: ["act_9 rdf:type Bring", "act_9 performedBy myself", "act_9 actsOnObject mug_1", "act_9 receivedBy anna"]
    turns:
      - say: "what did you bring me?"
        expect: {"answer": ["mug_1"]}

  - id: q10-what-did-own-verb
    description: "a verb of its own: the thing involved, not the performer"
    speaker: anna
    kb:
      all: *kitchen
      myself: ["act_6 rdf:type Wash", "act_6 performedBy carl", "act_6 involves pan_1"]
      anna: ["act_6 rdf:type Wash", "act_6 performedBy carl", "act_6 involves pan_1"]
    turns:
      - say: "what did Carl wash?"
        expect: {"answer": ["pan_1"]}

  - id: q10-what-did-someone-do
    speaker: anna
    kb:
      all: *kitchen
      myself: ["act_7 rdf:type Give", "act_7 performedBy ben", "act_7 actsOnObject ladle_1", "act_7 receivedBy carl"]
      anna: ["act_7 rdf:type Give", "act_7 performedBy ben", "act_7 actsOnObject ladle_1", "act_7 receivedBy carl"]
    turns:
      - say: "What did Ben do?"
        expect: {"reply": "Ben gave Carl the ladle"}

  - id: q10-whats-on
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "What's on the counter?"
        expect: {"answer": ["mug_1", "mug_2", "kettle_1"]}

  - id: q10-what-is-under
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "what is under the counter"
        expect: {"answer": ["pan_1"]}

  - id: q10-what-is-next-to
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "what is next to the white mug?"
        expect: {"answer": ["kettle_1"]}

  - id: q10-who-is-in
    description: "\"who\" asks for agents only"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "who is in the kitchen?"
        expect: {"answer": ["ben", "carl"]}

  - id: q10-what-is-in
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "what is in the kitchen?"
        expect: {"answer": ["ben", "carl", "mug_1"]}

  - id: q10-what-is-there
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "what is there"
        expect: {"reply": "mug|kettle"}

  - id: q10-what-is-here
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "What is here?"
        expect: {"answer": ["mug_2"], "reply": "white mug"}

  - id: q10-who-is-here
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "who is here?"
        expect: {"answer": ["ben"]}

  - id: q10-what-is-holding
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "what is Ben holding?"
        expect: {"answer": ["ladle_1"]}

  - id: q10-who-has
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "who has the ladle?"
        expect: {"answer": ["ben"]}

  - id: q10-what-is-stranded-under
    description: "the nearest of the chained places"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "what is the pan under?"
        expect: {"answer": ["counter_1"]}

  - id: q10-what-are-on
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "what are the mugs on?"
        expect: {"answer": ["counter_1"]}

  - id: q10-do-you-know-where
    description: "an embedded question"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "Do you know where the ladle is?"
        expect: {"answer": ["drawer_1"], "reply": "in the drawer"}

  - id: q10-can-you-tell-me-what
    description: "an embedded question in a request"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "can you tell me what you see?"
        expect: {"answer": ["kettle_1", "mug_1", "ben"]}

  - id: q10-what-can-you-do
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "What can you do"
        expect: {"reply": "give"}

  - id: q10-help
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "Help"
        expect: {"reply": "ask|tell", "absent": ["* rdf:type Help"]}

  - id: q10-help-exclaimed
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "help!"
        expect: {"reply": "ask|tell"}

  - id: q10-bye
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "is the kettle hot?"
        expect: {"answer": "yes"}
      - say: "goodbye"
        expect: {"reply": "bye"}

  - id: q10-embedded-who
    description: "an embedded \"who\" question"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "do you know who Ben is?"
        expect: {"answer": ["ben"], "reply": "chef"}

  - id: q10-embedded-what-in
    description: "an embedded question with a place"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "do you know what is in the drawer?"
        expect: {"answer": ["ladle_1"]}

  - id: q10-tell-me-about
    description: "\"tell me about X\" is what the robot knows about X"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "tell me about the kettle"
        expect: {"reply": "(?=.*counter)(?=.*hot)", "absent": ["* desires *"]}

  - id: q10-describe
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "describe the pan"
        expect: {"reply": "(?=.*under the counter)(?=.*dirty)", "absent": ["* desires *"]}

  - id: q10-tell-someone-is-an-order
    description: "telling someone else stays an order"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "tell Ben about the kettle"
        expect: {"statements": ["anna desires ?s", "?s * ben"]}

  - id: q10-passive
    description: "a passive question: its subject is the theme"
    speaker: anna
    kb:
      all: *kitchen
      myself: ["act_7 rdf:type Give", "act_7 performedBy ben", "act_7 actsOnObject ladle_1", "act_7 receivedBy carl"]
      anna: ["act_7 rdf:type Give", "act_7 performedBy ben", "act_7 actsOnObject ladle_1", "act_7 receivedBy carl"]
    turns:
      - say: "what was given to carl?"
        expect: {"answer": ["ladle_1"], "reply": "Ben gave Carl the ladle"}

  - id: q10-perfect
    description: "the present perfect asks about what was done"
    speaker: anna
    kb:
      all: *kitchen
      myself: ["act_7 rdf:type Give", "act_7 performedBy ben", "act_7 actsOnObject ladle_1", "act_7 receivedBy carl"]
      anna: ["act_7 rdf:type Give", "act_7 performedBy ben", "act_7 actsOnObject ladle_1", "act_7 receivedBy carl"]
    turns:
      - say: "what has Ben given to Carl?"
        expect: {"answer": ["ladle_1"], "reply": "Ben gave Carl the ladle"}

  - id: q10-did-anyone
    speaker: anna
    kb:
      all: *kitchen
      myself: ["act_8 rdf:type Get", "act_8 performedBy carl", "act_8 actsOnObject pan_1"]
      anna: ["act_8 rdf:type Get", "act_8 performedBy carl", "act_8 actsOnObject pan_1"]
    turns:
      - say: "did anyone take the pan?"
        expect: {"answer": "yes", "reply": "Carl took the pan"}

  - id: q10-what-is-visible
    description: "what the speaker sees"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "what is visible?"
        expect: {"answer": ["mug_2"]}

  - id: q10-who-is-on-none
    description: "nobody on the counter"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "who is on the counter?"
        expect: {"answer": [], "reply": "anyone"}

  - id: q10-lower-name-knows
    description: "lower-case names English does not know are names; Ben has no model: open world"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "does carl know ben?"
        expect: {"answer": "unknown"}

  - id: q10-features-apart
    description: "two mugs, each with its colour"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "what colour are the mugs?"
        expect: {"answer": ["red", "white"], "reply": "(?=.*red mug is red)(?=.*white mug is white)"}

  - id: q10-who-are-you
    description: "the robot says what it is"
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "who are you?"
        expect: {"answer": ["myself"], "reply": "^I am a robot"}

  - id: q10-who-am-i
    speaker: anna
    kb:
      all: *kitchen
    turns:
      - say: "who am I?"
        expect: {"answer": ["anna"], "reply": "Anna"}
