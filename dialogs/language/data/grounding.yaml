# Linguistic knowledge of the grounding stages (resolution and interpretation). Closed-class words shared
# with the parser (determiners, pronouns, wh-words) are in words.yaml; the robot's English in phrases.yaml.
# Data, not code: extend these lists rather than adding `if`s.

pronouns:
  speaker: [i, me, myself]                  # -> the current speaker
  robot: [you, yourself]                    # -> the robot (`myself`)
  anaphoric: [it, itself, they, them, he, him, she, her, theirs]   # -> last concept spoken about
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
  behind: behind
  "in front of": inFrontOf
  "on the left of": leftOf
  "to the left of": leftOf
  "left of": leftOf
  "on the right of": rightOf
  "to the right of": rightOf
  "right of": rightOf
  at: isAt

# Vague directions ("the one on the left") the robot cannot ground without a reference:
# a relative clause using them adds no constraint.
directions: [left, right, front, back, top, bottom, middle, side, corner]

# "where is X?" is answered with the most specific of these (isAt is their super-property)
location_predicates: [isOn, isIn, isNextTo, isAbove, isBelow, behind, inFrontOf, leftOf, rightOf, isAt]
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
# The class of those who act and perceive: "who" asks for them, and they receive what is given
agent_class: Agent
about_prepositions: [about, of]

# "where is X?": places X only has through a chain (the mug on the counter is above what is under the
# counter) are said only when nothing more specific is known
implied_location_predicates: [isAbove, isBelow]

# Places that chain (the tape in the box in the garage is in the garage too): an answer keeps the nearest
chained_location_predicates: [isIn, isAbove, isBelow]

# Relational nouns of place in questions ("which binder is at the left?", "what is on your right?"): the
# relation to the anchor (the possessor; without one, the thing at that end among those asked about)
relational_nouns:
  left: leftOf
  right: rightOf
  front: inFrontOf
  back: behind

# "tell me about the kettle", "describe the kettle": what the robot knows about it (as "what do you know about
# the kettle?"); the thing is the "about" complement, else the object
describing_verbs: [describe, tell, say]

# "what did I ask you (to do)?", "what did Kim ask for?": the orders and wishes of the subject
asking_verbs: [ask, tell, order, request]

# "what was given to Carl by Ben?": the preposition of a passive's performer
agent_prepositions: [by]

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
# "I want the juice": a goal verb with an object and no secondary verb is a desire for this action
goal_object_action: give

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

