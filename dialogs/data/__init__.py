"""Data files shipped with Dialogs: the built-in demo scene (``living_room.yaml``) of ``dialogs chat``."""
