suite: phenomena-dialogue
description: >
  Dialogue-level behaviour: social turns, several sentences in one input,
  history across turns, robustness to sloppy and bad input.
speaker: human
kb:
  human:
    - banana_01 rdf:type Banana
    - banana_01 hasColor yellow
    - table_1 rdf:type Table
cases:
  - id: greeting
    turns:
      - say: Hello!
        expect:
          reply: hello
  - id: thanks
    turns:
      - say: thanks a lot
        expect:
          reply: ^You're welcome\.$
  - id: goodbye
    turns:
      - say: bye
        expect:
          reply: goodbye
  - id: agreement
    turns:
      - say: ok
        expect:
          reply: alright
  - id: several-sentences
    turns:
      - say: Hello. The banana is on the table. Give it to me please.
        expect:
          statements: [banana_01 isOn table_1, '?s actsOnObject banana_01', '?s rdf:type Give']
          reply: Hello.*Alright.*give the banana to you
  - id: sloppy-lowercase-no-punctuation
    turns:
      - say: gimme the banana pls
        expect:
          statements: ['?s rdf:type Give', '?s actsOnObject banana_01']
  - id: sloppy-missing-apostrophe
    turns:
      - say: whats on the table
        before:
          add: {human: [banana_01 isOn table_1]}
        expect:
          answer: [banana_01]
  - id: gibberish
    turns:
      - say: "}{ ;; \"' <<>>"
        expect:
          understood: false
  - id: fragment-without-question
    turns:
      - say: the green one
        expect:
          understood: false
  - id: very-long-input
    turns:
      - say: "give me the banana and the banana and the banana and the banana and the banana and the banana and the banana and the banana"
        expect:
          statements: ['?s actsOnObject banana_01']
  - id: vocative-alone-after-greeting
    kb:
      all: ['myself rdfs:label "Jido"']
    turns:
      - say: hello jido
        expect:
          reply: ^Hello! What can I do for you\?$
  - id: answer-after-fragment-question-is-new-order
    turns:
      - say: give me the banana. thanks!
        expect:
          statements: ['?s actsOnObject banana_01']
          reply: give you the banana.*welcome
