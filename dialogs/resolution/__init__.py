"""Resolution: grounding the parsed sentence in the KB from the speaker's point of view (thesis 5.2).

- ``nominal``: nominal groups → ids (descriptions, pronouns, "other", "one", perspective filters, ambiguity);
- ``verbal``: verbal groups → actions with thematic roles (action library, range checks);
- ``knowledge``: the KB view (speaker's model for queries, recorded writes);
- ``context``: the anaphora history; ``vocabulary``: the linguistic data (vocabulary.yaml).
"""
