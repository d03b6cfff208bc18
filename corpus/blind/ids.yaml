suite: blind-ids
description: >
  Blind cases (workshop / garage scene) checking that no internal id reaches the person:
  generated ids of actions created by earlier orders never appear in answers, replies or
  clarification questions, and scene objects whose ids are not words (obj_12, tool_3, ...)
  are spoken with their labels. REPLY regexes forbid: any "_" followed by 4+ hex digits,
  action-like prefixes (give_, bring_, sit_, ...), and the scene's own non-word ids.
kb:
  all:
    - Human rdfs:subClassOf Agent
    - Robot rdfs:subClassOf Agent
    - Tool rdfs:subClassOf Artifact
    - Wrench rdfs:subClassOf Tool
    - Hammer rdfs:subClassOf Tool
    - Drill rdfs:subClassOf Tool
    - Screwdriver rdfs:subClassOf Tool
    - Part rdfs:subClassOf Artifact
    - Fuse rdfs:subClassOf Part
    - Washer rdfs:subClassOf Part
    - Container rdfs:subClassOf Artifact
    - Container rdfs:subClassOf PhysicalSupport
    - Box rdfs:subClassOf Container
    - Vehicle rdfs:subClassOf Artifact
    - Van rdfs:subClassOf Vehicle
    - Furniture rdfs:subClassOf Artifact
    - Furniture rdfs:subClassOf PhysicalSupport
    - PhysicalSupport rdfs:subClassOf Location
    - Shelf rdfs:subClassOf Furniture
    - Workbench rdfs:subClassOf Furniture
    - Room rdfs:subClassOf Location
    - Garage rdfs:subClassOf Room
    - Office rdfs:subClassOf Room
    - myself rdf:type Robot
    - human rdf:type Human
    - hum_1 rdf:type Human
    - hum_1 rdfs:label "Lena"
    - hum_1 isIn room_2
    - room_1 rdf:type Garage
    - room_1 rdfs:label "garage"
    - room_2 rdf:type Office
    - room_2 rdfs:label "office"
    - furn_2 rdf:type Shelf
    - furn_2 rdfs:label "shelf"
    - furn_5 rdf:type Workbench
    - furn_5 rdfs:label "workbench"
    - obj_12 rdf:type Wrench
    - obj_12 rdfs:label "wrench"
    - obj_12 hasColor red
    - obj_12 isOn furn_2
    - tool_3 rdf:type Hammer
    - tool_3 rdfs:label "hammer"
    - tool_3 isOn furn_2
    - tool_4 rdf:type Drill
    - tool_4 rdfs:label "drill"
    - tool_4 hasColor yellow
    - tool_4 isOn furn_5
    - tool_4 isNextTo cont_8
    - tool_6 rdf:type Screwdriver
    - tool_6 rdfs:label "screwdriver"
    - tool_6 isIn cont_8
    - part_9 rdf:type Fuse
    - part_9 rdfs:label "fuse"
    - part_9 isIn cont_8
    - part_10 rdf:type Washer
    - part_10 rdfs:label "washer"
    - part_10 isOn furn_5
    - cont_8 rdf:type Box
    - cont_8 rdfs:label "box"
    - cont_8 hasColor green
    - cont_8 isOn furn_5
    - veh_7 rdf:type Van
    - veh_7 rdfs:label "Bessie"
    - veh_7 hasColor white
    - veh_7 isIn room_1
cases:
  - id: order-then-what-is-on-shelf
    description: after a Give order, "what is on the shelf?" answers only scene objects, spoken by label
    turns:
      - say: Give me the wrench.
        expect:
          statements: ['?s actsOnObject obj_12', '?s receivedBy human']
          reply: '^(?![\s\S]*(_[0-9a-f]{4,}|\b(give|bring|get|put|move|show|look|sit|situation|action|desire)_|\b(obj|tool|part|cont|furn|veh|room|hum)_\d))[\s\S]*$'
      - say: What is on the shelf?
        expect:
          answer: [obj_12, tool_3]
          reply: '^(?![\s\S]*(_[0-9a-f]{4,}|\b(give|bring|get|put|move|show|look|sit|situation|action|desire)_|\b(obj|tool|part|cont|furn|veh|room|hum)_\d))(?=[\s\S]*wrench)[\s\S]*hammer'

  - id: orders-then-what-did-you-do
    description: two orders create actions; "what did you do?" must not speak their generated ids
    turns:
      - say: bring me the drill
      - say: Put the washer in the box.
      - say: what did you do?
        expect:
          reply: '^(?![\s\S]*(_[0-9a-f]{4,}|\b(give|bring|get|put|move|show|look|sit|situation|action|desire)_|\b(obj|tool|part|cont|furn|veh|room|hum)_\d))[\s\S]*$'

  - id: order-then-what-do-you-know
    description: after an order, "what do you know?" speaks no generated or internal id
    turns:
      - say: Give me the hammer.
      - say: What do you know?
        expect:
          reply: '^(?![\s\S]*(_[0-9a-f]{4,}|\b(give|bring|get|put|move|show|look|sit|situation|action|desire)_|\b(obj|tool|part|cont|furn|veh|room|hum)_\d))[\s\S]*$'

  - id: order-then-what-is-it
    description: '"what is it?" after an order refers to the drill (by its label), never to the created action'
    turns:
      - say: Bring me the drill.
      - say: What is it?
        expect:
          reply: '^(?![\s\S]*(_[0-9a-f]{4,}|\b(give|bring|get|put|move|show|look|sit|situation|action|desire)_|\b(obj|tool|part|cont|furn|veh|room|hum)_\d))[\s\S]*drill'

  - id: focus-two-candidates-after-order
    description: '"give me that" with two focused wrenches after an earlier order; the question lists colours, no ids'
    kb:
      all:
        - obj_13 rdf:type Wrench
        - obj_13 rdfs:label "wrench"
        - obj_13 hasColor blue
        - obj_13 isOn furn_2
    turns:
      - say: move the hammer to the workbench
        expect:
          statements: ['?s actsOnObject tool_3', '?s hasGoal furn_5']
      - before:
          add:
            human:
              - human focusesOn obj_12
              - human focusesOn obj_13
        say: give me that
        clarify:
          - question: '^(?![\s\S]*(_[0-9a-f]{4,}|\b(give|bring|get|put|move|show|look|sit|situation|action|desire)_|\b(obj|tool|part|cont|furn|veh|room|hum)_\d))[\s\S]*(red[\s\S]*blue|blue[\s\S]*red)'
            answer: the blue one
        expect:
          statements: ['?s rdf:type Give', '?s actsOnObject obj_13']
          absent: ['* actsOnObject obj_12']

  - id: tool-on-shelf-clarify-after-orders
    description: two earlier orders, then an ambiguous "tool on the shelf"; candidates are the wrench and the hammer only
    turns:
      - say: bring me the drill
      - say: put the washer in the box
      - say: Give me the tool on the shelf.
        clarify:
          - question: '^(?![\s\S]*(_[0-9a-f]{4,}|\b(give|bring|get|put|move|show|look|sit|situation|action|desire)_|\b(obj|tool|part|cont|furn|veh|room|hum)_\d))[\s\S]*(wrench|hammer|red)'
            answer: the hammer
        expect:
          statements: ['?s actsOnObject tool_3', '?s receivedBy human']
          absent: ['* actsOnObject obj_12']

  - id: put-order-then-box-content
    description: a put order is a desire, not a fact; "what is in the box?" answers the real content by label
    turns:
      - say: Put the washer in the box.
        expect:
          statements: ['?s actsOnObject part_10']
      - say: What is in the box?
        expect:
          answer: [tool_6, part_9]
          reply: '^(?![\s\S]*(_[0-9a-f]{4,}|\b(give|bring|get|put|move|show|look|sit|situation|action|desire)_|\b(obj|tool|part|cont|furn|veh|room|hum)_\d))(?=[\s\S]*screwdriver)[\s\S]*fuse'

  - id: where-is-labelled-van
    description: a vehicle known by its label "Bessie" (id veh_7); the reply names the garage label
    turns:
      - say: Where is Bessie?
        expect:
          answer: [room_1]
          reply: '^(?![\s\S]*(_[0-9a-f]{4,}|\b(give|bring|get|put|move|show|look|sit|situation|action|desire)_|\b(obj|tool|part|cont|furn|veh|room|hum)_\d))[\s\S]*garage'

  - id: color-of-labelled-van-sloppy
    description: lower-case question without punctuation about the van's colour; no ids in the reply
    turns:
      - say: what color is bessie
        expect:
          reply: '^(?![\s\S]*(_[0-9a-f]{4,}|\b(give|bring|get|put|move|show|look|sit|situation|action|desire)_|\b(obj|tool|part|cont|furn|veh|room|hum)_\d))[\s\S]*white'

  - id: polar-drill-on-workbench
    description: polar question on labelled objects; yes, and no internal id in the reply
    turns:
      - say: Is the drill on the workbench?
        expect:
          answer: 'yes'
          reply: '^(?![\s\S]*(_[0-9a-f]{4,}|\b(give|bring|get|put|move|show|look|sit|situation|action|desire)_|\b(obj|tool|part|cont|furn|veh|room|hum)_\d))[\s\S]*$'

  - id: whats-on-workbench-sloppy
    description: chat-style "whats on teh workbench"; answers the three objects, spoken by label
    turns:
      - say: whats on teh workbench
        expect:
          answer: [tool_4, part_10, cont_8]
          reply: '^(?![\s\S]*(_[0-9a-f]{4,}|\b(give|bring|get|put|move|show|look|sit|situation|action|desire)_|\b(obj|tool|part|cont|furn|veh|room|hum)_\d))(?=[\s\S]*drill)(?=[\s\S]*washer)[\s\S]*box'

  - id: order-reply-speaks-label
    description: the acknowledgement of an order speaks no generated id and no object id
    turns:
      - say: Give me the fuse.
        expect:
          statements: ['?s actsOnObject part_9', '?s receivedBy human']
          reply: '^(?![\s\S]*(_[0-9a-f]{4,}|\b(give|bring|get|put|move|show|look|sit|situation|action|desire)_|\b(obj|tool|part|cont|furn|veh|room|hum)_\d))[\s\S]*$'

  - id: bring-then-where-is-it
    description: after an order, "where is it?" is about the screwdriver, answered with the box label
    turns:
      - say: Bring me the screwdriver.
      - say: where is it?
        expect:
          answer: [cont_8]
          reply: '^(?![\s\S]*(_[0-9a-f]{4,}|\b(give|bring|get|put|move|show|look|sit|situation|action|desire)_|\b(obj|tool|part|cont|furn|veh|room|hum)_\d))[\s\S]*box'

  - id: order-then-know-about-object
    description: '"what do you know about the drill?" after an order on it: the action id must not be spoken'
    turns:
      - say: give me the drill
      - say: What do you know about the drill?
        expect:
          reply: '^(?![\s\S]*(_[0-9a-f]{4,}|\b(give|bring|get|put|move|show|look|sit|situation|action|desire)_|\b(obj|tool|part|cont|furn|veh|room|hum)_\d))[\s\S]*$'

  - id: want-then-what-do-i-want
    description: after "I want the hammer", "what do i want" does not speak the desired situation's id
    turns:
      - say: I want the hammer.
      - say: what do i want
        expect:
          reply: '^(?![\s\S]*(_[0-9a-f]{4,}|\b(give|bring|get|put|move|show|look|sit|situation|action|desire)_|\b(obj|tool|part|cont|furn|veh|room|hum)_\d))[\s\S]*$'

  - id: what-is-in-garage
    description: '"what is in the garage?" answers the van, spoken by its label Bessie'
    turns:
      - say: What is in the garage?
        expect:
          answer: [veh_7]
          reply: '^(?![\s\S]*(_[0-9a-f]{4,}|\b(give|bring|get|put|move|show|look|sit|situation|action|desire)_|\b(obj|tool|part|cont|furn|veh|room|hum)_\d))[\s\S]*bessie'

  - id: clarify-labelled-wrenches
    description: two wrenches with non-word ids; the clarification uses colours, never obj_12 / obj_13
    kb:
      all:
        - obj_13 rdf:type Wrench
        - obj_13 rdfs:label "wrench"
        - obj_13 hasColor blue
        - obj_13 isOn furn_2
    turns:
      - say: hand me the wrench
        clarify:
          - question: '^(?![\s\S]*(_[0-9a-f]{4,}|\b(give|bring|get|put|move|show|look|sit|situation|action|desire)_|\b(obj|tool|part|cont|furn|veh|room|hum)_\d))[\s\S]*(red|blue)'
            answer: the red one
        expect:
          statements: ['?s actsOnObject obj_12']
          absent: ['* actsOnObject obj_13']

  - id: orders-then-next-to-box
    description: three turns; two orders, then "what is next to the box?" answers only the drill
    turns:
      - say: Give me the hammer.
      - say: give me the washer
      - say: What is next to the box?
        expect:
          answer: [tool_4]
          reply: '^(?![\s\S]*(_[0-9a-f]{4,}|\b(give|bring|get|put|move|show|look|sit|situation|action|desire)_|\b(obj|tool|part|cont|furn|veh|room|hum)_\d))[\s\S]*drill'

  - id: order-then-what-are-you-doing
    description: '"what are you doing?" after an order speaks no generated id'
    turns:
      - say: bring me the fuse pls
      - say: what are you doing?
        expect:
          reply: '^(?![\s\S]*(_[0-9a-f]{4,}|\b(give|bring|get|put|move|show|look|sit|situation|action|desire)_|\b(obj|tool|part|cont|furn|veh|room|hum)_\d))[\s\S]*$'

  - id: which-tool-is-yellow
    description: '"which tool is yellow?" answers the drill, spoken by label'
    turns:
      - say: Which tool is yellow?
        expect:
          answer: [tool_4]
          reply: '^(?![\s\S]*(_[0-9a-f]{4,}|\b(give|bring|get|put|move|show|look|sit|situation|action|desire)_|\b(obj|tool|part|cont|furn|veh|room|hum)_\d))[\s\S]*drill'

  - id: where-is-labelled-person
    description: a person with id hum_1 and label Lena; the reply speaks the office label
    turns:
      - say: where is lena
        expect:
          answer: [room_2]
          reply: '^(?![\s\S]*(_[0-9a-f]{4,}|\b(give|bring|get|put|move|show|look|sit|situation|action|desire)_|\b(obj|tool|part|cont|furn|veh|room|hum)_\d))[\s\S]*office'

  - id: give-labelled-person
    description: '"give Lena the fuse" grounds Lena to hum_1; reply speaks no internal id'
    turns:
      - say: Give Lena the fuse.
        expect:
          statements: ['?s receivedBy hum_1', '?s actsOnObject part_9']
          reply: '^(?![\s\S]*(_[0-9a-f]{4,}|\b(give|bring|get|put|move|show|look|sit|situation|action|desire)_|\b(obj|tool|part|cont|furn|veh|room|hum)_\d))[\s\S]*$'

  - id: third-party-want-then-question
    description: after "Lena wants the washer", "what does Lena want?" speaks no generated id
    turns:
      - say: Lena wants the washer.
      - say: What does Lena want?
        expect:
          reply: '^(?![\s\S]*(_[0-9a-f]{4,}|\b(give|bring|get|put|move|show|look|sit|situation|action|desire)_|\b(obj|tool|part|cont|furn|veh|room|hum)_\d))[\s\S]*$'

  - id: order-on-box-then-what-is-in-it
    description: two turns; order on the box, then "what is in it?" answers the box content, not the action
    turns:
      - say: give me the box
      - say: whats in it
        expect:
          answer: [tool_6, part_9]
          reply: '^(?![\s\S]*(_[0-9a-f]{4,}|\b(give|bring|get|put|move|show|look|sit|situation|action|desire)_|\b(obj|tool|part|cont|furn|veh|room|hum)_\d))(?=[\s\S]*screwdriver)[\s\S]*fuse'
