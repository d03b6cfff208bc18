# How the robot talks about KB relations (verbalisation data).

# location predicate -> preposition ("The tape is on the table and next to the toolbox.")
locations:
  isOn: "on"
  isIn: in
  isNextTo: next to
  isAbove: above
  isBelow: under
  isBehind: behind
  isFrontOf: in front of
  isLeftOf: on the left of
  isRightOf: on the right of
  behind: behind
  inFrontOf: in front of
  leftOf: on the left of
  rightOf: on the right of
  isAt: at

# A place individual with no name of its own (its class one of `vague_place_classes`) is named by its
# relation to an anchor: "your left", "the back of the oven" (relative position predicate -> noun)
places:
  isLeftOf: left
  isRightOf: right
  isFrontOf: front
  isBehind: back
vague_place_classes: [Location, SpatialThing, SpaceRegion]

# relation predicate -> verb (third person singular, base form)
relations:
  sees: [sees, see]
  looksAt: [looks at, look at]
  pointsAt: [points at, point at]
  focusesOn: [focuses on, focus on]
  reaches: [reaches, reach]
  hasInHand: [has, have]
  owns: [owns, own]
  likes: [likes, like]
  knows: [knows, know]
  desires: [wants, want]
  belongsTo: [belongs to, belong to]

# feature predicate -> what it is called in a question ("Which colour?")
features:
  hasColor: colour
  hasSize: size
  hasShape: shape
  hasFeature: feature

# nouns with irregular plurals
plurals:
  box: boxes
  glass: glasses
  knife: knives
  person: people
  child: children
  man: men
  woman: women
  mouse: mice
  tomato: tomatoes
  potato: potatoes
  tableware: tableware      # uncountable: "the others are tableware"
  furniture: furniture
  food: food

# irregular past tenses (others take -ed), for actions the robot reports ("I brought you the drill"),
# and the verbs that double their last consonant
past_tense:
  drag: dragged
  drop: dropped
  grab: grabbed
  hug: hugged
  mop: mopped
  plug: plugged
  shop: shopped
  stop: stopped
  tap: tapped
  wrap: wrapped
  be: was
  bring: brought
  buy: bought
  catch: caught
  come: came
  do: did
  drink: drank
  drive: drove
  eat: ate
  fall: fell
  feel: felt
  find: found
  fly: flew
  get: got
  give: gave
  go: went
  hang: hung
  have: had
  hide: hid
  hold: held
  keep: kept
  lay: laid
  leave: left
  lend: lent
  let: let
  make: made
  meet: met
  put: put
  read: read
  ride: rode
  run: ran
  say: said
  see: saw
  sell: sold
  send: sent
  set: set
  show: showed
  sit: sat
  speak: spoke
  stand: stood
  steal: stole
  sweep: swept
  swim: swam
  take: took
  teach: taught
  tell: told
  think: thought
  throw: threw
  wear: wore
  write: wrote

numbers: [zero, one, two, three, four, five, six, seven, eight, nine, ten, eleven, twelve]

# Repeating the speaker's words from the robot's side ("my bottle" -> "your bottle")
perspective_swap: {my: your, your: my, mine: yours, yours: mine, i: you, me: you, you: me, our: your,
                   myself: yourself, yourself: myself}
# (Determiners the robot replaces by "the" when it repeats a group, "this bowl" -> "the bowl": the
# demonstratives, the indefinite determiners and the wh-words of words.yaml.)
# Classes never used to name or tell things apart
unspeakable_classes: [ActiveConcept]

# More items than this in a list are counted, with a few examples, instead of listed one by one
list_cap: 10

# A group that constrains nothing ("give me the"): ask what the speaker means. {order} is the verb with its
# pronoun objects seen from the robot's side ("Give you"); the plain form when there is no verb to echo.
empty_group: "{order} what?"
empty_group_plain: "What do you mean?"

# Said after the reply when the input was longer than the parser reads (the rest was dropped)
truncated_input: "(Your message was long: I only read its beginning.)"
# Said when a clarification answer is not understood, before the question is asked again
answer_not_understood: "Sorry, I didn't understand."
# When something went wrong inside the robot (a bug, or the KB cannot be reached); nothing was written
internal_error: "Sorry, something went wrong while I was processing that. Could you say it differently?"

# "help": what the robot can be told and asked, in a few words
help_reply: >-
  You can tell me facts ("the box is red"), ask me questions ("where is the box?", "what do you see?",
  "is the cup on the table?") or give me orders ("give me the box", "put the cup on the table").
  Say "bye" when you are done.

# Social turns (by parser sentence type) -> the robot's reply
social_replies:
  greeting: "Hello! What can I do for you?"
  farewell: "Goodbye!"
  gratitude: "You're welcome."
  apology: "No problem."
  agreement: "Alright."
  disagreement: "Okay, never mind."
  exclamation: "Alright."
