suite: thesis-chapter5
description: >
  The worked examples of thesis chapter 5 (figures 5.1, 5.4, 5.5, 5.6 and the
  text of sections 5.3.1-5.3.3), with the initial knowledge of each figure in
  the human's model (queries go to the speaker's model, thesis 5.3).
speaker: human
cases:
  - id: fig-5.4-yellow-banana-is-big
    source: thesis, figure 5.4 (informational content extraction)
    kb:
      human:
        - banana_01 rdf:type Banana
        - banana_01 hasColor yellow
    turns:
      - say: The yellow banana is big!
        expect:
          statements: [banana_01 hasSize big]
          absent: [banana_01 hasFeature big]

  - id: fig-5.5-give-me-the-banana
    source: thesis, figure 5.5 (processing an order)
    kb:
      human:
        - banana_01 rdf:type Banana
        - banana_01 hasColor yellow
    turns:
      - say: Give me the banana.
        expect:
          statements:
            - human desires ?act
            - ?act rdf:type Give
            - ?act performedBy myself
            - ?act actsOnObject banana_01
            - ?act receivedBy human

  - id: fig-5.6-the-banana-is-good
    source: thesis, figure 5.6 (ambiguity resolution by a closed question)
    kb:
      human:
        - banana_01 rdf:type Banana
        - banana_01 hasColor yellow
        - banana_02 rdf:type Banana
        - banana_02 hasColor green
    turns:
      - say: The banana is good.
        clarify:
          - question: yellow.*green|green.*yellow
            answer: The green one.
        expect:
          statements: [banana_02 hasFeature good]
          absent: [banana_01 hasFeature good]

  - id: fig-5.6-answered-with-the-noun
    source: thesis, figure 5.6 (the answer merged into the sentence, "the yellow banana")
    kb:
      human:
        - banana_01 rdf:type Banana
        - banana_01 hasColor yellow
        - banana_02 rdf:type Banana
        - banana_02 hasColor green
    turns:
      - say: The banana is good.
        clarify:
          - question: yellow.*green|green.*yellow
            answer: the yellow banana
        expect:
          statements: [banana_01 hasFeature good]
          absent: [banana_02 hasFeature good]

  - id: fig-5.1-give-me-this-bowl
    source: thesis, 5.1.1 ("Robi, give me this bowl", said looking at the bowl)
    kb:
      all:
        - myself rdfs:label "Robi"
      human:
        - bowl_1 rdf:type Bowl
        - bowl_2 rdf:type Bowl
        - knife_1 rdf:type Knife
        - human focusesOn bowl_2
    turns:
      - say: Robi, give me this bowl.
        expect:
          statements:
            - human desires ?act
            - ?act rdf:type Give
            - ?act actsOnObject bowl_2
            - ?act receivedBy human
          absent: ["* actsOnObject bowl_1"]

  - id: fig-5.3-remember-that-i-want-my-nice-blue-bottle
    source: thesis figure 5.3 ("remember that I want you to give me my nice blue bottle"), grounded
    kb:
      human:
        - bottle_1 rdf:type Bottle
        - bottle_1 hasColor blue
        - bottle_1 hasFeature nice
        - bottle_1 belongsTo human
        - bottle_2 rdf:type Bottle
        - bottle_2 hasColor blue
        - bottle_2 belongsTo myself
        - bottle_3 rdf:type Bottle
        - bottle_3 hasColor red
        - bottle_3 belongsTo human
    turns:
      - say: remember that I want you to give me my nice blue bottle.
        expect:
          statements:
            - human desires ?act
            - ?act rdf:type Give
            - ?act performedBy myself
            - ?act actsOnObject bottle_1
            - ?act receivedBy human
          absent: ["* actsOnObject bottle_2", "* actsOnObject bottle_3"]

  - id: 5.3.2-give-me-the-banana-i-like-it
    source: "thesis 5.3.2 (\"give me the banana, I like it\": the anaphora resolved in the same step)"
    kb:
      human:
        - banana_01 rdf:type Banana
        - apple_1 rdf:type Apple
    turns:
      - say: Give me the banana, I like it.
        expect:
          statements:
            - ?act rdf:type Give
            - ?act actsOnObject banana_01
            - human likes banana_01
          absent: ["* * apple_1"]

  - id: 5.3.3-what-is-on-the-table
    source: thesis, 5.3.3 ("What is on the table?" → find ?var [?var isOn table1])
    kb:
      all:
        - table1 rdf:type Table
        - banana_01 rdf:type Banana
        - banana_01 isOn table1
        - cup_1 rdf:type Cup
        - cup_1 isOn table1
        - bottle_1 rdf:type Bottle
        - bottle_1 isIn fridge_1
        - fridge_1 rdf:type Fridge
    turns:
      - say: What is on the table?
        expect:
          answer: [banana_01, cup_1]
          reply: banana.*cup|cup.*banana
          absent: ["* isOn table1"]

  - id: 5.3.3-which-colour-is-the-bottle
    source: thesis, 5.3.3 (the feature asked about cannot be the discriminant)
    kb:
      human:
        - bottle_1 rdf:type Bottle
        - bottle_1 hasColor blue
        - bottle_1 hasSize big
        - bottle_2 rdf:type Bottle
        - bottle_2 hasColor yellow
        - bottle_2 hasSize small
    turns:
      - say: Which colour is the bottle?
        clarify:
          - question: big.*small|small.*big
            answer: the small one
        expect:
          answer: [yellow]
          reply: yellow

  - id: 5.3.2-anaphora-to-the-last-object
    source: thesis, 5.3.2 (anaphora "it" replaced by the last concept spoken about)
    kb:
      human:
        - banana_01 rdf:type Banana
        - banana_01 isOn table1
        - table1 rdf:type Table
        - apple_1 rdf:type Apple
        - apple_1 isIn basket_1
        - basket_1 rdf:type Basket
    turns:
      - say: Where is the banana?
        expect:
          reply: table
      - say: Give it to me.
        expect:
          statements:
            - ?act rdf:type Give
            - ?act actsOnObject banana_01
            - ?act receivedBy human
          absent: ["* actsOnObject apple_1"]

  - id: 5.3.3-learn-that-this-is-a-banana
    source: thesis, end of 5.3.3 ("Learn that this is a banana" while pointing at the banana's tag)
    kb:
      all:
        - tag_42 rdf:type Artifact
      human:
        - human pointsAt tag_42
    turns:
      - say: Learn that this is a banana.
        expect:
          statements: [tag_42 rdf:type Banana]
          holds:
            myself: [tag_42 rdf:type Banana]

  - id: 5.1-give-me-the-unknown
    source: thesis, algorithm 5.2.1 ("Couldn't resolve the group!")
    kb:
      human:
        - banana_01 rdf:type Banana
    turns:
      - say: Give me the blue banana.
        expect:
          understood: false

  - id: 5.3.3-no-discriminant-asks-for-more
    source: "thesis 5.3.3: when no discriminant exists, the robot asks for more information"
    description: Only one of the two bottles has a known location, so no property tells them apart.
    kb:
      all: [table_1 rdf:type Table]
      human:
        - bottle_1 rdf:type Bottle
        - bottle_1 isOn table_1
        - bottle_2 rdf:type Bottle
    turns:
      - say: Give me the bottle.
        clarify:
          - answer: the one on the table
        expect:
          statements:
            - ?act rdf:type Give
            - ?act actsOnObject bottle_1
          absent: ["* actsOnObject bottle_2"]

  - id: 5.3.3-learn-that-creates-a-new-individual
    source: "thesis 5.3.3: with 'Learn that...', a group that cannot be resolved becomes a new concept"
    kb:
      all: [table_1 rdf:type Table, cup_1 rdf:type Cup, cup_1 hasColor white]
    turns:
      - say: Learn that the purple cup is on the table.
        expect:
          statements:
            - ?c rdf:type Cup
            - ?c hasColor purple
            - ?c isOn table_1
          absent: [cup_1 hasColor purple, cup_1 isOn table_1]

  - id: 5.2.3-no-other-banana
    source: "thesis algorithm 5.2.3: 'Couldn't find another object with the same characteristics!'"
    kb:
      human: [banana_01 rdf:type Banana, banana_01 isOn table_1, table_1 rdf:type Table]
    turns:
      - say: Where is the banana?
        expect:
          answer: [table_1]
      - say: Give me the other banana.
        expect:
          understood: false
          absent: ["* rdf:type Give"]

  - id: fig-5.1-give-me-this-bowl-looking
    source: "thesis 5.1.1: Tom says 'Robi, give me this bowl' looking at the table (looking as a cue for 'this')"
    kb:
      human:
        - bowl_1 rdf:type Bowl
        - bowl_2 rdf:type Bowl
        - human looksAt bowl_1
    turns:
      - say: Robi, give me this bowl.
        expect:
          statements:
            - ?act rdf:type Give
            - ?act actsOnObject bowl_1
          absent: ["* actsOnObject bowl_2"]

  - id: fig-5.6-two-rounds-of-questions
    source: "thesis 5.3.3: 'This process is repeated until no ambiguities arise'"
    kb:
      human:
        - banana_01 rdf:type Banana
        - banana_01 hasColor yellow
        - banana_01 hasSize small
        - banana_02 rdf:type Banana
        - banana_02 hasColor green
        - banana_02 hasSize small
        - banana_03 rdf:type Banana
        - banana_03 hasColor green
        - banana_03 hasSize big
    turns:
      - say: The banana is good.
        clarify:
          - question: yellow|green|big|small
            answer: The green one.
          - question: big.*small|small.*big|green
            answer: The big one.
        expect:
          statements: [banana_03 hasFeature good]
          absent: [banana_01 hasFeature good, banana_02 hasFeature good]

  - id: 5.3.3-previous-interaction-disambiguates
    source: "thesis 5.3.3: 'Did a previous interaction involve a specific object that would still be the subject?'"
    kb:
      human:
        - banana_01 rdf:type Banana
        - banana_01 hasColor yellow
        - banana_01 isOn table_1
        - banana_02 rdf:type Banana
        - banana_02 hasColor green
        - banana_02 isIn basket_1
        - table_1 rdf:type Table
        - basket_1 rdf:type Basket
    turns:
      - say: Where is the green banana?
        expect:
          answer: [basket_1]
      - say: The banana is good.
        expect:
          statements: [banana_02 hasFeature good]
          absent: [banana_01 hasFeature good]

  - id: fig-5.4-then-asked-back
    source: "thesis figure 5.4 followed by 5.3.3's polar questions: what was just said can be asked back"
    kb:
      human:
        - banana_01 rdf:type Banana
        - banana_01 hasColor yellow
    turns:
      - say: The yellow banana is big!
        expect:
          statements: [banana_01 hasSize big]
      - say: Is the yellow banana big?
        expect:
          answer: "yes"
          reply: "^yes"
