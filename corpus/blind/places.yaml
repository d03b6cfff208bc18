suite: blind-places
description: >
  Blind cases for relational place nouns in a flat's kitchen ("on my left",
  "behind me", "in front of the fridge", "at the back of the oven"), with and
  without place individuals in the scene, in statements, orders and questions.
  Place individuals are modelled as Locations standing in isLeftOf / isRightOf
  / isFrontOf / isBehind to their anchor.
kb:
  all:
    - Appliance rdfs:subClassOf Artifact
    - Blender rdfs:subClassOf Appliance
    - Microwave rdfs:subClassOf Appliance
    - Fridge rdfs:subClassOf Appliance
    - Oven rdfs:subClassOf Appliance
    - Stove rdfs:subClassOf Appliance
    - Container rdfs:subClassOf Artifact
    - Jug rdfs:subClassOf Container
    - Jar rdfs:subClassOf Container
    - Shaker rdfs:subClassOf Container
    - Utensil rdfs:subClassOf Artifact
    - Colander rdfs:subClassOf Utensil
    - Grater rdfs:subClassOf Utensil
    - Ladle rdfs:subClassOf Utensil
    - Spatula rdfs:subClassOf Utensil
    - Tableware rdfs:subClassOf Artifact
    - Teapot rdfs:subClassOf Tableware
    - Tray rdfs:subClassOf Tableware
    - Bowl rdfs:subClassOf Tableware
    - Cookware rdfs:subClassOf Artifact
    - Pan rdfs:subClassOf Cookware
    - Pot rdfs:subClassOf Cookware
    - CleaningTool rdfs:subClassOf Artifact
    - Broom rdfs:subClassOf CleaningTool
    - Stool rdfs:subClassOf Furniture
    - Sink rdfs:subClassOf Furniture
    - Counter rdfs:subClassOf Furniture
    - Bread rdfs:subClassOf Food
    - Sugar rdfs:subClassOf Food
cases:
  - id: behind-object-no-place
    description: '"X is behind Y" with no place individual states isBehind to the anchor'
    kb:
      all:
        - blender_1 rdf:type Blender
        - microwave_1 rdf:type Microwave
    turns:
      - say: The blender is behind the microwave.
        expect:
          statements: [blender_1 isBehind microwave_1]

  - id: front-of-object-no-place
    description: '"in front of Y" with no place individual states isFrontOf to the anchor'
    kb:
      all:
        - jug_1 rdf:type Jug
        - fridge_1 rdf:type Fridge
    turns:
      - say: the jug is in front of the fridge
        expect:
          statements: [jug_1 isFrontOf fridge_1]
          absent: [jug_1 isBehind fridge_1]

  - id: my-right-no-place
    description: '"on my right" with no place individual: isRightOf the speaker, not the robot'
    kb:
      all:
        - colander_1 rdf:type Colander
    turns:
      - say: The colander is on my right.
        expect:
          statements: [colander_1 isRightOf human]
          absent: [colander_1 isRightOf myself]

  - id: behind-me-no-place
    description: '"behind me" with no place individual: isBehind the speaker'
    kb:
      all:
        - grater_1 rdf:type Grater
    turns:
      - say: the grater is behind me
        expect:
          statements: [grater_1 isBehind human]

  - id: your-left-no-place
    description: '"at your left" anchors on the robot'
    kb:
      all:
        - ladle_1 rdf:type Ladle
    turns:
      - say: The ladle is at your left.
        expect:
          statements: [ladle_1 isLeftOf myself]
          absent: [ladle_1 isLeftOf human]

  - id: behind-u-chat
    description: 'chat-style "behind u" anchors on the robot'
    kb:
      all:
        - sugar_1 rdf:type Sugar
    turns:
      - say: the sugar is behind u
        expect:
          statements: [sugar_1 isBehind myself]

  - id: bare-left-named-speaker
    description: '"on the left" without anchor is the (named) speaker''s left'
    speaker: nora
    kb:
      all:
        - nora rdf:type Human
        - nora rdfs:label "Nora"
        - shaker_1 rdf:type Shaker
    turns:
      - say: The shaker is on the left.
        expect:
          statements: [shaker_1 isLeftOf nora]
          absent: [shaker_1 isLeftOf myself, shaker_1 isLeftOf human]

  - id: my-left-with-place
    description: 'where a place individual for the speaker''s left exists, "on my left" puts X at it'
    kb:
      all:
        - teapot_1 rdf:type Teapot
        - zone_hl rdf:type Location
        - zone_hl isLeftOf human
        - zone_hr rdf:type Location
        - zone_hr isRightOf human
    turns:
      - say: The teapot is on my left.
        expect:
          statements: [teapot_1 isAt zone_hl]
          absent: [teapot_1 isAt zone_hr]

  - id: back-of-object-with-place
    description: '"at the back of the oven" with a place individual behind the oven'
    kb:
      all:
        - tray_1 rdf:type Tray
        - oven_1 rdf:type Oven
        - spot_ob rdf:type Location
        - spot_ob isBehind oven_1
        - spot_of rdf:type Location
        - spot_of isFrontOf oven_1
    turns:
      - say: The tray is at the back of the oven.
        expect:
          statements: [tray_1 isAt spot_ob]
          absent: [tray_1 isAt spot_of]

  - id: back-of-object-no-place
    description: '"at the back of Y" with no place individual states isBehind to the anchor'
    kb:
      all:
        - broom_1 rdf:type Broom
        - fridge_2 rdf:type Fridge
    turns:
      - say: the broom is at the back of the fridge
        expect:
          statements: [broom_1 isBehind fridge_2]

  - id: what-on-my-left-relation
    description: '"what is on my left?" answered from a direct isLeftOf relation to the speaker'
    kb:
      all:
        - pan_1 rdf:type Pan
        - pan_1 isLeftOf human
        - pot_1 rdf:type Pot
        - pot_1 isRightOf human
    turns:
      - say: What is on my left?
        expect:
          answer: [pan_1]

  - id: what-at-my-right-place
    description: '"what is at my right?" answered through a place individual at the speaker''s right'
    kb:
      all:
        - zone_r rdf:type Location
        - zone_r isRightOf human
        - zone_l rdf:type Location
        - zone_l isLeftOf human
        - bread_1 rdf:type Bread
        - bread_1 isAt zone_r
        - jar_9 rdf:type Jar
        - jar_9 isAt zone_l
    turns:
      - say: What is at my right?
        expect:
          answer: [bread_1]

  - id: which-on-bare-left
    description: '"which X is on the left?" takes the speaker''s perspective, not the robot''s'
    kb:
      all:
        - jar_1 rdf:type Jar
        - jar_1 isLeftOf human
        - jar_1 isRightOf myself
        - jar_2 rdf:type Jar
        - jar_2 isLeftOf myself
        - jar_2 isRightOf human
    turns:
      - say: Which jar is on the left?
        expect:
          answer: [jar_1]

  - id: what-behind-object
    description: '"what is behind Y?" answered from isBehind'
    kb:
      all:
        - fridge_3 rdf:type Fridge
        - broom_2 rdf:type Broom
        - broom_2 isBehind fridge_3
        - jug_2 rdf:type Jug
        - jug_2 isFrontOf fridge_3
    turns:
      - say: What is behind the fridge?
        expect:
          answer: [broom_2]

  - id: whats-in-front-of-you-sloppy
    description: 'chat-style "whats in front of you" anchors on the robot'
    kb:
      all:
        - stool_1 rdf:type Stool
        - stool_1 isFrontOf myself
        - stool_2 rdf:type Stool
        - stool_2 isFrontOf human
    turns:
      - say: whats in front of you
        expect:
          answer: [stool_1]

  - id: unknown-your-right
    description: 'nothing at the robot''s right: the reply speaks of the right side, never of "a right"'
    kb:
      all:
        - jug_3 rdf:type Jug
        - jug_3 isLeftOf myself
    turns:
      - say: What is on your right?
        expect:
          reply: '^(?!.*\ban? right\b).*right'

  - id: unknown-back-of-object-sloppy
    description: 'nothing behind the sink: the reply names the sink, never "a back"'
    kb:
      all:
        - sink_1 rdf:type Sink
        - bowl_1 rdf:type Bowl
        - bowl_1 isIn sink_1
    turns:
      - say: whats at the back of the sink
        expect:
          reply: '^(?!.*\ban? back\b).*sink'

  - id: polar-on-my-right-sloppy
    description: 'sloppy polar "is teh X on my right" answers yes from isRightOf the speaker'
    kb:
      all:
        - jug_4 rdf:type Jug
        - jug_4 isRightOf human
    turns:
      - say: is teh jug on my right
        expect:
          answer: 'yes'

  - id: polar-in-front-of-object
    description: 'polar "is X in front of Y?" answers yes from isFrontOf'
    kb:
      all:
        - stool_3 rdf:type Stool
        - sink_2 rdf:type Sink
        - stool_3 isFrontOf sink_2
    turns:
      - say: Is the stool in front of the sink?
        expect:
          answer: 'yes'

  - id: order-object-on-bare-left
    description: 'an order whose object is chosen by "on the left" (speaker''s left) without clarification'
    kb:
      all:
        - spatula_1 rdf:type Spatula
        - spatula_1 isLeftOf human
        - spatula_2 rdf:type Spatula
        - spatula_2 isRightOf human
    turns:
      - say: Give me the spatula on the left.
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject spatula_1'
            - '?a receivedBy human'
          absent: ['* actsOnObject spatula_2']

  - id: which-in-front-of-object
    description: '"which X is in front of Y?" selects among two pans'
    kb:
      all:
        - oven_2 rdf:type Oven
        - stove_1 rdf:type Stove
        - pan_2 rdf:type Pan
        - pan_2 isFrontOf oven_2
        - pan_3 rdf:type Pan
        - pan_3 isOn stove_1
    turns:
      - say: Which pan is in front of the oven?
        expect:
          answer: [pan_2]

  - id: move-to-my-left-place
    description: '"move X to my left" with a place individual: the Move goal is that place'
    kb:
      all:
        - pot_2 rdf:type Pot
        - zone_ml rdf:type Location
        - zone_ml isLeftOf human
    turns:
      - say: Move the pot to my left.
        expect:
          statements:
            - '?a rdf:type Move'
            - '?a actsOnObject pot_2'
            - '?a hasGoal zone_ml'

  - id: tell-then-ask-your-right
    description: 'multi-turn: "X is on your right" stated, then "what is on your right?" asked'
    kb:
      all:
        - teapot_2 rdf:type Teapot
    turns:
      - say: The teapot is on your right.
        expect:
          statements: [teapot_2 isRightOf myself]
      - say: What is on your right?
        expect:
          answer: [teapot_2]

  - id: unknown-then-perceived
    description: 'multi-turn: nothing in front of the speaker, then perception adds a bowl and the question is answered'
    kb:
      all:
        - bowl_2 rdf:type Bowl
        - counter_1 rdf:type Counter
        - bowl_2 isOn counter_1
    turns:
      - say: What is in front of me?
        expect:
          reply: '^(?!.*\ban? front\b).*front'
      - before:
          add:
            myself: [bowl_2 isFrontOf human]
            human: [bowl_2 isFrontOf human]
        say: what is in front of me
        expect:
          answer: [bowl_2]

  - id: polar-at-my-left-place
    description: 'polar "is X at my left?" answered through a place individual'
    kb:
      all:
        - zone_pl rdf:type Location
        - zone_pl isLeftOf human
        - jar_3 rdf:type Jar
        - jar_3 isAt zone_pl
    turns:
      - say: Is the jar at my left?
        expect:
          answer: 'yes'
