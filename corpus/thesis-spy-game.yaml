suite: thesis-spy-game
description: >
  The Spy game (thesis 6.2.2, figures 6.8 and 6.9) mapped onto the dialogue
  loop: the human's first hint ("a tableware") gives the candidates, those the
  human cannot see are dropped, then the robot asks about the best discriminant
  (type, then colour) until one object remains. Here the hint is the object of
  an order, so the outcome is visible in the KB. The polar questions are the
  game's "Is it ...?" questions asked about the scene.
speaker: human
kb:
  all:
    - table rdf:type Table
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
  - id: fig-6.9-it-is-a-tableware
    source: thesis figure 6.9 (tableware → bottle or cup? → bottle → blue or yellow? → blue)
    turns:
      - say: Give me the tableware.
        clarify:
          - question: bottle.*cup|cup.*bottle
            answer: Bottle.
          - question: blue.*yellow|yellow.*blue
            answer: Blue.
        expect:
          statements:
            - ?act rdf:type Give
            - ?act actsOnObject blue_bottle
          absent: ["* actsOnObject orange_bottle", "* actsOnObject yellow_bottle"]

  - id: is-it-a-tableware
    source: thesis 6.2.2 ("Is it green? Is it a machine? ..."), answered from the categories of figure 6.8
    turns:
      - say: Is the blue bottle a tableware?
        expect:
          answer: yes

  - id: is-the-cup-on-the-table
    source: thesis 6.2.2 (spatial relations computed by the geometric reasoner)
    turns:
      - say: Is the cup on the table?
        expect:
          answer: yes

  - id: what-is-blue
    source: thesis 6.2.2 (features as descriptors)
    turns:
      - say: Which bottle is blue?
        expect:
          answer: [blue_bottle]

  - id: what-colour-is-the-cup-unknown
    source: "thesis 6.2.2 (open world: the cup's colour was never given)"
    turns:
      - say: Is the cup yellow?
        expect:
          answer: unknown

  - id: is-the-yellow-bottle-blue
    source: thesis 6.2.2 ("Is it green?"); a bottle has one colour (hasColor is functional)
    turns:
      - say: Is the yellow bottle blue?
        expect:
          answer: "no"
          reply: "^no"

  - id: what-kind-of-object-is-it
    source: thesis figure 6.8 (object categorisation)
    turns:
      - say: What kind of object is the blue bottle?
        expect:
          answer: [Bottle]
          reply: bottle

  - id: what-is-on-the-table-told-apart
    source: "thesis 6.2.2: the objects described by their discriminants (figure 6.8), not as 'the bottle and the bottle'"
    turns:
      - say: What is on the table?
        expect:
          answer: [blue_bottle, yellow_bottle, cup_with_handle]
          reply: blue bottle.*yellow bottle|yellow bottle.*blue bottle

  - id: which-bottles-can-i-see
    source: "thesis 6.2.2: only objects visible to the human are in the game"
    turns:
      - say: which bottles can i see
        expect:
          answer: [blue_bottle, yellow_bottle]

  - id: is-the-orange-bottle-visible
    source: "thesis 6.2.2: visibility computed for each agent (orange_bottle isVisible false in the human's model)"
    turns:
      - say: Is the orange bottle visible?
        expect:
          answer: "no"

  - id: is-it-on-the-left
    source: thesis 6.2.2 ("Is it on your left?"; left/right relations from the geometric reasoner)
    kb:
      human: [blue_bottle leftOf yellow_bottle]
    turns:
      - say: Is the blue bottle on the left of the yellow bottle?
        expect:
          answer: "yes"
