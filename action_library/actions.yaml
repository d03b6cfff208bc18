# The verbs the robot understands as actions (thesis table 5.1 and more).
#
# For each action:
#   concept:   the KB class of the action (`?act rdf:type <concept>`)
#   synonyms:  other verbs (lemmas) meaning the same action; only those that do: "push" is not
#              "move", "throw away" is not "throw" (a verb not listed keeps its own class, below)
#   roles:     how the verb's complements become thematic roles
#     - slot:      subject | direct_object | indirect | bare_indirect (a dative without preposition: "give *me*")
#       preps:     for `indirect`, the prepositions introducing it ([] or absent: any)
#       predicate: the thematic-role predicate (`?act <predicate> <filler>`)
#       range:     the KB class the filler should belong to (checked under the open-world
#                  assumption: a filler is refused only when it is known to be incompatible)
#       default:   filler when the slot is empty: `speaker` or `robot` (the performer of an order)
#       optional:  true when the role may stay empty (italics in table 5.1)
#       locates:   true when the filler is where the theme is ("take the tape *from the box*"): the
#                  theme is then looked for there first
# A complement matching no role is still kept, with the `involves` predicate.
# Verbs not listed here are still represented: `rdf:type` their capitalised lemma.

fallback_predicate: involves

actions:
  get:
    concept: Get
    synonyms: [take, pick, pick up, grab, fetch, catch, take up]
    roles:
      - {slot: subject, predicate: performedBy, range: Agent, default: robot}
      - {slot: direct_object, predicate: actsOnObject, range: GraspableObject}
      - {slot: indirect, preps: [from, "off", "out of"], predicate: hasSource, range: SpatialThing, optional: true, locates: true}
      - {slot: indirect, preps: [for], predicate: receivedBy, range: Agent, optional: true}
      - {slot: bare_indirect, predicate: receivedBy, range: Agent, optional: true}
  put:
    concept: Put
    synonyms: [place, drop, set, lay, store, put down, set down]
    roles:
      - {slot: subject, predicate: performedBy, range: Agent, default: robot}
      - {slot: direct_object, predicate: actsOnObject, range: GraspableObject}
      - {slot: indirect, preps: ["on", onto, "on top of", in, into, inside, under, "next to", near, behind, "in front of"], predicate: receivedBy, range: SpatialThing}
  give:
    concept: Give
    synonyms: [hand, pass, offer, give back, hand over]
    roles:
      - {slot: subject, predicate: performedBy, range: Agent, default: robot}
      - {slot: direct_object, predicate: actsOnObject, range: GraspableObject}
      - {slot: bare_indirect, predicate: receivedBy, range: Agent}
      - {slot: indirect, preps: [to], predicate: receivedBy, range: Agent}
  bring:
    concept: Bring
    synonyms: [carry, deliver, bring back]
    roles:
      - {slot: subject, predicate: performedBy, range: Agent, default: robot}
      - {slot: direct_object, predicate: actsOnObject, range: GraspableObject}
      - {slot: bare_indirect, predicate: receivedBy, range: Agent}
      - {slot: indirect, preps: [to], predicate: receivedBy, range: Agent, optional: true}
      - {slot: indirect, preps: [to, into, in, onto, "on", "next to", near, towards, toward], predicate: hasGoal, range: SpatialThing, optional: true}
      - {slot: indirect, preps: [from, "out of"], predicate: hasSource, range: SpatialThing, optional: true, locates: true}
  move:
    concept: Move
    synonyms: [relocate, shift]
    roles:
      - {slot: subject, predicate: performedBy, range: Agent, default: robot}
      - {slot: direct_object, predicate: actsOnObject, range: SpatialThing, optional: true}
      - {slot: indirect, preps: [to, "on", onto, in, into, "next to", near, towards, toward], predicate: hasGoal, range: SpatialThing}
  show:
    concept: Show
    synonyms: [present, display]
    roles:
      - {slot: subject, predicate: performedBy, range: Agent, default: robot}
      - {slot: direct_object, predicate: actsOnObject, range: SpatialThing}
      - {slot: bare_indirect, predicate: receivedBy, range: Agent, optional: true}
      - {slot: indirect, preps: [to], predicate: receivedBy, range: Agent, optional: true}
  hide:
    concept: Hide
    synonyms: [conceal]
    roles:
      - {slot: subject, predicate: performedBy, range: Agent, default: robot}
      - {slot: direct_object, predicate: actsOnObject, range: SpatialThing}
      - {slot: indirect, preps: [from], predicate: receivedBy, range: Agent, optional: true}
      - {slot: indirect, preps: [in, into, under, behind], predicate: hasGoal, range: SpatialThing, optional: true}
  look:
    concept: Look
    synonyms: [watch, observe, stare, glance]
    roles:
      - {slot: subject, predicate: performedBy, range: Agent, default: robot}
      - {slot: indirect, preps: [at, to, towards, toward], predicate: receivedBy, range: SpatialThing}
      - {slot: direct_object, predicate: receivedBy, range: SpatialThing, optional: true}
  point:
    concept: Point
    synonyms: [indicate]
    roles:
      - {slot: subject, predicate: performedBy, range: Agent, default: robot}
      - {slot: indirect, preps: [at, to, towards, toward], predicate: hasGoal, range: SpatialThing}
      - {slot: direct_object, predicate: hasGoal, range: SpatialThing, optional: true}
  follow:
    concept: Follow
    synonyms: [accompany]
    roles:
      - {slot: subject, predicate: performedBy, range: Agent, default: robot}
      - {slot: direct_object, predicate: actsOnObject, range: SpatialThing}
      - {slot: indirect, preps: [to, into, towards, toward], predicate: hasGoal, range: SpatialThing, optional: true}
  guide:
    concept: Guide
    synonyms: [lead, escort, show around]
    roles:
      - {slot: subject, predicate: performedBy, range: Agent, default: robot}
      - {slot: direct_object, predicate: actsOnObject, range: Agent}
      - {slot: indirect, preps: [to, into, towards, toward, through], predicate: hasGoal, range: SpatialThing, optional: true}
  stop:
    concept: Stop
    synonyms: [halt, freeze]
    roles:
      - {slot: subject, predicate: performedBy, range: Agent, default: robot}
      - {slot: direct_object, predicate: actsOnObject, optional: true}
  go:
    concept: Go
    synonyms: [navigate, walk, head, return, go back, come back, move on]
    roles:
      - {slot: subject, predicate: performedBy, range: Agent, default: robot}
      - {slot: indirect, preps: [to, towards, toward, into, in, near, "next to", "in front of", behind], predicate: hasGoal, range: SpatialThing}
      - {slot: direct_object, predicate: hasGoal, range: SpatialThing, optional: true}
  come:
    concept: Come
    synonyms: [approach]
    roles:
      - {slot: subject, predicate: performedBy, range: Agent, default: robot}
      - {slot: indirect, preps: [to, towards, toward, near, "next to", here], predicate: hasGoal, range: SpatialThing, optional: true}
      - {slot: direct_object, predicate: hasGoal, range: SpatialThing, optional: true}
  open:
    concept: Open
    roles:
      - {slot: subject, predicate: performedBy, range: Agent, default: robot}
      - {slot: direct_object, predicate: actsOnObject, range: SpatialThing}
  close:
    concept: Close
    synonyms: [shut]
    roles:
      - {slot: subject, predicate: performedBy, range: Agent, default: robot}
      - {slot: direct_object, predicate: actsOnObject, range: SpatialThing}
  clean:
    concept: Clean
    synonyms: [wipe, clean up]
    roles:
      - {slot: subject, predicate: performedBy, range: Agent, default: robot}
      - {slot: direct_object, predicate: actsOnObject, range: SpatialThing}
  throw:
    concept: Throw
    synonyms: [toss, fling, hurl]
    roles:
      - {slot: subject, predicate: performedBy, range: Agent, default: robot}
      - {slot: direct_object, predicate: actsOnObject, range: GraspableObject}
      - {slot: indirect, preps: [in, into, to, at], predicate: hasGoal, range: SpatialThing, optional: true}
  help:
    concept: Help
    synonyms: [assist]
    roles:
      - {slot: subject, predicate: performedBy, range: Agent, default: robot}
      - {slot: direct_object, predicate: receivedBy, range: Agent, optional: true}
  find:
    concept: Find
    synonyms: [search, seek, locate, look for, search for]
    roles:
      - {slot: subject, predicate: performedBy, range: Agent, default: robot}
      - {slot: direct_object, predicate: actsOnObject, range: SpatialThing}
      - {slot: indirect, preps: [for], predicate: actsOnObject, range: SpatialThing}
  reach:
    concept: Reach
    roles:
      - {slot: subject, predicate: performedBy, range: Agent, default: robot}
      - {slot: direct_object, predicate: actsOnObject, range: SpatialThing}
  turn:
    concept: Turn
    synonyms: [rotate]
    roles:
      - {slot: subject, predicate: performedBy, range: Agent, default: robot}
      - {slot: direct_object, predicate: actsOnObject, range: SpatialThing, optional: true}
      - {slot: indirect, preps: [to, towards, toward], predicate: hasGoal, range: SpatialThing, optional: true}
