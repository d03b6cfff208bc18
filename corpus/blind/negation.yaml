suite: blind-negation
description: >
  Blind cases for negation in a flat's kitchen: negated adjectives, classes,
  identities, locations and actions; negative relative clauses; polar
  questions answered from negative knowledge.
kb:
  all:
    - Tableware rdfs:subClassOf Artifact
    - Teapot rdfs:subClassOf Tableware
    - Plate rdfs:subClassOf Tableware
    - Bowl rdfs:subClassOf Tableware
    - Container rdfs:subClassOf Artifact
    - Jar rdfs:subClassOf Container
    - Vase rdfs:subClassOf Container
    - Jug rdfs:subClassOf Container
    - Canister rdfs:subClassOf Container
    - Cookware rdfs:subClassOf Artifact
    - Pot rdfs:subClassOf Cookware
    - Pan rdfs:subClassOf Cookware
    - Utensil rdfs:subClassOf Artifact
    - Spoon rdfs:subClassOf Utensil
    - Fork rdfs:subClassOf Utensil
    - Knife rdfs:subClassOf Utensil
    - Whisk rdfs:subClassOf Utensil
    - Ladle rdfs:subClassOf Utensil
    - Colander rdfs:subClassOf Utensil
    - Appliance rdfs:subClassOf Artifact
    - Stove rdfs:subClassOf Appliance
    - Fridge rdfs:subClassOf Appliance
    - Counter rdfs:subClassOf Furniture
    - Sink rdfs:subClassOf Furniture
    - Drawer rdfs:subClassOf Furniture
    - Butter rdfs:subClassOf Food
    - Apple rdfs:subClassOf Food
    - Bread rdfs:subClassOf Food
    - ravi rdf:type Human
    - ravi rdfs:label "Ravi"
    - mei rdf:type Human
    - mei rdfs:label "Mei"
cases:
  - id: colour-negated-retracts
    description: '"X is not COLOUR" retracts the asserted colour, and a later polar question answers no'
    kb:
      all:
        - teapot_1 rdf:type Teapot
        - teapot_1 hasColor green
    turns:
      - say: The teapot is not green.
        expect:
          removed: [teapot_1 hasColor green]
          absent: [teapot_1 hasColor green]
      - say: Is the teapot green?
        expect:
          answer: 'no'

  - id: colour-asserted-then-negated-sloppy
    description: a colour given in turn 1 is retracted by a sloppy "isnt" negation in turn 2, then queried
    kb:
      all:
        - jug_1 rdf:type Jug
    turns:
      - say: the jug is yellow
        expect:
          statements: [jug_1 hasColor yellow]
      - say: the jug isnt yellow
        expect:
          removed: [jug_1 hasColor yellow]
      - say: is the jug yellow
        expect:
          answer: 'no'

  - id: colour-negated-without-prior-colour
    description: negating a colour never asserted still makes the later polar question answer no
    kb:
      all:
        - ladle_1 rdf:type Ladle
        - ladle_1 isIn drawer_1
        - drawer_1 rdf:type Drawer
    turns:
      - say: The ladle is not black.
        expect:
          absent: [ladle_1 hasColor black]
      - say: Is the ladle black?
        expect:
          answer: 'no'

  - id: colour-negation-keeps-other-colour
    description: negating a colour the object does not have retracts nothing; its real colour still answers yes
    kb:
      all:
        - sink_1 rdf:type Sink
        - sink_1 hasColor white
    turns:
      - say: The sink is not black.
        expect:
          absent: [sink_1 hasColor black]
      - say: Is the sink white?
        expect:
          answer: 'yes'

  - id: polar-other-colour-answers-no
    description: a polar colour question on an object with another colour (functional category) answers no
    kb:
      all:
        - bowl_1 rdf:type Bowl
        - bowl_1 hasColor white
    turns:
      - say: is teh bowl orange
        expect:
          answer: 'no'
      - say: Is the bowl white?
        expect:
          answer: 'yes'

  - id: size-negated-retracts
    description: '"X is not SIZE" retracts the asserted hasSize value'
    kb:
      all:
        - pot_1 rdf:type Pot
        - pot_1 hasSize big
    turns:
      - say: the pot is not big
        expect:
          removed: [pot_1 hasSize big]
          absent: [pot_1 hasSize big]

  - id: class-negated-complement
    description: '"X is not a CLASS" types X with ComplementOfCLASS; the polar class question then answers no'
    kb:
      all:
        - jar_1 rdf:type Jar
        - jar_1 isOn counter_1
        - counter_1 rdf:type Counter
    turns:
      - say: The jar is not a vase.
        expect:
          statements: [jar_1 rdf:type ComplementOfVase]
      - say: Is the jar a vase?
        expect:
          answer: 'no'

  - id: class-negated-typo
    description: class negation with a "teh" typo and no final punctuation
    kb:
      all:
        - whisk_1 rdf:type Whisk
    turns:
      - say: teh whisk is not a spoon
        expect:
          statements: [whisk_1 rdf:type ComplementOfSpoon]
          absent: [whisk_1 rdf:type Spoon]

  - id: class-asserted-then-negated
    description: a class given in turn 1 is contradicted in turn 2; the old type is retracted, the complement added
    kb:
      all:
        - canister_1 rdf:type Canister
        - canister_1 hasColor orange
    turns:
      - say: The canister is a jar.
        expect:
          statements: [canister_1 rdf:type Jar]
      - say: The canister is not a jar.
        expect:
          statements: [canister_1 rdf:type ComplementOfJar]
          removed: [canister_1 rdf:type Jar]
      - say: Is the canister a jar?
        expect:
          answer: 'no'

  - id: class-negated-demonstrative
    description: '"that is not a CLASS" resolves "that" through what the speaker points at'
    kb:
      all:
        - bowl_7 rdf:type Bowl
        - bowl_7 hasColor black
        - plate_7 rdf:type Plate
        - human pointsAt bowl_7
        - human looksAt bowl_7
    turns:
      - say: That is not a colander.
        expect:
          statements: [bowl_7 rdf:type ComplementOfColander]
          absent: [plate_7 rdf:type ComplementOfColander]

  - id: generic-class-negation
    description: '"CLASSes are not CLASS2es" makes CLASS a subclass of ComplementOfCLASS2; an instance then answers no'
    kb:
      all:
        - fork_1 rdf:type Fork
        - fork_1 isIn drawer_1
        - drawer_1 rdf:type Drawer
    turns:
      - say: Forks are not spoons.
        expect:
          statements: [Fork rdfs:subClassOf ComplementOfSpoon]
      - say: Is the fork a spoon?
        expect:
          answer: 'no'

  - id: generic-class-negation-sloppy
    description: plural class negation typed without apostrophe ("arent"), lower case
    turns:
      - say: plates arent bowls
        expect:
          statements: [Plate rdfs:subClassOf ComplementOfBowl]
          absent: [Plate rdfs:subClassOf Bowl]

  - id: identity-two-humans
    description: '"A is not B" between two named humans gives owl:differentFrom'
    turns:
      - say: Ravi is not Mei.
        expect:
          statements: [ravi owl:differentFrom mei]

  - id: identity-robot-not-human
    description: '"you are not NAME" resolves "you" to the robot'
    turns:
      - say: You are not Ravi.
        expect:
          statements: [myself owl:differentFrom ravi]

  - id: identity-speaker-not-robot-sloppy
    description: lower-case "i am not you" resolves both pronouns (speaker, robot)
    turns:
      - say: i am not you
        expect:
          statements: [human owl:differentFrom myself]

  - id: identity-named-speaker
    description: with a named speaker, "I" in a negated identity is that speaker
    speaker: ravi
    turns:
      - say: I am not Mei.
        expect:
          statements: [ravi owl:differentFrom mei]
          absent: [human owl:differentFrom mei]

  - id: location-on-negated-retracts
    description: '"X is not on Y" retracts the asserted isOn, and "is X on Y?" then answers no'
    kb:
      all:
        - pan_1 rdf:type Pan
        - stove_1 rdf:type Stove
        - pan_1 isOn stove_1
    turns:
      - say: The pan is not on the stove.
        expect:
          removed: [pan_1 isOn stove_1]
          absent: [pan_1 isOn stove_1]
      - say: Is the pan on the stove?
        expect:
          answer: 'no'

  - id: location-in-negated-retracts-sloppy
    description: '"X isnt in Y" (no apostrophe, lower case) retracts the asserted isIn'
    kb:
      all:
        - butter_1 rdf:type Butter
        - fridge_1 rdf:type Fridge
        - butter_1 isIn fridge_1
    turns:
      - say: the butter isnt in the fridge
        expect:
          removed: [butter_1 isIn fridge_1]
          absent: [butter_1 isIn fridge_1]

  - id: location-negated-without-prior
    description: '"X is not on Y" with no prior location places X on some other support, never on Y'
    kb:
      all:
        - colander_1 rdf:type Colander
        - counter_1 rdf:type Counter
    turns:
      - say: The colander is not on the counter.
        expect:
          statements: ['colander_1 isOn *']
          absent: [colander_1 isOn counter_1]

  - id: action-negated-retracted
    description: '"A doesn''t VERB B to C" retracts the matching known Give action'
    kb:
      all:
        - jug_3 rdf:type Jug
        - give_1 rdf:type Give
        - give_1 performedBy ravi
        - give_1 actsOnObject jug_3
        - give_1 receivedBy mei
    turns:
      - say: Ravi doesn't give the jug to Mei.
        expect:
          removed: ['give_1 * *']

  - id: action-stated-then-negated
    description: an action stated in turn 1 is retracted by its negation in turn 2
    kb:
      all:
        - ladle_2 rdf:type Ladle
    turns:
      - say: Ravi gives the ladle to Mei.
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a performedBy ravi'
            - '?a actsOnObject ladle_2'
      - say: Ravi does not give the ladle to Mei.
        expect:
          removed: ['* actsOnObject ladle_2']

  - id: negative-relative-colour
    description: a negative relative clause on colour leaves one candidate; no clarification is asked
    kb:
      all:
        - jug_1 rdf:type Jug
        - jug_1 hasColor yellow
        - jug_2 rdf:type Jug
        - jug_2 hasColor white
    turns:
      - say: The jug that is not yellow is dirty.
        expect:
          statements: [jug_2 hasFeature dirty]
          absent: [jug_1 hasFeature dirty]

  - id: negative-relative-location-order
    description: an order whose object is filtered by a negated location relative ("isnt", "pls")
    kb:
      all:
        - knife_1 rdf:type Knife
        - knife_1 isOn counter_1
        - knife_2 rdf:type Knife
        - knife_2 isIn drawer_1
        - counter_1 rdf:type Counter
        - drawer_1 rdf:type Drawer
    turns:
      - say: give me the knife that isnt on the counter pls
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject knife_2'
            - '?a receivedBy human'
          absent: ['* actsOnObject knife_1']

  - id: negative-relative-in-question
    description: a negative relative clause inside a w-question selects the right plate
    kb:
      all:
        - plate_1 rdf:type Plate
        - plate_1 hasColor white
        - plate_2 rdf:type Plate
        - plate_2 hasColor black
        - bread_1 rdf:type Bread
        - bread_1 isOn plate_1
        - apple_1 rdf:type Apple
        - apple_1 isOn plate_2
    turns:
      - say: What is on the plate that is not white?
        expect:
          answer: [apple_1]

  - id: negative-relative-still-ambiguous
    description: a negative relative leaving two candidates triggers a clarification between them
    kb:
      all:
        - pot_1 rdf:type Pot
        - pot_1 hasColor black
        - pot_2 rdf:type Pot
        - pot_2 hasColor green
        - pot_3 rdf:type Pot
        - pot_3 hasColor white
    turns:
      - say: The pot that is not black is hot.
        clarify:
          - question: green.*white|white.*green
            answer: The white one.
        expect:
          statements: [pot_3 hasFeature hot]
          absent: [pot_1 hasFeature hot, pot_2 hasFeature hot]
