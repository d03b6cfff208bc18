suite: phenomena-ids
description: >
  No internal id reaches a person (issue 10): the situations orders create (give_39e68b) are never
  candidates, answers or words of a reply, in the session that made them or in another's; an office
  whose things have ids that are no words (it_1, d_1, p_7) is spoken of by labels and features.
  Reply patterns refuse a generated id, an action-like prefix and the scene's own ids.
speaker: sam
cases:
  - id: ids-order-then-what-is-on
    description: "after an order, the desk's content by label, no situation among the answers"
    kb:
      all: &office
        - "Human rdfs:subClassOf Agent"
        - "Tool rdfs:subClassOf Artifact"
        - "Stapler rdfs:subClassOf Tool"
        - "Scissors rdfs:subClassOf Tool"
        - "Marker rdfs:subClassOf Artifact"
        - "Desk rdfs:subClassOf Furniture"
        - "Drawer rdfs:subClassOf Container"
        - "sam rdf:type Human"
        - "sam rdfs:label \"Sam\""
        - "p_7 rdf:type Human"
        - "p_7 rdfs:label \"Kim\""
        - "it_1 rdf:type Stapler"
        - "it_1 rdfs:label \"stapler\""
        - "it_1 hasColor black"
        - "it_1 isOn d_1"
        - "it_2 rdf:type Scissors"
        - "it_2 rdfs:label \"scissors\""
        - "it_2 isIn dr_1"
        - "it_3 rdf:type Marker"
        - "it_3 rdfs:label \"marker\""
        - "it_3 hasColor red"
        - "it_3 isOn d_1"
        - "it_4 rdf:type Marker"
        - "it_4 rdfs:label \"marker\""
        - "it_4 hasColor blue"
        - "it_4 isOn d_1"
        - "d_1 rdf:type Desk"
        - "d_1 rdfs:label \"desk\""
        - "dr_1 rdf:type Drawer"
        - "dr_1 rdfs:label \"drawer\""
        - "dr_1 isIn d_1"
        - "myself sees it_1"
        - "myself sees it_3"
    turns:
      - {say: give me the stapler}
      - say: what is on the desk?
        expect:
          answer: [it_1, it_3, it_4]
          reply: ^(?![\s\S]*(_[0-9a-f]{6}\b|\b(give|bring|get|put|move|show|take|help)_|\b(it|d|dr|p)_\d))[\s\S]*stapler

  - id: ids-who-wants
    description: "who wants a thing: the desirer of the situation it is involved in, never the situation"
    kb:
      all: *office
    turns:
      - {say: hand me the scissors}
      - say: who wants the scissors?
        expect:
          answer: [sam]
          reply: ^(?![\s\S]*(_[0-9a-f]{6}\b|\b(give|bring|get|put|move|show|take|help)_|\b(it|d|dr|p)_\d))

  - id: ids-another-speaker-what-did-you-do
    description: "another person asks what the robot did: the order said as an action"
    kb:
      all: *office
    turns:
      - {say: give me the stapler}
      - speaker: p_7
        say: what did you do?
        expect: {reply: '^(?![\s\S]*(_[0-9a-f]{6}\b|\b(give|bring|get|put|move|show|take|help)_|\b(it|d|dr|p)_\d))[\s\S]*Sam asked me to give'}

  - id: ids-another-speaker-clarification
    description: "another person's ambiguous order: the question lists colours, never an action"
    kb:
      all: *office
    turns:
      - {say: give me the stapler}
      - speaker: p_7
        say: give me the marker
        clarify:
        - {question: '^(?![\s\S]*(_[0-9a-f]{6}\b|\b(give|bring|get|put|move|show|take|help)_|\b(it|d|dr|p)_\d))[\s\S]*(red|blue)', answer: the blue one}
        expect:
          statements: ['?s actsOnObject it_4']

  - id: ids-another-speaker-something
    description: "another person's \"something\" is never a situation an order made"
    kb:
      all: *office
    turns:
      - {say: give me the stapler}
      - {say: bring me the red marker}
      - speaker: p_7
        say: give me something on the desk
        expect:
          holds: {myself: ['p_7 desires ?s', '?s actsOnObject ?x', '?x isOn d_1']}

  - id: ids-another-speaker-what-do-you-know
    description: "what the robot knows, asked by another person, has no situation in it"
    kb:
      all: *office
    turns:
      - {say: give me the stapler}
      - speaker: p_7
        say: what do you know?
        expect: {reply: '^(?![\s\S]*(_[0-9a-f]{6}\b|\b(give|bring|get|put|move|show|take|help)_|\b(it|d|dr|p)_\d))[\s\S]*stapler'}

  - id: ids-what-are-you-going-to-do
    description: "the pending order named apart from its namesake"
    kb:
      all: *office
    turns:
      - {say: bring me the red marker}
      - say: what are you going to do?
        expect: {reply: '^(?![\s\S]*(_[0-9a-f]{6}\b|\b(give|bring|get|put|move|show|take|help)_|\b(it|d|dr|p)_\d))[\s\S]*red marker'}

  - id: ids-put-is-no-fact
    description: "a put order is a desire: the drawer still holds the scissors only"
    kb:
      all: *office
    turns:
      - {say: put the stapler in the drawer}
      - say: what is in the drawer?
        expect:
          answer: [it_2]
          reply: ^(?![\s\S]*(_[0-9a-f]{6}\b|\b(give|bring|get|put|move|show|take|help)_|\b(it|d|dr|p)_\d))[\s\S]*scissors

  - id: ids-know-about-after-order
    description: "what the robot knows about the stapler, not the order about it"
    kb:
      all: *office
    turns:
      - {say: give me the stapler}
      - say: what do you know about the stapler?
        expect: {reply: '^(?![\s\S]*(_[0-9a-f]{6}\b|\b(give|bring|get|put|move|show|take|help)_|\b(it|d|dr|p)_\d))[\s\S]*desk'}

  - id: ids-how-many-things
    description: "counting what the robot knows leaves the situations out"
    kb:
      all: *office
    turns:
      - {say: give me the stapler}
      - say: how many things do you know?
        expect: {reply: '^(?![\s\S]*(_[0-9a-f]{6}\b|\b(give|bring|get|put|move|show|take|help)_|\b(it|d|dr|p)_\d))[\s\S]*six things'}

  - id: ids-third-party-want
    description: "a third person's desire, said without its id"
    kb:
      all: *office
    turns:
      - {say: Kim wants the scissors}
      - say: what does kim want
        expect: {reply: '^(?![\s\S]*(_[0-9a-f]{6}\b|\b(give|bring|get|put|move|show|take|help)_|\b(it|d|dr|p)_\d))[\s\S]*scissors'}

  - id: ids-what-is-it-after-order
    description: "\"it\" is the stapler, not the order"
    kb:
      all: *office
    turns:
      - {say: give me the stapler}
      - say: what is it?
        expect:
          answer: [Stapler]
          reply: ^(?![\s\S]*(_[0-9a-f]{6}\b|\b(give|bring|get|put|move|show|take|help)_|\b(it|d|dr|p)_\d))[\s\S]*stapler

  - id: ids-what-do-you-see-after-order
    kb:
      all: *office
    turns:
      - {say: give me the stapler}
      - say: what do you see
        expect:
          answer: [it_1, it_3]
          reply: ^(?![\s\S]*(_[0-9a-f]{6}\b|\b(give|bring|get|put|move|show|take|help)_|\b(it|d|dr|p)_\d))[\s\S]*stapler and the red marker

  - id: ids-pointing-after-order
    description: "two markers pointed at after an order: asked by colour"
    kb:
      all: *office
    turns:
      - {say: give me the stapler}
      - before:
          add:
            sam: [sam pointsAt it_3, sam pointsAt it_4]
        say: what is that?
        clarify:
        - {question: '^(?![\s\S]*(_[0-9a-f]{6}\b|\b(give|bring|get|put|move|show|take|help)_|\b(it|d|dr|p)_\d))[\s\S]*(red|blue)', answer: the red one}
        expect:
          answer: [Marker]
          reply: marker

  - id: ids-labelled-person
    description: "a person known by label only"
    kb:
      all: *office
    turns:
      - say: who is kim
        expect:
          answer: [p_7]
          reply: ^(?![\s\S]*(_[0-9a-f]{6}\b|\b(give|bring|get|put|move|show|take|help)_|\b(it|d|dr|p)_\d))[\s\S]*Kim

  - id: ids-where-unknown-person
    kb:
      all: *office
    turns:
      - say: where is kim
        expect: {reply: '^(?![\s\S]*(_[0-9a-f]{6}\b|\b(give|bring|get|put|move|show|take|help)_|\b(it|d|dr|p)_\d))[\s\S]*Kim'}

  - id: ids-everything-after-order
    description: "everything on the desk: the things, told apart, no situation"
    kb:
      all: *office
    turns:
      - {say: give me the stapler}
      - say: give me everything on the desk
        expect:
          reply: ^(?![\s\S]*(_[0-9a-f]{6}\b|\b(give|bring|get|put|move|show|take|help)_|\b(it|d|dr|p)_\d))[\s\S]*red marker and the blue marker

  - id: ids-what-do-you-want
    description: "the robot desires nothing"
    kb:
      all: *office
    turns:
      - {say: give me the stapler}
      - say: what do you want?
        expect: {reply: '^(?![\s\S]*(_[0-9a-f]{6}\b|\b(give|bring|get|put|move|show|take|help)_|\b(it|d|dr|p)_\d))'}

  - id: ids-feature-after-order
    kb:
      all: *office
    turns:
      - {say: give me the stapler}
      - say: what is black?
        expect:
          answer: [it_1]
          reply: ^(?![\s\S]*(_[0-9a-f]{6}\b|\b(give|bring|get|put|move|show|take|help)_|\b(it|d|dr|p)_\d))[\s\S]*stapler

  - id: ids-did-you-after-order
    description: "an order acknowledged is no deed done"
    kb:
      all: *office
    turns:
      - {say: give me the stapler}
      - say: did you give me the stapler?
        expect: {answer: 'no', reply: '^(?![\s\S]*(_[0-9a-f]{6}\b|\b(give|bring|get|put|move|show|take|help)_|\b(it|d|dr|p)_\d))[\s\S]*didn''t give you the stapler'}

  - id: ids-what-do-i-want-twice
    description: "two same orders are one desire said once"
    kb:
      all: *office
    turns:
      - {say: give me the stapler}
      - {say: give me the stapler}
      - say: what do I want?
        expect: {reply: '^(?![\s\S]*(_[0-9a-f]{6}\b|\b(give|bring|get|put|move|show|take|help)_|\b(it|d|dr|p)_\d))[\s\S]*You want me to give you the stapler\.$'}

  - id: ids-kim-what-does-sam-want
    description: "another person asks what the speaker wants"
    kb:
      all: *office
    turns:
      - {say: bring me the scissors}
      - speaker: p_7
        say: what does Sam want?
        expect: {reply: '^(?![\s\S]*(_[0-9a-f]{6}\b|\b(give|bring|get|put|move|show|take|help)_|\b(it|d|dr|p)_\d))[\s\S]*Sam wants me to bring Sam the scissors'}

  - id: ids-what-did-i-ask
    description: "the speaker's orders said back, without their ids"
    kb:
      all: *office
    turns:
      - {say: bring me the scissors}
      - say: what did I ask you to do?
        expect: {reply: '^(?![\s\S]*(_[0-9a-f]{6}\b|\b(give|bring|get|put|move|show|take|help)_|\b(it|d|dr|p)_\d))[\s\S]*You asked me to bring you the scissors'}

  - id: ids-what-did-kim-ask
    description: "another person's orders, asked by the speaker"
    kb:
      all: *office
    turns:
      - {speaker: p_7, say: give me the black stapler}
      - say: what did Kim ask for?
        expect: {reply: '^(?![\s\S]*(_[0-9a-f]{6}\b|\b(give|bring|get|put|move|show|take|help)_|\b(it|d|dr|p)_\d))[\s\S]*Kim asked me to give Kim the stapler'}
