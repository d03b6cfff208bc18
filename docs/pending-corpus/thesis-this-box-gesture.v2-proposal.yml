# NOT VALID corpus format v1 — a proposal (.yml, so `dialogs eval docs/pending-corpus/` skips it).
#
# The thesis' own transcript of figure 6.10 (section 6.2.3): Jerry asks "What's
# in the box?", Jido asks "Which box, the toolbox or the cardboard box?", and
# Jerry answers "This box" while pointing at the cardboard box (perception adds
# `jerry pointsAt cardBoardBox` and `jerry looksAt cardBoardBox` *between* the
# question and the answer). Format v1 has `before` on turns only, and a
# clarification question and its answer belong to the same turn, so the gesture
# can only be given before the question — which changes the story (the robot
# then needs no question at all: see corpus/thesis-moving-to-london.yaml,
# cases jerry-points-while-asking-about-the-box and jerry-points-at-this-box).
#
# Proposal for format v2: an optional `before` in a `clarify` item, with the
# same shape as a turn's `before`, applied just before that answer is said.
suite: thesis-this-box-gesture
speaker: jerry
kb:
  all:
    - table rdf:type Table
    - cardBoardBox rdf:type CardBoardBox
    - cardBoardBox isVisible true
    - toolbox rdf:type Toolbox
    - toolbox isVisible true
    - videoTape1 rdf:type VideoTape
    - videoTape1 isOn table
  myself:
    - videoTape2 rdf:type VideoTape
    - videoTape2 rdfs:label "Jido-E"
    - videoTape2 isIn cardBoardBox
cases:
  - id: jerry-answers-this-box-pointing
    source: thesis 6.2.3, figure 6.10
    turns:
      - say: What's in the box?
        clarify:
          - question: toolbox.*cardboard box|cardboard box.*toolbox
            before:
              add:
                jerry: [jerry pointsAt cardBoardBox, jerry looksAt cardBoardBox]
            answer: This box.
        expect:
          answer: [videoTape2]
          reply: Jido-E
