suite: blind-questions-2
description: >
  Blind cases (greenhouse scene) for questions answered from the speaker's and the
  robot's models: feature questions, definitions, polar questions on relations,
  types, features, perception, knowledge and past actions, "what do you see",
  "what CLASS do you know", "who is", "where is", relational nouns, questions over
  past actions, and small talk (what can you do, help, bye).
speaker: lena
kb:
  all:
    - Human rdfs:subClassOf Agent
    - Gardener rdfs:subClassOf Human
    - 'lena rdf:type Human'
    - 'lena rdfs:label "Lena"'
    - 'omar rdf:type Human'
    - 'omar rdfs:label "Omar"'
    - 'priya rdf:type Human'
    - 'priya rdfs:label "Priya"'
    - Artifact rdfs:subClassOf Object
    - Tool rdfs:subClassOf Artifact
    - Trowel rdfs:subClassOf Tool
    - Spade rdfs:subClassOf Tool
    - Rake rdfs:subClassOf Tool
    - Hose rdfs:subClassOf Tool
    - Sprayer rdfs:subClassOf Tool
    - Container rdfs:subClassOf Artifact
    - Pot rdfs:subClassOf Container
    - Jar rdfs:subClassOf Container
    - Bucket rdfs:subClassOf Container
    - Basket rdfs:subClassOf Container
    - Tray rdfs:subClassOf Container
    - Wheelbarrow rdfs:subClassOf Artifact
    - Bench rdfs:subClassOf Furniture
    - Shed rdfs:subClassOf Building
    - Tomato rdfs:subClassOf Plant
    - Fern rdfs:subClassOf Plant
    - Cactus rdfs:subClassOf Plant
cases:
  - id: which-class-is-colour-and-what-object
    description: '"which tool is orange?" gives the orange tool only (not the orange bucket); "what object is cracked?" gives the cracked pot'
    kb:
      all:
        - trowel_1 rdf:type Trowel
        - trowel_1 hasColor orange
        - rake_1 rdf:type Rake
        - rake_1 hasColor green
        - bucket_1 rdf:type Bucket
        - bucket_1 hasColor orange
        - pot_1 rdf:type Pot
        - pot_2 rdf:type Pot
        - pot_2 hasFeature cracked
    turns:
      - say: Which tool is orange?
        expect:
          answer: [trowel_1]
      - say: What object is cracked?
        expect:
          answer: [pot_2]

  - id: whats-feature-then-definition
    description: '"whats rusty" (no apostrophe) lists the rusty individuals; "what is a trowel?" stays a definition (a tool)'
    kb:
      all:
        - spade_1 rdf:type Spade
        - spade_1 hasFeature rusty
        - rake_1 rdf:type Rake
        - rake_1 hasFeature rusty
        - trowel_1 rdf:type Trowel
        - trowel_1 hasFeature shiny
    turns:
      - say: whats rusty
        expect:
          answer: [spade_1, rake_1]
      - say: What is a trowel?
        expect:
          reply: tool

  - id: polar-relations-yes
    description: polar questions on isOn and isIn that hold in the KB are answered yes (second one lowercase, no mark)
    kb:
      all:
        - pot_1 rdf:type Pot
        - pot_1 hasColor red
        - pot_1 isOn bench_1
        - pot_2 rdf:type Pot
        - pot_2 hasColor green
        - pot_2 isIn shed_1
        - rake_1 rdf:type Rake
        - rake_1 isIn shed_1
        - bench_1 rdf:type Bench
        - shed_1 rdf:type Shed
    turns:
      - say: Is the red pot on the bench?
        expect:
          answer: 'yes'
      - say: is the rake in the shed
        expect:
          answer: 'yes'

  - id: polar-type-and-colour
    description: '"is the hose a tool?" is yes by subclass inference; the blue trowel is blue (yes) and not red (no)'
    kb:
      all:
        - hose_1 rdf:type Hose
        - trowel_1 rdf:type Trowel
        - trowel_1 hasColor blue
    turns:
      - say: Is the hose a tool?
        expect:
          answer: 'yes'
      - say: Is the trowel blue?
        expect:
          answer: 'yes'
      - say: Is the trowel red?
        expect:
          answer: 'no'

  - id: polar-robot-perception
    description: '"do you see X?" and chat-style "can u see X" are answered from what the robot sees'
    kb:
      all:
        - wheelbarrow_1 rdf:type Wheelbarrow
        - sprayer_1 rdf:type Sprayer
      myself:
        - myself sees wheelbarrow_1
        - myself sees sprayer_1
        - myself canSee sprayer_1
    turns:
      - say: Do you see the wheelbarrow?
        expect:
          answer: 'yes'
      - say: can u see the sprayer
        expect:
          answer: 'yes'

  - id: what-do-you-see-per-agent
    description: '"what do you see?" from the robot''s view, "what does omar see" from Omar''s, "what can I see?" from the speaker''s'
    kb:
      all:
        - pot_1 rdf:type Pot
        - rake_1 rdf:type Rake
        - basket_1 rdf:type Basket
        - tray_1 rdf:type Tray
      myself:
        - myself sees pot_1
        - myself sees rake_1
        - omar sees basket_1
        - lena sees tray_1
      omar:
        - omar sees basket_1
      lena:
        - lena sees tray_1
        - lena canSee tray_1
    turns:
      - say: What do you see?
        expect:
          answer: [pot_1, rake_1]
      - say: what does omar see
        expect:
          answer: [basket_1]
      - say: What can I see?
        expect:
          answer: [tray_1]

  - id: what-plants-do-you-know
    description: '"what plants do you know?" lists Plant instances (via subclasses) of the robot''s model only, not a plant only the speaker knows'
    kb:
      myself:
        - tomato_1 rdf:type Tomato
        - fern_1 rdf:type Fern
      lena:
        - cactus_1 rdf:type Cactus
    turns:
      - say: What plants do you know?
        expect:
          answer: [tomato_1, fern_1]

  - id: know-and-who-is
    description: '"do you know Priya?" is yes; "who is Priya?" refers to priya and names her class'
    kb:
      all:
        - priya rdf:type Gardener
    turns:
      - say: Do you know Priya?
        expect:
          answer: 'yes'
      - say: Who is Priya?
        expect:
          answer: [priya]
          reply: gardener|human

  - id: where-relations-and-left
    description: '"where is the bucket?" names both relations (next to, behind), never "at the location"; "which jar is at the left?" uses isLeftOf'
    kb:
      all:
        - bucket_1 rdf:type Bucket
        - bucket_1 isNextTo shed_1
        - bucket_1 isBehind wheelbarrow_1
        - shed_1 rdf:type Shed
        - wheelbarrow_1 rdf:type Wheelbarrow
        - jar_1 rdf:type Jar
        - jar_1 hasColor yellow
        - jar_2 rdf:type Jar
        - jar_2 hasColor white
        - jar_1 isLeftOf jar_2
        - jar_2 isRightOf jar_1
    turns:
      - say: Where is the bucket?
        expect:
          reply: '^(?!.*at the location)(?=.*next to)(?=.*behind)'
      - say: Which jar is at the left?
        expect:
          answer: [jar_1]

  - id: questions-over-past-gifts
    description: who / what / to whom questions over two past Give actions in the KB
    kb:
      all:
        - rake_1 rdf:type Rake
        - pot_1 rdf:type Pot
        - act_1 rdf:type Give
        - act_1 performedBy priya
        - act_1 actsOnObject rake_1
        - act_1 receivedBy omar
        - act_2 rdf:type Give
        - act_2 performedBy omar
        - act_2 actsOnObject pot_1
        - act_2 receivedBy lena
    turns:
      - say: Who gave the rake to Omar?
        expect:
          answer: [priya]
      - say: What did Priya give to Omar?
        expect:
          answer: [rake_1]
      - say: who did omar give the pot to
        expect:
          answer: [lena]

  - id: did-you-take
    description: '"did u take the trowel" is yes from a past take action of the robot; "what did you take?" names the trowel'
    kb:
      all:
        - trowel_1 rdf:type Trowel
        - spade_1 rdf:type Spade
        - act_3 rdf:type Get
        - act_3 rdf:type Take
        - act_3 performedBy myself
        - act_3 actsOnObject trowel_1
    turns:
      - say: did u take the trowel
        expect:
          answer: 'yes'
      - say: What did you take?
        expect:
          answer: [trowel_1]

  - id: small-talk
    description: '"what is there?", "what can you do?", "help" and "bye" are understood and get short replies'
    kb:
      all:
        - pot_1 rdf:type Pot
        - pot_1 isOn bench_1
        - bench_1 rdf:type Bench
      myself:
        - myself sees pot_1
        - myself sees bench_1
    turns:
      - say: What is there?
      - say: What can you do?
        expect:
          reply: give|show|take|answer|question|help
      - say: help
        expect:
          reply: give|show|ask|say|question|tell|can
      - say: bye
        expect:
          reply: bye|see you|later
