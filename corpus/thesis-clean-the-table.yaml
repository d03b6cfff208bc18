suite: thesis-clean-the-table
description: >
  "Cleaning the Table" (thesis 6.2.3, figures 6.13-6.14): a human and the robot
  remove objects from a table into a trash bin; the robot shares the plan
  verbally ("you take the black video tape and you throw it in the trashbin").
  Here the human gives those steps as orders.
speaker: human
kb:
  all:
    - table_1 rdf:type Table
    - green_box rdf:type Box
    - green_box hasColor green
    - green_box isOn table_1
    - black_tape rdf:type VideoTape
    - black_tape hasColor black
    - black_tape isOn table_1
    - grey_tape rdf:type VideoTape
    - grey_tape hasColor gray
    - grey_tape isOn table_1
    - trashbin_1 rdf:type TrashBin
cases:
  - id: take-the-black-tape-and-throw-it
    source: thesis 6.2.3 ("you take the black video tape and you throw it in the trashbin")
    turns:
      - say: Take the black video tape and throw it in the trashbin.
        expect:
          statements:
            - ?take rdf:type Get
            - ?take actsOnObject black_tape
            - ?throw rdf:type Throw
            - ?throw actsOnObject black_tape
            - ?throw hasGoal trashbin_1
          absent: ["* actsOnObject grey_tape"]

  - id: put-the-green-box-in-the-trashbin
    source: thesis 6.2.3 ("I take the green box and I put it in the trashbin")
    turns:
      - say: Put the green box in the trashbin.
        expect:
          statements:
            - human desires ?act
            - ?act rdf:type Put
            - ?act actsOnObject green_box
            - ?act receivedBy trashbin_1

  - id: what-is-still-on-the-table
    source: thesis 6.2.3 (monitoring the progress of the shared plan)
    turns:
      - before:
          remove:
            all: [black_tape isOn table_1]
          add:
            all: [black_tape isIn trashbin_1]
        say: What is on the table?
        expect:
          answer: [green_box, grey_tape]
          reply: box

  - id: which-tape-black-or-grey
    source: "thesis 6.2.3 scene: two tapes, a closed question on their colour (algorithm 3.2.4)"
    turns:
      - say: Throw the video tape in the trashbin.
        clarify:
          - question: black.*gr[ae]y|gr[ae]y.*black
            answer: the grey one
        expect:
          statements:
            - ?act rdf:type Throw
            - ?act actsOnObject grey_tape
            - ?act hasGoal trashbin_1

  - id: the-tape-is-not-on-the-table-anymore
    source: "thesis 6.2.3: the human tells the robot the shared plan progressed (a negation retracts)"
    turns:
      - say: The black video tape is not on the table anymore.
        expect:
          removed: [black_tape isOn table_1]
          absent: [black_tape isOn table_1]
