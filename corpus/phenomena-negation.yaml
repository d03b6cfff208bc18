suite: phenomena-negation
description: >
  Negation adds what it says and retracts what it contradicts (issue 10): negated features of any
  category, classes, identities, places, actions and relations; negative relative clauses; polar
  questions answered "no" from negative knowledge. A home scene of the common-sense ontology,
  other nouns and adjectives than the blind cases.
kb:
  all:
    - tom rdf:type Human
    - tom rdfs:label "Tom"
    - ann rdf:type Human
    - ann rdfs:label "Ann"
    - shelf_1 rdf:type Shelf
    - sofa_1 rdf:type Sofa
    - box_1 rdf:type Box
cases:
  - id: colour-denied-then-asked
    kb:
      all: [bottle_1 rdf:type Bottle, bottle_1 hasColor blue]
    turns:
      - say: The bottle is not blue.
        expect:
          removed: [bottle_1 hasColor blue]
          reply: won't believe
      - say: Is the bottle blue?
        expect:
          answer: 'no'
          reply: not blue

  - id: colour-denied-other-colour-unknown
    description: denying red says nothing of green
    kb:
      all: [cup_1 rdf:type Cup]
    turns:
      - say: the cup isn't red
        expect:
          absent: [cup_1 hasColor red]
      - say: is the cup green?
        expect:
          answer: unknown

  - id: colour-denied-then-another-colour-said
    kb:
      all: [book_1 rdf:type Book]
    turns:
      - say: The book is not red.
      - say: The book is green.
        expect:
          statements: [book_1 hasColor green]

  - id: colour-denied-then-asserted-refused
    description: what was denied cannot be asserted without a retraction; the reply says why
    kb:
      all: [book_1 rdf:type Book]
    turns:
      - say: The book is not red.
      - say: The book is red.
        expect:
          understood: false
          reply: not red

  - id: feature-denied-answers-no
    description: hasFeature is no functional category, yet the denial answers the question
    kb:
      all: [plate_1 rdf:type Plate]
    turns:
      - say: the plate is not clean
        expect:
          statements: ['plate_1 rdf:type ?c', '?c owl:complementOf ?r', '?r owl:hasValue clean']
      - say: is the plate clean
        expect:
          answer: 'no'

  - id: size-said-then-denied
    kb:
      all: [lamp_1 rdf:type Lamp]
    turns:
      - say: The lamp is big.
        expect:
          statements: [lamp_1 hasSize big]
      - say: The lamp is not big.
        expect:
          removed: [lamp_1 hasSize big]
      - say: Is the lamp big?
        expect:
          answer: 'no'

  - id: class-denied-with-axiom
    kb:
      all: [mug_1 rdf:type Mug]
    turns:
      - say: The mug is not a glass.
        expect:
          statements: [mug_1 rdf:type ComplementOfGlass, ComplementOfGlass owl:complementOf Glass]
      - say: Is the mug a glass?
        expect:
          answer: 'no'
          reply: not a glass

  - id: class-denied-against-taxonomy
    description: a mug is a cup by the ontology; denying it is refused, nothing is written
    kb:
      all: [mug_1 rdf:type Mug]
    turns:
      - say: The mug is not a cup.
        expect:
          understood: false

  - id: generic-class-denied-taxonomy-question
    turns:
      - say: Books are not boxes.
        expect:
          statements: [Book rdfs:subClassOf ComplementOfBox]
      - say: Are books boxes?
        expect:
          answer: 'no'

  - id: generic-class-denied-instance-question
    kb:
      all: [book_1 rdf:type Book]
    turns:
      - say: books aren't plates
        expect:
          statements: [Book rdfs:subClassOf ComplementOfPlate]
      - say: is the book a plate?
        expect:
          answer: 'no'

  - id: identity-of-two-descriptions
    kb:
      all: [cup_1 rdf:type Cup, cup_1 hasColor red, cup_2 rdf:type Cup, cup_2 hasColor blue]
    turns:
      - say: The red cup is not the blue cup.
        expect:
          statements: [cup_1 owl:differentFrom cup_2]

  - id: identity-of-a-robot-and-a-name
    kb:
      all: [myself rdfs:label "Jido"]
    turns:
      - say: You are not Ann.
        expect:
          statements: [myself owl:differentFrom ann]
      - say: Jido is not Tom
        expect:
          statements: [myself owl:differentFrom tom]

  - id: identity-speaker-and-named-agent
    speaker: ann
    turns:
      - say: i'm not Tom
        expect:
          statements: [ann owl:differentFrom tom]

  - id: place-denied-then-asked
    kb:
      all: [book_1 rdf:type Book, book_1 isIn box_1]
    turns:
      - say: The book is not in the box anymore.
        expect:
          removed: [book_1 isIn box_1]
      - say: Is the book in the box?
        expect:
          answer: 'no'
          reply: not in the box

  - id: place-denied-gives-another-support
    description: '"X is not on Y" puts X on some other place, never named by its id'
    kb:
      all: [cup_1 rdf:type Cup]
    turns:
      - say: the cup is not on the shelf
        expect:
          statements: ['cup_1 isOn ?p', '?p owl:differentFrom shelf_1']
          absent: [cup_1 isOn shelf_1]
      - say: where is the cup?
        expect:
          reply: '^(?!.*place_)'

  - id: next-to-denied-no-other-place
    description: '"not next to" makes no claim of another neighbour, but answers no'
    kb:
      all: [lamp_1 rdf:type Lamp]
    turns:
      - say: The lamp is not next to the sofa.
        expect:
          absent: ['lamp_1 isNextTo *']
      - say: Is the lamp next to the sofa?
        expect:
          answer: 'no'

  - id: plural-subject-denied
    kb:
      all: [cup_1 rdf:type Cup, cup_1 hasColor red, cup_2 rdf:type Cup, cup_2 hasColor red]
    turns:
      - say: The cups are not red.
        expect:
          removed: [cup_1 hasColor red, cup_2 hasColor red]

  - id: ownership-denied-then-asked
    kb:
      all: [cup_1 rdf:type Cup, cup_1 belongsTo human]
    turns:
      - say: The cup is not mine.
        expect:
          removed: [cup_1 belongsTo human]
      - say: Is the cup mine?
        expect:
          answer: 'no'

  - id: not-my-cup-is-still-a-cup
    description: '"that is not my cup" denies the ownership only: it is a cup'
    kb:
      all: [cup_1 rdf:type Cup, human pointsAt cup_1]
    turns:
      - say: That is not my cup.
        expect:
          absent: [cup_1 rdf:type ComplementOfCup]
          removed: []
      - say: is that a cup
        expect:
          answer: 'yes'

  - id: relation-denied-retracts
    kb:
      all: [bottle_1 rdf:type Bottle, tom sees bottle_1]
    turns:
      - say: Tom doesn't see the bottle.
        expect:
          removed: [tom sees bottle_1]

  - id: action-denied-retracts-the-desire-too
    kb:
      all:
        - book_1 rdf:type Book
        - take_1 rdf:type Get
        - take_1 performedBy tom
        - take_1 actsOnObject book_1
        - ann desires take_1
    turns:
      - say: Tom doesn't take the book.
        expect:
          removed: [take_1 actsOnObject book_1, ann desires take_1]

  - id: action-denied-unknown
    kb:
      all: [book_1 rdf:type Book]
    turns:
      - say: Ann does not give the book to Tom.
        expect:
          reply: didn't think so
          absent: ['* rdf:type Give']

  - id: action-denied-other-action-kept
    description: only the action the sentence describes goes
    kb:
      all:
        - book_1 rdf:type Book
        - cup_1 rdf:type Cup
        - give_1 rdf:type Give
        - give_1 performedBy tom
        - give_1 actsOnObject book_1
        - give_2 rdf:type Give
        - give_2 performedBy tom
        - give_2 actsOnObject cup_1
        - give_2 receivedBy ann
    turns:
      - say: Tom doesn't give the cup to Ann.
        expect:
          absent: []
          removed: [give_2 actsOnObject cup_1]
          holds:
            myself: [give_1 actsOnObject book_1]

  - id: negative-relative-place-order
    kb:
      all:
        - bottle_1 rdf:type Bottle
        - bottle_1 isOn shelf_1
        - bottle_2 rdf:type Bottle
        - bottle_2 isIn box_1
    turns:
      - say: Give me the bottle that is not on the shelf.
        expect:
          statements: ['?a rdf:type Give', '?a actsOnObject bottle_2']

  - id: negative-relative-in-where-question
    kb:
      all:
        - book_1 rdf:type Book
        - book_1 hasColor red
        - book_1 isOn shelf_1
        - book_2 rdf:type Book
        - book_2 hasColor green
        - book_2 isOn sofa_1
    turns:
      - say: where is the book which isn't red?
        expect:
          reply: sofa

  - id: negative-relative-class
    kb:
      all:
        - mug_1 rdf:type Mug
        - glass_1 rdf:type Glass
        - mug_1 isOn shelf_1
        - glass_1 isOn shelf_1
    turns:
      - say: the thing on the shelf that is not a mug is dirty
        expect:
          statements: [glass_1 hasFeature dirty]
          absent: [mug_1 hasFeature dirty]

  - id: negative-relative-clarified
    kb:
      all:
        - lamp_1 rdf:type Lamp
        - lamp_1 hasColor red
        - lamp_2 rdf:type Lamp
        - lamp_2 hasColor blue
        - lamp_3 rdf:type Lamp
        - lamp_3 hasColor white
    turns:
      - say: the lamp that isn't white is hot
        clarify:
          - question: red.*blue|blue.*red
            answer: the blue one
        expect:
          statements: [lamp_2 hasFeature hot]

  - id: negative-relative-nothing-left
    description: every candidate is ruled out
    kb:
      all: [cup_1 rdf:type Cup, cup_1 hasColor red]
    turns:
      - say: Give me the cup that is not red.
        expect:
          understood: false

  - id: denied-feature-used-in-description
    description: a denial made earlier does not stop the thing from being found by its other features
    kb:
      all: [cup_1 rdf:type Cup, cup_1 hasColor red, cup_2 rdf:type Cup, cup_2 hasColor blue]
    turns:
      - say: the red cup is not big
      - say: give me the red cup
        expect:
          statements: ['?a actsOnObject cup_1']

  - id: negated-identity-then-question
    description: no internal class name reaches the reply of a later identity question
    kb:
      all: [mug_1 rdf:type Mug]
    turns:
      - say: the mug is not a glass
      - say: what is the mug?
        expect:
          reply: '^(?!.*(complement|Complement|valued)).*mug'

  - id: no-longer-is-a-negation
    kb:
      all: [book_1 rdf:type Book, book_1 isOn shelf_1]
    turns:
      - say: the book is no longer on the shelf
        expect:
          removed: [book_1 isOn shelf_1]

  - id: there-is-no-thing-there
    description: '"there is no X on Y" denies it of every X, and invents no other place for them'
    kb:
      all: [cup_1 rdf:type Cup, cup_1 isOn shelf_1, cup_2 rdf:type Cup]
    turns:
      - say: There is no cup on the shelf.
        expect:
          removed: [cup_1 isOn shelf_1]
          absent: ['cup_2 isOn *', 'cup_1 isOn *']
      - say: is the cup on the shelf
        expect:
          answer: 'no'

  - id: there-is-no-thing-known
    turns:
      - say: there are no apples on the sofa
        expect:
          reply: didn't think so
          absent: ['* isOn sofa_1']

  - id: negative-polar-question-asks-the-fact
    kb:
      all: [lamp_1 rdf:type Lamp, lamp_1 hasColor white]
    turns:
      - say: isn't the lamp white?
        expect:
          answer: 'yes'
      - say: the lamp is not white
      - say: Isn't the lamp white?
        expect:
          answer: 'no'

  - id: named-feature-denied-then-asked
    turns:
      - say: Tom is not hungry.
      - say: is Tom hungry?
        expect:
          answer: 'no'

  - id: bathroom-colour-denied-sloppy
    kb:
      all:
      - Towel rdfs:subClassOf Artifact
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
      - towel_1 rdf:type Towel
      - towel_1 hasColor blue
    turns:
    - say: the towel isn't blue
      expect:
        removed:
        - towel_1 hasColor blue
    - say: is the towel blue
      expect:
        answer: 'no'
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)
  - id: bathroom-feature-denied-then-asked
    kb:
      all:
      - Soap rdfs:subClassOf Artifact
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
      - soap_1 rdf:type Soap
    turns:
    - say: The soap is not wet.
    - say: Is the soap wet?
      expect:
        answer: 'no'
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)
  - id: bathroom-class-denied
    kb:
      all:
      - Brush rdfs:subClassOf Artifact
      - Toothbrush rdfs:subClassOf Brush
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
      - brush_1 rdf:type Toothbrush
    turns:
    - say: the toothbrush is not a towel
      expect:
        statements:
        - brush_1 rdf:type ComplementOfTowel
    - say: is the toothbrush a towel?
      expect:
        answer: 'no'
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)
  - id: bathroom-generic-denied-lower-case
    turns:
    - say: towels are not brushes
      expect:
        statements:
        - Towel rdfs:subClassOf ComplementOfBrush
    kb:
      all:
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)
  - id: bathroom-identity-denied
    turns:
    - say: Lea is not Omar
      expect:
        statements:
        - lea owl:differentFrom omar
    kb:
      all:
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)
  - id: bathroom-place-denied
    kb:
      all:
      - Soap rdfs:subClassOf Artifact
      - Basin rdfs:subClassOf Furniture
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
      - soap_2 rdf:type Soap
      - basin_1 rdf:type Basin
      - soap_2 isIn basin_1
    turns:
    - say: the soap is not in the basin
      expect:
        removed:
        - soap_2 isIn basin_1
    - say: is the soap in the basin?
      expect:
        answer: 'no'
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)
  - id: bathroom-negative-relative-order
    kb:
      all:
      - Towel rdfs:subClassOf Artifact
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
      - towel_2 rdf:type Towel
      - towel_2 hasColor white
      - towel_3 rdf:type Towel
      - towel_3 hasColor green
    turns:
    - say: give me the towel that is not white
      expect:
        statements:
        - ?a actsOnObject towel_3
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)
  - id: bathroom-negative-relative-where
    kb:
      all:
      - Cabinet rdfs:subClassOf Furniture
      - Bathtub rdfs:subClassOf Furniture
      - Shampoo rdfs:subClassOf Artifact
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
      - sh_1 rdf:type Shampoo
      - cab_1 rdf:type Cabinet
      - sh_1 isIn cab_1
      - sh_2 rdf:type Shampoo
      - tub_1 rdf:type Bathtub
      - sh_2 isOn tub_1
    turns:
    - say: where is the shampoo that is not in the cabinet?
      expect:
        reply: bathtub
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)
  - id: bathroom-past-action-denied-sloppy
    kb:
      all:
      - Soap rdfs:subClassOf Artifact
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
      - give_9 rdf:type Give
      - give_9 performedBy lea
      - give_9 actsOnObject soap_9
      - soap_9 rdf:type Soap
      - give_9 receivedBy omar
    turns:
    - say: Lea didnt give the soap to Omar
      expect:
        removed:
        - give_9 * *
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)
  - id: bathroom-size-denied-sloppy
    kb:
      all:
      - Mirror rdfs:subClassOf Furniture
      - lea rdf:type Human
      - lea rdfs:label "Lea"
      - omar rdf:type Human
      - omar rdfs:label "Omar"
      - mirror_1 rdf:type Mirror
      - mirror_1 hasSize big
    turns:
    - say: the mirror isnt big
      expect:
        removed:
        - mirror_1 hasSize big
    - say: is the mirror big
      expect:
        answer: 'no'
    source: scene written to probe the issue-10 phenomena in a bathroom (not blind)

  - id: contrast-not-red-but-blue
    kb:
      all:
      - cup_1 rdf:type Cup
      - cup_1 hasColor red
    turns:
    - say: the cup is not red but blue
      expect:
        removed:
        - cup_1 hasColor red
        statements:
        - cup_1 hasColor blue
    source: probe of the issue-10 phenomena in a flat (not blind)
  - id: plural-denied-in-possessed-place
    kb:
      all:
      - Key rdfs:subClassOf Artifact
      - Bag rdfs:subClassOf Container
      - key_1 rdf:type Key
      - key_2 rdf:type Key
      - bag_1 rdf:type Bag
      - bag_1 belongsTo human
      - key_1 isIn bag_1
      - key_2 isIn bag_1
    turns:
    - say: the keys aren't in my bag
      expect:
        removed:
        - key_1 isIn bag_1
        - key_2 isIn bag_1
    source: probe of the issue-10 phenomena in a flat (not blind)
  - id: possessed-subject-denied-place
    kb:
      all:
      - table_1 rdf:type Table
      - cup_2 rdf:type Cup
      - cup_2 belongsTo human
      - cup_2 isOn table_1
    turns:
    - say: my cup isn't on the table
      expect:
        removed:
        - cup_2 isOn table_1
    source: probe of the issue-10 phenomena in a flat (not blind)
  - id: names-subject-denied-colour
    kb:
      all:
      - nina rdf:type Human
      - nina rdfs:label "Nina"
      - cup_3 rdf:type Cup
      - cup_3 belongsTo nina
      - cup_3 hasColor red
    turns:
    - say: Nina's cup is not red
      expect:
        removed:
        - cup_3 hasColor red
    source: probe of the issue-10 phenomena in a flat (not blind)
  - id: neither-nor
    kb:
      all:
      - cup_6 rdf:type Cup
      - cup_6 hasColor red
    turns:
    - say: The cup is neither red nor blue.
      expect:
        removed:
        - cup_6 hasColor red
    source: probe of the issue-10 phenomena in a flat (not blind)
  - id: denied-drawer-elsewhere-unnamed
    kb:
      all:
      - Key rdfs:subClassOf Artifact
      - Drawer rdfs:subClassOf Furniture
      - drawer_1 rdf:type Drawer
      - key_4 rdf:type Key
    turns:
    - say: the key is not in the drawer
      expect:
        statements:
        - key_4 isIn *
        absent:
        - key_4 isIn drawer_1
    - say: where is the key?
      expect:
        reply: ^(?!.*place_)
    source: probe of the issue-10 phenomena in a flat (not blind)
  - id: no-it-is-not-there
    kb:
      all:
      - Wallet rdfs:subClassOf Artifact
      - wallet_4 rdf:type Wallet
    turns:
    - say: the wallet is on the sofa
    - say: no, it is not on the sofa
      expect:
        removed:
        - wallet_4 isOn sofa_1
    source: probe of the issue-10 phenomena in a flat (not blind)

  - id: aint-sloppy
    kb:
      all:
      - Cushion rdfs:subClassOf Artifact
      - cushion_2 rdf:type Cushion
      - cushion_2 hasColor red
    turns:
    - say: the cushion aint red
      expect:
        removed:
        - cushion_2 hasColor red
    source: probe of the issue-10 phenomena in a living room (not blind)
  - id: not-there-any-more
    kb:
      all:
      - Cushion rdfs:subClassOf Artifact
      - sofa_1 rdf:type Sofa
      - cushion_3 rdf:type Cushion
      - cushion_3 isOn sofa_1
    turns:
    - say: The cushion is not on the sofa any more.
      expect:
        removed:
        - cushion_3 isOn sofa_1
    source: probe of the issue-10 phenomena in a living room (not blind)
