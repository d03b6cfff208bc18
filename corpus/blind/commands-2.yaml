suite: blind-commands-2
description: >
  Blind cases (group commands). Warehouse / supermarket back store with a service robot named
  Kobo. Commands as people give them: vocatives without comma or with "please", bring / hand /
  deliver me X (receiver = speaker), navigation with a destination (hasGoal), following and
  guiding people (actsOnObject), finding / locating objects, polite orders with a destination.
kb:
  all:
    - myself rdf:type Robot
    - myself rdfs:label "Kobo"
    - maria rdf:type Human
    - maria rdfs:label "Maria"
    - karim rdf:type Human
    - karim rdfs:label "Karim"
    - Stapler rdfs:subClassOf Artifact
    - Clipboard rdfs:subClassOf Artifact
    - Container rdfs:subClassOf Artifact
    - Parcel rdfs:subClassOf Container
    - Crate rdfs:subClassOf Container
    - Document rdfs:subClassOf Artifact
    - Invoice rdfs:subClassOf Document
    - Helmet rdfs:subClassOf Artifact
    - Ladder rdfs:subClassOf Artifact
    - Trolley rdfs:subClassOf Artifact
    - Dock rdfs:subClassOf Location
    - Storeroom rdfs:subClassOf Location
    - Checkout rdfs:subClassOf Location
    - Office rdfs:subClassOf Location
    - stapler_1 rdf:type Stapler
    - clipboard_1 rdf:type Clipboard
    - parcel_1 rdf:type Parcel
    - crate_1 rdf:type Crate
    - invoice_1 rdf:type Invoice
    - helmet_1 rdf:type Helmet
    - ladder_1 rdf:type Ladder
    - dock_1 rdf:type Dock
    - storeroom_1 rdf:type Storeroom
    - checkout_1 rdf:type Checkout
    - office_1 rdf:type Office
    - invoice_1 isOn clipboard_1
    - ladder_1 isIn storeroom_1
cases:
  - id: vocative-name-no-comma-bring
    description: leading robot name without a comma is a vocative; "bring me X" is an order with the speaker as receiver
    turns:
      - say: Kobo bring me the stapler
        expect:
          statements:
            - human desires ?s
            - '?s performedBy myself'
            - '?s actsOnObject stapler_1'
            - '?s receivedBy human'
          absent:
            - '* performedBy human'

  - id: vocative-robot-please-hand
    description: '"robot please hand me X" (lower case): order to the robot, receiver is the speaker'
    turns:
      - say: robot please hand me the clipboard
        expect:
          statements:
            - human desires ?s
            - '?s performedBy myself'
            - '?s actsOnObject clipboard_1'
            - '?s receivedBy human'

  - id: deliver-to-me-sloppy
    description: chat-style "pls deliver teh X to me" is an order whose receiver is the speaker
    turns:
      - say: pls deliver teh parcel to me
        expect:
          statements:
            - human desires ?s
            - '?s performedBy myself'
            - '?s actsOnObject parcel_1'
            - '?s receivedBy human'

  - id: navigate-destination
    description: '"navigate to X" is an action of the robot with X as hasGoal'
    turns:
      - say: Navigate to the dock.
        expect:
          statements:
            - human desires ?s
            - '?s performedBy myself'
            - '?s hasGoal dock_1'

  - id: go-to-sloppy
    description: '"go to the storeroom" without capital or punctuation: destination as hasGoal'
    turns:
      - say: go to the storeroom
        expect:
          statements:
            - human desires ?s
            - '?s performedBy myself'
            - '?s hasGoal storeroom_1'

  - id: follow-person
    description: '"Follow Karim" is a Follow action of the robot acting on Karim'
    turns:
      - say: Follow Karim.
        expect:
          statements:
            - human desires ?s
            - '?s rdf:type Follow'
            - '?s performedBy myself'
            - '?s actsOnObject karim'

  - id: guide-person-to-place
    description: guiding a person to a place, the person as actsOnObject and the place as hasGoal
    turns:
      - say: Guide Maria to the checkout.
        expect:
          statements:
            - human desires ?s
            - '?s performedBy myself'
            - '?s actsOnObject maria'
            - '?s hasGoal checkout_1'

  - id: find-object-please
    description: '"Find X please" is an order, the found object as actsOnObject'
    turns:
      - say: Find the ladder please.
        expect:
          statements:
            - human desires ?s
            - '?s performedBy myself'
            - '?s actsOnObject ladder_1'

  - id: locate-object-chat-style
    description: '"can u locate X" (chat style, no question mark) is a polite order to locate X'
    turns:
      - say: can u locate the invoice
        expect:
          statements:
            - human desires ?s
            - '?s performedBy myself'
            - '?s actsOnObject invoice_1'

  - id: would-you-kindly-carry-to
    description: very polite question form is an order with an object and a destination
    turns:
      - say: Would you kindly carry the crate to the dock?
        expect:
          statements:
            - human desires ?s
            - '?s performedBy myself'
            - '?s actsOnObject crate_1'
            - '?s hasGoal dock_1'

  - id: vocative-please-ambiguous-trolley-then-go-then-follow-me
    description: vocative + please with an ambiguous trolley (clarified), then a vocative navigation order, then "follow me"
    kb:
      all:
        - trolley_1 rdf:type Trolley
        - trolley_1 hasColor red
        - trolley_2 rdf:type Trolley
        - trolley_2 hasColor green
    turns:
      - say: Kobo please bring me the trolley
        clarify:
          - question: red.*green|green.*red
            answer: the green one
        expect:
          statements:
            - human desires ?s
            - '?s performedBy myself'
            - '?s actsOnObject trolley_2'
            - '?s receivedBy human'
          absent:
            - '* actsOnObject trolley_1'
      - say: Robot go to the dock
        expect:
          statements:
            - human desires ?s
            - '?s performedBy myself'
            - '?s hasGoal dock_1'
      - say: follow me
        expect:
          statements:
            - human desires ?s
            - '?s performedBy myself'
            - '?s actsOnObject human'

  - id: two-speakers-fetch-follow-guide
    description: orders from two named speakers; "me" is each time the current speaker
    turns:
      - speaker: maria
        say: Robot fetch me the helmet
        expect:
          statements:
            - maria desires ?s
            - '?s performedBy myself'
            - '?s actsOnObject helmet_1'
            - '?s receivedBy maria'
      - speaker: karim
        say: Kobo follow me.
        expect:
          statements:
            - karim desires ?s
            - '?s performedBy myself'
            - '?s actsOnObject karim'
      - speaker: karim
        say: Guide Maria to the office please.
        expect:
          statements:
            - karim desires ?s
            - '?s performedBy myself'
            - '?s actsOnObject maria'
            - '?s hasGoal office_1'
