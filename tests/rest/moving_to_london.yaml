# "Moving to London" (thesis section 6.2.3, figures 5.1 and 6.10, table 6.3):
# Tom and Jerry pack for London in the living room while Jido (the robot) watches.
# videoTape1 lies on the table next to the toolbox, visible to everybody;
# videoTape2 ("Jido-E") is inside the cardboard box: the robot sees it, Tom does not.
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
    - videoTape1 isOn table
    - videoTape1 isNextTo toolbox
    - videoTape1 isVisible true
  myself:
    - videoTape2 rdf:type VideoTape
    - videoTape2 rdfs:label "Jido-E"
    - videoTape2 isIn cardBoardBox
    - videoTape2 isVisible true
  tom:
    - videoTape2 rdf:type VideoTape
    - videoTape2 rdfs:label "Jido-E"
    - videoTape2 isIn cardBoardBox
    - videoTape2 isVisible false
  jerry:
    - videoTape2 rdf:type VideoTape
    - videoTape2 rdfs:label "Jido-E"
    - videoTape2 isIn cardBoardBox
    - videoTape2 isVisible true
