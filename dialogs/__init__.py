"""Dialogs: natural-language dialogue grounding for interactive robots.

English sentences are parsed, resolved against the robot's knowledge base from
the speaker's point of view, and turned into RDF statements or spoken answers.
"""

__version__ = "0.1.0"
