# The dialogue modes of a session (dialogs/modes/): the robot's lines, the words it reads in the
# speaker's answers, and what the modes take from the ontology. Thesis 6.2.2: Point & Learn, Odd One Out,
# the Spy game.

# ------------------------------------------------------------------ the robot's lines
# Templates filled by dialogs/verbalisation/modes.py: {a_class} is a class with its article ("a teapot"),
# {kind} a class name ("container"), {thing} an object named for the speaker ("the blue bottle"),
# {described} what the robot can say of an object it cannot name (" white thing on the table"),
# {options} the values offered ("a bottle or a cup"), {value} one of them, {feature} "colour", "size"...
phrases:
  # Point & Learn (the speaker points at something and names it)
  learn_opening: "Show me something and tell me what it is."
  ask_concept: "What is {a_class}?"
  ask_object: "I don't know. What is it?"
  learnt_kind: "Alright, now I know: {a_class} is a kind of {kind}."
  learnt_object: "Alright, {thing} is {a_class}."
  never_mind: "Alright, never mind."
  # Odd One Out (the robot asks about the objects it cannot classify)
  odd_ask_object: "What is this{described}?"
  odd_ask_kind: "Is {it} a kind of {kind}?"
  odd_it: "it"
  odd_none_unknown: "I know every object here."
  odd_all_known: "That was the last object I did not know."
  odd_one: "The odd one out is {thing}: the others are {kinds}."
  odd_several: "These objects are odd: {things}."
  odd_nothing: "None of them is odd."
  # Spy game, the robot guesses (the speaker thinks of something)
  guess_opening: "Think of something you can see, and give me a hint."
  guess_kind: "What kind of thing is it: {options}?"
  guess_kind_open: "What kind of thing is it?"
  guess_feature: "What {feature} is it: {options}?"
  guess_feature_open: "What {feature} is it?"
  guess_place: "Where is it: {options}?"
  guess_yes_no: "Is it {value}?"
  guess_is: "Is it {thing}?"
  guess_found: "The object is {thing}!"
  guess_lost: "I don't know anything like that that you can see. I give up!"
  guess_tie: "I can't tell {things} apart. You win!"
  guess_wrong: "Oh! Then I don't know what it is. You win!"
  # Spy game, the robot thinks of something (the speaker asks)
  think_opening: "I'm thinking of something you can see. Ask me about it, for instance \"is it on the table?\"."
  think_nothing: "I don't see anything I could think of."
  think_yes: "Yes."
  think_no: "No."
  think_unknown: "I don't know."
  think_told: "It is {value}."
  think_secret: "That's what you have to find out!"
  think_which: "Which one do you mean?"
  think_found: "Yes, you found it: it is {thing}!"
  think_reveal: "It was {thing}!"
  think_again: "I'm thinking of something else now."

# ------------------------------------------------------------------ what the robot reads in answers
# Compared with the answer in lower case, without punctuation (as clarification answers are).
dont_know: ["i don't know", "i do not know", "don't know", "dunno", "no idea", "not sure", "i'm not sure",
            "none", "none of them", "neither", "something else", "none of those", "other"]
give_up: ["i give up", "give up", "tell me", "i don't know what it is", "what is it then"]
# "a kind of container", "a sort of tool": the class is the complement of these nouns
kind_nouns: [kind, sort, type]

# ------------------------------------------------------------------ what the modes take from the ontology
# Classes any perceived object has (a segmented blob is just an "object"): they, their super-classes and
# classes the taxonomy does not place say nothing of what a thing is. An object with no other class is
# one the robot does not know (Point & Learn, Odd One Out); questions never ask about these classes.
unclassifying_classes: [PartiallyTangible, SolidTangibleThing]
# Individuals of these classes are never objects of a game (colours, people, actions, places).
not_objects: [Intangible, Agent, TemporalThing, Place]
# Odd One Out: what the objects are on or in (the table, a tray) is the setting, not one of them.
setting_predicates: [isOn, isIn]
# Spy game: at most this many values are offered in one question ("blue, yellow or red?"); with more, the
# question is open ("What colour is it?").
max_options: 4
# Questions before the robot gives up placing a new class (Odd One Out) or naming a concept (Point & Learn).
max_questions: 6
