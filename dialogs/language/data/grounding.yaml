# Linguistic knowledge of the grounding stages (resolution and interpretation). Closed-class words shared
# with the parser (determiners, pronouns, wh-words) are in words.yaml; the robot's English in phrases.yaml.
# Data, not code: extend these lists rather than adding `if`s.

pronouns:
  speaker: [i, me, myself]                  # -> the current speaker
  robot: [you, yourself]                    # -> the robot (`myself`)
  anaphoric: [it, itself, they, them, he, him, she, her, theirs, himself, herself]   # -> a concept spoken about
  place: [here, there]
# Also pronoun classes, from words.yaml: `demonstrative` (demonstratives: what the speaker focuses on /
# points at, else anaphoric), `substitute` (substitutes: "the green one" -> the noun of the group it
# stands for), `interrogative` (wh_words) and `indefinite` (indefinite_pronouns and generic_nouns).
# Nouns that say nothing of their referent ("the things", "that object"): indefinite like "something".
generic_nouns: [thing, things, object, objects, stuff]

# Generic groups ("the things", "everything", "something"): their description says almost nothing, so they
# stand for individuals only (never classes), minus the ontology's values and the agents; a word listed in
# `generic_classes` stands for that class instead ("someone" -> an Agent).
generic_excluded_classes: [Intangible, Agent, Situation]   # colours, sizes, materials, postures; people and
                                                            # robots; actions and desires
generic_classes:
  someone: Agent
  somebody: Agent
  anyone: Agent
  anybody: Agent
  everyone: Agent
  everybody: Agent
# More referents than this for a generic group: ask for more information (with a count), never list them
generic_referent_cap: 10

# Personal pronouns stand for agents only ("give him the cup"); the other anaphoric pronouns ("it",
# "this", "that") for things that are not agents.
personal_pronouns: [he, him, she, her, himself, herself]
# At most this many new individuals from one sentence ("there are 100000 cups on the table" is refused)
max_created: 100
# The preposition of the performer of a passive verb ("the cup was taken *by* Tom")
agent_prepositions: [by]
# The class of those who act and perceive: "who" asks for them, and they receive what is given
agent_class: Agent

# pronouns standing for several things at once ("give me all the red cups. put them on the table")
plural_pronouns: [they, them, these, those, theirs]

relative_pronouns: [that, which, who, whom, where]

# What the speaker attends to, strongest cue first (thesis 5.1.1: "this bowl")
focus_predicates: [focusesOn, pointsAt, looksAt]
# Perspective filter: what the speaker can see / cannot see ({x}: a candidate, {speaker}: the speaker)
visible_patterns: ["{x} isVisible true", "{speaker} sees {x}"]
hidden_patterns: ["{x} isVisible false"]

# Adjectives: the KB class of the adjective's individual -> predicate.
# Anything else -> hasFeature (thesis 5.3.1).
adjective_categories:
  Color: hasColor
  Colour: hasColor
  Size: hasSize
  Shape: hasShape
default_adjective_predicate: hasFeature
# Adjectives that stand for a whole statement about the thing (SPARK's perspective facts)
adjective_statements:
  visible: isVisible true
  invisible: isVisible false
  hidden: isVisible false
  reachable: isReachable true
  unreachable: isReachable false

# The aim of a w-question about a feature -> the feature predicate ("what colour is the bottle?")
feature_aims:
  color: hasColor
  colour: hasColor
  size: hasSize
  shape: hasShape

# Adjectives with a grammatical meaning, never turned into features.
special_adjectives:
  other: [other, another, different, else]
  same: [same]                              # "the same cup": the cup spoken about last
  ordinal: [first, second, third, fourth, fifth, last]

# Spatial prepositions -> location predicates (SPARK, thesis table 4.1-4.4)
prepositions:
  "on": isOn
  onto: isOn
  "on top of": isOn
  upon: isOn
  in: isIn
  inside: isIn
  into: isIn
  within: isIn
  "next to": isNextTo
  beside: isNextTo
  near: isNextTo
  "close to": isNextTo
  by: isNextTo
  under: isBelow
  below: isBelow
  beneath: isBelow
  underneath: isBelow
  above: isAbove
  over: isAbove
  behind: isBehind
  "in back of": isBehind
  "at the back of": isBehind
  "in the back of": isBehind
  "in front of": isFrontOf
  "at the front of": isFrontOf
  "on the left of": isLeftOf
  "to the left of": isLeftOf
  "at the left of": isLeftOf
  "left of": isLeftOf
  "on the right of": isRightOf
  "to the right of": isRightOf
  "at the right of": isRightOf
  "right of": isRightOf
  at: isAt

# Vague directions ("the one in the middle") the robot cannot ground without a reference: a relative
# clause using them adds no constraint (the relational nouns below are grounded).
directions: [top, bottom, middle, side, corner]

# Relational nouns of places (SPARK's agent-dependent placements, thesis table 4.2): "on my left",
# "behind me", "the back of the box" name the place that stands in the predicate to an anchor: the
# possessor ("my", "your", "Tom's"), the noun complement ("of the box"), else the speaker (their
# perspective). Where the scene has a place individual there (a Location that is no object), the
# place is that individual; where it has none, the relation to the anchor is stated directly.
relational_nouns:
  left: isLeftOf
  right: isRightOf
  front: isFrontOf
  back: isBehind
  rear: isBehind
# Nouns that name a relational place with one of the relational nouns as adjective ("my left side").
place_sides: [side, hand side, hand-side]
# Prepositions that introduce a place only before a relational noun ("the cup is to my left").
place_prepositions: [to, towards, toward]
# The class of the place an order creates where the scene has none ("put it on my left").
place_class: Location
# Individuals of these classes are things, never places that a relational noun names.
place_excluded_classes: [PartiallyTangible]

# Conjunctions of a copula's objects: after a denial, these assert instead ("not red but blue"); these deny
# every object ("neither red nor blue").
contrast_conjunctions: [but, instead]
denying_conjunctions: [nor]

# "X is not on Y" says that X is on something else (issue 10): these predicates get a place other than Y.
elsewhere_predicates: [isOn, isIn]

# "where is X?" is answered with the most specific of these (isAt is their super-property)
location_predicates: [isOn, isIn, isNextTo, isAbove, isBelow, isBehind, isFrontOf, isLeftOf, isRightOf, isAt]
location_root: isAt

# Verbs whose "can you ...?" is a question about the robot, not a request.
capability_verbs: [see, reach, hear, know, understand, remember, speak, read, fly, swim]

# Verbs expressing a state or relation, used in statements and questions
# ("I see the bottle", "what do you see?", "can you reach this tape?").
relation_verbs:
  see: sees
  look: looksAt
  watch: looksAt
  point: pointsAt
  reach: reaches
  want: desires
  have: hasInHand
  own: owns
  hold: hasInHand
  like: likes
  know: knows
  belong: belongsTo                   # "the book belongs to me", "who does the book belong to?"

# Knowing (thesis 3.2, one model per agent): an agent knows what its model holds, so "do you know Lena?",
# "what books do you know?" and "what do you know about the box?" are answered from the knower's model,
# not only from statements with this predicate. `about_prepositions` introduce what the question is about.
knowing_predicate: knows
# The KB predicates of perceiving and of desiring ("what do you see?", "what does Tom want?", "who wants X?")
perception_predicate: sees
desire_predicate: desires
about_prepositions: [about, of]

# "where is X?": places X only has through a chain (the mug on the counter is above what is under the
# counter) are said only when nothing more specific is known
implied_location_predicates: [isAbove, isBelow]

# Places that chain (the tape in the box in the garage is in the garage too): an answer keeps the nearest
chained_location_predicates: [isIn, isAbove, isBelow]

# "tell me about the kettle", "describe the kettle": what the robot knows about it (as "what do you know about
# the kettle?"); the thing is the "about" complement, else the object
describing_verbs: [describe, tell, say]

# "what did I ask you (to do)?", "what did Kim ask for?": the orders and wishes of the subject
asking_verbs: [ask, tell, order, request]


# "do you know where the ladle is?", "can you tell me what you see?": a question embedded in one of these
# verbs (with no object of its own) is asked for itself
embedding_verbs: [know, tell, say]

# "help" alone (no object, no complement): a request for the short help reply; "help me" stays an order
help_verbs: [help, assist]

# What an order creates and an action is (thesis figure 5.5): a situation is never a candidate, an answer or a
# word of a reply; it is said as the action it is ("you asked me to bring you the drill").
situation_class: Situation
# "what did you do?", "what is Tom doing?": a verb standing for any action of its subject
any_action_verbs: [do]

# Verbs expressing a desire of the subject: their secondary verb (or object) is what is desired.
# The value says in which tense the verb is a desire ("I'd like" but not "I like").
goal_verbs:
  want: any
  need: any
  wish: any
  desire: any
  like: conditional
  love: conditional
  prefer: conditional
# "I want the juice": a goal verb with an object and no secondary verb is a desire for this action, whose
# performer is left open (the robot's planner decides who brings it about)
goal_object_action: give
# The role of the direct object of a verb the action library does not know ("polish the car": the theme,
# thesis 5.3.2); its other complements `involve` the action (the library's fallback predicate)
theme_predicate: actsOnObject
# When a situation told about occurs, by the verb's tense (`eventOccurs` of the situation): "Tom will drive the
# truck" is a future action, not an order; the modal of "I can take the mug" is its `hasModality`.
tense_times:
  present simple: present
  present progressive: present
  present perfect: past
  past simple: past
  past progressive: past
  past perfect: past
  future simple: future
  future progressive: future
  conditional: possible

# Sentence openers meaning "do this": "can you give me...", "could you", "would you".
request_modals: [can, could, would, will]

# "Can I have the wine?", "may I get a cup?": the speaker asks to receive something -> this action
speaker_request_modals: [can, could, may]
speaker_request_verbs:
  have: give
  get: give
  take: give

# Verbs that introduce new knowledge to learn ("learn that this is a banana").
learning_verbs: [learn, remember, know, note, memorise, memorize]

