# Thesis figure 5.6: two bananas, a yellow one and a green one, in the speaker's model,
# so "the banana" needs a clarification ("the yellow one or the green one?").
ontology: commonsense
robot: myself
speaker: human
kb:
  all:
    - human rdf:type Human
    - banana_01 rdf:type Banana
    - banana_01 hasColor yellow
    - banana_02 rdf:type Banana
    - banana_02 hasColor green
