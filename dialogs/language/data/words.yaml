# Closed-class words of English that several stages read (the parser, the grounding stages and the
# verbaliser). Each word list lives here once; the other data files never repeat them.

# Interrogative words: they open w-questions and stand for the questioned slot.
wh_words: [what, which, who, whom, whose, where, when, why, how, whatever, whichever]

# Articles: never a group's noun.
articles: [the, a, an]

# Demonstratives: determiners or pronouns pointing at what the speaker shows ("this box", "that").
demonstratives: [this, that, these, those]

# Substitutes: "the green one" stands for the noun of a group spoken about before.
substitutes: [one, ones]

# Possessive determiners: the pronoun they stand for ("what is its colour?" asks the colour of "it")
# and who owns the thing: the speaker, the robot, someone spoken about before (agent: the last person or
# robot; anaphoric: the last thing, whatever it is).
possessive_determiners:
  my: {pronoun: I, owner: speaker}
  our: {pronoun: we, owner: speaker}
  your: {pronoun: you, owner: robot}
  his: {pronoun: he, owner: agent}
  her: {pronoun: she, owner: agent}
  its: {pronoun: it, owner: anaphoric}
  their: {pronoun: they, owner: anaphoric}
  whose: {pronoun: who}

# Possessive pronouns as attributes ("the tape is mine") and their owner.
possessive_pronouns:
  mine: speaker
  ours: speaker
  yours: robot
  his: agent
  hers: agent
  theirs: anaphoric

# Indefinite pronouns and their quantifier ("everything" = all, "something" = some).
indefinite_pronouns:
  everything: all
  everybody: all
  everyone: all
  all: all
  something: some
  somebody: some
  someone: some
  anything: some
  anybody: some
  anyone: some
  nothing: none
  nobody: none
  none: none
  "no one": none

# Determiners and their quantifier (any other determiner is definite: "one"). A determiner with
# quantifier `some` is indefinite ("a cup", "some cups").
determiner_quantifiers:
  a: some
  an: some
  some: some
  any: some
  several: some
  few: some
  many: some
  more: some
  much: some
  most: all
  all: all
  every: all
  each: all
  both: all
  no: none
  another: some

# Modal verbs.
modals: [can, could, must, should, may, might, shall, would, ought]

# Politeness markers: they make a verbless group an order ("juice please").
polite_words: [please]
