"""``dialogs serve``: dialogue sessions over HTTP (a REST API and a web chat page).

A thin transport over :class:`dialogs.session.Session`: the routes parse and
check requests, find the session, call ``handle`` and return the reply; all
grounding happens in the session. See ``app.create_app``.
"""
