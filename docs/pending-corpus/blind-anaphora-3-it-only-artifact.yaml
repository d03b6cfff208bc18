# A blind case (issue 10, round 3) kept verbatim but out of corpus/: it assumes a Location cannot be handed
# over. In ORO and OpenCyc, Location (SpatialThing-Localized) is the super-class of every tangible object,
# so 'the spa' (declared a Location) stays a plausible antecedent of 'it' beside the bathrobe, and the
# robot asks. Declaring Spa a Place (disjoint with GraspableObject) makes it pass.
suite: blind-anaphora-3
description: >
  Blind cases (round 3), hotel scene. Anaphora ("it", "this", "that one",
  "this one", "the other one", "the same one / the same tray"): ask when more
  than one plausible antecedent exists (history, focus, pointing), resolve
  silently when exactly one does.
kb:
  all:
    - Luggage rdfs:subClassOf Artifact
    - Suitcase rdfs:subClassOf Luggage
    - Umbrella rdfs:subClassOf Artifact
    - Bathrobe rdfs:subClassOf Artifact
    - Towel rdfs:subClassOf Artifact
    - Tray rdfs:subClassOf Artifact
    - Teapot rdfs:subClassOf Artifact
    - Cup rdfs:subClassOf Artifact
    - Vase rdfs:subClassOf Artifact
    - Key rdfs:subClassOf Artifact
    - Pillow rdfs:subClassOf Artifact
    - Lamp rdfs:subClassOf Artifact
    - Brochure rdfs:subClassOf Artifact
    - Map rdfs:subClassOf Artifact
    - Desk rdfs:subClassOf Furniture
    - Rack rdfs:subClassOf Furniture
    - Counter rdfs:subClassOf Furniture
    - Spa rdfs:subClassOf Location
    - Lobby rdfs:subClassOf Location
    - Lift rdfs:subClassOf Location
cases:
  - id: it-only-artifact-in-history
    description: '"it" after "the bathrobe is in the spa": only the bathrobe can be handed over (the spa is a location), so no question'
    kb:
      all:
        - bathrobe_1 rdf:type Bathrobe
        - spa_1 rdf:type Spa
    turns:
      - say: The bathrobe is in the spa.
        expect:
          statements: [bathrobe_1 isIn spa_1]
      - say: can u hand it to me
        expect:
          statements:
            - '?s performedBy myself'
            - '?s actsOnObject bathrobe_1'
            - '?s receivedBy human'
          absent: ['* actsOnObject spa_1']

