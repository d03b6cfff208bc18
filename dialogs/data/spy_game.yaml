# The demo scene of the Spy game modes (thesis figures 6.8-6.9): what the human can see, and one bottle
# hidden from them. `dialogs chat --scenario dialogs/data/spy_game.yaml --mode spy-guess` (or spy-answer)
speaker: human
kb:
  all:
    - table rdf:type Table
    - shelf rdf:type Shelf
    - blue_bottle rdf:type Bottle
    - blue_bottle hasColor blue
    - blue_bottle isOn table
    - yellow_bottle rdf:type Bottle
    - yellow_bottle hasColor yellow
    - yellow_bottle isOn table
    - orange_bottle rdf:type Bottle
    - orange_bottle hasColor orange
    - cup_with_handle rdf:type Cup
    - cup_with_handle isOn table
  myself:
    - orange_bottle isVisible true
  human:
    - blue_bottle isVisible true
    - yellow_bottle isVisible true
    - cup_with_handle isVisible true
    - orange_bottle isVisible false
