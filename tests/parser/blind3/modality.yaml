- {text: "You should call the landlord.", why: "should gives conditional",
   s: [{type: statement, verbs: [{verb: call, modal: should, tense: conditional, negative: false, direct_objects: ["the landlord"]}]}]}
- {text: "The bridge could have been repaired.", why: "could have been + participle: conditional passive",
   s: [{type: statement, subject: ["the bridge"], verbs: [{verb: repair, modal: could, tense: conditional, passive: true}]}]}
- {text: "This wall shouldn't be painted.", why: "negative modal passive",
   s: [{type: statement, subject: ["this wall"], verbs: [{verb: paint, modal: should, tense: conditional, negative: true, passive: true}]}]}
- {text: "Omar would lend you his bicycle.", why: "would gives conditional, with a bare dative",
   s: [{type: statement, subject: ["Omar"], verbs: [{verb: lend, modal: would, tense: conditional,
        direct_objects: ["his bicycle"], indirect: [{prep: null, groups: ["you"]}]}]}]}
- {text: "they might have missed the train", why: "sloppy: might have + participle is conditional, active",
   s: [{type: statement, verbs: [{verb: miss, modal: might, tense: conditional, passive: false, direct_objects: ["the train"]}]}]}
- {text: "The courier will deliver the parcel tomorrow.", why: "future simple with will",
   s: [{type: statement, verbs: [{verb: deliver, tense: future simple, negative: false, direct_objects: ["the parcel"]}]}]}
- {text: "The children are building a sandcastle.", why: "present progressive",
   s: [{type: statement, verbs: [{verb: build, tense: present progressive, passive: false, direct_objects: ["a sandcastle"]}]}]}
- {text: "The surgeon will be operating at noon.", why: "future progressive",
   s: [{type: statement, subject: ["the surgeon"], verbs: [{verb: operate, tense: future progressive}]}]}
- {text: "the printer isnt working", why: "sloppy: isn't without apostrophe, negative progressive",
   s: [{type: statement, subject: ["the printer"], verbs: [{verb: work, tense: present progressive, negative: true}]}]}
- {text: "i dont like spinach", why: "sloppy: don't without apostrophe, negative present simple",
   s: [{type: statement, verbs: [{verb: like, tense: present simple, negative: true, direct_objects: ["spinach"]}]}]}
- {text: "The pharmacy won't open on Sunday.", why: "won't: negative future",
   s: [{type: statement, subject: ["the pharmacy"], verbs: [{verb: open, tense: future simple, negative: true}]}]}
- {text: "My grandfather never drinks coffee.", why: "never makes the verb negative",
   s: [{type: statement, subject: ["my grandfather"], verbs: [{verb: drink, tense: present simple, negative: true, direct_objects: ["coffee"]}]}]}
