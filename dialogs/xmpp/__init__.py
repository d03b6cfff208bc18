"""``dialogs xmpp``: the robot as an XMPP (Jabber) chat contact, as in the thesis' experiments.

A thin transport over :class:`dialogs.session.Session`: each allowed JID talks
to its own session; see ``bot.DialogsBot``.
"""
