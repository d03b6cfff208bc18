# One or more cases per construction of issue 4.

# --- statements with be / have, action verbs
- {text: "The bottle is red.", s: [{type: statement, subject: ["the bottle"], verbs: [{verb: be, tense: present simple, direct_objects: [{noun: null, adjectives: [[red, []]]}]}]}]}
- {text: "The bottle is very big.", s: [{type: statement, verbs: [{verb: be, direct_objects: [{adjectives: [[big, [very]]]}]}]}]}
- {text: "This is a bottle.", s: [{type: statement, subject: [{noun: this, pronoun: true}], verbs: [{verb: be, direct_objects: [{det: a, noun: bottle, quantifier: some}]}]}]}
- {text: "That is my cup.", s: [{type: statement, subject: [{noun: that, pronoun: true}], verbs: [{verb: be, direct_objects: [{det: my, noun: cup}]}]}]}
- {text: "I have a cat.", s: [{type: statement, subject: ["I"], verbs: [{verb: have, direct_objects: [{det: a, noun: cat, quantifier: some}]}]}]}
- {text: "Tom has two bottles.", s: [{type: statement, subject: [{noun: Tom, proper: true}], verbs: [{verb: have, direct_objects: [{det: two, noun: bottle, quantifier: digit, number: 2}]}]}]}
- {text: "The cup is on the table.", s: [{type: statement, subject: ["the cup"], verbs: [{verb: be, indirect: [{prep: on, groups: ["the table"]}]}]}]}
- {text: "The keys are in the drawer.", s: [{type: statement, subject: [{det: the, noun: key}], verbs: [{verb: be, indirect: [{prep: in, groups: ["the drawer"]}]}]}]}
- {text: "I see the bottle.", s: [{type: statement, subject: ["I"], verbs: [{verb: see, direct_objects: ["the bottle"]}]}]}
- {text: "The robot takes the cup.", s: [{type: statement, subject: ["the robot"], verbs: [{verb: take, tense: present simple, direct_objects: ["the cup"]}]}]}
- {text: "Cats are animals.", s: [{type: statement, subject: [{det: null, noun: cat, quantifier: all}], verbs: [{verb: be, direct_objects: [{noun: animal, quantifier: all}]}]}]}
- {text: "The sky is blue and the grass is green.", s: [{type: statement, subject: ["the sky"], verbs: [{verb: be, direct_objects: ["blue"]}]}, {type: statement, conjunction: and, subject: ["the grass"]}]}
- {text: "Mugs are tableware.", s: [{type: statement, subject: [{noun: mug, quantifier: all}], verbs: [{verb: be}]}]}

# --- there is
- {text: "There is a bottle on the table.", s: [{type: statement, subject: [{det: a, noun: bottle, relatives: []}], verbs: [{verb: be, indirect: [{prep: on, groups: ["the table"]}]}]}]}
- {text: "There are three cups in the kitchen.", s: [{type: statement, subject: [{noun: cup, number: 3, quantifier: digit}], verbs: [{verb: be, indirect: [{prep: in, groups: ["the kitchen"]}]}]}]}
- {text: "Is there a bottle on the table?", s: [{type: yes_no_question, subject: ["a bottle"], verbs: [{verb: be, indirect: [{prep: on}]}]}]}
- {text: "There is no milk.", s: [{type: statement, subject: [{det: no, noun: milk, quantifier: none}], verbs: [{verb: be}]}]}

# --- negation
- {text: "The bottle is not red.", s: [{type: statement, verbs: [{verb: be, negative: true, direct_objects: ["red"]}]}]}
- {text: "I do not like tea.", s: [{type: statement, subject: ["I"], verbs: [{verb: like, negative: true, direct_objects: ["tea"]}]}]}
- {text: "I don't see the box.", s: [{type: statement, verbs: [{verb: see, negative: true, direct_objects: ["the box"]}]}]}
- {text: "It isn't on the table.", s: [{type: statement, verbs: [{verb: be, negative: true, indirect: [{prep: on}]}]}]}
- {text: "Tom never drinks coffee.", s: [{type: statement, verbs: [{verb: drink, negative: true, direct_objects: ["coffee"]}]}]}
- {text: "You can't take it.", s: [{type: statement, verbs: [{verb: take, negative: true, modal: can}]}]}

# --- tenses and modals
- {text: "I gave the cup to Tom.", s: [{type: statement, verbs: [{verb: give, tense: past simple, direct_objects: ["the cup"], indirect: [{prep: to, groups: [{noun: Tom, proper: true}]}]}]}]}
- {text: "I am taking the bottle.", s: [{type: statement, verbs: [{verb: take, tense: present progressive}]}]}
- {text: "I was reading a book.", s: [{type: statement, verbs: [{verb: read, tense: past progressive, direct_objects: ["a book"]}]}]}
- {text: "I have eaten the apple.", s: [{type: statement, verbs: [{verb: eat, tense: present perfect}]}]}
- {text: "She had left the room.", s: [{type: statement, verbs: [{verb: leave, tense: past perfect}]}]}
- {text: "I will play football.", s: [{type: statement, verbs: [{verb: play, tense: future simple, modal: null, direct_objects: ["football"]}]}]}
- {text: "I'll play tomorrow.", pre: "I will play tomorrow.", s: [{type: statement, verbs: [{verb: play, tense: future simple, adverbs: [tomorrow]}]}]}
- {text: "I will be waiting here.", s: [{type: statement, verbs: [{verb: wait, tense: future progressive, adverbs: [here]}]}]}
- {text: "I would like a coffee.", s: [{type: statement, verbs: [{verb: like, tense: conditional, direct_objects: ["a coffee"]}]}]}
- {text: "I am going to take the cup.", s: [{type: statement, subject: ["I"], verbs: [{verb: take, tense: future simple, direct_objects: ["the cup"]}]}]}
- {text: "You must clean the table.", s: [{type: statement, verbs: [{verb: clean, modal: must, direct_objects: ["the table"]}]}]}
- {text: "You should go home.", s: [{type: statement, verbs: [{verb: go, modal: should}]}]}
- {text: "It might rain.", s: [{type: statement, verbs: [{verb: rain, modal: might}]}]}
- {text: "You may leave now.", s: [{type: statement, verbs: [{verb: leave, modal: may, adverbs: [now]}]}]}
- {text: "I could help you.", s: [{type: statement, verbs: [{verb: help, modal: could, direct_objects: ["you"]}]}]}
- {text: "He's been there.", pre: "He has been there.", s: [{type: statement, verbs: [{verb: be, tense: present perfect}]}]}
- {text: "It's red.", pre: "It is red.", s: [{type: statement, subject: ["it"], verbs: [{verb: be, direct_objects: ["red"]}]}]}
- {text: "We're in the kitchen.", pre: "We are in the kitchen.", s: [{type: statement, subject: ["we"], verbs: [{verb: be, indirect: [{prep: in}]}]}]}

# --- passives
- {text: "The bottle was taken by Tom.", s: [{type: statement, subject: ["the bottle"], verbs: [{verb: take, passive: true, tense: past simple, indirect: [{prep: by, groups: ["Tom"]}]}]}]}
- {text: "The cup is washed every day.", s: [{type: statement, verbs: [{verb: wash, passive: true, tense: present simple}]}]}
- {text: "The door has been opened.", s: [{type: statement, verbs: [{verb: open, passive: true, tense: present perfect}]}]}

# --- imperatives
- {text: "Give me the bottle.", s: [{type: imperative, subject: [], verbs: [{verb: give, tense: imperative, direct_objects: ["the bottle"], indirect: [{prep: null, groups: [{noun: me, pronoun: true}]}]}]}]}
- {text: "Please give me the bottle.", s: [{type: imperative, verbs: [{verb: give, adverbs: [], direct_objects: ["the bottle"], indirect: [{prep: null}]}]}]}
- {text: "Give the bottle to me.", s: [{type: imperative, verbs: [{verb: give, direct_objects: ["the bottle"], indirect: [{prep: to, groups: ["me"]}]}]}]}
- {text: "Don't quickly give me the cup.", s: [{type: imperative, verbs: [{verb: give, negative: true, tense: imperative, adverbs: [quickly], direct_objects: ["the cup"], indirect: [{prep: null, groups: ["me"]}]}]}]}
- {text: "Do not touch the box.", s: [{type: imperative, verbs: [{verb: touch, negative: true, direct_objects: ["the box"]}]}]}
- {text: "Put the cup on the table.", s: [{type: imperative, verbs: [{verb: put, direct_objects: [{noun: cup, relatives: []}], indirect: [{prep: on, groups: ["the table"]}]}]}]}
- {text: "Place the bottle on the shelf.", s: [{type: imperative, verbs: [{verb: place, direct_objects: [{noun: bottle, relatives: []}], indirect: [{prep: on, groups: ["the shelf"]}]}]}]}
- {text: "Take the cup.", s: [{type: imperative, verbs: [{verb: take, direct_objects: ["the cup"]}]}]}
- {text: "Bring me the book.", s: [{type: imperative, verbs: [{verb: bring, direct_objects: ["the book"], indirect: [{prep: null, groups: ["me"]}]}]}]}
- {text: "Show me the red box.", s: [{type: imperative, verbs: [{verb: show, direct_objects: [{det: the, noun: box, adjectives: [[red, []]], proper: false}], indirect: [{prep: null}]}]}]}
- {text: "Pass me the salt.", s: [{type: imperative, verbs: [{verb: pass, direct_objects: ["the salt"], indirect: [{prep: null, groups: ["me"]}]}]}]}
- {text: "Hand me the bottle.", s: [{type: imperative, verbs: [{verb: hand, direct_objects: ["the bottle"], indirect: [{prep: null, groups: ["me"]}]}]}]}
- {text: "Move the box to the kitchen.", s: [{type: imperative, verbs: [{verb: move, direct_objects: ["the box"], indirect: [{prep: to, groups: ["the kitchen"]}]}]}]}
- {text: "Pick up the bottle.", why: "a phrasal verb keeps its particle (parse format, issue 11)", s: [{type: imperative, verbs: [{verb: pick up, adverbs: [], direct_objects: ["the bottle"]}]}]}
- {text: "Point at the box.", why: "tagged NN by spaCy: reparsed", s: [{type: imperative, verbs: [{verb: point, tense: imperative, indirect: [{prep: at, groups: ["the box"]}]}]}]}
- {text: "Turn left.", why: "tagged NN/VBD by spaCy: reparsed", s: [{type: imperative, verbs: [{verb: turn, adverbs: [left]}]}]}
- {text: "Clean the table.", why: "tagged JJ by spaCy: reparsed", s: [{type: imperative, verbs: [{verb: clean, direct_objects: ["the table"]}]}]}
- {text: "Fetch the remote.", s: [{type: imperative, verbs: [{verb: fetch, direct_objects: [{det: the}]}]}]}
- {text: "Stop", s: [{type: imperative, verbs: [{verb: stop}]}]}
- {text: "Wait here.", s: [{type: imperative, verbs: [{verb: wait, adverbs: [here]}]}]}
- {text: "Open the door slowly.", s: [{type: imperative, verbs: [{verb: open, direct_objects: ["the door"], adverbs: [slowly]}]}]}
- {text: "Hide the box behind the table.", s: [{type: imperative, verbs: [{verb: hide, direct_objects: ["the box"], indirect: [{prep: behind, groups: ["the table"]}]}]}]}
- {text: "Get the bottle.", s: [{type: imperative, verbs: [{verb: get, direct_objects: ["the bottle"]}]}]}
- {text: "Drop it.", s: [{type: imperative, verbs: [{verb: drop, direct_objects: ["it"]}]}]}
- {text: "Let us go.", pre: "Let us go.", s: [{type: imperative, verbs: [{verb: let, direct_objects: ["us"], secondary: [{verb: go}]}]}]}
- {text: "Let's go to the kitchen.", pre: "Let us go to the kitchen.", s: [{type: imperative, verbs: [{verb: let, secondary: [{verb: go, indirect: [{prep: to}]}]}]}]}

# --- vocatives
- {text: "Jido, give me the bottle.", why: "spaCy reads Jido as the subject", s: [{type: imperative, vocative: {noun: Jido, proper: true}, subject: [], verbs: [{verb: give, indirect: [{prep: null, groups: ["me"]}]}]}]}
- {text: "Jido, point at the box.", s: [{type: imperative, vocative: {noun: Jido}, verbs: [{verb: point, indirect: [{prep: at}]}]}]}
- {text: "Patrick and you, give me the bottle.", s: [{type: imperative, vocative: {noun: Patrick, proper: true}, subject: ["Patrick", {noun: you, conjunction: and}], verbs: [{verb: give}]}]}
- {text: "Give me the bottle, Jido.", s: [{type: imperative, vocative: {noun: Jido}, verbs: [{verb: give, direct_objects: ["the bottle"]}]}]}
- {text: "Robot, what is on the table?", s: [{type: w_question, aim: thing, vocative: {noun: robot}, subject: [], verbs: [{verb: be, indirect: [{prep: on}]}]}]}
- {text: "PR2, can you see me?", s: [{type: yes_no_question, vocative: {noun: PR2}, subject: ["you"], verbs: [{verb: see, modal: can, direct_objects: ["me"]}]}]}
- {text: "Hello Jido", s: [{type: greeting, vocative: {noun: Jido, proper: true}}]}
- {text: "Thank you Jido", s: [{type: gratitude, vocative: {noun: Jido}}]}
- {text: "Tom is in the kitchen.", why: "a name followed by a verb is a subject, not a vocative", s: [{type: statement, vocative: null, subject: [{noun: Tom}], verbs: [{verb: be}]}]}

# --- yes/no questions
- {text: "Is the bottle red?", s: [{type: yes_no_question, subject: ["the bottle"], verbs: [{verb: be, direct_objects: ["red"]}]}]}
- {text: "Can you see the box?", s: [{type: yes_no_question, subject: ["you"], verbs: [{verb: see, modal: can, direct_objects: ["the box"]}]}]}
- {text: "Do you like tea?", s: [{type: yes_no_question, verbs: [{verb: like, tense: present simple, direct_objects: ["tea"]}]}]}
- {text: "Did Tom take the cup?", s: [{type: yes_no_question, subject: ["Tom"], verbs: [{verb: take, tense: past simple}]}]}
- {text: "Are you ready?", s: [{type: yes_no_question, subject: ["you"], verbs: [{verb: be, direct_objects: ["ready"]}]}]}
- {text: "Have you seen my keys?", s: [{type: yes_no_question, verbs: [{verb: see, tense: present perfect, direct_objects: [{det: my, noun: key}]}]}]}
- {text: "Will you help me?", s: [{type: yes_no_question, verbs: [{verb: help, tense: future simple}]}]}
- {text: "Could you give me the cup?", s: [{type: yes_no_question, verbs: [{verb: give, modal: could, direct_objects: ["the cup"], indirect: [{prep: null}]}]}]}
- {text: "you can see it?", why: "question without inversion", s: [{type: yes_no_question, subject: ["you"], verbs: [{verb: see, modal: can, direct_objects: ["it"]}]}]}
- {text: "Isn't it red?", s: [{type: yes_no_question, verbs: [{verb: be, negative: true}]}]}

# --- w-questions and aims
- {text: "What do you see?", s: [{type: w_question, aim: thing, subject: ["you"], verbs: [{verb: see, direct_objects: []}]}]}
- {text: "Who is the man?", s: [{type: w_question, aim: person, subject: ["the man"], verbs: [{verb: be}]}]}
- {text: "Who took the cup?", s: [{type: w_question, aim: person, subject: [], verbs: [{verb: take, direct_objects: ["the cup"]}]}]}
- {text: "Whom did you see?", s: [{type: w_question, aim: person, subject: ["you"]}]}
- {text: "Whose car is red?", s: [{type: w_question, aim: owner, subject: [{det: whose, noun: car}], verbs: [{verb: be}]}]}
- {text: "Where is the bottle?", s: [{type: w_question, aim: place, subject: ["the bottle"], verbs: [{verb: be}]}]}
- {text: "Where did you put the keys?", s: [{type: w_question, aim: place, subject: ["you"], verbs: [{verb: put, tense: past simple, adverbs: []}]}]}
- {text: "When is the meeting?", s: [{type: w_question, aim: time, subject: ["the meeting"]}]}
- {text: "Why is the box open?", s: [{type: w_question, aim: reason, subject: ["the box"]}]}
- {text: "How do you open the door?", s: [{type: w_question, aim: manner, verbs: [{verb: open, direct_objects: ["the door"]}]}]}
- {text: "How many bottles are on the table?", s: [{type: w_question, aim: quantity, subject: [{noun: bottle, det: null}], verbs: [{verb: be, indirect: [{prep: on}]}]}]}
- {text: "How much water is in the glass?", s: [{type: w_question, aim: quantity, subject: [{noun: water}]}]}
- {text: "How long is the table?", s: [{type: w_question, aim: duration, subject: ["the table"]}]}
- {text: "How far is the kitchen?", s: [{type: w_question, aim: distance, subject: ["the kitchen"]}]}
- {text: "How often do you clean the table?", s: [{type: w_question, aim: frequency, verbs: [{verb: clean, adverbs: []}]}]}
- {text: "How old are you?", s: [{type: w_question, aim: age, subject: ["you"]}]}
- {text: "What colour is the bottle?", s: [{type: w_question, aim: color, subject: ["the bottle"], verbs: [{verb: be, direct_objects: []}]}]}
- {text: "What color is the cup?", s: [{type: w_question, aim: color, subject: ["the cup"]}]}
- {text: "What size is the box?", s: [{type: w_question, aim: size, subject: ["the box"]}]}
- {text: "What kind of object is the bottle?", s: [{type: w_question, aim: classification, subject: ["the bottle"]}]}
- {text: "What type of drink is this?", s: [{type: w_question, aim: classification, subject: ["this"]}]}
- {text: "Which one is yours?", s: [{type: w_question, aim: choice}]}
- {text: "Which box is red?", s: [{type: w_question, aim: choice, subject: [{det: which, noun: box}], verbs: [{verb: be, direct_objects: ["red"]}]}]}
- {text: "What is in the box?", s: [{type: w_question, aim: thing, subject: [], verbs: [{verb: be, indirect: [{prep: in, groups: ["the box"]}]}]}]}
- {text: "what are you doing", s: [{type: w_question, aim: thing, subject: ["you"], verbs: [{verb: do, tense: present progressive}]}]}

# --- datives, indirect complements, multi-word prepositions
- {text: "Put the bottle next to the box.", s: [{type: imperative, verbs: [{verb: put, indirect: [{prep: next to, groups: ["the box"]}]}]}]}
- {text: "Put the bottle in front of the box.", s: [{type: imperative, verbs: [{verb: put, direct_objects: ["the bottle"], indirect: [{prep: in front of, groups: ["the box"]}]}]}]}
- {text: "Put the cup on the left of the plate.", s: [{type: imperative, verbs: [{verb: put, indirect: [{prep: on the left of, groups: ["the plate"]}]}]}]}
- {text: "Put it on top of the box.", s: [{type: imperative, verbs: [{verb: put, direct_objects: ["it"], indirect: [{prep: on top of, groups: ["the box"]}]}]}]}
- {text: "Place the glass to the right of the bottle.", s: [{type: imperative, verbs: [{verb: place, indirect: [{prep: to the right of, groups: ["the bottle"]}]}]}]}
- {text: "The box is in front of the table.", s: [{type: statement, verbs: [{verb: be, indirect: [{prep: in front of, groups: ["the table"]}]}]}]}
- {text: "The cup is next to the bottle.", s: [{type: statement, verbs: [{verb: be, indirect: [{prep: next to, groups: ["the bottle"]}]}]}]}
- {text: "The lamp is close to the sofa.", s: [{type: statement, verbs: [{verb: be, indirect: [{prep: close to, groups: ["the sofa"]}]}]}]}
- {text: "Give Tom the cup.", s: [{type: imperative, verbs: [{verb: give, direct_objects: ["the cup"], indirect: [{prep: null, groups: ["Tom"]}]}]}]}
- {text: "Show the box to Tom.", s: [{type: imperative, verbs: [{verb: show, direct_objects: ["the box"], indirect: [{prep: to, groups: ["Tom"]}]}]}]}
- {text: "Give me the bottle on the table.", why: "a location after the object of give describes the object", s: [{type: imperative, verbs: [{verb: give, indirect: [{prep: null, groups: ["me"]}], direct_objects: [{det: the, noun: bottle, relatives: [{verbs: [{verb: be, indirect: [{prep: on, groups: ["the table"]}]}]}]}]}]}]}
- {text: "Give me this bowl.", s: [{type: imperative, verbs: [{verb: give, direct_objects: [{det: this, noun: bowl}], indirect: [{prep: null, groups: ["me"]}]}]}]}

# --- secondary verbs
- {text: "I want you to give me the bottle.", s: [{type: statement, subject: ["I"], verbs: [{verb: want, direct_objects: ["you"], secondary: [{verb: give, tense: infinitive, direct_objects: ["the bottle"], indirect: [{prep: null, groups: ["me"]}]}]}]}]}
- {text: "I want to go.", s: [{type: statement, verbs: [{verb: want, direct_objects: [], secondary: [{verb: go}]}]}]}
- {text: "Let the man go.", s: [{type: imperative, verbs: [{verb: let, direct_objects: ["the man"], secondary: [{verb: go}]}]}]}
- {text: "Help me carry the box.", s: [{type: imperative, verbs: [{verb: help, direct_objects: ["me"], secondary: [{verb: carry, direct_objects: ["the box"]}]}]}]}
- {text: "I'd like you to clean the table.", s: [{type: statement, verbs: [{verb: like, tense: conditional, direct_objects: ["you"], secondary: [{verb: clean, direct_objects: ["the table"]}]}]}]}
- {text: "Try to find the keys.", s: [{type: imperative, verbs: [{verb: try, secondary: [{verb: find, direct_objects: [{det: the, noun: key}]}]}]}]}

# --- subordinates
- {text: "I think that the bottle is red.", s: [{type: statement, verbs: [{verb: think, subordinates: [{conjunction: that, subject: ["the bottle"], verbs: [{verb: be}]}]}]}]}
- {text: "Tell me where the bottle is.", s: [{type: imperative, verbs: [{verb: tell, indirect: [{prep: null, groups: ["me"]}], subordinates: [{conjunction: where, subject: ["the bottle"], verbs: [{verb: be}]}]}]}]}
- {text: "Tell me what you see.", s: [{type: imperative, verbs: [{verb: tell, subordinates: [{conjunction: what, subject: ["you"], verbs: [{verb: see, direct_objects: []}]}]}]}]}
- {text: "If you do your job, I will give you a cookie.", s: [{type: statement, subject: ["I"], verbs: [{verb: give, tense: future simple, subordinates: [{conjunction: if, subject: ["you"], verbs: [{verb: do, direct_objects: ["your job"]}]}]}]}]}
- {text: "Give me the cup when you see it.", s: [{type: imperative, verbs: [{verb: give, subordinates: [{conjunction: when, subject: ["you"], verbs: [{verb: see}]}]}]}]}
- {text: "I left because I was tired.", s: [{type: statement, verbs: [{verb: leave, tense: past simple, subordinates: [{conjunction: because, verbs: [{verb: be, tense: past simple}]}]}]}]}
- {text: "Wait while I clean the table.", s: [{type: imperative, verbs: [{verb: wait, subordinates: [{conjunction: while, subject: ["I"], verbs: [{verb: clean}]}]}]}]}
- {text: "Do you know if the door is open?", s: [{type: yes_no_question, verbs: [{verb: know, subordinates: [{conjunction: if, subject: ["the door"]}]}]}]}
- {text: "I know you are here.", s: [{type: statement, verbs: [{verb: know, subordinates: [{subject: ["you"], verbs: [{verb: be, adverbs: [here]}]}]}]}]}

# --- relative clauses
- {text: "The bottle that I bought is red.", s: [{type: statement, subject: [{noun: bottle, relatives: [{conjunction: that, subject: ["I"], verbs: [{verb: buy, tense: past simple, direct_objects: []}]}]}], verbs: [{verb: be, direct_objects: ["red"]}]}]}
- {text: "Give me the bottle that is on the table.", s: [{type: imperative, verbs: [{verb: give, direct_objects: [{noun: bottle, relatives: [{conjunction: that, subject: [], verbs: [{verb: be, indirect: [{prep: on, groups: ["the table"]}]}]}]}]}]}]}
- {text: "The man who is in the kitchen is Tom.", s: [{type: statement, subject: [{noun: man, relatives: [{conjunction: who, verbs: [{verb: be, indirect: [{prep: in}]}]}]}], verbs: [{verb: be, direct_objects: ["Tom"]}]}]}
- {text: "The box which is under the table is empty.", s: [{type: statement, subject: [{noun: box, relatives: [{conjunction: which}]}], verbs: [{verb: be, direct_objects: ["empty"]}]}]}
- {text: "The man whose car is red is here.", s: [{type: statement, subject: [{noun: man, relatives: [{conjunction: whose}]}]}]}
- {text: "The room where I sleep is small.", s: [{type: statement, subject: [{noun: room, relatives: [{conjunction: where, subject: ["I"], verbs: [{verb: sleep}]}]}], verbs: [{verb: be, direct_objects: ["small"]}]}]}
- {text: "The bottle on the table is red.", why: "reduced relative", s: [{type: statement, subject: [{det: the, noun: bottle, relatives: [{conjunction: null, verbs: [{verb: be, indirect: [{prep: on, groups: ["the table"]}]}]}]}], verbs: [{verb: be, direct_objects: ["red"]}]}]}
- {text: "The book I read was good.", s: [{type: statement, subject: [{noun: book, relatives: [{subject: ["I"], verbs: [{verb: read}]}]}], verbs: [{verb: be, tense: past simple}]}]}
- {text: "The cup next to the bottle is mine.", s: [{type: statement, subject: [{noun: cup, relatives: [{verbs: [{verb: be, indirect: [{prep: next to, groups: ["the bottle"]}]}]}]}]}]}

# --- coordination
- {text: "Give me the bottle and the cup.", s: [{type: imperative, verbs: [{verb: give, direct_objects: ["the bottle", {det: the, noun: cup, conjunction: and}]}]}]}
- {text: "Give me the bottle or the cup.", s: [{type: imperative, verbs: [{verb: give, direct_objects: ["the bottle", {noun: cup, conjunction: or}]}]}]}
- {text: "Tom and Jerry are here.", s: [{type: statement, subject: [{noun: Tom, proper: true}, {noun: Jerry, conjunction: and}], verbs: [{verb: be, adverbs: [here]}]}]}
- {text: "The big and heavy box is here.", s: [{type: statement, subject: [{noun: box, adjectives: [[big, []], [heavy, []]]}]}]}
- {text: "Take the cup and put it on the table.", s: [{type: imperative, verbs: [{verb: take, direct_objects: ["the cup"]}, {verb: put, conjunction: and, tense: imperative, direct_objects: ["it"], indirect: [{prep: on}]}]}]}
- {text: "I like apples, bananas and oranges.", s: [{type: statement, verbs: [{verb: like, direct_objects: ["apple", "banana", {noun: orange, conjunction: and}]}]}]}
- {text: "The cup is small but heavy.", s: [{type: statement, verbs: [{verb: be, direct_objects: ["small", {adjectives: [[heavy, []]], conjunction: but}]}]}]}

# --- possessives
- {text: "My brother's car is blue.", s: [{type: statement, subject: [{noun: car, complements: [{det: my, noun: brother}]}], verbs: [{verb: be, direct_objects: ["blue"]}]}]}
- {text: "The boys' ball is red.", s: [{type: statement, subject: [{noun: ball, complements: [{det: the, noun: boy}]}]}]}
- {text: "The car of my brother is blue.", s: [{type: statement, subject: [{det: the, noun: car, complements: [{det: my, noun: brother}]}]}]}
- {text: "Tom's cup is empty.", s: [{type: statement, subject: [{noun: cup, complements: [{noun: Tom, proper: true}]}]}]}
- {text: "Give me your cup.", s: [{type: imperative, verbs: [{verb: give, direct_objects: [{det: your, noun: cup}]}]}]}

# --- ordinals, quantities, other/another, one
- {text: "Give me the fourth bottle.", s: [{type: imperative, verbs: [{verb: give, direct_objects: [{det: the, noun: bottle, ordinal: 4, adjectives: []}]}]}]}
- {text: "Take the first cup.", s: [{type: imperative, verbs: [{verb: take, direct_objects: [{noun: cup, ordinal: 1}]}]}]}
- {text: "Give me the twenty second bottle.", pre: "Give me the 22nd bottle.", s: [{type: imperative, verbs: [{verb: give, direct_objects: [{noun: bottle, ordinal: 22}]}]}]}
- {text: "the thirty thousand twenty eighth bottle", pre: "the 30028th bottle", s: [{type: statement, fragment: nominal, subject: [{det: the, noun: bottle, ordinal: 30028}]}]}
- {text: "Give me twenty two bottles.", pre: "Give me 22 bottles.", s: [{type: imperative, verbs: [{verb: give, direct_objects: [{noun: bottle, quantifier: digit, number: 22}]}]}]}
- {text: "Give me three cups.", s: [{type: imperative, verbs: [{verb: give, direct_objects: [{det: three, noun: cup, quantifier: digit, number: 3}]}]}]}
- {text: "Give me some water.", s: [{type: imperative, verbs: [{verb: give, direct_objects: [{det: some, noun: water, quantifier: some}]}]}]}
- {text: "All the bottles are empty.", s: [{type: statement, subject: [{noun: bottle, quantifier: all}]}]}
- {text: "Every cup is clean.", s: [{type: statement, subject: [{det: every, noun: cup, quantifier: all}]}]}
- {text: "Give me the other cup.", s: [{type: imperative, verbs: [{verb: give, direct_objects: [{det: the, noun: cup, adjectives: [[other, []]]}]}]}]}
- {text: "Give me another cup.", s: [{type: imperative, verbs: [{verb: give, direct_objects: [{det: another, noun: cup, adjectives: [[other, []]], quantifier: some}]}]}]}
- {text: "Give me the red one.", s: [{type: imperative, verbs: [{verb: give, direct_objects: [{det: the, noun: one, pronoun: true, adjectives: [[red, []]]}]}]}]}
- {text: "I want the big one.", s: [{type: statement, verbs: [{verb: want, direct_objects: [{noun: one, pronoun: true, adjectives: [[big, []]]}]}]}]}
- {text: "Nothing is on the table.", s: [{type: statement, subject: [{noun: nothing, pronoun: true, quantifier: none}]}]}
- {text: "Something is in the box.", s: [{type: statement, subject: [{noun: something, quantifier: some}]}]}

# --- fragments
- {text: "the green one", s: [{type: statement, fragment: nominal, subject: [{det: the, noun: one, pronoun: true, adjectives: [[green, []]]}], verbs: []}]}
- {text: "on the table", s: [{type: statement, fragment: prepositional, subject: [], verbs: [{verb: be, indirect: [{prep: on, groups: ["the table"]}]}]}]}
- {text: "this box", s: [{type: statement, fragment: nominal, subject: [{det: this, noun: box}]}]}
- {text: "the one on the left", s: [{type: statement, fragment: nominal, subject: [{noun: one, relatives: [{verbs: [{verb: be, indirect: [{prep: on, groups: [{det: the, noun: left}]}]}]}]}]}]}
- {text: "bottle.", s: [{type: statement, fragment: nominal, subject: [{noun: bottle, det: null}]}]}
- {text: "next to the box", s: [{type: statement, fragment: prepositional, verbs: [{verb: be, indirect: [{prep: next to, groups: ["the box"]}]}]}]}
- {text: "in front of the table", s: [{type: statement, fragment: prepositional, verbs: [{indirect: [{prep: in front of, groups: ["the table"]}]}]}]}
- {text: "green", s: [{type: statement, fragment: adjectival, subject: [{noun: null, adjectives: [[green, []]]}]}]}
- {text: "here", s: [{type: statement, fragment: adverbial, verbs: [{verb: be, adverbs: [here]}]}]}
- {text: "the big red box", s: [{type: statement, fragment: nominal, subject: [{noun: box, adjectives: [[big, []], [red, []]]}]}]}
- {text: "the toolbox", s: [{type: statement, fragment: nominal, subject: ["the toolbox"]}]}
- {text: "Tom", s: [{type: statement, fragment: nominal, subject: [{noun: Tom, proper: true}]}]}
- {text: "me", s: [{type: statement, fragment: nominal, subject: [{noun: me, pronoun: true}]}]}
- {text: "the blue one?", s: [{type: yes_no_question, fragment: nominal, subject: [{noun: one, adjectives: [[blue, []]]}]}]}
- {text: "which one?", s: [{type: w_question, aim: choice}]}

# --- social turns
- {text: "hello", s: [{type: greeting}]}
- {text: "Hi!", s: [{type: greeting}]}
- {text: "Good morning", s: [{type: greeting}]}
- {text: "thanks", s: [{type: gratitude}]}
- {text: "Thank you very much!", s: [{type: gratitude}]}
- {text: "ok", s: [{type: agreement}]}
- {text: "Sure.", s: [{type: agreement}]}
- {text: "yes please", s: [{type: agreement}]}
- {text: "No.", s: [{type: disagreement}]}
- {text: "nope", s: [{type: disagreement}]}
- {text: "sorry", s: [{type: apology}]}
- {text: "I'm sorry", s: [{type: apology}]}
- {text: "bye", s: [{type: farewell}]}
- {text: "See you later!", s: [{type: farewell}]}
- {text: "wow", s: [{type: exclamation}]}
- {text: "so", s: [{type: start}]}
- {text: "Well, give me the cup.", why: "a start word stays in its sentence (issue 11)", s: [{type: imperative, verbs: [{verb: give}]}]}
- {text: "Yes, give me the bottle.", s: [{type: agreement}, {type: imperative, verbs: [{verb: give, direct_objects: ["the bottle"]}]}]}
- {text: "No, the other one.", s: [{type: disagreement}, {type: statement, fragment: nominal, subject: [{noun: one, adjectives: [[other, []]]}]}]}
- {text: "Thanks, that is nice.", s: [{type: gratitude}, {type: statement, subject: ["that"], verbs: [{verb: be}]}]}
- {text: "Ok, Jido, give me the bottle", s: [{type: agreement}, {type: imperative, vocative: {noun: Jido}, verbs: [{verb: give}]}]}
- {text: "Give me the bottles.", s: [{type: imperative, verbs: [{verb: give, direct_objects: [{det: the, noun: bottle, quantifier: all}]}]}]}
- {text: "Where are my keys?", s: [{type: w_question, aim: place, subject: [{det: my, noun: key, quantifier: all}]}]}
- {text: "Give me the two bottles.", s: [{type: imperative, verbs: [{verb: give, direct_objects: [{det: the, noun: bottle, quantifier: digit, number: 2}]}]}]}
- {text: "Give me a bottle.", s: [{type: imperative, verbs: [{verb: give, direct_objects: [{det: a, noun: bottle, quantifier: some}]}]}]}
- {text: "Give me the bottle.", s: [{type: imperative, verbs: [{verb: give, direct_objects: [{det: the, noun: bottle, quantifier: one}]}]}]}
- {text: "I like tea but I hate coffee.", why: "spaCy gives two roots", s: [{type: statement, subject: ["I"], verbs: [{verb: like, direct_objects: ["tea"]}]}, {type: statement, conjunction: but, subject: ["I"], verbs: [{verb: hate, direct_objects: ["coffee"]}]}]}
- {text: "I like tea but hate coffee.", why: "spaCy makes 'hate' a conjunct of 'tea'", s: [{type: statement, subject: ["I"], verbs: [{verb: like, direct_objects: ["tea"]}, {verb: hate, conjunction: but, direct_objects: ["coffee"]}]}]}
- {text: "Tom, Jerry and Jido are in the room.", s: [{type: statement, subject: ["Tom", {noun: Jerry, conjunction: and}, {noun: Jido, conjunction: and}], verbs: [{verb: be, indirect: [{prep: in}]}]}]}
- {text: "Put it where I can see it.", s: [{type: imperative, verbs: [{verb: put, subordinates: [{conjunction: where, subject: ["I"], verbs: [{verb: see, modal: can}]}]}]}]}
- {text: "Is it big or small?", s: [{type: yes_no_question, verbs: [{verb: be, direct_objects: ["big", {adjectives: [[small, []]], conjunction: or}]}]}]}
