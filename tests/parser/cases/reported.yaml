# Wrong parses reported by the pipeline's author, with the structure a person means.

# 1. copula questions where spaCy makes the adjective the subject ("banana" a compound of "yellow")
- {text: "Is the banana yellow?", why: "spaCy: yellow/nsubj, banana/compound", s: [{type: yes_no_question, subject: [{det: the, noun: banana, adjectives: []}], verbs: [{verb: be, direct_objects: [{noun: null, adjectives: [[yellow, []]]}]}]}]}
- {text: "The banana is yellow.", why: "the statement form, for consistency", s: [{type: statement, subject: [{det: the, noun: banana}], verbs: [{verb: be, direct_objects: [{noun: null, adjectives: [[yellow, []]]}]}]}]}
- {text: "Is the toolbox red?", why: "spaCy: red/NN/nsubj, toolbox/compound", s: [{type: yes_no_question, subject: [{det: the, noun: toolbox, adjectives: []}], verbs: [{verb: be, direct_objects: [{noun: null, adjectives: [[red, []]]}]}]}]}
- {text: "is the banana yellow", s: [{type: yes_no_question, subject: ["the banana"], verbs: [{verb: be, direct_objects: ["yellow"]}]}]}
- {text: "Is the video tape red?", why: "a real compound stays", s: [{type: yes_no_question, subject: [{det: the, noun: video tape}], verbs: [{verb: be, direct_objects: ["red"]}]}]}

# 2. "is X a Y?" with "a Y" read as an apposition of X
- {text: "is Jerry a human?", why: "spaCy: human/appos of Jerry", s: [{type: yes_no_question, subject: [{noun: Jerry, proper: true}], verbs: [{verb: be, direct_objects: [{det: a, noun: human, quantifier: some}]}]}]}
- {text: "Is Jerry an animal?", s: [{type: yes_no_question, subject: ["Jerry"], verbs: [{verb: be, direct_objects: ["an animal"]}]}]}

# 3. "like" read as a preposition: parsed as "enjoy", "like" put back
- {text: "does Tom like Jerry?", why: "spaCy: does/ROOT, like/IN", s: [{type: yes_no_question, subject: [{noun: Tom, proper: true}], verbs: [{verb: like, tense: present simple, direct_objects: [{noun: Jerry, proper: true}], indirect: []}]}]}
- {text: "Does the robot like bananas?", s: [{type: yes_no_question, subject: ["the robot"], verbs: [{verb: like, direct_objects: [{noun: banana, quantifier: all}], indirect: []}]}]}
- {text: "did Tom like the movie?", s: [{type: yes_no_question, subject: ["Tom"], verbs: [{verb: like, tense: past simple, direct_objects: ["the movie"]}]}]}
- {text: "does jerry like cheese?", why: "lower-case name read as a verb", s: [{type: yes_no_question, subject: [{noun: jerry}], verbs: [{verb: like, direct_objects: ["cheese"]}]}]}
- {text: "do you like tea?", s: [{type: yes_no_question, subject: ["you"], verbs: [{verb: like, direct_objects: ["tea"]}]}]}
- {text: "Do cats like milk?", s: [{type: yes_no_question, subject: [{noun: cat, quantifier: all}], verbs: [{verb: like, direct_objects: ["milk"]}]}]}
- {text: "Cats like milk", s: [{type: statement, subject: [{noun: cat, proper: false, quantifier: all}], verbs: [{verb: like, direct_objects: ["milk"]}]}]}
- {text: "What does Tom like?", s: [{type: w_question, aim: thing, subject: ["Tom"], verbs: [{verb: like, indirect: []}]}]}
- {text: "is it like a cup?", why: "a real preposition stays", s: [{type: yes_no_question, subject: ["it"], verbs: [{verb: be, indirect: [{prep: like, groups: ["a cup"]}]}]}]}

# 4. social turns addressed to a lower-case name
- {text: "thanks jido", s: [{type: gratitude, vocative: {noun: jido, proper: true}}]}
- {text: "thank you jido", s: [{type: gratitude, vocative: {noun: jido, proper: true}}]}
- {text: "hello jido", s: [{type: greeting, vocative: {noun: jido, proper: true}}]}
- {text: "bye jido", s: [{type: farewell, vocative: {noun: jido, proper: true}}]}
- {text: "ok jido", s: [{type: agreement, vocative: {noun: jido, proper: true}}]}
- {text: "thanks tom", why: "a known word after a phrase that takes no object", s: [{type: gratitude, vocative: {noun: tom}}]}
- {text: "no milk", why: "after 'no' only an unknown word is an addressee", s: [{type: statement, fragment: nominal, subject: [{det: no, noun: milk, quantifier: none}]}]}

# 5. ids and names stay one proper noun
- {text: "jido-e", s: [{type: statement, fragment: nominal, subject: [{noun: jido-e, proper: true}]}]}
- {text: "can you see jido-e?", s: [{type: yes_no_question, verbs: [{verb: see, direct_objects: [{noun: jido-e, proper: true}]}]}]}
- {text: "wheres jido-e", s: [{type: w_question, aim: place, subject: [{noun: jido-e, proper: true}]}]}
- {text: "Is Jido-E in the cardboard box?", s: [{type: yes_no_question, subject: [{noun: Jido-E, proper: true}], verbs: [{verb: be, indirect: [{prep: in, groups: ["the cardboard box"]}]}]}]}
- {text: "put Lord of the Robots in the box", s: [{type: imperative, verbs: [{verb: put, direct_objects: [{noun: Lord of the Robots, proper: true, complements: []}], indirect: [{prep: in, groups: ["the box"]}]}]}]}
- {text: "Lord of the Robots", s: [{type: statement, fragment: nominal, subject: [{noun: Lord of the Robots, proper: true}]}]}
- {text: "bottle_2", s: [{type: statement, fragment: nominal, subject: [{noun: bottle_2, proper: true}]}]}
- {text: "give me bottle_2", s: [{type: imperative, verbs: [{verb: give, direct_objects: [{noun: bottle_2, proper: true}], indirect: [{prep: null, groups: ["me"]}]}]}]}
- {text: "OBJ002", s: [{type: statement, fragment: nominal, subject: [{noun: OBJ002, proper: true}]}]}
- {text: "What kind of object is OBJ002?", s: [{type: w_question, aim: classification, subject: [{det: null, noun: OBJ002, proper: true}]}]}
- {text: "Is OBJ002 a computer?", s: [{type: yes_no_question, subject: [{det: null, noun: OBJ002, proper: true}], verbs: [{verb: be, direct_objects: ["a computer"]}]}]}
- {text: "coffee-cup", why: "an English hyphenated word stays a common noun", s: [{type: statement, fragment: nominal, subject: [{noun: coffee-cup, proper: false}]}]}
- {text: "the 3rd cup", why: "an ordinal is no id", s: [{type: statement, fragment: nominal, subject: [{noun: cup, ordinal: 3}]}]}

# 6. sentence-initial capitals of generic plurals are common nouns
- {text: "Bananas are fruits", s: [{type: statement, subject: [{det: null, noun: banana, proper: false, quantifier: all}], verbs: [{verb: be, direct_objects: [{noun: fruit, quantifier: all}]}]}]}
- {text: "Bananas are fruits.", s: [{type: statement, subject: [{noun: banana, proper: false, quantifier: all}]}]}
- {text: "Cats are animals", s: [{type: statement, subject: [{noun: cat, proper: false, quantifier: all}], verbs: [{verb: be, direct_objects: [{noun: animal, quantifier: all}]}]}]}

# 7. colours and sloppy class statements are not parts of a compound noun
- {text: "red cups", s: [{type: statement, fragment: nominal, subject: [{noun: cup, adjectives: [[red, []]], quantifier: all}]}]}
- {text: "toolbox red", why: "sloppy 'the toolbox is red'", s: [{type: statement, subject: [{noun: toolbox, adjectives: []}], verbs: [{verb: be, direct_objects: [{noun: null, adjectives: [[red, []]]}]}]}]}
- {text: "the toolbox red", why: "spaCy: red/ROOT with toolbox/nsubj", s: [{type: statement, subject: [{det: the, noun: toolbox}], verbs: [{verb: be, direct_objects: ["red"]}]}]}
- {text: "bottle blue?", s: [{type: yes_no_question, subject: [{noun: bottle}], verbs: [{verb: be, direct_objects: ["blue"]}]}]}
- {text: "the bottle very big", s: [{type: statement, subject: [{det: the, noun: bottle, adjectives: []}], verbs: [{verb: be, direct_objects: [{noun: null, adjectives: [[big, [very]]]}]}]}]}
- {text: "the toolbox is red", s: [{type: statement, subject: [{det: the, noun: toolbox}], verbs: [{verb: be, direct_objects: [{noun: null, adjectives: [[red, []]]}]}]}]}
- {text: "teacups tableware", why: "sloppy 'teacups are tableware'", s: [{type: statement, subject: [{noun: teacup, quantifier: all}], verbs: [{verb: be, direct_objects: [{noun: tableware}]}]}]}
- {text: "cats animals", s: [{type: statement, subject: [{noun: cat, quantifier: all}], verbs: [{verb: be, direct_objects: [{noun: animal, quantifier: all}]}]}]}
- {text: "sports car", why: "a plural modifier tagged as such stays a compound", s: [{type: statement, fragment: nominal, subject: [{noun: sports car}]}]}
- {text: "the red", why: "an elliptic group is no predicate", s: [{type: statement, fragment: nominal, subject: [{det: the, noun: null, adjectives: [[red, []]]}]}]}

# 8. inverted copula questions where spaCy gives an attribute and no subject
- {text: "Is the blue bottle on the left of the toolbox?", why: "spaCy: bottle/attr", s: [{type: yes_no_question, subject: [{det: the, noun: bottle, adjectives: [[blue, []]], relatives: []}], verbs: [{verb: be, direct_objects: [], indirect: [{prep: on the left of, groups: ["the toolbox"]}]}]}]}
- {text: "Is the blue bottle on the table?", s: [{type: yes_no_question, subject: ["the blue bottle"], verbs: [{verb: be, direct_objects: [], indirect: [{prep: on, groups: ["the table"]}]}]}]}
- {text: "Is the blue bottle a tableware?", s: [{type: yes_no_question, subject: ["the blue bottle"], verbs: [{verb: be, direct_objects: ["a tableware"]}]}]}
- {text: "is the blue bottle on the table", why: "no question mark", s: [{type: yes_no_question, subject: ["the blue bottle"], verbs: [{verb: be, indirect: [{prep: on, groups: ["the table"]}]}]}]}

# 9. negated fragments: an extra NG key `negative` (only when true)
- {text: "not the bottle", s: [{type: statement, fragment: nominal, subject: [{det: the, noun: bottle, negative: true}]}]}
- {text: "no, not that one", s: [{type: disagreement}, {type: statement, fragment: nominal, subject: [{det: that, noun: one, negative: true}]}]}
- {text: "not the purple one", s: [{type: statement, fragment: nominal, subject: [{det: the, noun: one, adjectives: [[purple, []]], negative: true}]}]}
- {text: "not red", s: [{type: statement, fragment: adjectival, subject: [{noun: null, adjectives: [[red, []]], negative: true}]}]}
- {text: "not on the table", s: [{type: statement, fragment: prepositional, verbs: [{verb: be, negative: true, indirect: [{prep: on, groups: ["the table"]}]}]}]}
- {text: "the green one", why: "no key when not negated", s: [{type: statement, fragment: nominal, subject: [{det: the, noun: one, negative: null}]}]}
- {text: "Point at bottle_2", why: "the imperative reparse keeps the id whole too", s: [{type: imperative, verbs: [{verb: point, indirect: [{prep: at, groups: [{noun: bottle_2, proper: true}]}]}]}]}

# 10. copula questions about classes: spaCy reads "cats animals" as one compound noun, leaving no predicate
- {text: "Are cats animals?", why: "spaCy: cats/compound of animals/attr", s: [{type: yes_no_question, subject: [{det: null, noun: cat, proper: false, quantifier: all}], verbs: [{verb: be, direct_objects: [{noun: animal, quantifier: all, complements: []}]}]}]}
- {text: "are bananas fruits?", s: [{type: yes_no_question, subject: [{noun: banana, quantifier: all}], verbs: [{verb: be, direct_objects: [{noun: fruit, quantifier: all}]}]}]}
- {text: "Are teacups tableware?", s: [{type: yes_no_question, subject: [{noun: teacup, quantifier: all}], verbs: [{verb: be, direct_objects: [{noun: tableware, adjectives: []}]}]}]}
- {text: "Are the cats animals?", s: [{type: yes_no_question, subject: [{det: the, noun: cat, quantifier: all}], verbs: [{verb: be, direct_objects: [{noun: animal}]}]}]}
- {text: "Is the mug tableware?", s: [{type: yes_no_question, subject: [{det: the, noun: mug}], verbs: [{verb: be, direct_objects: [{noun: tableware}]}]}]}
- {text: "Are coffee cups tableware?", why: "the compound before the subject stays", s: [{type: yes_no_question, subject: [{noun: coffee cup, quantifier: all}], verbs: [{verb: be, direct_objects: [{noun: tableware}]}]}]}
- {text: "are cats animals", why: "no question mark", s: [{type: yes_no_question, subject: [{noun: cat}], verbs: [{verb: be, direct_objects: [{noun: animal}]}]}]}
- {text: "Are sports cars fast?", why: "a compound subject with its own predicate stays whole", s: [{type: yes_no_question, subject: [{noun: sports car}]}]}

# 11. a predicate tagged JJ that English knows only as a noun is a noun
- {text: "Mugs are tableware.", why: "spaCy: tableware/JJ/acomp", s: [{type: statement, subject: [{noun: mug, quantifier: all}], verbs: [{verb: be, direct_objects: [{det: null, noun: tableware, adjectives: []}]}]}]}
- {text: "Forks are cutlery.", s: [{type: statement, subject: [{noun: fork, quantifier: all}], verbs: [{verb: be, direct_objects: [{noun: cutlery, adjectives: []}]}]}]}
- {text: "It is okay.", why: "a word English also knows as an adjective stays one", s: [{type: statement, verbs: [{verb: be, direct_objects: [{noun: null, adjectives: [[okay, []]]}]}]}]}

# 12. one-word fragments: with a final stop the tagger makes any capitalised word a name
- {text: "Juice please.", why: "'please' is dropped; spaCy: Juice./NNP", s: [{type: statement, fragment: nominal, subject: [{det: null, noun: juice, proper: false}]}]}
- {text: "Juice.", s: [{type: statement, fragment: nominal, subject: [{noun: juice, proper: false}]}]}
- {text: "water please", s: [{type: statement, fragment: nominal, subject: [{noun: water, proper: false}]}]}
- {text: "the juice please", s: [{type: statement, fragment: nominal, subject: [{det: the, noun: juice, proper: false}]}]}
- {text: "juice pls", s: [{type: statement, fragment: nominal, subject: [{noun: juice, proper: false}]}]}
- {text: "Coffee!", s: [{type: statement, fragment: nominal, subject: [{noun: coffee, proper: false}]}]}
- {text: "Tom.", why: "a name stays a name", s: [{type: statement, fragment: nominal, subject: [{noun: Tom, proper: true}]}]}

# 13. progressive questions: the subject read as a compound of the "-ing" word, or the "-ing" word as a noun
- {text: "What is Tom pointing at?", why: "spaCy: Tom/compound of pointing", s: [{type: w_question, aim: thing, subject: [{noun: Tom, proper: true}], verbs: [{verb: point, tense: present progressive, direct_objects: [], indirect: [{prep: at, groups: []}]}]}]}
- {text: "What is the robot pointing at?", why: "spaCy: pointing/NN/nsubj", s: [{type: w_question, aim: thing, subject: [{det: the, noun: robot}], verbs: [{verb: point, tense: present progressive, direct_objects: [], indirect: [{prep: at, groups: []}]}]}]}
- {text: "What is Tom holding?", why: "spaCy: is/ROOT, holding/nsubj", s: [{type: w_question, aim: thing, subject: [{noun: Tom, proper: true}], verbs: [{verb: hold, tense: present progressive, direct_objects: [], indirect: []}]}]}
- {text: "Is Tom pointing at the box?", s: [{type: yes_no_question, subject: [{noun: Tom, proper: true}], verbs: [{verb: point, tense: present progressive, indirect: [{prep: at, groups: ["the box"]}]}]}]}
- {text: "Is the robot holding the cup?", why: "spaCy: holding/acl of robot", s: [{type: yes_no_question, subject: [{det: the, noun: robot, relatives: []}], verbs: [{verb: hold, tense: present progressive, direct_objects: ["the cup"]}]}]}
- {text: "What are the robots holding?", s: [{type: w_question, aim: thing, subject: [{det: the, noun: robot, relatives: [], quantifier: all}], verbs: [{verb: hold, tense: present progressive, direct_objects: []}]}]}
- {text: "Which box is Tom pointing at?", why: "'which' stays the determiner of its group, in its slot", s: [{type: w_question, aim: choice, subject: ["Tom"], verbs: [{verb: point, indirect: [{prep: at, groups: [{det: which, noun: box}]}]}]}]}
- {text: "Is the building tall?", why: "a copula with its own predicate", s: [{type: yes_no_question, subject: ["the building"], verbs: [{verb: be, direct_objects: ["tall"]}]}]}
- {text: "Where is the office building?", why: "an -ing noun without verb-like complement stays a noun", s: [{type: w_question, aim: place, subject: [{det: the, noun: office building}], verbs: [{verb: be}]}]}

# 14. a stranded preposition after the subject of "be" is the asked slot, whatever its meaning
- {text: "What is the book about?", why: "'about' was a reduced relative of the book", s: [{type: w_question, aim: thing, subject: [{det: the, noun: book, relatives: []}], verbs: [{verb: be, direct_objects: [], indirect: [{prep: about, groups: []}]}]}]}
- {text: "Who is the letter from?", s: [{type: w_question, aim: person, subject: [{det: the, noun: letter, relatives: []}], verbs: [{verb: be, indirect: [{prep: from, groups: []}]}]}]}
- {text: "What is the toolbox on?", why: "the spatial case, for consistency", s: [{type: w_question, aim: thing, subject: [{det: the, noun: toolbox, relatives: []}], verbs: [{verb: be, indirect: [{prep: on, groups: []}]}]}]}

# 15. "give me the 🍌" gave the noun "the": an emoji right after an article is kept as the noun typed (so the
#     pipeline can say it does not know it); other emoji are dropped; an article is never a noun
- {text: "give me the 🍌", pre: "give me the 🍌", s: [{type: imperative, verbs: [{verb: give, direct_objects: [{det: the, noun: "🍌", pronoun: false, adjectives: []}], indirect: [{prep: null, groups: ["me"]}]}]}]}
- {text: "give me a 🍌", s: [{type: imperative, verbs: [{verb: give, direct_objects: [{det: a, noun: "🍌", quantifier: some}]}]}]}
- {text: "put the 🍌🍌 on the table", pre: "put the 🍌 on the table", s: [{type: imperative, verbs: [{verb: put, direct_objects: [{det: the, noun: "🍌"}], indirect: [{prep: on, groups: ["the table"]}]}]}]}
- {text: "give me the bottle 😀", pre: "give me the bottle", s: [{type: imperative, verbs: [{verb: give, direct_objects: ["the bottle"]}]}]}
- {text: "give me the", why: "an article left alone: a group without noun", s: [{type: imperative, verbs: [{verb: give, direct_objects: [{det: the, noun: null, pronoun: false, adjectives: []}], indirect: [{prep: null, groups: ["me"]}]}]}]}
- {text: "give me this", why: "a demonstrative stays a pronoun", s: [{type: imperative, verbs: [{verb: give, direct_objects: [{noun: this, pronoun: true}]}]}]}

# 16. the extra NG key `text`: the group's words as typed, so that names can be looked up as typed
- {text: "where is lord of the robots?", why: "a lower-case title: the noun of the complement is the lemma 'robot'", s: [{type: w_question, aim: place, subject: [{noun: lord, text: lord of the robots, complements: [{det: the, noun: robot, text: the robots}]}]}]}
- {text: "Lord of the Robots", s: [{type: statement, fragment: nominal, subject: [{noun: Lord of the Robots, text: Lord of the Robots}]}]}
- {text: "give me the bottle on the table and the red cup, Jido", why: "coordinated groups have their own text", s: [{type: imperative, vocative: {noun: Jido, text: Jido}, verbs: [{verb: give, direct_objects: [{noun: bottle, text: the bottle on the table}, {noun: cup, text: the red cup}], indirect: [{prep: null, groups: [{noun: me, text: me}]}]}]}]}
- {text: "put the cup on the table", why: "a complement of the verb is not in the group's text", s: [{type: imperative, verbs: [{verb: put, direct_objects: [{noun: cup, text: the cup}], indirect: [{prep: on, groups: [{text: the table}]}]}]}]}
- {text: "the bottle that I bought", s: [{type: statement, fragment: nominal, subject: [{noun: bottle, text: the bottle that I bought}]}]}
- {text: "not the purple one", s: [{type: statement, fragment: nominal, subject: [{noun: one, text: the purple one, negative: true}]}]}
