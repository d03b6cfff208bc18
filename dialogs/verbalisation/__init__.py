"""Verbalisation: KB ids and outcomes back into natural English (labels, articles, lists)."""

from dialogs.verbalisation.phrases import Describer, join, indefinite, plural, number_word, capitalise

__all__ = ["Describer", "join", "indefinite", "plural", "number_word", "capitalise"]
