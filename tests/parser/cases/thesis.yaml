# Every sentence of the thesis chapters 5 and 6 (figures 5.3-5.6, transcripts 6.4, 6.6, 6.9,
# Moving to London, Aperitif Time, Cleaning the Table, Roboscopie), with the structure meant.

# --- chapter 5
- text: "Robi, give me this bowl"
  s: [{type: imperative, vocative: {noun: Robi, proper: true}, subject: [],
       verbs: [{verb: give, tense: imperative, direct_objects: ["this bowl"],
                indirect: [{prep: null, groups: [{noun: me, pronoun: true}]}]}]}]
- text: "remember that I want you to give me my nice blue bottle."
  why: figure 5.3
  s: [{type: imperative, subject: [],
       verbs: [{verb: remember, tense: imperative, direct_objects: [],
                subordinates: [{conjunction: that, subject: [{noun: I, pronoun: true}],
                                verbs: [{verb: want, tense: present simple, direct_objects: [{noun: you, pronoun: true}],
                                         secondary: [{verb: give, direct_objects: [{det: my, noun: bottle, adjectives: [[nice, []], [blue, []]]}],
                                                      indirect: [{prep: null, groups: ["me"]}]}]}]}]}]}]
- text: "The yellow banana is big!"
  why: figure 5.4
  s: [{type: statement, subject: [{det: the, noun: banana, adjectives: [[yellow, []]]}],
       verbs: [{verb: be, tense: present simple, direct_objects: [{noun: null, adjectives: [[big, []]]}]}]}]
- text: "Give me the banana."
  why: figure 5.5
  s: [{type: imperative, verbs: [{verb: give, direct_objects: ["the banana"], indirect: [{prep: null, groups: ["me"]}]}]}]
- text: "The banana is good."
  why: figure 5.6
  s: [{type: statement, subject: ["the banana"], verbs: [{verb: be, direct_objects: ["good"]}]}]
- text: "The yellow one or the green one?"
  s: [{type: yes_no_question, fragment: nominal,
       subject: [{det: the, noun: one, pronoun: true, adjectives: [[yellow, []]]},
                 {det: the, noun: one, adjectives: [[green, []]], conjunction: or}]}]
- text: "The green one."
  s: [{type: statement, fragment: nominal, subject: [{det: the, noun: one, pronoun: true, adjectives: [[green, []]], quantifier: one}], verbs: []}]
- text: "The green banana is good."
  s: [{type: statement, subject: ["the green banana"], verbs: [{verb: be, direct_objects: ["good"]}]}]
- text: "Is it yellow or green?"
  s: [{type: yes_no_question, subject: [{noun: it, pronoun: true}],
       verbs: [{verb: be, direct_objects: [{adjectives: [[yellow, []]]}, {adjectives: [[green, []]], conjunction: or}]}]}]
- text: "give me more information"
  s: [{type: imperative, verbs: [{verb: give, direct_objects: [{det: more, noun: information, quantifier: some}], indirect: [{prep: null}]}]}]
- text: "Learn that this is a banana"
  s: [{type: imperative, verbs: [{verb: learn, subordinates: [{conjunction: that, subject: [{noun: this, pronoun: true}],
                                                              verbs: [{verb: be, direct_objects: [{det: a, noun: banana, quantifier: some}]}]}]}]}]
- text: "Which colour is the bottle?"
  s: [{type: w_question, aim: color, subject: ["the bottle"], verbs: [{verb: be, direct_objects: []}]}]
- text: "What is on the table?"
  s: [{type: w_question, aim: thing, subject: [], verbs: [{verb: be, indirect: [{prep: on, groups: ["the table"]}]}]}]
- text: "give me the banana, I like it."
  s: [{type: imperative, verbs: [{verb: give, direct_objects: ["the banana"], indirect: [{prep: null, groups: ["me"]}]}]},
      {type: statement, subject: ["I"], verbs: [{verb: like, direct_objects: [{noun: it, pronoun: true}]}]}]
- text: "The sight is beautiful"
  s: [{type: statement, subject: ["the sight"], verbs: [{verb: be, direct_objects: [{noun: null, adjectives: [[beautiful, []]]}]}]}]
- text: "Tom is preparing the brownie"
  s: [{type: statement, subject: [{noun: Tom, proper: true}], verbs: [{verb: prepare, tense: present progressive, direct_objects: ["the brownie"]}]}]
- text: "The robot smoothly grasps the bowl, and hands it to the human."
  s: [{type: statement, subject: ["the robot"],
       verbs: [{verb: grasp, adverbs: [smoothly], direct_objects: ["the bowl"]},
               {verb: hand, conjunction: and, direct_objects: ["it"], indirect: [{prep: to, groups: ["the human"]}]}]}]

# --- figure 6.4: Bert
- text: "Initializing... What's next?"
  s: [{type: statement}, {type: w_question, aim: thing, verbs: [{verb: be}]}]
- text: "How is it called?"
  s: [{type: w_question, aim: manner, subject: ["it"], verbs: [{verb: call, passive: true}]}]
- text: "coffee-cup"
  s: [{type: statement, fragment: nominal, subject: [{noun: coffee-cup}]}]
- text: "Did you say coffee-cup?"
  s: [{type: yes_no_question, subject: ["you"], verbs: [{verb: say, tense: past simple, direct_objects: [{noun: coffee-cup}]}]}]
- text: "yes"
  s: [{type: agreement}]
- text: "Ok. Now I know. What kind of object is coffee-cup?"
  s: [{type: agreement},
      {type: statement, subject: ["I"], verbs: [{verb: know, adverbs: [now]}]},
      {type: w_question, aim: classification, subject: [{noun: coffee-cup}], verbs: [{verb: be}]}]
- text: "a cup"
  s: [{type: statement, fragment: nominal, subject: [{det: a, noun: cup, quantifier: some}]}]
- text: "Did you say cup?"
  s: [{type: yes_no_question, verbs: [{verb: say, direct_objects: [{noun: cup}]}]}]
- text: "So coffee cup is a cup. What's next?"
  s: [{type: statement, subject: ["coffee cup"], verbs: [{verb: be, direct_objects: ["a cup"]}]},
      {type: w_question, aim: thing}]

# --- figure 6.6: Rosie
- text: "Servus! The Bavarian robot is up and fit!"
  s: [{type: greeting}, {type: statement, subject: [{det: the, noun: robot}], verbs: [{verb: be}]}]
- text: "What is the name of the WHITE CLUSTER on the TABLE?"
  pre: "What is the name of the white cluster on the table?"
  s: [{type: w_question, aim: name, subject: [{det: the, noun: cluster, adjectives: [[white, []]]}],
       verbs: [{verb: be}]}]
- text: "\"Rosie's mug\""
  s: [{type: statement, fragment: nominal, subject: [{noun: mug, complements: [{noun: Rosie, proper: true}]}]}]
- text: "What kind of object is Rosie's mug?"
  s: [{type: w_question, aim: classification, subject: [{noun: mug, complements: [{noun: Rosie}]}], verbs: [{verb: be}]}]
- text: "Mug"
  s: [{type: statement, fragment: nominal, subject: [{noun: mug, proper: false}]}]
- text: "What is a Mug?"
  s: [{type: w_question, aim: thing, subject: [{det: a}], verbs: [{verb: be}]}]
- text: "Tableware"
  s: [{type: statement, fragment: nominal, subject: [{noun: tableware, proper: false}]}]
- text: "What is the name of the BLACK CLUSTER on the TABLE?"
  s: [{type: w_question, aim: name, subject: ["the black cluster"]}]
- text: "my laptop"
  s: [{type: statement, fragment: nominal, subject: [{det: my, noun: laptop}]}]
- text: "What kind of object is my laptop?"
  s: [{type: w_question, aim: classification, subject: ["my laptop"]}]
- text: "Computer"
  s: [{type: statement, fragment: nominal, subject: [{noun: computer, proper: false}]}]
- text: "What is a Computer?"
  s: [{type: w_question, aim: thing, verbs: [{verb: be}]}]
- text: "Artifact"
  s: [{type: statement, fragment: nominal, subject: [{noun: artifact}]}]
- text: "Do you want me to learn more objects?"
  s: [{type: yes_no_question, subject: ["you"],
       verbs: [{verb: want, direct_objects: ["me"], secondary: [{verb: learn, direct_objects: [{det: more, noun: object}]}]}]}]
- text: "no"
  s: [{type: disagreement}]
- text: "These objects are odd: my laptop"
  s: [{type: statement, subject: [{det: these, noun: object}], verbs: [{verb: be, direct_objects: ["odd"]}]}]

# --- figure 6.9: spy game
- text: "It is a tableware."
  s: [{type: statement, subject: ["it"], verbs: [{verb: be, direct_objects: [{det: a, noun: tableware}]}]}]
- text: "Which type of object is: bottle or cup?"
  s: [{type: w_question, aim: classification}]
- text: "Bottle."
  s: [{type: statement, fragment: nominal, subject: [{noun: bottle, proper: false}]}]
- text: "What color the object is: blue or yellow?"
  s: [{type: w_question, aim: color, subject: ["the object"],
       verbs: [{verb: be, direct_objects: [{adjectives: [[blue, []]]}, {adjectives: [[yellow, []]], conjunction: or}]}]}]
- text: "Blue."
  s: [{type: statement, fragment: adjectival, subject: [{noun: null, adjectives: [[blue, []]]}]}]
- text: "The object is the blue-bottle!"
  s: [{type: statement, subject: ["the object"], verbs: [{verb: be, direct_objects: [{det: the}]}]}]
- text: "Is it green? Is it a machine? Is it on your left?"
  s: [{type: yes_no_question, verbs: [{verb: be, direct_objects: ["green"]}]},
      {type: yes_no_question, verbs: [{verb: be, direct_objects: ["a machine"]}]},
      {type: yes_no_question, subject: ["it"], verbs: [{verb: be, indirect: [{prep: on, groups: [{det: your, noun: left}]}]}]}]

# --- Moving to London
- text: "Jido, can you give me the video tape"
  s: [{type: yes_no_question, vocative: {noun: Jido, proper: true}, subject: [{noun: you, pronoun: true}],
       verbs: [{verb: give, modal: can, tense: present simple, direct_objects: [{det: the, noun: video tape}],
                indirect: [{prep: null, groups: ["me"]}]}]}]
- text: "What's in the box?"
  pre: "What is in the box?"
  s: [{type: w_question, aim: thing, subject: [], verbs: [{verb: be, indirect: [{prep: in, groups: ["the box"]}]}]}]
- text: "Which box, the toolbox or the cardboard box?"
  s: [{type: w_question, aim: choice, subject: [{det: which, noun: box}, "the toolbox", {det: the, noun: cardboard box, conjunction: or}]}]
- text: "This box"
  s: [{type: statement, fragment: nominal, subject: [{det: this, noun: box, quantifier: one}]}]
- text: "And where is the other tape?"
  s: [{type: w_question, aim: place, conjunction: and,
       subject: [{det: the, noun: tape, adjectives: [[other, []]]}], verbs: [{verb: be}]}]
- text: "The other tape is on the table and next to the toolbox."
  s: [{type: statement, subject: ["the other tape"],
       verbs: [{verb: be, indirect: [{prep: on, groups: ["the table"]}, {prep: next to, groups: ["the toolbox"]}]}]}]

# --- Aperitif Time, Cleaning the Table
- text: "Give me the juice"
  s: [{type: imperative, verbs: [{verb: give, direct_objects: ["the juice"], indirect: [{prep: null, groups: ["me"]}]}]}]
- text: "I take the green box and I put it in the trashbin, you take the black video tape and you throw it in the trashbin"
  s: [{type: statement, subject: ["I"], verbs: [{verb: take, direct_objects: ["the green box"]},
                                               {verb: put, conjunction: and, direct_objects: ["it"], indirect: [{prep: in, groups: ["the trashbin"]}]}]},
      {type: statement, subject: ["you"], verbs: [{verb: take, direct_objects: ["the black video tape"]},
                                                 {verb: throw, conjunction: and, indirect: [{prep: in}]}]}]

# --- Roboscopie
- text: "Stop!"
  s: [{type: imperative, subject: [], verbs: [{verb: stop, tense: imperative}]}]
- text: "Look at this phone!"
  s: [{type: imperative, verbs: [{verb: look, indirect: [{prep: at, groups: ["this phone"]}]}]}]
- text: "look at this phone"
  s: [{type: imperative, verbs: [{verb: look, tense: imperative, direct_objects: [], indirect: [{prep: at, groups: [{det: this, noun: phone}]}]}]}]
- text: "Everything is fake"
  s: [{type: statement, subject: [{noun: everything, pronoun: true, quantifier: all}], verbs: [{verb: be, direct_objects: ["fake"]}]}]
- text: "Everything was just an experiment"
  s: [{type: statement, subject: ["everything"], verbs: [{verb: be, tense: past simple, direct_objects: [{det: an, noun: experiment}]}]}]
