suite: phenomena-possession
description: >
  Possession and ownership (issue 10): "this is my X", "that is Tom's X", "X is mine / yours /
  his / hers / Tom's" write belongsTo the right agent ("this"/"that" by focus or pointing, "his" the
  last person spoken about); "my X", "your X", "Tom's X" resolve through belongsTo in any role.
  A study scene of the common-sense ontology.
kb:
  all:
    - myself rdfs:label "Jido"
    - tom rdf:type Human
    - tom rdfs:label "Tom"
    - ann rdf:type Human
    - ann rdfs:label "Ann"
    - desk_1 rdf:type Desk
    - shelf_1 rdf:type Shelf
cases:
  - id: this-is-your-by-focus
    kb:
      all: [pen_1 rdf:type Pen, pen_2 rdf:type Pen, human focusesOn pen_2]
    turns:
      - say: This is your pen.
        expect:
          statements: [pen_2 belongsTo myself]
          absent: ['pen_1 belongsTo *']

  - id: that-is-names-by-pointing
    kb:
      all: [book_1 rdf:type Book, book_2 rdf:type Book, human pointsAt book_1]
    turns:
      - say: that's Ann's book
        expect:
          statements: [book_1 belongsTo ann]

  - id: this-is-robots-name
    description: the robot named by its label owns it
    kb:
      all: [laptop_1 rdf:type Laptop, human focusesOn laptop_1]
    turns:
      - say: this is Jido's laptop
        expect:
          statements: [laptop_1 belongsTo myself]

  - id: x-is-names
    kb:
      all: [phone_1 rdf:type Phone]
    turns:
      - say: The phone is Tom's.
        expect:
          statements: [phone_1 belongsTo tom]
          absent: [phone_1 owl:sameAs tom]

  - id: x-is-names-lower-case
    kb:
      all: [phone_1 rdf:type Phone]
    turns:
      - say: the phone is ann's
        expect:
          statements: [phone_1 belongsTo ann]

  - id: his-is-the-last-person
    description: '"his" is the person spoken about, not the last thing'
    kb:
      all: [pen_1 rdf:type Pen, book_1 rdf:type Book]
    turns:
      - say: Tom is tired.
      - say: the book is on the desk
      - say: the pen is his
        expect:
          statements: [pen_1 belongsTo tom]
          absent: [pen_1 belongsTo desk_1, pen_1 belongsTo book_1]

  - id: hers-after-mention
    kb:
      all: [cup_1 rdf:type Cup]
    turns:
      - say: Ann is thirsty
      - say: The cup is hers.
        expect:
          statements: [cup_1 belongsTo ann]

  - id: his-with-nobody-mentioned
    kb:
      all: [cup_1 rdf:type Cup]
    turns:
      - say: The cup is his.
        expect:
          understood: false

  - id: his-determiner-in-order
    kb:
      all: [pen_1 rdf:type Pen, pen_1 belongsTo tom, pen_2 rdf:type Pen, pen_2 belongsTo ann]
    turns:
      - say: Tom needs to write.
      - say: give me his pen
        expect:
          statements: ['?a rdf:type Give', '?a actsOnObject pen_1']

  - id: whose-after-this-is-my
    kb:
      all: [book_1 rdf:type Book, human focusesOn book_1]
    turns:
      - say: this is my book
        expect:
          statements: [book_1 belongsTo human]
      - say: whose book is this?
        expect:
          answer: [human]

  - id: polar-is-this-names
    kb:
      all: [book_1 rdf:type Book, book_1 belongsTo tom, human pointsAt book_1]
    turns:
      - say: Is this Tom's book?
        expect:
          answer: 'yes'

  - id: polar-is-x-names
    kb:
      all: [phone_1 rdf:type Phone, phone_1 belongsTo ann]
    turns:
      - say: is the phone Ann's?
        expect:
          answer: 'yes'

  - id: polar-denied-ownership
    kb:
      all: [phone_1 rdf:type Phone]
    turns:
      - say: The phone is not Tom's.
      - say: Is the phone Tom's?
        expect:
          answer: 'no'

  - id: possessive-subject-with-place
    kb:
      all: [book_1 rdf:type Book, book_1 belongsTo human, book_2 rdf:type Book, book_2 belongsTo tom]
    turns:
      - say: My book is on the shelf.
        expect:
          statements: [book_1 isOn shelf_1]
          absent: ['book_2 isOn *']

  - id: possessive-subject-polar
    kb:
      all: [cup_1 rdf:type Cup, cup_1 belongsTo human, cup_1 hasColor red,
            cup_2 rdf:type Cup, cup_2 belongsTo ann, cup_2 hasColor blue]
    turns:
      - say: Is my cup red?
        expect:
          answer: 'yes'
      - say: is Ann's cup red
        expect:
          answer: 'no'

  - id: possessive-feature-question
    kb:
      all: [cup_1 rdf:type Cup, cup_1 belongsTo human, cup_1 hasColor red,
            cup_2 rdf:type Cup, cup_2 belongsTo ann, cup_2 hasColor blue]
    turns:
      - say: what colour is Ann's cup?
        expect:
          answer: [blue]

  - id: possessive-where-question
    kb:
      all: [pen_1 rdf:type Pen, pen_1 belongsTo tom, pen_1 isOn desk_1,
            pen_2 rdf:type Pen, pen_2 belongsTo human, pen_2 isOn shelf_1]
    turns:
      - say: where is Tom's pen?
        expect:
          reply: '^(?!.*shelf).*desk'

  - id: possessive-place-of-an-order
    kb:
      all: [book_1 rdf:type Book, box_1 rdf:type Box, box_1 belongsTo ann, box_2 rdf:type Box, box_2 belongsTo tom]
    turns:
      - say: put the book in Ann's box
        expect:
          statements: ['?a rdf:type Put', '?a actsOnObject book_1', '?a receivedBy box_1']

  - id: your-object-in-question
    kb:
      all: [laptop_1 rdf:type Laptop, laptop_1 belongsTo myself, laptop_1 isOn desk_1,
            laptop_2 rdf:type Laptop, laptop_2 belongsTo tom, laptop_2 isOn desk_2,
            desk_2 rdf:type Desk, desk_2 belongsTo tom, desk_1 belongsTo myself]
    turns:
      - say: What is on your desk?
        expect:
          answer: [laptop_1]
      - say: where is your laptop
        expect:
          reply: desk

  - id: taught-ownership-used-later
    kb:
      all: [cup_1 rdf:type Cup, cup_2 rdf:type Cup, human pointsAt cup_2]
    turns:
      - say: that is Tom's cup
        expect:
          statements: [cup_2 belongsTo tom]
      - before:
          remove:
            all: [human pointsAt cup_2]
          add:
            all: [human pointsAt cup_1]
        say: give Tom's cup to Ann
        expect:
          statements: ['?a actsOnObject cup_2', '?a receivedBy ann']

  - id: ownership-of-a-denied-thing-refused
    kb:
      all: [cup_1 rdf:type Cup]
    turns:
      - say: the cup isn't mine
      - say: the cup is mine
        expect:
          understood: false
          reply: doesn't belong to you

  - id: mine-and-the-robots
    kb:
      all: [pen_1 rdf:type Pen, pen_2 rdf:type Pen, pen_2 hasColor blue, pen_1 hasColor red]
    turns:
      - say: the red pen is mine and the blue pen is yours
        expect:
          statements: [pen_1 belongsTo human, pen_2 belongsTo myself]

  - id: mine-as-a-referent
    description: '"mine" alone is the thing of the kind spoken about that belongs to the speaker'
    kb:
      all: [cup_1 rdf:type Cup, cup_1 belongsTo human, cup_1 hasColor red,
            cup_2 rdf:type Cup, cup_2 belongsTo tom, cup_2 hasColor blue, cup_2 isOn desk_1]
    turns:
      - say: where is Tom's cup?
        expect:
          reply: desk
      - say: give me mine
        expect:
          statements: ['?a rdf:type Give', '?a actsOnObject cup_1']
      - say: is mine red
        expect:
          answer: 'yes'

  - id: yours-as-a-subject
    kb:
      all: [pen_1 rdf:type Pen, pen_1 belongsTo myself, pen_2 rdf:type Pen]
    turns:
      - say: the pen is on the desk
        clarify:
          - answer: the first one
      - say: yours is broken
        expect:
          statements: [pen_1 hasFeature broken]

  - id: bathroom-thats-my
    kb:
      all:
      - Towel rdfs:subClassOf Artifact
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
      - towel_4 rdf:type Towel
      - human pointsAt towel_4
    turns:
    - say: thats my towel
      expect:
        statements:
        - towel_4 belongsTo human
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)
  - id: bathroom-pass-me-names
    kb:
      all:
      - Brush rdfs:subClassOf Artifact
      - Toothbrush rdfs:subClassOf Brush
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
      - brush_2 rdf:type Toothbrush
      - brush_3 rdf:type Toothbrush
      - brush_2 belongsTo omar
      - brush_3 belongsTo lea
    turns:
    - say: pass me Omar's toothbrush
      expect:
        statements:
        - ?a actsOnObject brush_2
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)
  - id: bathroom-x-is-names
    kb:
      all:
      - Soap rdfs:subClassOf Artifact
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
      - soap_3 rdf:type Soap
    turns:
    - say: the soap is Lea's
      expect:
        statements:
        - soap_3 belongsTo lea
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)
  - id: bathroom-feature-of-your
    kb:
      all:
      - Towel rdfs:subClassOf Artifact
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
      - towel_5 rdf:type Towel
      - towel_5 belongsTo myself
      - towel_6 rdf:type Towel
      - towel_6 belongsTo lea
      - towel_5 hasColor red
    turns:
    - say: what colour is your towel?
      expect:
        answer:
        - red
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)
  - id: bathroom-this-x-is-yours
    kb:
      all:
      - Towel rdfs:subClassOf Artifact
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
      - towel_7 rdf:type Towel
      - human focusesOn towel_7
    turns:
    - say: this towel is yours
      expect:
        statements:
        - towel_7 belongsTo myself
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)
  - id: bathroom-is-this-x-mine
    kb:
      all:
      - Brush rdfs:subClassOf Artifact
      - Toothbrush rdfs:subClassOf Brush
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
      - brush_4 rdf:type Toothbrush
      - brush_4 belongsTo human
    turns:
    - say: is this toothbrush mine?
      before:
        add:
          all:
          - human pointsAt brush_4
      expect:
        answer: 'yes'
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)
  - id: bathroom-his-after-mention
    kb:
      all:
      - Towel rdfs:subClassOf Artifact
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
      - towel_8 rdf:type Towel
    turns:
    - say: Omar is tired
    - say: the towel is his
      expect:
        statements:
        - towel_8 belongsTo omar
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)
  - id: bathroom-put-my
    kb:
      all:
      - Towel rdfs:subClassOf Artifact
      - Cabinet rdfs:subClassOf Furniture
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
      - towel_9 rdf:type Towel
      - towel_9 belongsTo human
      - cab_2 rdf:type Cabinet
    turns:
    - say: put my towel in the cabinet
      expect:
        statements:
        - ?a actsOnObject towel_9
        - ?a receivedBy cab_2
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)

  - id: demonstrative-not-names
    kb:
      all:
      - Wallet rdfs:subClassOf Artifact
      - nina rdf:type Human
      - nina rdfs:label "Nina"
      - wallet_1 rdf:type Wallet
      - human pointsAt wallet_1
    turns:
    - say: that is not Nina's
      expect:
        absent:
        - wallet_1 belongsTo nina
    - say: is that Nina's?
      expect:
        answer: 'no'
    source: probe of the issue-10 phenomena in a flat (not blind)
  - id: relative-place-subject-is-names
    kb:
      all:
      - nina rdf:type Human
      - nina rdfs:label "Nina"
      - cup_4 rdf:type Cup
      - cup_4 isFrontOf human
    turns:
    - say: the cup in front of me is Nina's
      expect:
        statements:
        - cup_4 belongsTo nina
    source: probe of the issue-10 phenomena in a flat (not blind)
  - id: not-names-but-mine
    kb:
      all:
      - Wallet rdfs:subClassOf Artifact
      - nina rdf:type Human
      - nina rdfs:label "Nina"
      - wallet_3 rdf:type Wallet
      - wallet_3 belongsTo nina
    turns:
    - say: the wallet isn't Nina's, it's mine
      expect:
        removed:
        - wallet_3 belongsTo nina
        statements:
        - wallet_3 belongsTo human
    source: probe of the issue-10 phenomena in a flat (not blind)

  - id: bring-me-names-lower-case
    kb:
      all:
      - Remote rdfs:subClassOf Artifact
      - kai rdf:type Human
      - kai rdfs:label "Kai"
      - remote_2 rdf:type Remote
      - remote_2 belongsTo kai
    turns:
    - say: bring me kai's remote
      expect:
        statements:
        - ?a actsOnObject remote_2
        - ?a receivedBy human
    source: probe of the issue-10 phenomena in a living room (not blind)
  - id: this-one-is-names
    kb:
      all:
      - Remote rdfs:subClassOf Artifact
      - kai rdf:type Human
      - kai rdfs:label "Kai"
      - remote_3 rdf:type Remote
      - human focusesOn remote_3
    turns:
    - say: this one is kai's
      expect:
        statements:
        - remote_3 belongsTo kai
    source: probe of the issue-10 phenomena in a living room (not blind)
  - id: whose-after-pointing
    kb:
      all:
      - Remote rdfs:subClassOf Artifact
      - kai rdf:type Human
      - kai rdfs:label "Kai"
      - remote_4 rdf:type Remote
      - remote_4 belongsTo kai
    turns:
    - say: whose remote is this
      before:
        add:
          all:
          - human pointsAt remote_4
      expect:
        answer:
        - kai
    source: probe of the issue-10 phenomena in a living room (not blind)
  - id: names-denied-then-asked-lower-case
    kb:
      all:
      - Cushion rdfs:subClassOf Artifact
      - kai rdf:type Human
      - kai rdfs:label "Kai"
      - cushion_4 rdf:type Cushion
      - cushion_5 rdf:type Cushion
      - cushion_4 hasColor blue
      - cushion_5 hasColor green
    turns:
    - say: The blue cushion isn't Kai's.
      expect:
        absent:
        - cushion_4 belongsTo kai
    - say: is the blue cushion kai's
      expect:
        answer: 'no'
    source: probe of the issue-10 phenomena in a living room (not blind)
