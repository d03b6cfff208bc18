- {text: "Milo, bring me the stapler.", why: "leading name with comma; order is imperative",
   s: [{type: imperative, vocative: "Milo", verbs: [{verb: bring, direct_objects: ["the stapler"],
        indirect: [{prep: null, groups: ["me"]}]}]}]}
- {text: "Kiko please close the curtains", why: "sloppy: name then please without comma",
   s: [{type: imperative, vocative: "Kiko", verbs: [{verb: close, direct_objects: [{det: the, noun: curtain}]}]}]}
- {text: "Baxter fetch the ladder from the garage.", why: "leading name without comma",
   s: [{type: imperative, vocative: "Baxter", verbs: [{verb: fetch, direct_objects: ["the ladder"],
        indirect: [{prep: "from", groups: ["the garage"]}]}]}]}
- {text: "Pass me the salt, Rosa.", why: "trailing vocative is not an object",
   s: [{type: imperative, vocative: "Rosa", verbs: [{verb: pass, direct_objects: ["the salt"],
        indirect: [{prep: null, groups: ["me"]}]}]}]}
- {text: "Doctor, can you check my pulse?", why: "title as vocative before a yes/no question",
   s: [{type: yes_no_question, vocative: {noun: doctor}, verbs: [{verb: check, modal: can, direct_objects: ["my pulse"]}]}]}
- {text: "Nao, where did you put the remote?", why: "vocative before a w-question",
   s: [{type: w_question, aim: place, vocative: "Nao", verbs: [{verb: put, direct_objects: ["the remote"]}]}]}
- {text: "Sofia, are you ready?", why: "vocative before a yes/no question with be",
   s: [{type: yes_no_question, vocative: "Sofia", subject: ["you"], verbs: [{verb: be}]}]}
- {text: "Zara, Leo is waiting for you downstairs.", why: "vocative followed by a statement with another name as subject",
   s: [{type: statement, vocative: "Zara", subject: ["Leo"], verbs: [{verb: wait, tense: present progressive,
        indirect: [{prep: "for", groups: ["you"]}]}]}]}
- {text: "Could you lower the volume, Kiko?", why: "trailing vocative on a question",
   s: [{type: yes_no_question, vocative: "Kiko", verbs: [{verb: lower, modal: could, tense: conditional, direct_objects: ["the volume"]}]}]}
- {text: "Milo stop the music", why: "sloppy: name, order, no punctuation",
   s: [{type: imperative, vocative: "Milo", verbs: [{verb: stop, direct_objects: ["the music"]}]}]}
- {text: "Leo, don't touch the stove.", why: "vocative before a negative order",
   s: [{type: imperative, vocative: "Leo", verbs: [{verb: touch, negative: true, direct_objects: ["the stove"]}]}]}
- {text: "Waiter please bring the bill", why: "sloppy: title then please, no comma",
   s: [{type: imperative, vocative: {noun: waiter}, verbs: [{verb: bring, direct_objects: ["the bill"]}]}]}
