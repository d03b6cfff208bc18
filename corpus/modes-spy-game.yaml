suite: modes-spy-game
description: >
  The Spy game as dialogue modes (thesis 6.2.2, figures 6.7-6.9; issue 14), in
  both roles, over the scene of thesis-spy-game.yaml. spy-guess: the human
  thinks of something they can see, gives a hint, and the robot asks the
  questions that narrow the candidates down fastest (discriminants over what
  the human can see) until it names it. spy-answer: the robot thinks of
  something (the `secret` option) and answers the human's "Is it ...?" from
  its model without giving it away.
speaker: human
kb:
  all:
    - table rdf:type Table
    - shelf rdf:type Shelf
    - blue_bottle rdf:type Bottle
    - blue_bottle hasColor blue
    - blue_bottle isOn table
    - yellow_bottle rdf:type Bottle
    - yellow_bottle hasColor yellow
    - yellow_bottle isOn table
    - orange_bottle rdf:type Bottle
    - orange_bottle hasColor orange
    - cup_with_handle rdf:type Cup
    - cup_with_handle isOn table
  myself:
    - orange_bottle isVisible true
  human:
    - blue_bottle isVisible true
    - yellow_bottle isVisible true
    - cup_with_handle isVisible true
    - orange_bottle isVisible false
cases:
  # ------------------------------------------------------------ the robot guesses
  - id: guess-fig-6.9
    source: "thesis figure 6.9: tableware -> 'bottle or cup?' -> bottle -> 'blue or yellow?' -> blue -> the blue bottle"
    mode: spy-guess
    opening: think of something you can see
    turns:
      - say: It is a tableware.
        clarify:
          - question: ^what kind of thing is it:? a bottle or a cup\?$
            answer: Bottle.
          - question: ^what colour is it:? blue or yellow\?$
            answer: Blue.
        expect:
          answer: [blue_bottle]
          reply: ^the object is the blue bottle!$

  - id: guess-the-hidden-bottle-is-no-candidate
    source: "thesis 6.2.2: only the objects visible to the human are in the game (the orange bottle is hidden from them)"
    mode: spy-guess
    turns:
      - say: it is a bottle
        clarify:
          - question: ^what colour is it:? blue or yellow\?$
            answer: yellow
        expect:
          answer: [yellow_bottle]

  - id: guess-an-object-comes-into-view
    source: "thesis 6.2.2: visibility is computed on-line; once the human sees the orange bottle it is a candidate"
    mode: spy-guess
    turns:
      - before:
          update:
            human: [orange_bottle isVisible true]
        say: it is a bottle
        clarify:
          - question: blue, orange or yellow
            answer: the orange one
        expect:
          answer: [orange_bottle]

  - id: guess-a-place-as-hint
    source: "thesis 6.2.2 (spatial relations as descriptors): a hint about where the thing is"
    mode: spy-guess
    turns:
      - say: I spy something on the table
        clarify:
          - question: bottle or a cup
            answer: a cup
        expect:
          answer: [cup_with_handle]
          reply: the cup

  - id: guess-one-candidate-needs-no-question
    source: "thesis 6.2.2: 'until obtaining a single object that fulfills all the descriptor values'"
    mode: spy-guess
    turns:
      - say: it is yellow
        expect:
          answer: [yellow_bottle]
          reply: yellow bottle

  - id: guess-nothing-like-that
    source: "thesis 6.2.2: 'or failing (i.e. no object found)'"
    mode: spy-guess
    turns:
      - say: it is on the shelf
        expect:
          reply: I give up

  - id: guess-wrong-claim
    source: "Spy game: the human says the robot is wrong"
    mode: spy-guess
    turns:
      - say: it is yellow
        expect:
          answer: [yellow_bottle]
      - say: "no"
        expect:
          reply: you win

  - id: guess-two-games-in-a-row
    source: "Spy game: after a game, the next hint starts another one"
    mode: spy-guess
    turns:
      - say: it is blue
        expect:
          answer: [blue_bottle]
      - say: it is a cup
        expect:
          answer: [cup_with_handle]

  - id: guess-answer-not-understood
    source: "Spy game: an answer the robot cannot read gets the question again"
    mode: spy-guess
    turns:
      - say: it is a tableware
        clarify:
          - question: bottle or a cup
            answer: hmm, well
          - question: ^what kind of thing is it
            answer: a bottle
          - question: blue or yellow
            answer: blue
        expect:
          answer: [blue_bottle]

  # ------------------------------------------------------------ the robot thinks of something
  - id: answer-polar-questions
    source: "thesis 6.2.2 ('Is it green? Is it a machine? Is it on your left?'), the robot in the role that thinks"
    mode: {name: spy-answer, secret: yellow_bottle}
    opening: I'm thinking of something you can see
    turns:
      - say: Is it red?
        expect:
          answer: "no"
          reply: ^no\.$
      - say: Is it on the table?
        expect:
          answer: "yes"
          reply: ^yes\.$
      - say: Is it a bottle?
        expect:
          answer: "yes"
      - say: Is it a cup?
        expect:
          answer: "no"
      - say: Is it next to the cup?
        expect:
          answer: unknown
          reply: ^I don't know\.$
      - say: What colour is it?
        expect:
          answer: [yellow]
          reply: ^it is yellow\.$
      - say: Is it the blue bottle?
        expect:
          answer: "no"
      - say: Is it the yellow bottle?
        expect:
          answer: "yes"
          reply: "^yes, you found it: it is the yellow bottle!"

  - id: answer-gives-nothing-away
    source: "Spy game: 'what is it?' is not answered, and the thing is not marked active (the KB view would show it)"
    mode: {name: spy-answer, secret: cup_with_handle}
    turns:
      - say: what is it?
        expect:
          reply: find out
          absent: ["cup_with_handle rdf:type ActiveConcept"]
      - say: is it on the table?
        expect:
          answer: "yes"
          absent: ["cup_with_handle rdf:type ActiveConcept"]

  - id: answer-ambiguous-guess
    source: "Spy game: 'is it the bottle?' with two bottles in sight"
    mode: {name: spy-answer, secret: blue_bottle}
    turns:
      - say: is it the bottle?
        expect:
          reply: which one
      - say: the blue bottle
        expect:
          answer: "yes"
          reply: found it

  - id: answer-give-up
    source: "Spy game: the human gives up, the robot tells and thinks of another"
    mode: {name: spy-answer, secret: blue_bottle, seed: 3}
    turns:
      - say: I give up
        expect:
          reply: ^it was the blue bottle! I'm thinking of something else now\.$

  - id: answer-the-scene-changes
    source: "thesis 6.2.2 (spatial relations computed on-line): the answer follows perception (open world: once
      the bottle is on the shelf, the robot no longer knows it is on the table)"
    mode: {name: spy-answer, secret: blue_bottle}
    turns:
      - say: is it on the table?
        expect:
          answer: "yes"
      - before:
          remove:
            all: [blue_bottle isOn table]
          add:
            all: [blue_bottle isOn shelf]
        say: is it on the shelf?
        expect:
          answer: "yes"
      - say: is it on the table?
        expect:
          answer: unknown
