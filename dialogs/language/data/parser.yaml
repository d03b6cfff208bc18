# Word lists of the parser's rules (dialogs/parser/). Closed-class words shared with the other stages
# (wh-words, determiners, pronouns, modals) are in words.yaml.

# Whole-utterance social turns (lower case, no punctuation). Matched after
# removing a trailing addressee ("thanks Jido", "hello robot").
social:
  greeting: [hello, hi, hey, hey there, hi there, hello there, good morning, good afternoon, good evening,
             howdy, greetings, yo, hiya, how are you, how are you doing, how do you do, nice to meet you,
             servus, whats up, what is up, good day]
  farewell: [bye, goodbye, good bye, bye bye, see you, see you later, see you soon, good night, farewell,
             cheers, later, ciao, take care, have a nice day]
  gratitude: [thanks, thank you, thank you very much, thanks a lot, many thanks, thank you so much,
              thanks so much, ty, cheers mate, great thanks, ok thanks, ok thank you, thank you robot]
  agreement: [yes, yeah, yep, yup, yea, ya, ok, okay, k, kk, sure, of course, right, alright, all right,
              fine, correct, exactly, indeed, absolutely, certainly, definitely, agreed, i agree, yes please,
              sure thing, good, great, perfect, that is right, that is correct, it is, i do, yes it is,
              yes i do, sounds good, why not, ok then, affirmative, "true"]
  disagreement: [no, nope, nah, no way, not really, not at all, never, wrong, incorrect, no thanks,
                 no thank you, i do not agree, i disagree, that is wrong, not that one, no it is not,
                 it is not, certainly not, of course not, no no, negative, "false", neither]
  apology: [sorry, i am sorry, so sorry, my bad, oops, excuse me, pardon, pardon me, i apologize,
            i apologise, sorry about that, my apologies, oops sorry, sorry sorry]
  exclamation: [wow, oh, ah, oh no, great job, well done, cool, awesome, nice, damn, ouch, hooray, yay,
                oh my god, hmm, hm, huh, uh, um, er, eh, bravo]

# Social kinds that take no object: a noun after them addresses someone ("thanks jido",
# "hello tom"). After the others ("ok", "no") only an unknown word does ("ok jido", not "no milk").
addressable_social: [greeting, farewell, gratitude, apology]

# Sentence-start words: emitted as a separate `start` sentence.
starts: [so, well, anyway, actually, now then, alright then, hmm, um, uh, er]
# Sentence-initial coordinators: kept as the sentence's `conjunction`.
initial_conjunctions: [and, but, or, then]

# Words that may address someone at the head of a sentence ("Jido, ...", "you, ...").
addressees: [you, robot, robots, guys, everybody, everyone, all, buddy, friend, dude, sir, madam, man]

# W-question aims. Two-word phrases are matched first ("how many"), then
# "what/which" + noun ("what colour"), then the wh-word alone.
aims:
  phrases:
    how many: quantity
    how much: quantity
    how long: duration
    how far: distance
    how often: frequency
    how old: age
    how big: size
    how large: size
    how small: size
    how tall: size
    how heavy: weight
    how come: reason
    what about: opinion
    how about: invitation
    which one: choice
    which ones: choice
  # what/which + noun -> aim (the noun is the asked attribute and is dropped)
  attributes:
    colour: color
    color: color
    size: size
    shape: shape
    kind: classification
    type: classification
    sort: classification
    sorts: classification
    kinds: classification
    types: classification
    time: time
    place: place
    age: age
    weight: weight
    name: name
  words:
    what: thing
    which: choice
    who: person
    whom: person
    whose: owner
    where: place
    when: time
    why: reason
    how: manner
    whence: place
    whither: place
  # "What do you think of X?", "How do you feel about X?": the wh-word asks for an opinion when it is
  # the object of one of these verbs, which has a complement with one of these prepositions.
  opinion_wh: [what, how]
  opinion_verbs: [think, feel]
  opinion_prepositions: [about, of]
  # "What a mess!": these words before an indefinite article open an exclamation.
  exclamative_wh: [what]

future_auxiliaries: [will]
# Modals whose verb has the tense `conditional` (parse format): "you should call", "could have been".
conditional_modals: [should, could, would, might]

# Multi-word prepositions, longest first.
multiword_prepositions:
  - [on, the, left, of]
  - [on, the, right, of]
  - [to, the, left, of]
  - [to, the, right, of]
  - [at, the, left, of]
  - [at, the, right, of]
  - [on, the, other, side, of]
  - [in, the, middle, of]
  - [at, the, back, of]
  - [in, the, back, of]
  - [at, the, bottom, of]
  - [at, the, top, of]
  - [at, the, front, of]
  - [in, front, of]
  - [on, top, of]
  - [in, back, of]
  - [on, the, side, of]
  - [next, to]
  - [close, to]
  - [near, to]
  - [far, from]
  - [away, from]
  - [out, of]
  - [inside, of]
  - [because, of]
  - [instead, of]
  - [in, between]
  - [on, to]

# Spatial prepositions: after the direct object of a verb of giving (dative_verbs), of an order
# (imperative_verbs) or of the speaker's present need, they describe the object ("give me the bottle
# on the table", "open the box on the table", "we need the glass in the kitchen"): the robot has to
# find it. After a location verb they are the verb's; after other verbs spaCy's attachment stands.
spatial_prepositions: [on, in, under, behind, near, inside, beside, above, below, next to, in front of,
                       on top of, on the left of, on the right of, to the left of, to the right of,
                       close to, far from, at the back of, in the middle of, between, at, by, underneath,
                       over, beneath, among, outside, against]

# Source and goal prepositions: after the object of a verb that takes a location they belong to the verb
# ("move the rack from the hall to the attic"), as the spatial ones do.
directional_prepositions: [to, from, into, onto, towards, toward, through, across, past, along]
# A companion ("sit on the sofa with Tom", "go there with her"): with a name or a personal pronoun
# the complement is the verb's, even when spaCy hangs it on another complement's group.
comitative_prepositions: [with]

# Verbs that take a location or goal: a spatial complement after their object
# belongs to the verb ("put the bottle on the table").
location_verbs: [put, place, move, set, lay, drop, throw, hide, push, pull, carry, bring, take, leave,
                 store, stack, pour, go, come, look, point, turn, stand, sit, keep, slide, roll, toss,
                 hang, insert, be, remain, stay, live, see, find, wait, meet, walk, run, drive, fly]

# Imperative verbs: at the head of a sentence without subject they are verbs,
# whatever the tagger says ("Point at the box", "Clean the table"). A place after their object
# tells which object is meant (see spatial_prepositions).
imperative_verbs: [give, put, take, get, bring, show, look, move, place, hide, pick, drop, grab, go, come,
                   stop, wait, tell, say, remember, learn, forget, open, close, turn, push, pull, follow,
                   point, find, help, let, make, clean, throw, hand, pass, fetch, carry, lift, check,
                   watch, listen, see, sit, stand, hold, release, raise, lower, fill, empty, pour, start,
                   come, leave, wash, set, lay, stack, switch, answer, ask, repeat, explain, describe,
                   count, read, write, draw, play, dance, sing, speak, talk, walk, run, jump, keep,
                   search, try, stay, call, clear, tidy, arrange, sort, store, slide, rotate, wave,
                   greet, touch, catch, kick, load, unload, shut, do, think, imagine, guess, consider,
                   return, deliver, serve, prepare, cook, cut, mix, bring, point]

# Verbs after which a base-form verb with its own "subject" is a secondary verb
# ("let the man go", "make him laugh", "help me carry it").
bare_infinitive_verbs: [let, make, help, have, see, watch, hear, bid]

# Verbs whose object may be followed by its name or a predicate noun ("name the cat Tom", "call the dog
# Rex", "make Ana the captain"): a name after their object is no vocative ("sweep the stage Mila" has one).
naming_verbs: [name, call, nickname, dub, christen, rename, baptise, baptize, title, label, term, elect,
               appoint, crown, declare, make, consider, proclaim, nominate, vote]

# Linking verbs: an adjective after them is an attribute, not an adverb.
linking_verbs: [be, seem, look, become, get, stay, remain, feel, appear, sound, smell, taste, turn, keep, grow]

# Adverb-like words that follow verbs of motion ("turn left", "go back").
direction_words: [left, right, up, down, back, forward, forwards, backward, backwards, around, away, home, here, there, inside, outside, upstairs, downstairs, straight]

# A phrasal verb keeps its particle (parse format): "pick up", "turn the music down". spaCy labels most
# particles `prt`; these verb + particle pairs are those it may read as a preposition with an object
# ("switch on the light", "plug in the kettle"): right after such a verb, the word is its particle and
# the noun after it the verb's object. Common English separable phrasal verbs and idiomatic prepositional
# verbs. Left out on purpose: pairs that also read as a motion or placement along a path ("run into
# the kitchen", "go over the bridge", "put on the table", "look into the box"), where the preposition
# and its object are a place.
phrasal_verbs: [
  # in
  plug in, fill in, hand in, let in, bring in, log in, check in, sign in, key in, type in, tuck in,
  # on
  switch on, turn on, try on, log on, pass on,
  # off
  switch off, turn off, take off, cut off, wipe off, log off, shut off, drop off, call off, tear off,
  peel off, brush off, dust off, knock off, scrape off, rinse off,
  # over
  hand over, turn over, knock over, tip over, think over, look over,
  # up
  pick up, put up, clean up, fill up, set up, give up, look up, hang up, wake up, tidy up, sweep up,
  wash up, wrap up, fold up, roll up, pack up, back up, warm up, heat up, mop up, stack up, line up,
  # down
  put down, write down, turn down, shut down, note down, take down, knock down, set down, wipe down,
  # out
  fill out, take out, throw out, find out, point out, try out, sort out, print out, check out, carry out,
  # away, back
  put away, throw away, give away, take away, give back, bring back, put back, take back,
  # prepositional verbs, whose object follows the preposition
  look after, take after, look for,
]
# Adverbial particles: one of these that spaCy reads as an adverb right after the verb (or its object)
# is the verb's particle ("come back", "put the bottle back").
particles: [up, down, off, out, away, back, over, around, about, along, apart, aside]
# Verbs of an activity named by a gerund, which the verb keeps (parse format): "go swimming".
activity_verbs: [go]

# Words that are adjectives when the tagger makes them noun compounds ("the red/NN cups").
compound_adjectives: [red, green, blue, yellow, black, white, orange, purple, pink, brown, grey, gray,
                      violet, golden, silver, dark, light, big, small, large, little, tall, short, long,
                      empty, full, old, new, clean, dirty, left, right, other, cold, hot, heavy]

# Verbs whose first object pronoun is a bare dative ("pass me the salt", "tell me where...").
dative_verbs: [give, show, tell, hand, pass, bring, send, teach, offer, lend, sell, buy, fetch, get, pour,
               read, ask, throw, grab, find, make]
dative_pronouns: [me, us, him, her, them, you]

# One-word question tags: "..., right?"
tag_words: [right, ok, okay, yes, no, correct, "true", eh, huh]

# Surrogate parses (repair.py). Verbs the small model reads as prepositions in
# some sentences ("does Tom like Jerry?", "Cats like milk"), with a synonym it
# parses as a verb; the original word is put back on the synonym's tree.
surrogate_verbs: {like: enjoy}
# The name parsed in place of ids and titles ("bottle_2", "OBJ002", "jido-e",
# "Lord of the Robots"), which then stay one proper-noun token.
surrogate_name: Tom
# Lower-case words allowed inside a capitalised title: "Lord of the Robots".
name_links: [of, the]
