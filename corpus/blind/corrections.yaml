suite: blind-corrections
description: >
  Blind cases (issue 10, group corrections). Office / lab scene with a service robot, the
  default speaker `human`, and colleagues Lena and Marco. When a nominal group is resolved by
  context rather than by its words (last mentioned one, the only one the speaker sees), the
  reply names the chosen object by its distinguishing feature; corrections right after a turn
  ("no, the other one", "no, the blue one", "I meant the laptop") undo that turn's statements
  and redo it with the corrected referent.
kb:
  all:
    - 'Human rdfs:subClassOf Agent'
    - 'Book rdfs:subClassOf Artifact'
    - 'Novel rdfs:subClassOf Book'
    - 'Cookbook rdfs:subClassOf Book'
    - 'Stapler rdfs:subClassOf Artifact'
    - 'Laptop rdfs:subClassOf Artifact'
    - 'Charger rdfs:subClassOf Artifact'
    - 'Folder rdfs:subClassOf Artifact'
    - 'Binder rdfs:subClassOf Artifact'
    - 'Pen rdfs:subClassOf Artifact'
    - 'Highlighter rdfs:subClassOf Artifact'
    - 'Notebook rdfs:subClassOf Artifact'
    - 'Envelope rdfs:subClassOf Artifact'
    - 'Headset rdfs:subClassOf Artifact'
    - 'Calculator rdfs:subClassOf Artifact'
    - 'Desk rdfs:subClassOf Furniture'
    - 'Shelf rdfs:subClassOf Furniture'
    - 'desk_1 rdf:type Desk'
    - 'shelf_1 rdf:type Shelf'
    - 'human rdf:type Human'
    - 'lena rdf:type Human'
    - 'lena rdfs:label "Lena"'
    - 'marco rdf:type Human'
    - 'marco rdfs:label "Marco"'
cases:
  - id: last-mentioned-stapler-named-in-reply
    description: '"give me the stapler" right after talking about the red one: red stapler chosen by history, reply says "red"'
    kb:
      all:
        - 'stapler_1 rdf:type Stapler'
        - 'stapler_1 hasColor red'
        - 'stapler_2 rdf:type Stapler'
        - 'stapler_2 hasColor black'
    turns:
      - say: The red stapler is jammed.
        expect:
          statements:
            - 'stapler_1 hasFeature jammed'
      - say: Give me the stapler.
        expect:
          statements:
            - '?a rdf:type Give'
            - '?a actsOnObject stapler_1'
          reply: red

  - id: last-mentioned-stapler-then-other-one
    description: '"no, the other one" after a history-resolved order undoes the give of the red stapler and gives the black one'
    kb:
      all:
        - 'stapler_1 rdf:type Stapler'
        - 'stapler_1 hasColor red'
        - 'stapler_2 rdf:type Stapler'
        - 'stapler_2 hasColor black'
    turns:
      - say: The red stapler is jammed.
        expect:
          statements:
            - 'stapler_1 hasFeature jammed'
      - say: Give me the stapler.
        expect:
          statements:
            - '?a actsOnObject stapler_1'
      - say: No, the other one.
        expect:
          removed:
            - '* actsOnObject stapler_1'
          statements:
            - '?b rdf:type Give'
            - '?b actsOnObject stapler_2'
            - '?b receivedBy human'

  - id: visible-laptop-named-in-reply
    description: 'two laptops, the speaker sees only the grey one: it is chosen without asking and the reply says "grey"'
    kb:
      all:
        - 'laptop_1 rdf:type Laptop'
        - 'laptop_1 hasColor grey'
        - 'laptop_2 rdf:type Laptop'
        - 'laptop_2 hasColor black'
      myself:
        - 'myself sees laptop_1'
        - 'myself sees laptop_2'
        - 'human sees laptop_1'
      human:
        - 'human sees laptop_1'
        - 'laptop_1 isVisible true'
        - 'laptop_2 isVisible false'
    turns:
      - say: Give me the laptop.
        expect:
          statements:
            - '?a actsOnObject laptop_1'
          absent:
            - '* actsOnObject laptop_2'
          reply: grey

  - id: visible-folder-then-blue-one
    description: '"no, the blue one" after the visibility-resolved green folder: undo, then give the blue folder'
    kb:
      all:
        - 'folder_1 rdf:type Folder'
        - 'folder_1 hasColor green'
        - 'folder_2 rdf:type Folder'
        - 'folder_2 hasColor blue'
      myself:
        - 'human sees folder_1'
      human:
        - 'human sees folder_1'
        - 'folder_1 isVisible true'
        - 'folder_2 isVisible false'
    turns:
      - say: give me the folder
        expect:
          statements:
            - '?a actsOnObject folder_1'
          reply: green
      - say: no, the blue one
        expect:
          removed:
            - '* actsOnObject folder_1'
          statements:
            - '?b rdf:type Give'
            - '?b actsOnObject folder_2'

  - id: last-mentioned-book-then-i-meant-cookbook
    description: '"the book" taken as the novel just mentioned (reply says "novel"); "I meant the cookbook" redoes the order with the cookbook'
    kb:
      all:
        - 'novel_1 rdf:type Novel'
        - 'cookbook_1 rdf:type Cookbook'
    turns:
      - say: The novel is on the shelf.
        expect:
          statements:
            - 'novel_1 isOn shelf_1'
      - say: Give me the book.
        expect:
          statements:
            - '?a actsOnObject novel_1'
          reply: novel
      - say: I meant the cookbook.
        expect:
          removed:
            - '* actsOnObject novel_1'
          statements:
            - '?b actsOnObject cookbook_1'
            - '?b receivedBy human'

  - id: fact-by-history-then-blue-one
    description: 'a fact about "the pen" goes to the last mentioned (red) pen, reply says "red"; "no, the blue one" moves the fact'
    kb:
      all:
        - 'pen_1 rdf:type Pen'
        - 'pen_1 hasColor red'
        - 'pen_2 rdf:type Pen'
        - 'pen_2 hasColor blue'
    turns:
      - say: The red pen is on the desk.
        expect:
          statements:
            - 'pen_1 isOn desk_1'
      - say: The pen is empty.
        expect:
          statements:
            - 'pen_1 hasFeature empty'
          reply: red
      - say: No, the blue one.
        expect:
          removed:
            - 'pen_1 hasFeature empty'
          statements:
            - 'pen_2 hasFeature empty'

  - id: words-resolved-then-other-one
    description: 'a correction also applies when the first referent was named by its words: black stapler -> red stapler'
    kb:
      all:
        - 'stapler_1 rdf:type Stapler'
        - 'stapler_1 hasColor red'
        - 'stapler_2 rdf:type Stapler'
        - 'stapler_2 hasColor black'
    turns:
      - say: Give me the black stapler.
        expect:
          statements:
            - '?a actsOnObject stapler_2'
      - say: no the other one
        expect:
          removed:
            - '* actsOnObject stapler_2'
          statements:
            - '?b actsOnObject stapler_1'

  - id: correction-undoes-only-the-last-turn
    description: '"no, the red one" after a fact about the black stapler redoes that fact only; the earlier order is not replayed'
    kb:
      all:
        - 'stapler_1 rdf:type Stapler'
        - 'stapler_1 hasColor red'
        - 'stapler_2 rdf:type Stapler'
        - 'stapler_2 hasColor black'
    turns:
      - say: Give me the red stapler.
        expect:
          statements:
            - '?a actsOnObject stapler_1'
      - say: The black stapler is jammed.
        expect:
          statements:
            - 'stapler_2 hasFeature jammed'
      - say: No, the red one.
        expect:
          removed:
            - 'stapler_2 hasFeature jammed'
          statements:
            - 'stapler_1 hasFeature jammed'
          absent:
            - '* rdf:type Give'

  - id: i-meant-another-class
    description: '"sorry, i meant the laptop" after an order about the charger: the charger order is undone, the laptop is given'
    kb:
      all:
        - 'charger_1 rdf:type Charger'
        - 'laptop_1 rdf:type Laptop'
    turns:
      - say: Give me the charger.
        expect:
          statements:
            - '?a actsOnObject charger_1'
      - say: sorry, i meant the laptop
        expect:
          removed:
            - '* actsOnObject charger_1'
          statements:
            - '?b rdf:type Give'
            - '?b actsOnObject laptop_1'

  - id: last-mentioned-envelope-size-then-small-one
    description: 'envelopes differing by size: "the envelope" = last mentioned big one (reply "big"); "no, the small one" keeps Marco as recipient'
    kb:
      all:
        - 'envelope_1 rdf:type Envelope'
        - 'envelope_1 hasSize big'
        - 'envelope_2 rdf:type Envelope'
        - 'envelope_2 hasSize small'
    turns:
      - say: The big envelope is sealed.
        expect:
          statements:
            - 'envelope_1 hasFeature sealed'
      - say: Give Marco the envelope.
        expect:
          statements:
            - '?a actsOnObject envelope_1'
            - '?a receivedBy marco'
          reply: big
      - say: no, the small one
        expect:
          removed:
            - '* actsOnObject envelope_1'
          statements:
            - '?b actsOnObject envelope_2'
            - '?b receivedBy marco'

  - id: speaker-lena-sees-one-headset
    description: 'speaker Lena sees only the black headset: it is chosen from her perspective and named in the reply'
    speaker: lena
    kb:
      all:
        - 'headset_1 rdf:type Headset'
        - 'headset_1 hasColor white'
        - 'headset_2 rdf:type Headset'
        - 'headset_2 hasColor black'
      myself:
        - 'myself sees headset_1'
        - 'myself sees headset_2'
        - 'lena sees headset_2'
      lena:
        - 'lena sees headset_2'
        - 'headset_2 isVisible true'
        - 'headset_1 isVisible false'
    turns:
      - say: can you give me the headset
        expect:
          statements:
            - '?a actsOnObject headset_2'
            - '?a receivedBy lena'
          reply: black

  - id: visible-notebook-fact-then-other-one
    description: 'a fact about "the notebook" goes to the visible yellow one (reply "yellow"); "no, the other one" moves it to the purple one'
    kb:
      all:
        - 'notebook_1 rdf:type Notebook'
        - 'notebook_1 hasColor yellow'
        - 'notebook_2 rdf:type Notebook'
        - 'notebook_2 hasColor purple'
      myself:
        - 'human sees notebook_1'
      human:
        - 'human sees notebook_1'
        - 'notebook_1 isVisible true'
        - 'notebook_2 isVisible false'
    turns:
      - say: The notebook is full.
        expect:
          statements:
            - 'notebook_1 hasFeature full'
          reply: yellow
      - say: No, the other one.
        expect:
          removed:
            - 'notebook_1 hasFeature full'
          statements:
            - 'notebook_2 hasFeature full'

  - id: location-is-the-distinguishing-feature
    description: 'two calculators that differ only by location: the history-resolved one is named by its place ("desk")'
    kb:
      all:
        - 'calculator_1 rdf:type Calculator'
        - 'calculator_1 isOn desk_1'
        - 'calculator_2 rdf:type Calculator'
        - 'calculator_2 isOn shelf_1'
    turns:
      - say: The calculator on the desk is broken.
        expect:
          statements:
            - 'calculator_1 hasFeature broken'
      - say: Give me the calculator.
        expect:
          statements:
            - '?a actsOnObject calculator_1'
          reply: desk

  - id: sloppy-visible-binder-i-meant-green
    description: '"plz give me the binder" picks the visible orange binder (reply "orange"); "i meant teh green one" corrects it'
    kb:
      all:
        - 'binder_1 rdf:type Binder'
        - 'binder_1 hasColor orange'
        - 'binder_2 rdf:type Binder'
        - 'binder_2 hasColor green'
      myself:
        - 'human sees binder_1'
      human:
        - 'human sees binder_1'
        - 'binder_1 isVisible true'
        - 'binder_2 isVisible false'
    turns:
      - say: plz give me the binder
        expect:
          statements:
            - '?a actsOnObject binder_1'
          reply: orange
      - say: i meant teh green one
        expect:
          removed:
            - '* actsOnObject binder_1'
          statements:
            - '?b actsOnObject binder_2'

  - id: correction-after-clarification
    description: 'the speaker answered a clarification with "the red one", then says "no, the blue one": the order is redone with the blue pen'
    kb:
      all:
        - 'pen_1 rdf:type Pen'
        - 'pen_1 hasColor red'
        - 'pen_2 rdf:type Pen'
        - 'pen_2 hasColor blue'
    turns:
      - say: Give me the pen.
        clarify:
          - question: red|blue
            answer: The red one.
        expect:
          statements:
            - '?a actsOnObject pen_1'
      - say: No, the blue one.
        expect:
          removed:
            - '* actsOnObject pen_1'
          statements:
            - '?b rdf:type Give'
            - '?b actsOnObject pen_2'

  - id: correction-keeps-recipient
    description: 'history picks the green folder for Marco (reply "green"); "No, I meant the blue one." gives the blue folder to Marco instead'
    kb:
      all:
        - 'folder_1 rdf:type Folder'
        - 'folder_1 hasColor green'
        - 'folder_2 rdf:type Folder'
        - 'folder_2 hasColor blue'
    turns:
      - say: The green folder is empty.
        expect:
          statements:
            - 'folder_1 hasFeature empty'
      - say: Give the folder to Marco.
        expect:
          statements:
            - '?a actsOnObject folder_1'
            - '?a receivedBy marco'
          reply: green
      - say: No, I meant the blue one.
        expect:
          removed:
            - '* actsOnObject folder_1'
          statements:
            - '?b actsOnObject folder_2'
            - '?b receivedBy marco'

  - id: fact-by-words-then-other-one
    description: '"no, the other one" after a fact about the white headset moves the fact to the black headset'
    kb:
      all:
        - 'headset_1 rdf:type Headset'
        - 'headset_1 hasColor white'
        - 'headset_2 rdf:type Headset'
        - 'headset_2 hasColor black'
    turns:
      - say: The white headset is broken.
        expect:
          statements:
            - 'headset_1 hasFeature broken'
      - say: No, the other one.
        expect:
          removed:
            - 'headset_1 hasFeature broken'
          statements:
            - 'headset_2 hasFeature broken'
          absent:
            - 'headset_1 hasFeature broken'

  - id: speaker-marco-sees-pink-highlighter
    description: 'speaker Marco sees only the pink highlighter (reply "pink"); "no, the yellow one" gives him the yellow one'
    speaker: marco
    kb:
      all:
        - 'highlighter_1 rdf:type Highlighter'
        - 'highlighter_1 hasColor yellow'
        - 'highlighter_2 rdf:type Highlighter'
        - 'highlighter_2 hasColor pink'
      myself:
        - 'myself sees highlighter_1'
        - 'myself sees highlighter_2'
        - 'marco sees highlighter_2'
      marco:
        - 'marco sees highlighter_2'
        - 'highlighter_2 isVisible true'
        - 'highlighter_1 isVisible false'
    turns:
      - say: Give me the highlighter.
        expect:
          statements:
            - '?a actsOnObject highlighter_2'
            - '?a receivedBy marco'
          reply: pink
      - say: No, the yellow one.
        expect:
          removed:
            - '* actsOnObject highlighter_2'
          statements:
            - '?b actsOnObject highlighter_1'
            - '?b receivedBy marco'

  - id: visible-charger-size-then-big-one
    description: 'chargers differing by size, only the small one visible to the speaker (reply "small"); "no the big one" corrects it'
    kb:
      all:
        - 'charger_1 rdf:type Charger'
        - 'charger_1 hasSize big'
        - 'charger_2 rdf:type Charger'
        - 'charger_2 hasSize small'
      myself:
        - 'human sees charger_2'
      human:
        - 'human sees charger_2'
        - 'charger_2 isVisible true'
        - 'charger_1 isVisible false'
    turns:
      - say: give me the charger pls
        expect:
          statements:
            - '?a actsOnObject charger_2'
          reply: small
      - say: no the big one
        expect:
          removed:
            - '* actsOnObject charger_2'
          statements:
            - '?b actsOnObject charger_1'

  - id: it-resolved-then-grey-one
    description: '"give it to marco" takes the black laptop just mentioned; "no, the grey one" redoes the order with the grey laptop, still for Marco'
    kb:
      all:
        - 'laptop_1 rdf:type Laptop'
        - 'laptop_1 hasColor black'
        - 'laptop_2 rdf:type Laptop'
        - 'laptop_2 hasColor grey'
    turns:
      - say: the black laptop is slow
        expect:
          statements:
            - 'laptop_1 hasFeature slow'
      - say: give it to marco
        expect:
          statements:
            - '?a actsOnObject laptop_1'
            - '?a receivedBy marco'
      - say: no, the grey one
        expect:
          removed:
            - '* actsOnObject laptop_1'
          statements:
            - '?b actsOnObject laptop_2'
            - '?b receivedBy marco'
