# The built-in demo scene of `dialogs chat`: the living room of the thesis'
# "Moving to London" experiment (section 6.2.3, figures 5.1 and 6.10, table 6.3).
#
# Tom and Jerry are packing for London; Jido (the robot, `myself`) watches.
# One video tape ("Lord of the Robots") lies on the table next to the toolbox;
# the other ("Jido-E") is inside the cardboard box, where the robot can see it
# but Tom cannot (table 6.3). Jerry has just come in: he sees the table, the
# two boxes and the tape on the table, and does not know where the other tape is.
#
# Try, as Tom (the default speaker):
#   what is in the box?            -> "Which box, the toolbox or the cardboard box?"
#   the cardboard box              -> the tape Jido-E
#   and where is the other tape?   -> on the table and next to the toolbox
#   can you give me the video tape -> the one Tom can see
# or `dialogs chat --speaker jerry`.
#
# Same keys as a corpus file header (docs/spec/scenario-format.md): `all`
# goes to the robot's model and to every agent's model.
ontology: commonsense
robot: myself
speaker: tom
kb:
  all:
    - myself rdfs:label "Jido"
    - tom rdf:type Human
    - tom rdfs:label "Tom"
    - jerry rdf:type Human
    - jerry rdfs:label "Jerry"
    - table rdf:type Table
    - cardBoardBox rdf:type CardBoardBox
    - cardBoardBox rdfs:label "cardboard box"
    - cardBoardBox isVisible true
    - toolbox rdf:type Toolbox
    - toolbox rdfs:label "toolbox"
    - toolbox isVisible true
    - toolbox isOn table
    - videoTape1 rdf:type VideoTape
    - videoTape1 rdfs:label "Lord of the Robots"
    - videoTape1 isOn table
    - videoTape1 isNextTo toolbox
    - videoTape1 isVisible true
  myself:              # the robot's beliefs about itself (table 6.3)
    - videoTape2 rdf:type VideoTape
    - videoTape2 rdfs:label "Jido-E"
    - videoTape2 isIn cardBoardBox
    - videoTape2 isVisible true
  tom:                 # the robot's beliefs about Tom (table 6.3)
    - videoTape2 rdf:type VideoTape
    - videoTape2 rdfs:label "Jido-E"
    - videoTape2 isIn cardBoardBox
    - videoTape2 isVisible false
  jerry: []            # Jerry knows only what everybody sees
