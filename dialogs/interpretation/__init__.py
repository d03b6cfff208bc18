"""Interpretation: what a resolved sentence means for the robot (thesis 5.2-5.3).

``analysis`` tells information, desires, questions, learning and social turns apart; ``information``,
``desires`` and ``questions`` build statements or KB queries; ``pipeline`` runs parse ▸ resolve ▸
interpret ▸ verbalise for one dialogue, including the clarification loop.
"""
