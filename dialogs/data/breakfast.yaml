# The demo scene of the Odd One Out and Point & Learn modes (thesis figures 6.4-6.6): a breakfast table
# with a cup and a plate the robot knows, and two clusters perception only gives as objects with a colour.
# `dialogs chat --scenario dialogs/data/breakfast.yaml --mode odd-one-out`
speaker: human
kb:
  all:
    - table rdf:type Table
    - cup_1 rdf:type Cup
    - cup_1 isOn table
    - plate_1 rdf:type Plate
    - plate_1 isOn table
    - OBJ001 rdf:type Object
    - OBJ001 hasColor white
    - OBJ001 isOn table
    - OBJ002 rdf:type Object
    - OBJ002 hasColor black
    - OBJ002 isOn table
  myself:
    - table isVisible true
    - cup_1 isVisible true
    - plate_1 isVisible true
    - OBJ001 isVisible true
    - OBJ002 isVisible true
