"""The dialogue modes over XMPP, where the transport matters: the robot speaks first (its opening line comes
before the reply to a person's first message), and ``/mode`` switches a person's dialogue. A private prosody,
the real ``dialogs xmpp`` bot, a slixmpp user client."""

from __future__ import annotations

from pathlib import Path

import pytest

from test_xmpp_bot import Bot
from xmpp_harness import ChatClient, Prosody

SCENE = Path(__file__).parents[2] / "dialogs" / "data" / "breakfast.yaml"   # a cup, a plate, two unknown clusters

pytestmark = [pytest.mark.needs("prosody", "prosodyctl", "openssl"), pytest.mark.slow]


def test_odd_one_out_opens_the_chat_and_mode_switches_to_the_spy_game(tmp_path):
    prosody = Prosody(tmp_path / "prosody")
    robot = prosody.register("rosie", "robot-pw")
    tom = prosody.register("tom", "tom-pw")
    prosody.start()
    bot = Bot(tmp_path, prosody, robot, "robot-pw", allow=[tom + "=human"], scenario=SCENE,
              extra=("--mode", "odd-one-out"))
    client = None
    try:
        bot.wait_online()
        client = ChatClient(tom, "tom-pw", prosody.port, prosody.ca_file)
        # Rosie asks first: the opening, then the reply to the greeting, which asks again
        client.say(robot, "Servus!")
        assert client.next_reply()[1] == "What is this white thing on the table?"
        assert client.next_reply()[1] == "Hello! What can I do for you? What is this white thing on the table?"
        assert client.ask(robot, "a mug") == "Alright, it is a mug. What is this black thing on the table?"
        assert client.ask(robot, "my laptop").endswith("The odd one out is the laptop: the others are tableware.")
        # the same person's dialogue, now in the other role of the Spy game
        assert client.ask(robot, "/mode spy-guess") == "Think of something you can see, and give me a hint."
        assert client.ask(robot, "it is white") == "The object is the mug!"
        assert client.ask(robot, "/mode nonsense").startswith("(no mode 'nonsense'")
        assert "human: mode opened" in bot.log() and "Traceback" not in bot.log(), bot.log()
    finally:
        if client is not None:
            client.close()
        bot.stop()
        prosody.stop()
