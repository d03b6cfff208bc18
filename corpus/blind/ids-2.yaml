suite: blind-ids-2
description: >
  Blind cases (group ids). Supermarket back store with a service robot named Kobo. Objects
  have non-word ids (p_20, it_58, bx_7, sh_2) and human labels (vinegar, crowbar, parcel,
  rack). Earlier turns create actions (orders); later questions, clarifications and replies
  must never expose generated ids (word_hexdigits) nor the raw object ids, and must speak labels.
kb:
  all:
    - myself rdf:type Robot
    - myself rdfs:label "Kobo"
    - maria rdf:type Human
    - maria rdfs:label "Maria"
    - karim rdf:type Human
    - karim rdfs:label "Karim"
    - Product rdfs:subClassOf Artifact
    - Tool rdfs:subClassOf Artifact
    - Container rdfs:subClassOf Artifact
    - Crate rdfs:subClassOf Container
    - Box rdfs:subClassOf Container
    - Trolley rdfs:subClassOf Artifact
    - Furniture rdfs:subClassOf Artifact
    - Shelf rdfs:subClassOf Furniture
    - Dock rdfs:subClassOf Location
    - p_20 rdf:type Product
    - p_20 rdfs:label "vinegar"
    - p_20 hasColor red
    - p_21 rdf:type Product
    - p_21 rdfs:label "flour"
    - p_21 hasColor white
    - it_58 rdf:type Tool
    - it_58 rdfs:label "crowbar"
    - bx_7 rdf:type Box
    - bx_7 rdfs:label "parcel"
    - sh_2 rdf:type Shelf
    - sh_2 rdfs:label "rack"
    - tr_1 rdf:type Trolley
    - dk_1 rdf:type Dock
    - cr_4 rdf:type Crate
    - cr_4 hasColor yellow
    - cr_9 rdf:type Crate
    - cr_9 hasColor blue
    - p_20 isIn cr_4
    - it_58 isOn sh_2
    - p_21 isOn sh_2
    - bx_7 isIn tr_1
    - sh_2 isNextTo tr_1
cases:
  - id: label-not-id-in-answer
    description: the content of a crate is answered with the object's label, never its id
    turns:
      - say: What is in the yellow crate?
        expect:
          answer: [p_20]
          reply: '(?s)^(?!.*p_20)(?=.*vinegar)'

  - id: order-reply-has-no-generated-id
    description: the acknowledgement of an order (lower case, no punctuation) speaks no generated id and no object id
    turns:
      - say: kobo bring me the crowbar
        expect:
          statements:
            - human desires ?s
            - '?s actsOnObject it_58'
            - '?s receivedBy human'
          reply: '(?s)^(?!.*_[0-9a-f]{4,})(?!.*it_58)'

  - id: order-then-whats-on-the-rack
    description: after an order, "whats on the rack" answers only the scene's objects, by label
    turns:
      - say: Kobo bring me the crowbar.
      - say: whats on the rack
        expect:
          answer: [it_58, p_21]
          reply: '(?s)^(?!.*_[0-9a-f]{4,})(?!.*(it_58|p_21))(?=.*crowbar)'

  - id: two-orders-then-what-did-you-do
    description: after two orders, "what did you do?" mentions no generated action id nor object id
    turns:
      - say: Give me the flour.
      - say: Hand me the vinegar please.
      - say: What did you do?
        expect:
          reply: '(?s)^(?!.*_[0-9a-f]{4,})(?!.*p_2[01])'

  - id: order-then-what-is-it
    description: '"what is it?" after an order refers to the object, never to the generated action'
    turns:
      - say: Fetch the crowbar.
      - say: what is it?
        expect:
          reply: '(?s)^(?!.*_[0-9a-f]{4,})(?!.*it_58)'

  - id: it-after-two-orders-is-last-object
    description: '"it" after two orders is the last object (flour), not an action created by an earlier turn'
    turns:
      - say: Bring me the vinegar.
      - say: Bring me the flour.
      - say: put it in the blue crate
        expect:
          statements:
            - human desires ?s
            - '?s actsOnObject p_21'
            - '?s * cr_9'
          absent:
            - '* actsOnObject p_20'
          reply: '(?s)^(?!.*_[0-9a-f]{4,})'

  - id: clarify-crate-after-order
    description: the clarification between two crates, after an earlier order, offers colours, no generated or raw ids
    turns:
      - say: Give me the crowbar.
      - say: Bring me the crate.
        clarify:
          - question: '(?s)^(?!.*_[0-9a-f]{4,})(?!.*cr_[49])(?=.*(yellow|blue))'
            answer: The blue one.
        expect:
          statements:
            - human desires ?s
            - '?s actsOnObject cr_9'
            - '?s receivedBy human'
          absent:
            - '* actsOnObject cr_4'

  - id: give-me-that-two-focused-products
    description: '"give me that" while focusing on two products: the question lists only those products, by colour or label'
    turns:
      - say: Kobo fetch me the parcel
      - before:
          add:
            human:
              - human focusesOn p_20
              - human focusesOn p_21
            myself:
              - human focusesOn p_20
              - human focusesOn p_21
        say: give me that
        clarify:
          - question: '(?s)^(?!.*_[0-9a-f]{4,})(?!.*(p_20|p_21|bx_7))(?=.*(red|white|vinegar|flour))'
            answer: the red one
        expect:
          statements:
            - human desires ?s
            - '?s actsOnObject p_20'
            - '?s receivedBy human'

  - id: wheres-label-location
    description: sloppy "wheres the crowbar" is answered with the rack's label, not its id
    turns:
      - say: wheres the crowbar
        expect:
          answer: [sh_2]
          reply: '(?s)^(?!.*(sh_2|it_58))(?=.*rack)'

  - id: order-then-polar-question
    description: a polar question after an order is answered yes, without ids in the reply
    turns:
      - say: Robot please give me the flour
      - say: Is the vinegar in the yellow crate?
        expect:
          answer: 'yes'
          reply: '(?s)^(?!.*_[0-9a-f]{4,})(?!.*(p_20|cr_4))'

  - id: other-speaker-order-then-content
    description: Karim orders a move of the trolley, then asks its content; the answer is the parcel only, by label
    speaker: karim
    turns:
      - say: Robot push the trolley to the dock
      - say: whats in the trolley?
        expect:
          answer: [bx_7]
          reply: '(?s)^(?!.*_[0-9a-f]{4,})(?!.*bx_7)(?=.*parcel)'

  - id: several-orders-then-next-to
    description: after orders involving a person and a place, a w-question answers only scene objects, by label
    turns:
      - say: Give me the parcel.
      - say: Guide Maria to the dock.
      - say: What is next to the trolley?
        expect:
          answer: [sh_2]
          reply: '(?s)^(?!.*_[0-9a-f]{4,})(?!.*sh_2)(?=.*rack)'
