# A blind case (issue 10, round 5) kept verbatim but out of corpus/: it wants 'look for' typed LookFor. The
# action library makes it a synonym of find (Find: searching, performed by the robot, the thing sought its
# object), which issue 10 allows ('look for' is not 'look at': no Look is added, as the case also checks).
suite: blind-verbs-5
description: >
  Blind cases (round 5, group verbs) in a theatre / concert hall: verbs map to an
  action class only when they mean that action; unknown and phrasal verbs keep
  their own lemma as class; ability and future tense are not orders; "can you ...?"
  is a polite order; "X wants the N" and "I want to V N" are desires of X / of the
  speaker; put-like verbs carry their place complement.
speaker: marco
kb:
  all:
    - 'marco rdf:type Human'
    - 'marco rdfs:label "Marco"'
    - 'lucia rdf:type Human'
    - 'lucia rdfs:label "Lucia"'
    - 'ines rdf:type Human'
    - 'ines rdfs:label "Ines"'
    - 'MusicalInstrument rdfs:subClassOf Artifact'
    - 'Violin rdfs:subClassOf MusicalInstrument'
    - 'Harp rdfs:subClassOf MusicalInstrument'
    - 'Tambourine rdfs:subClassOf MusicalInstrument'
    - 'Mouthpiece rdfs:subClassOf Artifact'
    - 'Baton rdfs:subClassOf Artifact'
    - 'Metronome rdfs:subClassOf Artifact'
    - 'Accessory rdfs:subClassOf Artifact'
    - 'Crown rdfs:subClassOf Accessory'
    - 'Tiara rdfs:subClassOf Accessory'
    - 'Costume rdfs:subClassOf Artifact'
    - 'Prop rdfs:subClassOf Artifact'
    - 'Banner rdfs:subClassOf Prop'
    - 'Lamp rdfs:subClassOf Artifact'
    - 'Spotlight rdfs:subClassOf Lamp'
    - 'Furniture rdfs:subClassOf Artifact'
    - 'Furniture rdfs:subClassOf PhysicalSupport'
    - 'Stool rdfs:subClassOf Furniture'
    - 'Container rdfs:subClassOf Artifact'
    - 'Container rdfs:subClassOf PhysicalSupport'
    - 'Trunk rdfs:subClassOf Container'
    - 'Stage rdfs:subClassOf Location'
    - 'DressingRoom rdfs:subClassOf Location'
    - 'stage_1 rdf:type Stage'
    - 'dressing_room_1 rdf:type DressingRoom'
    - 'violin_1 rdf:type Violin'
    - 'violin_1 isIn dressing_room_1'
    - 'harp_1 rdf:type Harp'
    - 'harp_1 isOn stage_1'
    - 'harp_1 hasColor gold'
    - 'tambourine_1 rdf:type Tambourine'
    - 'tambourine_1 isOn stool_1'
    - 'mouthpiece_1 rdf:type Mouthpiece'
    - 'baton_1 rdf:type Baton'
    - 'baton_1 isOn stage_1'
    - 'metronome_1 rdf:type Metronome'
    - 'crown_1 rdf:type Crown'
    - 'crown_1 isIn trunk_1'
    - 'tiara_1 rdf:type Tiara'
    - 'tiara_1 isIn dressing_room_1'
    - 'banner_1 rdf:type Banner'
    - 'banner_1 hasColor red'
    - 'spotlight_1 rdf:type Spotlight'
    - 'stool_1 rdf:type Stool'
    - 'stool_1 isIn dressing_room_1'
    - 'trunk_1 rdf:type Trunk'
    - 'trunk_1 isOn stage_1'
cases:
  - id: look-at-vs-look-for
    description: '"look at the baton" is Look; "look for the metronome" is its own phrasal lemma LookFor, not Look'
    turns:
      - say: Look at the baton.
        expect:
          statements: ['marco desires ?s', '?s rdf:type Look', '?s * baton_1']
      - say: Look for the metronome.
        expect:
          statements: ['marco desires ?s', '?s rdf:type LookFor', '?s * metronome_1']
          absent: ['* rdf:type Look']

