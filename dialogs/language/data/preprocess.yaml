# Text normalisation before spaCy (dialogs/parser/preprocess.py).
# Keys are matched as whole words, case-insensitively; a capital first letter is kept.

# Words with an apostrophe (after ’ ‘ ` are turned into ').
contractions:
  "can't": "can not"
  "cannot": "can not"
  "won't": "will not"
  "shan't": "shall not"
  "ain't": "is not"
  "let's": "let us"
  "i'm": "I am"
  "y'all": "you all"
  "ma'am": "madam"
  "o'clock": "o'clock"

# Suffixes (applied after the table above): word + suffix -> word + expansion.
suffixes:
  "n't": " not"
  "'re": " are"
  "'ve": " have"
  "'ll": " will"
  "'m": " am"

# "'s" after these words is "is" (or "has" before the words of has_after); after
# other words it is left to spaCy (possessive or "is").
s_is_after: [it, he, she, that, this, what, where, who, there, here, how, when, why, which, everything, something, nothing, everyone, someone, nobody, everybody, somebody]
s_has_after_next: [been, got, gone, done, had, seen, taken, put, given, left, eaten, finished]
# "'d" is "had" before these words, "would" otherwise.
d_had_before: [been, better, done, gone, got, had, seen, taken, given, put, left, finished]

# Chat spellings and missing apostrophes.
typos:
  dont: "do not"
  doesnt: "does not"
  didnt: "did not"
  cant: "can not"
  wont: "will not"
  isnt: "is not"
  arent: "are not"
  wasnt: "was not"
  werent: "were not"
  couldnt: "could not"
  shouldnt: "should not"
  wouldnt: "would not"
  havent: "have not"
  hasnt: "has not"
  hadnt: "had not"
  mustnt: "must not"
  im: "I am"
  ive: "I have"
  youre: "you are"
  youve: "you have"
  youll: "you will"
  theyre: "they are"
  whats: "what is"
  wheres: "where is"
  whos: "who is"
  hows: "how is"
  thats: "that is"
  theres: "there is"
  heres: "here is"
  lets: "let us"
  wanna: "want to"
  gonna: "going to"
  gotta: "got to"
  lemme: "let me"
  gimme: "give me"
  dunno: "do not know"
  kinda: "kind of"
  sorta: "sort of"
  pls: "please"
  plz: "please"
  plse: "please"
  pleas: "please"
  plase: "please"
  thx: "thanks"
  thanx: "thanks"
  tnx: "thanks"
  u: "you"
  ur: "your"
  r: "are"
  teh: "the"
  hte: "the"
  wat: "what"
  wht: "what"
  whta: "what"
  giv: "give"
  gve: "give"
  botle: "bottle"
  bottel: "bottle"
  tabel: "table"
  thier: "their"
  recieve: "receive"
  i: "I"

# Abbreviations whose final dot does not end a sentence.
abbreviations: [mr, mrs, ms, dr, prof, vs, etc, e.g, i.e, approx, jr, sr, a.m, p.m]
