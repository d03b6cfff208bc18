suite: blind-questions
description: >
  Blind cases (issue 10, group questions). A university library with a service robot; the
  speaker is Priya, with the librarian Lena, the student Marco and Jonas around. W-questions
  and polar questions answered from the speaker's and the robot's models: features, relations,
  types, perception, known instances, locations, past actions, and a few conversational
  utterances (help, what can you do, bye).
speaker: priya
kb:
  all:
    - 'Human rdfs:subClassOf Agent'
    - 'Librarian rdfs:subClassOf Human'
    - 'Student rdfs:subClassOf Human'
    - 'Student owl:disjointWith Librarian'
    - 'Artifact rdfs:subClassOf Object'
    - 'Book rdfs:subClassOf Artifact'
    - 'Atlas rdfs:subClassOf Book'
    - 'Novel rdfs:subClassOf Book'
    - 'Dictionary rdfs:subClassOf Book'
    - 'Tool rdfs:subClassOf Artifact'
    - 'Stapler rdfs:subClassOf Tool'
    - 'Folder rdfs:subClassOf Artifact'
    - 'Binder rdfs:subClassOf Artifact'
    - 'Laptop rdfs:subClassOf Artifact'
    - 'Book owl:disjointWith Laptop'
    - 'Cable rdfs:subClassOf Artifact'
    - 'Scanner rdfs:subClassOf Artifact'
    - 'Lamp rdfs:subClassOf Artifact'
    - 'Globe rdfs:subClassOf Artifact'
    - 'Calculator rdfs:subClassOf Artifact'
    - 'Shelf rdfs:subClassOf Furniture'
    - 'Desk rdfs:subClassOf Furniture'
    - 'Cabinet rdfs:subClassOf Furniture'
    - 'priya rdf:type Human'
    - 'priya rdfs:label "Priya"'
    - 'lena rdf:type Librarian'
    - 'lena rdfs:label "Lena"'
    - 'marco rdf:type Student'
    - 'marco rdfs:label "Marco"'
    - 'jonas rdf:type Human'
    - 'jonas rdfs:label "Jonas"'
cases:
  - id: what-is-colour-adjective
    description: '"What is orange?" lists the orange things, not the category of the adjective'
    kb:
      all:
        - 'folder_1 rdf:type Folder'
        - 'folder_1 hasColor orange'
        - 'cable_1 rdf:type Cable'
        - 'cable_1 hasColor orange'
        - 'laptop_1 rdf:type Laptop'
        - 'laptop_1 hasColor black'
    turns:
      - say: What is orange?
        expect:
          answer: [folder_1, cable_1]

  - id: which-class-is-adjective
    description: '"Which folder is empty?" returns the empty folder only (not the empty binder, not the full folder)'
    kb:
      all:
        - 'folder_1 rdf:type Folder'
        - 'folder_1 hasFeature empty'
        - 'folder_2 rdf:type Folder'
        - 'folder_2 hasFeature full'
        - 'binder_1 rdf:type Binder'
        - 'binder_1 hasFeature empty'
    turns:
      - say: Which folder is empty?
        expect:
          answer: [folder_1]

  - id: what-object-is-adjective-sloppy
    description: '"what object is heavy" (no question mark) lists the heavy objects'
    kb:
      all:
        - 'dictionary_1 rdf:type Dictionary'
        - 'dictionary_1 hasFeature heavy'
        - 'globe_1 rdf:type Globe'
        - 'globe_1 hasFeature heavy'
        - 'lamp_1 rdf:type Lamp'
        - 'lamp_1 hasFeature light'
    turns:
      - say: what object is heavy
        expect:
          answer: [dictionary_1, globe_1]

  - id: what-is-a-class-is-a-definition
    description: '"What is a stapler?" stays a definition: the reply gives its superclass (tool)'
    kb:
      all:
        - 'stapler_1 rdf:type Stapler'
        - 'stapler_1 hasColor red'
    turns:
      - say: What is a stapler?
        expect:
          reply: tool

  - id: polar-is-on
    description: '"Is the atlas on the shelf?" is answered yes from an isOn fact'
    kb:
      all:
        - 'atlas_1 rdf:type Atlas'
        - 'shelf_1 rdf:type Shelf'
        - 'atlas_1 isOn shelf_1'
    turns:
      - say: Is the atlas on the shelf?
        expect:
          answer: 'yes'

  - id: polar-is-in-sloppy
    description: '"is the scanner in the cabinet" (lower case, no question mark) is answered yes from an isIn fact'
    kb:
      all:
        - 'scanner_1 rdf:type Scanner'
        - 'cabinet_1 rdf:type Cabinet'
        - 'scanner_1 isIn cabinet_1'
    turns:
      - say: is the scanner in the cabinet
        expect:
          answer: 'yes'

  - id: polar-is-next-to
    description: '"Is the lamp next to the laptop?" is answered yes from an isNextTo fact'
    kb:
      all:
        - 'lamp_1 rdf:type Lamp'
        - 'laptop_1 rdf:type Laptop'
        - 'lamp_1 isNextTo laptop_1'
    turns:
      - say: Is the lamp next to the laptop?
        expect:
          answer: 'yes'

  - id: polar-feature-other-value-no
    description: '"Is the binder red?" when the binder is known to be green: no'
    kb:
      all:
        - 'binder_1 rdf:type Binder'
        - 'binder_1 hasColor green'
    turns:
      - say: Is the binder red?
        expect:
          answer: 'no'

  - id: polar-feature-nothing-known-unknown
    description: '"Is the globe blue?" when nothing is known about its colour: unknown (open world)'
    kb:
      all:
        - 'globe_1 rdf:type Globe'
        - 'globe_1 hasFeature heavy'
    turns:
      - say: Is the globe blue?
        expect:
          answer: unknown

  - id: polar-is-a-class-by-inference
    description: '"Is the atlas a book?" is yes through the subclass relation Atlas < Book'
    kb:
      all:
        - 'atlas_1 rdf:type Atlas'
    turns:
      - say: Is the atlas a book?
        expect:
          answer: 'yes'

  - id: polar-is-a-class-disjoint-no
    description: '"is marco a librarian" is no: Marco is a student and students are not librarians'
    turns:
      - say: is marco a librarian
        expect:
          answer: 'no'

  - id: polar-do-you-know-someone
    description: '"Do you know Lena?" is yes: Lena is in the robot model'
    turns:
      - say: Do you know Lena?
        expect:
          answer: 'yes'

  - id: polar-do-you-see-chat-style
    description: '"do u see the laptop" (chat style) is yes from myself sees laptop_1'
    kb:
      all:
        - 'laptop_1 rdf:type Laptop'
        - 'myself sees laptop_1'
    turns:
      - say: do u see the laptop
        expect:
          answer: 'yes'

  - id: polar-can-you-see
    description: '"Can you see the scanner?" is yes from the robot''s perception'
    kb:
      all:
        - 'scanner_1 rdf:type Scanner'
        - 'myself canSee scanner_1'
        - 'myself sees scanner_1'
    turns:
      - say: Can you see the scanner?
        expect:
          answer: 'yes'

  - id: polar-did-you-take
    description: '"Did you take the dictionary?" is yes from a past action of the robot in the KB'
    kb:
      all:
        - 'dictionary_1 rdf:type Dictionary'
        - 'act_1 rdf:type Take'
        - 'act_1 rdf:type Get'
        - 'act_1 performedBy myself'
        - 'act_1 actsOnObject dictionary_1'
    turns:
      - say: Did you take the dictionary?
        expect:
          answer: 'yes'

  - id: what-do-you-see-vs-what-can-i-see
    description: '"What do you see?" gives the robot''s view, then "what can i see" the speaker''s own view'
    kb:
      all:
        - 'laptop_1 rdf:type Laptop'
        - 'lamp_1 rdf:type Lamp'
        - 'globe_1 rdf:type Globe'
        - 'myself sees laptop_1'
        - 'myself sees lamp_1'
        - 'priya sees globe_1'
        - 'priya canSee globe_1'
    turns:
      - say: What do you see?
        expect:
          answer: [laptop_1, lamp_1]
      - say: what can i see
        expect:
          answer: [globe_1]

  - id: what-does-someone-see
    description: '"What does Lena see?" gives what Lena sees, not what the robot or the speaker sees'
    kb:
      all:
        - 'laptop_1 rdf:type Laptop'
        - 'binder_1 rdf:type Binder'
        - 'cable_1 rdf:type Cable'
        - 'globe_1 rdf:type Globe'
        - 'myself sees laptop_1'
        - 'priya sees globe_1'
        - 'lena sees binder_1'
        - 'lena sees cable_1'
    turns:
      - say: What does Lena see?
        expect:
          answer: [binder_1, cable_1]

  - id: what-books-do-you-know
    description: '"What books do you know?" lists the books of the robot model, not a book only the speaker knows'
    kb:
      myself:
        - 'atlas_1 rdf:type Atlas'
        - 'novel_1 rdf:type Novel'
      priya:
        - 'atlas_1 rdf:type Atlas'
        - 'diary_1 rdf:type Book'
    turns:
      - say: What books do you know?
        expect:
          answer: [atlas_1, novel_1]

  - id: which-humans-do-you-know
    description: '"Which humans do you know?" lists every human of the robot model, librarians and students included'
    turns:
      - say: Which humans do you know?
        expect:
          answer: [priya, lena, marco, jonas]

  - id: who-is-someone
    description: '"Who is Lena?" refers to lena and the reply gives her class (librarian)'
    turns:
      - say: Who is Lena?
        expect:
          answer: [lena]
          reply: librarian

  - id: where-is-two-relations
    description: '"Where is the atlas?" names both relations (on the shelf, next to the globe), never "at the location"'
    kb:
      all:
        - 'atlas_1 rdf:type Atlas'
        - 'shelf_1 rdf:type Shelf'
        - 'globe_1 rdf:type Globe'
        - 'atlas_1 isOn shelf_1'
        - 'atlas_1 isNextTo globe_1'
    turns:
      - say: Where is the atlas?
        expect:
          reply: '(?s)^(?!.*at the location)(?=.*\bon\b.*shelf)(?=.*next to.*globe)'

  - id: where-is-in-sloppy
    description: '"wheres the scanner" (missing apostrophe) says it is in the cabinet'
    kb:
      all:
        - 'scanner_1 rdf:type Scanner'
        - 'cabinet_1 rdf:type Cabinet'
        - 'scanner_1 isIn cabinet_1'
    turns:
      - say: wheres the scanner
        expect:
          reply: '(?s)^(?!.*at the location).*\bin\b.*cabinet'

  - id: where-is-left-of
    description: '"Where is the lamp?" verbalises isLeftOf as left of the laptop'
    kb:
      all:
        - 'lamp_1 rdf:type Lamp'
        - 'laptop_1 rdf:type Laptop'
        - 'lamp_1 isLeftOf laptop_1'
    turns:
      - say: Where is the lamp?
        expect:
          reply: '(?s)^(?!.*at the location).*left.*laptop'

  - id: which-binder-is-at-the-left
    description: '"Which binder is at the left?" resolves the relational noun: the binder left of the other one'
    kb:
      all:
        - 'binder_1 rdf:type Binder'
        - 'binder_1 hasColor green'
        - 'binder_2 rdf:type Binder'
        - 'binder_2 hasColor blue'
        - 'binder_1 isLeftOf binder_2'
        - 'binder_2 isRightOf binder_1'
    turns:
      - say: Which binder is at the left?
        expect:
          answer: [binder_1]

  - id: who-gave-object-to-someone
    description: '"Who gave the atlas to Lena?" is answered from a past Give action: Marco'
    kb:
      all:
        - 'atlas_1 rdf:type Atlas'
        - 'act_2 rdf:type Give'
        - 'act_2 performedBy marco'
        - 'act_2 actsOnObject atlas_1'
        - 'act_2 receivedBy lena'
    turns:
      - say: Who gave the atlas to Lena?
        expect:
          answer: [marco]

  - id: what-did-someone-give
    description: '"what did marco give to lena" returns the object of the past Give action'
    kb:
      all:
        - 'atlas_1 rdf:type Atlas'
        - 'calculator_1 rdf:type Calculator'
        - 'act_2 rdf:type Give'
        - 'act_2 performedBy marco'
        - 'act_2 actsOnObject atlas_1'
        - 'act_2 receivedBy lena'
        - 'act_3 rdf:type Give'
        - 'act_3 performedBy jonas'
        - 'act_3 actsOnObject calculator_1'
        - 'act_3 receivedBy marco'
    turns:
      - say: what did marco give to lena
        expect:
          answer: [atlas_1]

  - id: who-does-someone-give-to
    description: '"Who does Jonas give the calculator to?" returns the recipient of that action: Marco'
    kb:
      all:
        - 'atlas_1 rdf:type Atlas'
        - 'calculator_1 rdf:type Calculator'
        - 'act_2 rdf:type Give'
        - 'act_2 performedBy marco'
        - 'act_2 actsOnObject atlas_1'
        - 'act_2 receivedBy lena'
        - 'act_3 rdf:type Give'
        - 'act_3 performedBy jonas'
        - 'act_3 actsOnObject calculator_1'
        - 'act_3 receivedBy marco'
    turns:
      - say: Who does Jonas give the calculator to?
        expect:
          answer: [marco]

  - id: fact-then-questions
    description: 'a new fact is then used by a w-question and a polar question (3 turns)'
    kb:
      all:
        - 'globe_1 rdf:type Globe'
        - 'lamp_1 rdf:type Lamp'
    turns:
      - say: The globe is dusty.
        expect:
          statements:
            - 'globe_1 hasFeature dusty'
      - say: What is dusty?
        expect:
          answer: [globe_1]
      - say: is the globe dusty
        expect:
          answer: 'yes'

  - id: whats-on-the-shelf-typo
    description: '"whats on teh shelf" (missing apostrophe, typo) lists what is on the shelf'
    kb:
      all:
        - 'shelf_1 rdf:type Shelf'
        - 'desk_1 rdf:type Desk'
        - 'atlas_1 rdf:type Atlas'
        - 'atlas_1 isOn shelf_1'
        - 'novel_1 rdf:type Novel'
        - 'novel_1 isOn shelf_1'
        - 'laptop_1 rdf:type Laptop'
        - 'laptop_1 isOn desk_1'
    turns:
      - say: whats on teh shelf
        expect:
          answer: [atlas_1, novel_1]

  - id: what-is-there
    description: '"What is there?" is understood and mentions what is in the scene (only a lamp and a laptop)'
    kb:
      all:
        - 'lamp_1 rdf:type Lamp'
        - 'laptop_1 rdf:type Laptop'
        - 'myself sees lamp_1'
        - 'myself sees laptop_1'
    turns:
      - say: What is there?
        expect:
          reply: lamp|laptop

  - id: what-is-here-sloppy
    description: '"what is here" (lower case) is understood and mentions what is in the scene'
    kb:
      all:
        - 'lamp_1 rdf:type Lamp'
        - 'laptop_1 rdf:type Laptop'
        - 'myself sees lamp_1'
        - 'myself sees laptop_1'
    turns:
      - say: what is here
        expect:
          reply: lamp|laptop

  - id: what-can-you-do
    description: '"What can you do?" lists some of the robot''s actions'
    turns:
      - say: What can you do?
        expect:
          reply: give|take|show|move|bring

  - id: help
    description: '"help" gets a short help reply, nothing added'
    turns:
      - say: help
        expect:
          reply: you can|ask|tell|say|give
          absent:
            - '* rdf:type Give'

  - id: question-then-bye
    description: 'a short dialogue ending with "bye": the robot answers the question, then says goodbye'
    kb:
      all:
        - 'atlas_1 rdf:type Atlas'
        - 'shelf_1 rdf:type Shelf'
        - 'atlas_1 isOn shelf_1'
    turns:
      - say: is the atlas on the shelf?
        expect:
          answer: 'yes'
      - say: bye
        expect:
          reply: bye|see you
