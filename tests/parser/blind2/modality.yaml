- {text: "You should call the plumber.", why: "should gives conditional with modal should",
   s: [{type: statement, subject: [{pronoun: true}], verbs: [{verb: call, modal: should, tense: conditional, negative: false,
        direct_objects: ["the plumber"]}]}]}
- {text: "Could you close the window?", why: "could in a yes/no question gives conditional",
   s: [{type: yes_no_question, verbs: [{verb: close, modal: could, tense: conditional, direct_objects: ["the window"]}]}]}
- {text: "The bridge could have been finished last year.", why: "could have been + participle: conditional passive",
   s: [{type: statement, subject: ["the bridge"], verbs: [{verb: finish, modal: could, tense: conditional, passive: true, negative: false}]}]}
- {text: "This wall shouldn't be painted.", why: "negated should + be + participle: conditional, negative, passive",
   s: [{type: statement, subject: ["this wall"], verbs: [{verb: paint, modal: should, tense: conditional, passive: true, negative: true}]}]}
- {text: "She will be sleeping at midnight.", why: "future progressive",
   s: [{type: statement, subject: [{pronoun: true}], verbs: [{verb: sleep, tense: future progressive, negative: false, passive: false}]}]}
- {text: "i wasnt listening", why: "sloppy: negated past progressive with missing apostrophe",
   s: [{type: statement, verbs: [{verb: listen, tense: past progressive, negative: true}]}]}
- {text: "he doesnt eat meat", why: "sloppy: negated present simple with missing apostrophe",
   s: [{type: statement, verbs: [{verb: eat, tense: present simple, negative: true, direct_objects: [{noun: meat}]}]}]}
- {text: "We won't forget your birthday.", why: "won't: negated future simple",
   s: [{type: statement, subject: [{pronoun: true}], verbs: [{verb: forget, tense: future simple, negative: true,
        direct_objects: ["your birthday"]}]}]}
- {text: "I never drink coffee at night.", why: "never makes the verb negative",
   s: [{type: statement, subject: ["I"], verbs: [{verb: drink, tense: present simple, negative: true}]}]}
- {text: "the printer isnt working", why: "sloppy: isnt, negated present progressive",
   s: [{type: statement, subject: ["the printer"], verbs: [{verb: work, tense: present progressive, negative: true}]}]}
- {text: "It might rain tomorrow.", why: "might gives conditional; tomorrow is not a direct object",
   s: [{type: statement, subject: [{pronoun: true}], verbs: [{verb: rain, modal: might, tense: conditional, direct_objects: []}]}]}
- {text: "I would like a glass of water.", why: "would gives conditional; NG string excludes the complement",
   s: [{type: statement, subject: ["I"], verbs: [{verb: like, modal: would, tense: conditional, negative: false,
        direct_objects: ["a glass"]}]}]}
