# The dialogue modes over REST (issue 14, part 3): a breakfast table the robot sees (a cup and a plate it
# knows, a white cluster it does not: Odd One Out), two bottles and the cup Tom sees (the Spy game), and
# objects a perception module adds during the tests (Point & Learn: what Tom points at).
ontology: commonsense
robot: myself
speaker: tom
kb:
  all:
    - tom rdf:type Human
    - table rdf:type Table
    - cup_1 rdf:type Cup
    - cup_1 isOn table
    - plate_1 rdf:type Plate
    - plate_1 isOn table
    - OBJ001 rdf:type Object
    - OBJ001 hasColor white
    - OBJ001 isOn table
    - blue_bottle rdf:type Bottle
    - blue_bottle hasColor blue
    - blue_bottle isOn table
    - yellow_bottle rdf:type Bottle
    - yellow_bottle hasColor yellow
    - yellow_bottle isOn table
  myself:
    - table isVisible true
    - cup_1 isVisible true
    - plate_1 isVisible true
    - OBJ001 isVisible true
  tom:
    - cup_1 isVisible true
    - blue_bottle isVisible true
    - yellow_bottle isVisible true
    - plate_1 isVisible false
