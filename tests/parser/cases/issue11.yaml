# Issue 11: coordination, modality, phrasal verbs, vocatives, complements, questions, short turns.
# Written for the rules of issue 11 with words other than those of the blind set (tests/parser/blind/).
- {text: "Bring a cup, a saucer and a spoon to the kitchen.", s: [{type: imperative, verbs: [{verb: bring, direct_objects: ["a cup", "a saucer", "a spoon"], indirect: [{prep: to, groups: ["the kitchen"]}]}]}]}
- {text: "give me a pen a pencil and an eraser", s: [{type: imperative, verbs: [{verb: give, direct_objects: ["a pen", "a pencil", "an eraser"]}]}]}
- {text: "We bought five or six apples.", s: [{type: statement, verbs: [{verb: buy, direct_objects: [{number: 5, noun: apple}, {number: 6, noun: apple, conjunction: or}]}]}]}
- {text: "Take the red or green bottle.", s: [{type: imperative, verbs: [{verb: take, direct_objects: [{noun: bottle, adjectives: [[red, []]]}, {noun: bottle, adjectives: [[green, []]], conjunction: or}]}]}]}
- {text: "Clean the second and fifth window.", s: [{type: imperative, verbs: [{verb: clean, direct_objects: [{noun: window, ordinal: 2}, {noun: window, ordinal: 5, conjunction: and}]}]}]}
- {text: "Anna, Tom and you will cook dinner.", s: [{type: statement, subject: ["Anna", "Tom", "you"], verbs: [{verb: cook, tense: future simple}]}]}
- {text: "The mug is red, big and heavy.", s: [{type: statement, subject: ["the mug"], verbs: [{verb: be, direct_objects: [{noun: null, adjectives: [[red, []], [big, []], [heavy, []]]}]}]}]}
- {text: "The box is small or large?", s: [{verbs: [{verb: be, direct_objects: [{adjectives: [[small, []]]}, {adjectives: [[large, []]], conjunction: or}]}]}]}
- {text: "Open the door and close the window.", s: [{type: imperative, verbs: [{verb: open, direct_objects: ["the door"]}, {verb: close, direct_objects: ["the window"], conjunction: and}]}]}
- {text: "My father and my uncle repaired the car.", s: [{type: statement, subject: ["my father", {noun: uncle, conjunction: and}], verbs: [{verb: repair, tense: past simple}]}]}
- {text: "She speaks French, German and Italian.", s: [{type: statement, verbs: [{verb: speak, direct_objects: ["French", "German", "Italian"]}]}]}
- {text: "Put the plates and the glasses in the sink.", s: [{type: imperative, verbs: [{verb: put, direct_objects: [{noun: plate}, {noun: glass}], indirect: [{prep: in, groups: ["the sink"]}]}]}]}
- {text: "It is cold and wet.", s: [{type: statement, verbs: [{verb: be, direct_objects: [{noun: null, adjectives: [[cold, []], [wet, []]]}]}]}]}
- {text: "You could open the window.", s: [{verbs: [{verb: open, modal: could, tense: conditional}]}]}
- {text: "He should have called me.", s: [{verbs: [{verb: call, modal: should, tense: conditional}]}]}
- {text: "The bridge might be closed.", s: [{verbs: [{modal: might, tense: conditional}]}]}
- {text: "The report must be finished today.", s: [{verbs: [{verb: finish, modal: must, passive: true}]}]}
- {text: "We won't leave before noon.", s: [{verbs: [{verb: leave, tense: future simple, negative: true}]}]}
- {text: "I never eat meat.", s: [{verbs: [{verb: eat, negative: true}]}]}
- {text: "They were playing football.", s: [{verbs: [{verb: play, tense: past progressive}]}]}
- {text: "The windows have been cleaned.", s: [{verbs: [{verb: clean, tense: present perfect, passive: true}]}]}
- {text: "wouldnt you like some tea", s: [{type: yes_no_question, verbs: [{verb: like, modal: would, tense: conditional, negative: true}]}]}
- {text: "Can't you see it?", s: [{type: yes_no_question, verbs: [{verb: see, modal: can, negative: true}]}]}
- {text: "I will be sleeping.", s: [{verbs: [{verb: sleep, tense: future progressive}]}]}
- {text: "Turn off the oven.", s: [{type: imperative, verbs: [{verb: turn off, direct_objects: ["the oven"]}]}]}
- {text: "Put your shoes on.", s: [{type: imperative, verbs: [{verb: put on, direct_objects: [{noun: shoe}]}]}]}
- {text: "Hang up the phone.", s: [{type: imperative, verbs: [{verb: hang up, direct_objects: ["the phone"]}]}]}
- {text: "She gave up smoking.", s: [{verbs: [{verb: give up}]}]}
- {text: "Sit down, please.", s: [{type: imperative, verbs: [{verb: sit down}]}]}
- {text: "Go away!", s: [{type: imperative, verbs: [{verb: go away}]}]}
- {text: "Write down the address.", s: [{type: imperative, verbs: [{verb: write down, direct_objects: ["the address"]}]}]}
- {text: "They went swimming yesterday.", s: [{verbs: [{verb: go swimming, tense: past simple}]}]}
- {text: "Let's go shopping.", s: [{verbs: [{verb: let, secondary: [{verb: go shopping}]}]}]}
- {text: "Let me see.", s: [{type: imperative, verbs: [{verb: let, secondary: [{verb: see}]}]}]}
- {text: "Make him stop.", s: [{type: imperative, verbs: [{verb: make, secondary: [{verb: stop}]}]}]}
- {text: "Help me lift the box.", s: [{type: imperative, verbs: [{verb: help, secondary: [{verb: lift, direct_objects: ["the box"]}]}]}]}
- {text: "Bring the chairs back.", s: [{type: imperative, verbs: [{verb: bring back, direct_objects: [{noun: chair}]}]}]}
- {text: "go back to the kitchen", s: [{type: imperative, verbs: [{verb: go back, indirect: [{prep: to, groups: ["the kitchen"]}]}]}]}
- {text: "Turn left.", s: [{type: imperative, verbs: [{verb: turn, adverbs: [left]}]}]}
- {text: "Jido, bring me the cup.", s: [{type: imperative, vocative: "Jido", verbs: [{verb: bring}]}]}
- {text: "Robot please fetch me the kettle", s: [{type: imperative, vocative: {noun: robot}, verbs: [{verb: fetch, direct_objects: ["the kettle"]}]}]}
- {text: "Jido bring me the spatula", s: [{type: imperative, vocative: "Jido", verbs: [{verb: bring}]}]}
- {text: "give me the cup, Jido", s: [{type: imperative, vocative: "Jido", verbs: [{verb: give, direct_objects: ["the cup"]}]}]}
- {text: "doctor please help me", s: [{type: imperative, vocative: {noun: doctor}, verbs: [{verb: help}]}]}
- {text: "sergeant open the gate", s: [{type: imperative, vocative: {noun: sergeant}, verbs: [{verb: open}]}]}
- {text: "Maria, the bus is here.", s: [{type: statement, vocative: "Maria", subject: ["the bus"]}]}
- {text: "Paul, what are you doing?", s: [{type: w_question, vocative: "Paul"}]}
- {text: "Come here, buddy.", s: [{type: imperative, vocative: {noun: buddy}, verbs: [{verb: come}]}]}
- {text: "Bring the tea, mum.", s: [{type: imperative, vocative: {noun: mum}, verbs: [{verb: bring, direct_objects: ["the tea"]}]}]}
- {text: "I like tea, coffee and milk.", s: [{type: statement, vocative: null, verbs: [{verb: like, direct_objects: ["tea", "coffee", "milk"]}]}]}
- {text: "Tom reads the paper.", s: [{type: statement, vocative: null, subject: ["Tom"]}]}
- {text: "Water boils at 100 degrees.", s: [{type: statement, vocative: null, subject: ["water"]}]}
- {text: "Lena could you close the door", s: [{type: yes_no_question, vocative: "Lena"}]}
- {text: "Walk from the door to the window.", s: [{type: imperative, verbs: [{verb: walk, indirect: [{prep: from, groups: ["the door"]}, {prep: to, groups: ["the window"]}]}]}]}
- {text: "Go to the kitchen at noon.", s: [{type: imperative, verbs: [{verb: go, indirect: [{prep: to, groups: ["the kitchen"]}, {prep: at, groups: ["noon"]}]}]}]}
- {text: "I went there with her.", s: [{verbs: [{verb: go, indirect: [{prep: with, groups: ["her"]}]}]}]}
- {text: "Wait for a while.", s: [{type: imperative, verbs: [{verb: wait, indirect: [{prep: for, groups: ["a while"]}]}]}]}
- {text: "We arrived at the same moment.", s: [{verbs: [{verb: arrive, indirect: [{prep: at, groups: ["the same moment"]}]}]}]}
- {text: "Call me at 9 am.", s: [{type: imperative, verbs: [{verb: call, direct_objects: ["me"]}]}]}
- {text: "I will see you tomorrow morning.", s: [{verbs: [{verb: see, direct_objects: ["you"]}]}]}
- {text: "I met him two weeks ago.", s: [{verbs: [{verb: meet, direct_objects: ["him"]}]}]}
- {text: "Give me the bath towel.", s: [{type: imperative, verbs: [{verb: give, direct_objects: ["the bath towel"]}]}]}
- {text: "Where is the coffee mug?", s: [{type: w_question, aim: place, subject: ["the coffee mug"]}]}
- {text: "Pull the door handle.", s: [{type: imperative, verbs: [{verb: pull, direct_objects: ["the door handle"]}]}]}
- {text: "how long is the walk from the station to the museum?", s: [{type: w_question, aim: duration, subject: [{noun: walk, relatives: [{verbs: [{indirect: [{prep: from}]}]}, {verbs: [{indirect: [{prep: to}]}]}]}]}]}
- {text: "They did it on their own.", s: [{verbs: [{verb: do, direct_objects: ["it"], indirect: [{prep: on}]}]}]}
- {text: "To whom should I give the letter?", s: [{type: w_question, aim: person}]}
- {text: "Who would you write to?", s: [{type: w_question, aim: person, verbs: [{verb: write, tense: conditional}]}]}
- {text: "What kind of tea do you like?", s: [{type: w_question, aim: classification}]}
- {text: "What type of car is this?", s: [{type: w_question, aim: classification}]}
- {text: "How about a coffee?", s: [{type: w_question, aim: invitation}]}
- {text: "How soon will you be ready?", s: [{type: w_question}]}
- {text: "How far is the station?", s: [{type: w_question, aim: distance}]}
- {text: "What is the weather like?", s: [{type: w_question, subject: ["the weather"]}]}
- {text: "What do you think about the plan?", s: [{type: w_question, aim: opinion}]}
- {text: "How do you feel about it?", s: [{type: w_question, aim: opinion}]}
- {text: "So, could you open the door.", s: [{type: yes_no_question, verbs: [{verb: open, modal: could}]}]}
- {text: "could you open the door", s: [{type: yes_no_question}]}
- {text: "When Ann arrived, we were eating.", s: [{type: statement, subject: ["we"], verbs: [{verb: eat, subordinates: [{conjunction: when}]}]}]}
- {text: "When did Ann arrive?", s: [{type: w_question, aim: time}]}
- {text: "If you see him, tell him.", s: [{type: imperative}]}
- {text: "Do you know where the key is?", s: [{type: yes_no_question}]}
- {text: "You put it where?", s: [{type: w_question, aim: place}]}
- {text: "quite nice", s: [{}]}
- {text: "not really", s: [{type: disagreement}]}
- {text: "the top of what?", s: [{type: w_question}]}
- {text: "so I need to leave", s: [{verbs: [{verb: need}]}]}
- {text: "Well, thanks!", s: [{type: gratitude}]}
- {text: "What a nice day!", s: [{type: exclamation}]}
- {text: "so", s: [{type: start}]}
- {text: "Very good.", s: [{}]}
- {text: "On the shelf.", s: [{}]}
- {text: "John likes apples, pears and plums.", s: [{type: statement, subject: ["John"], verbs: [{verb: like, direct_objects: [{noun: apple}, {noun: pear}, {noun: plum}]}]}]}
- {text: "The tall and heavy man left.", s: [{type: statement, subject: [{noun: man, adjectives: [[tall, []], [heavy, []]]}]}]}
- {text: "Give me one or two cups.", s: [{type: imperative, verbs: [{verb: give, direct_objects: [{number: 1, noun: cup}, {number: 2, noun: cup, conjunction: or}]}]}]}
- {text: "I picked it up.", s: [{verbs: [{verb: pick up, direct_objects: ["it"]}]}]}
- {text: "He looked up at the sky.", s: [{verbs: [{verb: look up, indirect: [{prep: at, groups: ["the sky"]}]}]}]}
- {text: "Look at the box.", s: [{type: imperative, verbs: [{verb: look, indirect: [{prep: at, groups: ["the box"]}]}]}]}
- {text: "I will be back.", s: [{verbs: [{verb: be}]}]}
- {text: "Turn around.", s: [{type: imperative, verbs: [{verb: turn around}]}]}
- {text: "Go down the stairs.", s: [{type: imperative, verbs: [{verb: go, indirect: [{prep: down, groups: [{noun: stair}]}]}]}]}
- {text: "Walk over to the door.", s: [{type: imperative, verbs: [{verb: walk over, indirect: [{prep: to, groups: ["the door"]}]}]}]}
- {text: "I am going home.", s: [{verbs: [{verb: go, tense: present progressive}]}]}
- {text: "I am going to eat.", s: [{verbs: [{verb: eat, tense: future simple}]}]}
- {text: "Stop talking.", s: [{type: imperative, verbs: [{verb: stop}]}]}
- {text: "Bread rises in the oven.", s: [{type: statement, vocative: null, subject: ["bread"]}]}
- {text: "Mary, Jane and I went home.", s: [{type: statement, vocative: null, subject: ["Mary", "Jane", "I"]}]}
- {text: "Yes, Tom is here.", s: [{type: agreement}, {type: statement, subject: ["Tom"]}]}
- {text: "Where do you go, Tom?", s: [{type: w_question, aim: place, vocative: "Tom"}]}
- {text: "When I was young, I lived in Paris.", s: [{type: statement, subject: ["I"], verbs: [{verb: live, subordinates: [{conjunction: when}]}]}]}
- {text: "Give the dog a bone.", s: [{type: imperative, verbs: [{verb: give, direct_objects: ["a bone"]}]}]}
- {text: "Show me the kitchen door.", s: [{type: imperative, verbs: [{verb: show, direct_objects: ["the kitchen door"]}]}]}
- {text: "We met last week.", s: [{verbs: [{verb: meet, direct_objects: [], adverbs: ["last week"]}]}]}
- {text: "I saw the movie yesterday evening.", s: [{verbs: [{verb: see, direct_objects: ["the movie"], adverbs: ["yesterday evening"]}]}]}
- {text: "She left three hours ago.", s: [{verbs: [{verb: leave, direct_objects: [], adverbs: ["three hours ago"]}]}]}
- {text: "The red and the blue bottles are here.", s: [{subject: [{adjectives: [[red, []]]}, {noun: bottle, adjectives: [[blue, []]]}]}]}
- {text: "Is the cup red or blue?", s: [{type: yes_no_question, verbs: [{verb: be, direct_objects: [{adjectives: [[red, []]]}, {adjectives: [[blue, []]], conjunction: or}]}]}]}
- {text: "Jido, Tom is in the kitchen.", s: [{type: statement, vocative: "Jido", subject: ["Tom"]}]}
- {text: "Tom, come here.", s: [{type: imperative, vocative: "Tom"}]}
- {text: "Pass the salt, please.", s: [{type: imperative, verbs: [{verb: pass, direct_objects: ["the salt"]}]}]}
- {text: "what color is the mug", s: [{type: w_question, aim: color, subject: ["the mug"]}]}
- {text: "What kind of animal is a cat?", s: [{type: w_question, aim: classification, subject: ["a cat"]}]}
- {text: "How often do you come here?", s: [{type: w_question, aim: frequency}]}
- {text: "Who is coming with me?", s: [{type: w_question, aim: person}]}
- {text: "With whom did you go?", s: [{type: w_question, aim: person, verbs: [{verb: go, indirect: [{prep: with, groups: []}]}]}]}
- {text: "Which box is yours?", s: [{type: w_question, aim: choice}]}
- {text: "I know where you live.", s: [{type: statement}]}
- {text: "Tell me when you are ready.", s: [{type: imperative}]}
- {text: "Well, well.", s: [{}]}
- {text: "so what?", s: [{type: w_question}]}
- {text: "Not now.", s: [{}]}
- {text: "The tv remote is on the sofa.", s: [{type: statement, subject: ["the tv remote"], verbs: [{verb: be, indirect: [{prep: on, groups: ["the sofa"]}]}]}]}
- {text: "put the cup on the table and the plate in the sink", s: [{type: imperative}]}
- {text: "Take out the trash.", s: [{type: imperative, verbs: [{verb: take out, direct_objects: ["the trash"]}]}]}
- {text: "turn the lights off please", s: [{type: imperative, verbs: [{verb: turn off, direct_objects: [{noun: light}]}]}]}
- {text: "He fell down.", s: [{verbs: [{verb: fall down, tense: past simple}]}]}
- {text: "Could you pick me up at six?", s: [{type: yes_no_question, verbs: [{verb: pick up, modal: could, tense: conditional}]}]}
- {text: "hand me the spatula, the plate and the napkin", s: [{type: imperative, verbs: [{verb: hand, direct_objects: ["the spatula", "the plate", "the napkin"]}]}]}
- {text: "a ladle a whisk and a sieve", s: [{subject: ["a ladle", "a whisk", "a sieve"]}]}
- {text: "I want a ladle, a whisk and a sieve", s: [{verbs: [{direct_objects: ["a ladle", "a whisk", "a sieve"]}]}]}
- {text: "four or five plates", s: [{subject: [{number: 4, noun: plate}, {number: 5, noun: plate, conjunction: or}]}]}
- {text: "the green or blue mug", s: [{subject: [{noun: mug, adjectives: [[green, []]]}, {noun: mug, adjectives: [[blue, []]], conjunction: or}]}]}
- {text: "Bring me the second and fifth box.", s: [{verbs: [{direct_objects: [{noun: box, ordinal: 2}, {noun: box, ordinal: 5}]}]}]}
- {text: "Sam and I washed the car and cleaned the garage.", s: [{subject: ["Sam", "I"], verbs: [{verb: wash}, {verb: clean, conjunction: and}]}]}
- {text: "the soup is hot and salty", s: [{verbs: [{verb: be, direct_objects: [{adjectives: [[hot, []], [salty, []]]}]}]}]}
- {text: "They could have won.", s: [{verbs: [{verb: win, modal: could, tense: conditional}]}]}
- {text: "This house shouldn't be sold.", s: [{verbs: [{verb: sell, modal: should, tense: conditional, negative: true, passive: true}]}]}
- {text: "It isn't raining.", s: [{verbs: [{verb: rain, tense: present progressive, negative: true}]}]}
- {text: "We don't have time.", s: [{verbs: [{verb: have, negative: true}]}]}
- {text: "Nobody will come.", s: [{verbs: [{verb: come, tense: future simple}]}]}
- {text: "She has never seen snow.", s: [{verbs: [{verb: see, tense: present perfect, negative: true}]}]}
- {text: "The kids are playing outside.", s: [{verbs: [{verb: play, tense: present progressive}]}]}
- {text: "He would never lie.", s: [{verbs: [{verb: lie, modal: would, tense: conditional, negative: true}]}]}
- {text: "Give up!", s: [{type: imperative, verbs: [{verb: give up}]}]}
- {text: "Turn off the lights before you leave.", s: [{type: imperative, verbs: [{verb: turn off}]}]}
- {text: "I hung up the phone.", s: [{verbs: [{verb: hang up, tense: past simple}]}]}
- {text: "Please go swimming with me.", s: [{type: imperative, verbs: [{verb: go swimming}]}]}
- {text: "let me know", s: [{type: imperative, verbs: [{verb: let, secondary: [{verb: know}]}]}]}
- {text: "Let me know when you arrive.", s: [{type: imperative, verbs: [{verb: let, secondary: [{verb: know}]}]}]}
- {text: "Jido please give me the cup", s: [{type: imperative, vocative: "Jido", verbs: [{verb: give}]}]}
- {text: "Robot, please fetch me the kettle.", s: [{type: imperative, vocative: {noun: robot}}]}
- {text: "robot fetch me the kettle", s: [{type: imperative, vocative: {noun: robot}, verbs: [{verb: fetch}]}]}
- {text: "Give me the cup Jido", s: [{type: imperative}]}
- {text: "Thank you, Jido.", s: [{type: gratitude}]}
- {text: "Jido, where is the cup?", s: [{type: w_question, aim: place, vocative: "Jido"}]}
- {text: "Jido, is the cup on the table?", s: [{type: yes_no_question, vocative: "Jido"}]}
- {text: "Sit on the sofa with Tom for a while.", s: [{type: imperative, verbs: [{verb: sit, indirect: [{prep: on}, {prep: with}, {prep: for}]}]}]}
- {text: "Bring the coffee mug from the kitchen to the living room.", s: [{type: imperative, verbs: [{verb: bring, direct_objects: ["the coffee mug"], indirect: [{prep: from}, {prep: to}]}]}]}
- {text: "I'll call you at 9 am tomorrow.", s: [{verbs: [{verb: call, direct_objects: ["you"], indirect: [{prep: at}]}]}]}
- {text: "Hang the bath towel on the door handle.", s: [{type: imperative, verbs: [{verb: hang, direct_objects: ["the bath towel"], indirect: [{prep: on, groups: ["the door handle"]}]}]}]}
- {text: "How good is the pizza?", s: [{type: w_question, subject: ["the pizza"]}]}
- {text: "How long will it take?", s: [{type: w_question, aim: duration}]}
- {text: "Who did you give it to?", s: [{type: w_question, aim: person}]}
- {text: "What sort of music do you like?", s: [{type: w_question, aim: classification}]}
- {text: "How about tomorrow?", s: [{type: w_question, aim: invitation}]}
- {text: "what about the blue one?", s: [{type: w_question, aim: opinion}]}
- {text: "Why did you leave.", s: [{type: w_question, aim: reason}]}
- {text: "Where is the cup", s: [{type: w_question, aim: place}]}
- {text: "is the door open", s: [{type: yes_no_question}]}
- {text: "Because it was late, we went home.", s: [{type: statement, subject: ["we"]}]}
- {text: "While you were out, Tom called.", s: [{type: statement, subject: ["Tom"]}]}
- {text: "Not bad.", s: [{}]}
- {text: "Really?", s: [{}]}
- {text: "the one on the left", s: [{}]}
- {text: "so what do you want", s: [{type: w_question}]}
- {text: "well I think so", s: [{type: statement}]}
- {text: "Maybe later.", s: [{}]}
- {text: "Put it down there.", s: [{type: imperative, verbs: [{verb: put down, direct_objects: ["it"], adverbs: [there]}]}]}
- {text: "Give me two spoons and a fork.", s: [{verbs: [{direct_objects: [{number: 2, noun: spoon}, "a fork"]}]}]}
- {text: "I need milk, eggs and bread.", s: [{verbs: [{direct_objects: ["milk", {noun: egg}, "bread"]}]}]}
- {text: "Tom and Mary are cooking.", s: [{subject: ["Tom", "Mary"], verbs: [{verb: cook, tense: present progressive}]}]}
- {text: "Clean the kitchen, the bathroom and the hall.", s: [{type: imperative, verbs: [{verb: clean, direct_objects: ["the kitchen", "the bathroom", "the hall"]}]}]}
- {text: "Open the first or second door.", s: [{verbs: [{direct_objects: [{noun: door, ordinal: 1}, {noun: door, ordinal: 2, conjunction: or}]}]}]}
- {text: "He is tall, thin and very old.", s: [{verbs: [{verb: be, direct_objects: [{adjectives: [[tall, []], [thin, []], [old, [very]]]}]}]}]}
- {text: "Do you want the red one or the blue one?", s: [{type: yes_no_question, verbs: [{direct_objects: [{noun: one}, {noun: one, conjunction: or}]}]}]}
- {text: "take the knife and cut the bread", s: [{type: imperative, verbs: [{verb: take, direct_objects: ["the knife"]}, {verb: cut, direct_objects: ["the bread"]}]}]}
- {text: "You should not smoke.", s: [{verbs: [{verb: smoke, modal: should, tense: conditional, negative: true}]}]}
- {text: "Could it be broken?", s: [{type: yes_no_question, verbs: [{verb: break, modal: could, tense: conditional, passive: true}]}]}
- {text: "I might have lost it.", s: [{verbs: [{verb: lose, modal: might, tense: conditional}]}]}
- {text: "He can't swim.", s: [{verbs: [{verb: swim, modal: can, negative: true}]}]}
- {text: "I wasn't sleeping.", s: [{verbs: [{verb: sleep, tense: past progressive, negative: true}]}]}
- {text: "Don't you like it?", s: [{type: yes_no_question, verbs: [{verb: like, negative: true}]}]}
- {text: "He hasn't been told.", s: [{verbs: [{verb: tell, tense: present perfect, negative: true, passive: true}]}]}
- {text: "Put away your toys.", s: [{type: imperative, verbs: [{verb: put away, direct_objects: [{noun: toy}]}]}]}
- {text: "Can you turn up the volume?", s: [{type: yes_no_question, verbs: [{verb: turn up, direct_objects: ["the volume"]}]}]}
- {text: "She picked the baby up.", s: [{verbs: [{verb: pick up, direct_objects: ["the baby"]}]}]}
- {text: "Switch it off.", s: [{type: imperative, verbs: [{verb: switch off, direct_objects: ["it"]}]}]}
- {text: "I woke up early.", s: [{verbs: [{verb: wake up, tense: past simple}]}]}
- {text: "Get out!", s: [{type: imperative, verbs: [{verb: get out}]}]}
- {text: "They went shopping.", s: [{verbs: [{verb: go shopping}]}]}
- {text: "Let her go.", s: [{type: imperative, verbs: [{verb: let, secondary: [{verb: go}]}]}]}
- {text: "Make me laugh.", s: [{type: imperative, verbs: [{verb: make, secondary: [{verb: laugh}]}]}]}
- {text: "Jido, come here!", s: [{type: imperative, vocative: "Jido", verbs: [{verb: come}]}]}
- {text: "Open the door, robot.", s: [{type: imperative, vocative: {noun: robot}}]}
- {text: "Can you help me, Tom?", s: [{type: yes_no_question, vocative: "Tom"}]}
- {text: "Jido, Tom wants the cup.", s: [{type: statement, vocative: "Jido", subject: ["Tom"]}]}
- {text: "Jido what is this", s: [{type: w_question, vocative: "Jido"}]}
- {text: "Professor please sit down", s: [{type: imperative, vocative: {noun: professor}, verbs: [{verb: sit down}]}]}
- {text: "Go to the kitchen with Tom.", s: [{type: imperative, verbs: [{verb: go, indirect: [{prep: to}, {prep: with}]}]}]}
- {text: "Meet me in front of the station at 5 pm.", s: [{type: imperative, verbs: [{verb: meet, indirect: [{prep: in front of}, {prep: at}]}]}]}
- {text: "I have lived here for ten years.", s: [{verbs: [{verb: live, tense: present perfect, indirect: [{prep: for}]}]}]}
- {text: "We left two hours ago.", s: [{verbs: [{verb: leave, direct_objects: []}]}]}
- {text: "Put the glass next to the water bottle.", s: [{type: imperative, verbs: [{verb: put, direct_objects: ["the glass"], indirect: [{prep: next to, groups: ["the water bottle"]}]}]}]}
- {text: "The kitchen table is dirty.", s: [{subject: ["the kitchen table"]}]}
- {text: "From where did you come?", s: [{type: w_question, aim: place}]}
- {text: "Who are you talking to?", s: [{type: w_question, aim: person}]}
- {text: "What kind of car do you drive?", s: [{type: w_question, aim: classification}]}
- {text: "How about some music?", s: [{type: w_question, aim: invitation}]}
- {text: "What's the weather like today?", s: [{type: w_question}]}
- {text: "Can you open the window.", s: [{type: yes_no_question}]}
- {text: "If you want, I can help.", s: [{type: statement}]}
- {text: "Pretty good.", s: [{}]}
- {text: "Not at all.", s: [{type: disagreement}]}
- {text: "The left one?", s: [{}]}
- {text: "Me neither.", s: [{}]}
- {text: "Next to the sink.", s: [{}]}
- {text: "Why not?", s: [{}]}
# Round 2 (tests/parser/blind2/): where a place after the object goes, social words in a row.
- {text: "The students finished the exam at the same hour.", why: "a verb that neither places nor gives: spaCy's attachment stands",
   s: [{verbs: [{verb: finish, direct_objects: ["the exam"], indirect: [{prep: at, groups: ["the same hour"]}]}]}]}
- {text: "repair the bike in front of the garage", why: "a place spaCy hangs on a verb that neither places nor gives",
   s: [{type: imperative, verbs: [{verb: repair, direct_objects: [{noun: bike, relatives: []}], indirect: [{prep: in front of}]}]}]}
- {text: "Open the box on the table.", why: "an order: the place tells which box",
   s: [{type: imperative, verbs: [{verb: open, indirect: [], direct_objects: [{noun: box, relatives: [{verbs: [{verb: be, indirect: [{prep: "on"}]}]}]}]}]}]}
- {text: "We need the glass in the kitchen.", why: "the speaker's present need: the place tells which glass",
   s: [{verbs: [{verb: need, indirect: [], direct_objects: [{noun: glass, relatives: [{verbs: [{verb: be}]}]}]}]}]}
- {text: "Call the plumber at noon.", why: "a group without determiner after a preposition is a time, the verb's",
   s: [{type: imperative, verbs: [{verb: call, direct_objects: [{noun: plumber, relatives: []}], indirect: [{prep: at, groups: ["noon"]}]}]}]}
- {text: "Give me the cup at 8 am.", why: "a clock time is the verb's, even after the object of a giving",
   s: [{type: imperative, verbs: [{verb: give, direct_objects: [{noun: cup, relatives: []}], indirect: [{prep: null}, {prep: at}]}]}]}
- {text: "Yes, sure.", why: "a social word and a social phrase of the same kind: one turn", s: [{type: agreement}]}
- {text: "no, certainly not", why: "a social word and a social phrase of the same kind: one turn", s: [{type: disagreement}]}
- {text: "Yes, certainly, Jido.", why: "one agreement with its addressee", s: [{type: agreement, vocative: "Jido"}]}
- {text: "No, not this one.", why: "a phrase pointing at something stays its own sentence",
   s: [{type: disagreement}, {subject: [{noun: one, negative: true}]}]}
- {text: "Sure, put it on the shelf.", why: "a social word before an order: two sentences", s: [{type: agreement}, {type: imperative}]}
- {text: "Nuko bring me the towel", why: "a leading name spaCy hangs as an interjection",
   s: [{type: imperative, vocative: {noun: Nuko, proper: true}, subject: [], verbs: [{verb: bring, direct_objects: ["the towel"]}]}]}
- {text: "Tiko bring me the towel", why: "a capitalised word English does not know is a name, even tagged as a noun",
   s: [{type: imperative, vocative: {noun: Tiko, proper: true}, subject: [], verbs: [{verb: bring}]}]}
- {text: "Please Mia, close the window.", why: "please before the vocative",
   s: [{type: imperative, vocative: "Mia", verbs: [{verb: close, direct_objects: ["the window"], adverbs: []}]}]}
- {text: "waiter, bring me the bill please", why: "a lower-case title with a comma",
   s: [{type: imperative, vocative: {noun: waiter, proper: false}, verbs: [{verb: bring, adverbs: []}]}]}
- {text: "teacher, help me", why: "a bare common noun before an order",
   s: [{type: imperative, vocative: {noun: teacher, proper: false}, verbs: [{verb: help, direct_objects: ["me"]}]}]}
- {text: "Today, bring me the paper.", why: "a word English also uses as an adverb is no addressee",
   s: [{type: imperative, vocative: null}]}
# round 3: the third blind set and the parses the grounding stages need (other words than theirs)
- {text: "The bells sang at noon.", why: "an irregular past tagged as a present: lemma from the lemmatizer's exceptions",
   s: [{type: statement, verbs: [{verb: sing, tense: past simple, indirect: [{prep: at}]}]}]}
- {text: "We will paint the fence tonight.", why: "a time word is an adverb, never the head of a compound object",
   s: [{verbs: [{verb: paint, tense: future simple, direct_objects: ["the fence"], adverbs: [tonight]}]}]}
- {text: "Put the bowl on the kitchen counter.", why: "a compound head English also uses as an adverb, but no time, stays",
   s: [{verbs: [{verb: put, indirect: [{prep: on, groups: [{noun: kitchen counter}]}]}]}]}
- {text: "He took out the bin from the garage.", why: "a particle makes a verb of motion: the source is the verb's",
   s: [{verbs: [{verb: take out, direct_objects: [{noun: bin, relatives: []}], indirect: [{prep: from, groups: ["the garage"]}]}]}]}
- {text: "Thanks again.", why: "a social phrase with an adverb is that social turn", s: [{type: gratitude}]}
- {text: "Good night, see you soon.", why: "two social phrases of one kind", s: [{type: farewell}, {type: farewell}]}
- {text: "Ravi will clean the garage.", why: "a capitalised name tagged as an adverb is the subject",
   s: [{type: statement, subject: [{noun: Ravi, proper: true}], verbs: [{verb: clean, tense: future simple}]}]}
- {text: "please call ravi", why: "a lower-case name tagged as an adverb is the object",
   s: [{type: imperative, verbs: [{verb: call, direct_objects: [{noun: ravi}], adverbs: []}]}]}
- {text: "hand it to dario", why: "a lower-case name read as an infinitive after 'to' keeps its complement",
   s: [{type: imperative, verbs: [{verb: hand, direct_objects: ["it"], indirect: [{prep: to, groups: [{noun: dario}]}], subordinates: []}]}]}
- {text: "Oskar stop the car", why: "a name tagged as a determiner, before an order",
   s: [{type: imperative, vocative: {noun: Oskar, proper: true}, subject: [], verbs: [{verb: stop}]}]}
- {text: "the mirror is cracked", why: "present be + participle, no agent, no complement: a state",
   s: [{type: statement, subject: ["the mirror"], verbs: [{verb: be, passive: false, direct_objects: [{noun: null, adjectives: [[cracked, []]]}]}]}]}
- {text: "are the windows locked?", why: "a participle spaCy makes the predicate is an adjective, not a noun",
   s: [{type: yes_no_question, verbs: [{verb: be, direct_objects: [{noun: null, adjectives: [[locked, []]]}]}]}]}
- {text: "The printer is not jammed.", why: "a state negated: the verb is negative",
   s: [{verbs: [{verb: be, negative: true, direct_objects: [{noun: null, negative: null}]}]}]}
- {text: "the vase was dropped by Ann", why: "a past passive with its agent stays passive",
   s: [{verbs: [{verb: drop, passive: true, tense: past simple, indirect: [{prep: by}]}]}]}
- {text: "the jar is stored in the cellar", why: "a passive with a complement stays passive",
   s: [{verbs: [{verb: store, passive: true, indirect: [{prep: in}]}]}]}
- {text: "Robot carry Ines to the car", why: "an addressee before an order that spaCy reads as a compound noun",
   s: [{type: imperative, vocative: {noun: robot}, subject: [], verbs: [{verb: carry, direct_objects: ["Ines"], indirect: [{prep: to}]}]}]}
- {text: "spark fetch me the pliers", why: "a bare noun subject of a base form is the addressee, even a word English uses as an adverb",
   s: [{type: imperative, vocative: {noun: spark}, subject: [], verbs: [{verb: fetch}]}]}
# round 4 (blind4 misses), sentences of our own
- {text: "Get us a table, two chairs and a lamp.", why: "the second item of a list hung on the verb as its conjunct",
   s: [{type: imperative, verbs: [{verb: get, direct_objects: ["a table", {noun: chair, number: 2, conjunction: and}, {noun: lamp, conjunction: and}],
        indirect: [{prep: null, groups: ["us"]}]}]}]}
- {text: "Buy us a cake, some candles and a card.", why: "the second item of a list read as a second object",
   s: [{type: imperative, verbs: [{verb: buy, direct_objects: ["a cake", {noun: candle, conjunction: and}, {noun: card, conjunction: and}]}]}]}
- {text: "the train arrives at 11 am", why: "the word after the number of a clock time is no object",
   s: [{type: statement, verbs: [{verb: arrive, direct_objects: [], indirect: [{prep: at, groups: [{noun: am, number: 11}]}]}]}]}
- {text: "the shop opens at 9 a.m.", why: "a dotted a.m. is one word of the time, not a sentence end nor an adverb",
   s: [{type: statement, verbs: [{verb: open, direct_objects: [], adverbs: [], indirect: [{prep: at, groups: [{number: 9}]}]}]}]}
- {text: "we leave at 9:30 a.m. tomorrow", why: "a clock time stays one word, the sentence one",
   s: [{type: statement, verbs: [{verb: leave, direct_objects: [], adverbs: [tomorrow], indirect: [{prep: at}]}]}]}
- {text: "meet me at 5 tomorrow", why: "a time word after the number is its own adverb",
   s: [{type: imperative, verbs: [{verb: meet, adverbs: [tomorrow], indirect: [{prep: at, groups: [{number: 5}]}]}]}]}
- {text: "The bell rings at noon.", why: "a verb read as the plural of a compound noun: a time complement tells an event",
   s: [{type: statement, subject: ["the bell"], verbs: [{verb: ring, tense: present simple, indirect: [{prep: at, groups: ["noon"]}]}]}]}
- {text: "The phone rings every night.", why: "the same with a time noun adverb",
   s: [{type: statement, subject: ["the phone"], verbs: [{verb: ring, adverbs: [every night]}]}]}
- {text: "The coffee cups on the table.", why: "a compound plural with a place stays a group",
   s: [{fragment: nominal, subject: [{noun: coffee cup, relatives: [{verbs: [{verb: be, indirect: [{prep: on}]}]}]}]}]}
- {text: "Omar, you and Lina will cook tonight.", why: "a name, its comma, then a subject list opening with you: the name is addressed",
   s: [{type: statement, vocative: {noun: Omar}, subject: ["you", {noun: Lina, conjunction: and}], verbs: [{verb: cook, tense: future simple}]}]}
- {text: "Maya, you and Leo will wash the car.", why: "the same when spaCy hangs the name beside the subject",
   s: [{type: statement, vocative: {noun: Maya}, subject: ["you", "Leo"], verbs: [{verb: wash, direct_objects: ["the car"]}]}]}
- {text: "Maya, Leo and you will wash the car.", why: "'you' last, after a third person: a list of three",
   s: [{type: statement, vocative: null, subject: ["Maya", "Leo", "you"]}]}
- {text: "Thanks for the tea.", why: "a social phrase with its complement is one social turn", s: [{type: gratitude}]}
- {text: "Thank you for your patience.", s: [{type: gratitude}]}
- {text: "Sorry for the wait, Jido.", why: "with a trailing addressee", s: [{type: apology, vocative: {noun: Jido}}]}
- {text: "Sorry, I broke the cup.", why: "an apology before a clause of its own stays apart",
   s: [{type: apology}, {type: statement, verbs: [{verb: break}]}]}
- {text: "wash the car Leo", why: "a name closing a complete order, without comma, is addressed",
   s: [{type: imperative, vocative: {noun: Leo}, verbs: [{verb: wash, direct_objects: ["the car"], adverbs: []}]}]}
- {text: "put the box on the shelf Tom", s: [{type: imperative, vocative: {noun: Tom}, verbs: [{verb: put, direct_objects: ["the box"], indirect: [{prep: on}]}]}]}
- {text: "follow Leo", why: "the name is the order's object", s: [{type: imperative, vocative: null, verbs: [{verb: follow, direct_objects: ["Leo"]}]}]}
- {text: "give the plate Leo", why: "after a verb of giving the name may be the recipient: no vocative",
   s: [{type: imperative, vocative: null}]}
- {text: "name the kitten Rex", why: "after a verb of naming the name is the object's: no vocative", s: [{type: imperative, vocative: null}]}
- {text: "clean the garage Friday", why: "a date is no addressee", s: [{type: imperative, vocative: null, verbs: [{verb: clean, adverbs: [friday]}]}]}
- {text: "pilots please fasten your belts", why: "'please' between a plural-looking noun and a base form: addressed, not a subject",
   s: [{type: imperative, vocative: {noun: pilots}, subject: [], verbs: [{verb: fasten, direct_objects: ["your belt"]}]}]}
