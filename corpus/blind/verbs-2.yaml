suite: blind-verbs-2
description: >
  Blind cases (group verbs). Supermarket / warehouse with a service robot. Verbs map to an
  action class only when they mean it; unknown verbs and phrasal verbs keep their own lemma;
  ability and future tense are not orders; "can you ..." is a polite order; "X wants Y" is a
  desire of X; "I want to VERB X" is a desired VERB situation; put-like verbs keep the place.
kb:
  all:
    - myself rdf:type Robot
    - maria rdf:type Human
    - maria rdfs:label "Maria"
    - karim rdf:type Human
    - karim rdfs:label "Karim"
    - Product rdfs:subClassOf Artifact
    - Food rdfs:subClassOf Product
    - Watermelon rdfs:subClassOf Food
    - Tomato rdfs:subClassOf Food
    - Honey rdfs:subClassOf Food
    - Yogurt rdfs:subClassOf Food
    - Device rdfs:subClassOf Artifact
    - Scanner rdfs:subClassOf Device
    - Appliance rdfs:subClassOf Artifact
    - Freezer rdfs:subClassOf Appliance
    - Trolley rdfs:subClassOf Artifact
    - Ladder rdfs:subClassOf Artifact
    - Broom rdfs:subClassOf Artifact
    - Pallet rdfs:subClassOf Artifact
    - Container rdfs:subClassOf Artifact
    - Crate rdfs:subClassOf Container
    - Vehicle rdfs:subClassOf Artifact
    - Van rdfs:subClassOf Vehicle
    - Aisle rdfs:subClassOf Location
    - Checkout rdfs:subClassOf Location
    - watermelon_1 rdf:type Watermelon
    - watermelon_1 hasColor green
    - tomato_1 rdf:type Tomato
    - honey_1 rdf:type Honey
    - yogurt_1 rdf:type Yogurt
    - scanner_1 rdf:type Scanner
    - freezer_1 rdf:type Freezer
    - trolley_1 rdf:type Trolley
    - ladder_1 rdf:type Ladder
    - broom_1 rdf:type Broom
    - pallet_1 rdf:type Pallet
    - van_1 rdf:type Van
    - aisle_1 rdf:type Aisle
    - checkout_1 rdf:type Checkout
    - scanner_1 isNextTo checkout_1
    - ladder_1 isIn aisle_1
cases:
  - id: unknown-verb-weigh-then-scan-it
    description: unknown verbs (weigh, scan) keep their own class with performedBy/actsOnObject; "it" refers back to the watermelon
    turns:
      - say: Weigh the watermelon.
        expect:
          statements:
            - human desires ?s
            - '?s rdf:type Weigh'
            - '?s performedBy myself'
            - '?s actsOnObject watermelon_1'
      - say: Scan it.
        expect:
          statements:
            - human desires ?s
            - '?s rdf:type Scan'
            - '?s actsOnObject watermelon_1'

  - id: take-is-not-give
    description: '"take" is not mapped to Give: no Give action and no recipient'
    turns:
      - say: Take the scanner.
        expect:
          statements:
            - human desires ?s
            - '?s performedBy myself'
            - '?s actsOnObject scanner_1'
          absent:
            - '* rdf:type Give'
            - '* receivedBy *'

  - id: push-is-not-move
    description: sloppy order with an unknown verb (push) keeps class Push, not Move
    turns:
      - say: push the trolley
        expect:
          statements:
            - human desires ?s
            - '?s rdf:type Push'
            - '?s actsOnObject trolley_1'
          absent:
            - '* rdf:type Move'

  - id: phrasal-switch-off-polite-sloppy
    description: chat-style polite order ("can u", "teh") with a phrasal verb, class SwitchOff, not Switch
    turns:
      - say: can u switch off teh freezer
        expect:
          statements:
            - human desires ?s
            - '?s rdf:type SwitchOff'
            - '?s performedBy myself'
            - '?s actsOnObject freezer_1'
          absent:
            - '* rdf:type Switch'

  - id: phrasal-throw-away
    description: phrasal verb "throw away" is its own lemma ThrowAway, not Throw
    turns:
      - say: Please throw away the tomato.
        expect:
          statements:
            - human desires ?s
            - '?s rdf:type ThrowAway'
            - '?s performedBy myself'
            - '?s actsOnObject tomato_1'
          absent:
            - '* rdf:type Throw'

  - id: look-for-is-not-look
    description: '"look for" (searching) is not the Look action; the ladder is involved in the desired situation'
    turns:
      - say: look for the ladder pls
        expect:
          statements:
            - human desires ?s
            - '?s performedBy myself'
            - '?s * ladder_1'
          absent:
            - '* rdf:type Look'

  - id: ability-is-not-an-order
    description: '"i can carry X" states an ability of the speaker, it is not an order to the robot'
    turns:
      - say: i can carry the watermelon
        expect:
          absent:
            - '* desires *'
            - '* performedBy myself'

  - id: future-then-polite-order
    description: a future-tense statement about Karim is not a desire; the following "Can you ...?" is a polite order
    turns:
      - say: Karim will unload the van.
        expect:
          absent:
            - '* desires *'
            - '* performedBy myself'
      - say: Can you wrap the pallet?
        expect:
          statements:
            - human desires ?s
            - '?s rdf:type Wrap'
            - '?s performedBy myself'
            - '?s actsOnObject pallet_1'

  - id: i-want-object-no-performer
    description: '"I want X" is a desire of the speaker involving X, without inventing the robot as performer'
    turns:
      - say: I want the honey.
        expect:
          statements:
            - human desires ?s
            - '?s * honey_1'
          absent:
            - '* performedBy myself'

  - id: third-person-wants
    description: '"Maria wants X" is a desire of Maria (not of the speaker) involving X'
    turns:
      - say: Maria wants the broom.
        expect:
          statements:
            - maria desires ?s
            - '?s * broom_1'
          absent:
            - 'human desires *'
            - '* performedBy myself'

  - id: i-want-to-verb
    description: '"i want to VERB X" (lower case, no punctuation): the desired situation is Sweep acting on the aisle'
    turns:
      - say: i want to sweep the aisle
        expect:
          statements:
            - human desires ?s
            - '?s rdf:type Sweep'
            - '?s actsOnObject aisle_1'

  - id: put-in-ambiguous-crate-then-open-then-ability
    description: put-like verb keeps object and place (after clarifying which crate); open is an order; "i can lift it" is not
    kb:
      all:
        - crate_1 rdf:type Crate
        - crate_1 hasColor red
        - crate_2 rdf:type Crate
        - crate_2 hasColor blue
    turns:
      - say: Put the yogurt in the crate.
        clarify:
          - question: red.*blue|blue.*red
            answer: The blue one.
        expect:
          statements:
            - human desires ?s
            - '?s performedBy myself'
            - '?s actsOnObject yogurt_1'
            - '?s * crate_2'
          absent:
            - '* * crate_1'
      - say: open the red crate
        expect:
          statements:
            - human desires ?s
            - '?s rdf:type Open'
            - '?s actsOnObject crate_1'
      - say: i can lift it
        expect:
          absent:
            - '* desires *'
